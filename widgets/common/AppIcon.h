#pragma once
// The application icon drawn with QPainter (the same design as resources/icons/parley.svg, which
// the desktop entry uses), so the window icon needs no SVG image plugin at run time.
#include <QIcon>

namespace parley::widgets {
QIcon appIcon();
}
