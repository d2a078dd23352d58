#include "FaceRegions.h"

#include <algorithm>
#include <cmath>

namespace parley::synth {

double lipLineY(const HeadModel& head, double x) {
    const double r = std::min(1.0, std::abs(x) / head.mouthCorner.x);
    return head.mouthCenter.y + (head.mouthCorner.y - head.mouthCenter.y) * r * r;
}

double vermilionWeight(const HeadModel& head, const Vec3& p) {
    const double cx = head.mouthCorner.x, lt = head.identity.lipThickness;
    const double r = std::abs(p.x) / (cx + 0.05);
    if (r >= 1.0 || p.z < head.mouthCenter.z - 2.2) return 0.0;
    const double shape = std::pow(1.0 - r * r, 0.55);
    const double dy = p.y - lipLineY(head, p.x);
    // Upper lip with a cupid's bow (a dip at the midline), lower lip fuller.
    const double bow = 1.0 - 0.12 * std::exp(-p.x * p.x / 0.08);
    const double height = dy >= 0 ? (0.95 * lt * bow) * shape + 0.05 : (1.1 * lt) * shape + 0.05;
    const double edge = 1.0 - smoothstep(height - 0.12, height + 0.04, std::abs(dy));
    return edge * (1.0 - smoothstep(0.9, 1.0, r));
}

double perioralWeight(const HeadModel& head, const Vec3& p) {
    const double cx = head.mouthCorner.x + 1.1;
    const double dy = p.y - lipLineY(head, p.x);
    const double ey = dy >= 0 ? 2.0 : 2.3;
    const double e = (p.x / cx) * (p.x / cx) + (dy / ey) * (dy / ey);
    const double front = smoothstep(head.mouthCenter.z - 4.5, head.mouthCenter.z - 2.0, p.z);
    return (1.0 - smoothstep(0.25, 1.0, e)) * front;
}

double eyebrowWeight(const HeadModel& head, const Vec3& p) {
    const Vec3& b = head.browCenter;
    const double ax = std::abs(p.x);
    const double u = (ax - b.x) / 2.1;  // -1 inner end, +1 outer end
    if (std::abs(u) > 1.15 || p.z < 3.0) return 0.0;
    const double arch = b.y + 0.35 - 0.45 * u * u - 0.15 * u;
    const double thickness = 0.36 * (1.0 - 0.5 * (u + 1.0) * 0.5);
    const double across = 1.0 - smoothstep(thickness * 0.35, thickness, std::abs(p.y - arch));
    const double along = 1.0 - smoothstep(0.85, 1.1, std::abs(u));
    return across * along;
}

double browRegionWeight(const HeadModel& head, const Vec3& p) {
    const Vec3& b = head.browCenter;
    const double above = smoothstep(b.y - 1.6, b.y - 0.2, p.y) * (1.0 - smoothstep(b.y + 2.0, b.y + 6.5, p.y));
    const double front = smoothstep(2.5, 6.0, p.z);
    const double lateral = 1.0 - smoothstep(b.x + 1.5, b.x + 3.5, std::abs(p.x));
    return above * front * lateral;
}

double faceWeight(const HeadModel& head, const Vec3& p) {
    const double front = smoothstep(0.5, 3.0, p.z);
    const double vertical = smoothstep(head.chin.y - 1.2, head.chin.y - 0.2, p.y) *
                            (1.0 - smoothstep(head.browCenter.y + 4.5, head.browCenter.y + 6.0, p.y));
    return front * vertical;
}

}  // namespace parley::synth
