#pragma once
// Motion in the heat map's legend and messages, in millimetres whatever units the mesh is in: the
// template is in metres, a character in its own (centimetres, inches, ...), converted by the fit's
// similarity (metres per unit = 1 / its scale), so a real-sized character reads in real millimetres.
#include <QString>

namespace parley::widgets {

// "4.2 mm" for a motion of `value` mesh units.
QString motionInMillimetres(double value, double metresPerUnit);

}  // namespace parley::widgets
