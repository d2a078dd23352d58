#include "viewport/Colormap.h"

#include <algorithm>
#include <cmath>

namespace parley::widgets {
namespace {
struct Stop {
    float t, r, g, b;
};
// Hand-placed stops; luminance rises monotonically from stop to stop.
constexpr std::array<Stop, 7> kStops{{{0.00f, 0.02f, 0.02f, 0.08f},
                                      {0.18f, 0.20f, 0.05f, 0.38f},
                                      {0.36f, 0.50f, 0.10f, 0.48f},
                                      {0.54f, 0.80f, 0.22f, 0.35f},
                                      {0.72f, 0.96f, 0.45f, 0.15f},
                                      {0.88f, 0.99f, 0.72f, 0.25f},
                                      {1.00f, 0.99f, 0.96f, 0.70f}}};
}  // namespace

QColor heatColor(float t) {
    t = std::clamp(std::isfinite(t) ? t : 0.f, 0.f, 1.f);
    std::size_t i = 1;
    while (i + 1 < kStops.size() && kStops[i].t < t) ++i;
    const Stop& a = kStops[i - 1];
    const Stop& b = kStops[i];
    const float u = (t - a.t) / (b.t - a.t);
    return QColor::fromRgbF(a.r + (b.r - a.r) * u, a.g + (b.g - a.g) * u, a.b + (b.b - a.b) * u);
}

std::vector<unsigned char> heatColormapRgba(int size) {
    std::vector<unsigned char> out(std::size_t(size) * 4);
    for (int i = 0; i < size; ++i) {
        const QColor c = heatColor(float(i) / float(std::max(1, size - 1)));
        out[i * 4 + 0] = static_cast<unsigned char>(c.red());
        out[i * 4 + 1] = static_cast<unsigned char>(c.green());
        out[i * 4 + 2] = static_cast<unsigned char>(c.blue());
        out[i * 4 + 3] = 255;
    }
    return out;
}

}  // namespace parley::widgets
