#include "HeadShape.h"

#include <algorithm>
#include <cmath>

namespace parley::synth {

namespace {

// Approximate ellipsoid distance (exact on the surface, conservative near it).
double ellipsoid(const Vec3& p, const Vec3& c, const Vec3& r) {
    const Vec3 q = p - c;
    const double k0 = length(Vec3{q.x / r.x, q.y / r.y, q.z / r.z});
    const double k1 = length(Vec3{q.x / (r.x * r.x), q.y / (r.y * r.y), q.z / (r.z * r.z)});
    return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -std::min(r.x, std::min(r.y, r.z));
}

// Capsule from a to b whose radius goes from ra to rb.
double taperedCapsule(const Vec3& p, const Vec3& a, const Vec3& b, double ra, double rb) {
    const Vec3 ab = b - a;
    const double t = clamp01(dot(p - a, ab) / dot(ab, ab));
    return length(p - (a + ab * t)) - (ra + (rb - ra) * t);
}

double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

Vec3 mirrorX(const Vec3& p) { return {std::abs(p.x), p.y, p.z}; }

}  // namespace

HeadShape::HeadShape(const HeadIdentity& identity) : id_(identity) {
    const HeadIdentity& d = id_;
    f_.rayOrigin = {0, -1.5, 0.5};
    f_.eyeRadius = 1.22 * d.eyeSize;
    f_.eyeCenter = {3.15 * d.eyeSpacing, 0.0, 6.55};
    const double eyeHalfWidth = 1.55 * d.eyeSize;
    f_.eyeInnerCorner = {f_.eyeCenter.x - eyeHalfWidth, 0.05, 7.35};
    f_.eyeOuterCorner = {f_.eyeCenter.x + eyeHalfWidth, 0.15, 6.75};
    f_.eyeOpenHeight = 1.2 * d.eyeSize;
    const double mouthY = -6.55 * d.faceHeight;
    f_.mouthCenter = {0, mouthY, 9.35};
    f_.mouthCorner = {2.45 * d.mouthWidth, mouthY + 0.05, 8.35};
    f_.browCenter = {3.0 * d.eyeSpacing, 2.1 + d.browHeight, 8.2};
    f_.chin = {0, -11.0 * d.faceHeight * d.chinLength, 7.3};
    f_.jawHinge = {0, -3.2, -0.4};  // effective rotation centre of the mandible (mid ramus)
    f_.cheek = {3.9 * d.faceWidth, -4.6 * d.faceHeight, 6.6};
    f_.noseTip = {0, -3.5 * d.noseLength, 11.2 * d.noseProjection};
}

double HeadShape::skull(const Vec3& p) const {
    const HeadIdentity& d = id_;
    const double fh = d.faceHeight;
    double s = ellipsoid(p, {0, 2.2, -0.9}, {7.25 * d.faceWidth, 9.3, 9.7});
    // Face mass (maxilla and cheeks) and the mandible, narrowing into the chin.
    s = smin(s, ellipsoid(p, {0, -3.2 * fh, 2.6}, {6.3 * d.faceWidth, 6.2 * fh, 6.2}), 2.5);
    s = smin(s, ellipsoid(p, {0, -7.2 * fh, 2.3}, {5.2 * d.jawWidth, 4.0 * fh, 5.9}), 2.2);
    s = smin(s, ellipsoid(p, {0, f_.chin.y + 1.6, 6.5}, {2.5 * d.jawWidth, 1.9, 1.9}), 1.8);
    // Neck: a capsule under the skull, ending in a rounded cut.
    s = smin(s, taperedCapsule(p, {0, -6.5, -1.2}, {0, -19.0, -1.8}, 5.0, 5.6), 3.0);
    // Ears.
    s = smin(s, ellipsoid(mirrorX(p), {7.05 * d.faceWidth, -0.6, -0.9}, {0.8, 2.9, 1.6}), 0.7);
    return s;
}

double HeadShape::face(const Vec3& p) const {
    const HeadIdentity& d = id_;
    const Vec3 m = mirrorX(p);
    double s = skull(p);
    // Brow ridge and cheekbones.
    s = smin(s, ellipsoid(m, {2.7 * d.eyeSpacing, 2.05 + d.browHeight, 7.7}, {2.5, 0.85, 1.25}), 1.3);
    s = smin(s, ellipsoid(m, {4.2 * d.faceWidth, -1.8, 5.9}, {2.1, 1.4, 2.1}), 1.6);
    s = smin(s, ellipsoid(m, f_.cheek, Vec3{2.1, 2.3, 1.8} * d.cheekFullness), 2.0);
    // Eye sockets carved in, eyeballs set into them.
    s = smax(s, -ellipsoid(m, {f_.eyeCenter.x, 0.25, 8.5}, {1.95 * d.eyeSize, 1.35 * d.eyeSize, 1.45}), 1.3);
    s = smin(s, length(m - f_.eyeCenter) - f_.eyeRadius, 0.35);
    // Nose: bridge, tip and alae.
    const Vec3 tip = f_.noseTip;
    s = smin(s, taperedCapsule(p, {0, 1.0, 8.0}, tip + Vec3{0, 0.35, -0.5}, 0.55, 0.95 * d.noseWidth), 0.9);
    s = smin(s, length(p - (tip + Vec3{0, 0.05, -0.3})) - 0.95 * d.noseWidth, 0.6);
    s = smin(s, ellipsoid(m, {1.15 * d.noseWidth, tip.y - 0.25, tip.z - 1.55}, Vec3{0.8, 0.65, 0.75} * d.noseWidth),
             0.5);
    // Lips: two rolls meeting in a crease at the lip line, with corners pulled in.
    const double lt = d.lipThickness, my = f_.mouthCenter.y;
    s = smin(s, ellipsoid(p, {0, my + 0.62 * lt, 8.55}, {2.45 * d.mouthWidth, 0.72 * lt, 1.05}), 0.7);
    s = smin(s, ellipsoid(p, {0, my - 0.68 * lt, 8.35}, {2.25 * d.mouthWidth, 0.78 * lt, 1.05}), 0.7);
    s = smax(s, -ellipsoid(p, {0, my, 9.9}, {2.6 * d.mouthWidth, 0.1, 1.25}), 0.2);
    // Chin pad.
    s = smin(s, ellipsoid(p, {0, f_.chin.y + 1.1, 7.0}, {1.7, 1.2, 1.0}), 1.0);
    return s;
}

double HeadShape::distance(const Vec3& p) const { return face(p); }

Vec3 HeadShape::gradient(const Vec3& p) const {
    const double e = 1e-3;
    return normalize(Vec3{distance(p + Vec3{e, 0, 0}) - distance(p - Vec3{e, 0, 0}),
                          distance(p + Vec3{0, e, 0}) - distance(p - Vec3{0, e, 0}),
                          distance(p + Vec3{0, 0, e}) - distance(p - Vec3{0, 0, e})});
}

Vec3 HeadShape::cast(const Vec3& origin, const Vec3& dir, double maxT) const {
    // March inward from outside so the outermost crossing is found, then bisect.
    double t = maxT, prev = maxT;
    for (int i = 0; i < 400; ++i) {
        const double dist = distance(origin + dir * t);
        if (dist < 0) break;
        prev = t;
        t -= std::max(dist * 0.8, 1e-3);
        if (t <= 0) return origin;
    }
    double lo = std::max(t, 0.0), hi = prev;  // distance(lo) < 0 <= distance(hi)
    for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (lo + hi);
        (distance(origin + dir * mid) < 0 ? lo : hi) = mid;
    }
    return origin + dir * (0.5 * (lo + hi));
}

}  // namespace parley::synth
