#pragma once
// The heat-map colour ramp: near-black violet through red and orange to pale yellow, perceptually
// ordered so a brighter colour always means more. Used by the GL shader (as a lookup texture)
// and by CPU-drawn legends and sparklines so both agree.
#include <QColor>
#include <array>
#include <vector>

namespace parley::widgets {

QColor heatColor(float t);  // t clamped to [0, 1]
std::vector<unsigned char> heatColormapRgba(int size = 256);

}  // namespace parley::widgets
