#include "parley/synth/HeadAppearance.h"

#include <cmath>

#include "FaceRegions.h"

namespace parley::synth {

namespace {
Vec3 mix(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }
}  // namespace

std::vector<float> headColors(const HeadModel& head) {
    const Vec3 skin{0.86, 0.70, 0.60}, lip{0.74, 0.42, 0.42}, brow{0.42, 0.31, 0.25};
    const Vec3 cavity{0.22, 0.05, 0.07}, teeth{0.9, 0.88, 0.82}, sclera{0.93, 0.92, 0.90}, iris{0.30, 0.42, 0.55},
        pupil{0.05, 0.05, 0.06};
    std::vector<float> colors(head.rest.size() * 3);
    for (std::size_t v = 0; v < head.rest.size(); ++v) {
        const Vec3& p = head.rest[v];
        const VertexInfo& info = head.info[v];
        Vec3 c = skin;
        switch (info.part) {
            case VertexPart::MouthCavity: {
                // Teeth just behind the lips (upper and lower), then the dark oral cavity.
                const double depth = info.cavityDepth;
                if (depth > 0.2 && depth < 0.4 && info.rowsFromSlit != 0 && std::abs(info.column) <= 7) c = teeth;
                else c = mix(lip * 0.7, cavity, std::min(1.0, depth * 2.5));
                break;
            }
            case VertexPart::UpperLip:
            case VertexPart::LowerLip: c = lip; break;
            case VertexPart::Eyeball: {
                const Vec3& centre = head.eyeCenter[info.eye > 0 ? 0 : 1];
                const Vec3 d = normalize(p - centre);
                const Vec3 gaze = normalize(Vec3{0.0, -0.05, 1.0});
                const double angle = std::acos(std::max(-1.0, std::min(1.0, dot(d, gaze))));
                c = angle < 0.2 ? pupil : angle < 0.52 ? mix(iris, pupil, 0.15) : sclera;
                break;
            }
            default: {
                // Skin: a little warmer on cheeks and nose, red lips, dark brows.
                c = mix(c, Vec3{0.88, 0.62, 0.56},
                        0.5 * std::exp(-length(Vec3{std::abs(p.x), p.y, p.z} - head.cheek) / 2.0));
                c = mix(c, lip, vermilionWeight(head, p));
                c = mix(c, brow, 0.9 * eyebrowWeight(head, p));
            }
        }
        colors[3 * v] = float(c.x), colors[3 * v + 1] = float(c.y), colors[3 * v + 2] = float(c.z);
    }
    return colors;
}

render::Image renderHead(const HeadModel& head, const std::vector<float>& positions, int width, int height,
                         double yawDegrees, const std::vector<float>* colors) {
    render::RenderOptions options;
    options.width = width;
    options.height = height;
    options.view.yawDegrees = yawDegrees;
    options.view.pitchDegrees = 4;
    // Frame the face (brow to chin), not the whole head and neck.
    options.view.center = {0.0, -0.025, 0.0};
    options.view.radius = 0.125;
    options.view.fill = 1.0;
    const auto tris = render::triangulate(head.mesh);
    const std::vector<float> own = colors ? std::vector<float>() : headColors(head);
    return render::renderTriangles(positions, tris, colors ? *colors : own, options);
}

}  // namespace parley::synth
