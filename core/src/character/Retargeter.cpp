#include "parley/character/Retargeter.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace parley::character {
namespace {

// Offsets below this fraction of the face size move less than float rounding would show.
constexpr double kNegligibleOffset = 1e-4;

void unitNormal(const float* a, const float* b, const float* c, float* n) {
    const float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const float inv = len > 0 ? 1.f / len : 0.f;
    n[0] *= inv, n[1] *= inv, n[2] *= inv;
}

}  // namespace

Retargeter::Retargeter(const CharacterBinding& b)
    : sourceRest_(b.sourceRest), targetRest_(b.target.positions), registered_(b.registered),
      triangles_(b.sourceTriangles), jawSources_(b.jawVertices) {
    const Eigen::Matrix3d linear = b.sourceToTarget.scale * b.sourceToTarget.rotation;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            linear_[3 * r + c] = float(linear(r, c));
            rotation_[3 * r + c] = b.sourceToTarget.rotation(r, c);
        }
    for (int k = 0; k < 3; ++k) translation_[k] = b.sourceToTarget.translation[k];
    scale_ = b.sourceToTarget.scale;
    const double negligible = kNegligibleOffset * std::max(b.report.headSize, 1e-12);
    std::vector<bool> usedTriangle(triangles_.size() / 3, false);
    for (std::uint32_t v = 0; v < b.targetVertexCount(); ++v) {
        const VertexBinding& vb = b.bindings[v];
        const bool jaw = b.motion[v] == PartMotion::Jaw && b.jawVertices.size() >= 3;
        if (jaw) jawTargets_.push_back(v);
        if (!jaw && (b.motion[v] != PartMotion::Surface || vb.weight <= 0)) staticVertices_.push_back(v);
        if (b.motion[v] != PartMotion::Surface || vb.weight <= 0) continue;
        Follower f{v, {}, {}};
        for (int k = 0; k < 3; ++k) {
            f.source[k] = triangles_[3 * vb.triangle + k];
            f.weight[k] = vb.barycentric[k] * vb.weight;
        }
        followers_.push_back(f);
        if (std::abs(vb.normalOffset) > negligible) {
            offsetFollowers_.push_back({v, vb.triangle, vb.normalOffset * vb.weight});
            if (!usedTriangle[vb.triangle]) offsetTriangles_.push_back(vb.triangle);
            usedTriangle[vb.triangle] = true;
        }
    }
    moved_.resize(sourceRest_.size());
    normalDelta_.resize(triangles_.size());
}

void Retargeter::apply(const float* source, float* out) {
    const std::size_t ns = sourceVertices();
    bool still = true;
    for (std::size_t i = 0; i < ns; ++i) {
        const float d[3] = {source[3 * i] - sourceRest_[3 * i], source[3 * i + 1] - sourceRest_[3 * i + 1],
                            source[3 * i + 2] - sourceRest_[3 * i + 2]};
        still = still && d[0] == 0 && d[1] == 0 && d[2] == 0;
        for (int r = 0; r < 3; ++r)
            moved_[3 * i + r] = linear_[3 * r] * d[0] + linear_[3 * r + 1] * d[1] + linear_[3 * r + 2] * d[2];
    }
    if (still) {  // the rest pose, exactly
        std::copy(targetRest_.begin(), targetRest_.end(), out);
        return;
    }
    for (std::uint32_t v : staticVertices_) std::copy_n(&targetRest_[3 * v], 3, out + 3 * v);

    const float* moved = moved_.data();
    const float* rest = targetRest_.data();
    for (const Follower& f : followers_) {
        const float* a = moved + 3 * f.source[0];
        const float* b = moved + 3 * f.source[1];
        const float* c = moved + 3 * f.source[2];
        // Summed in locals: `out` could alias `moved` as far as the compiler knows.
        const float x = rest[3 * f.vertex] + f.weight[0] * a[0] + f.weight[1] * b[0] + f.weight[2] * c[0];
        const float y = rest[3 * f.vertex + 1] + f.weight[0] * a[1] + f.weight[1] * b[1] + f.weight[2] * c[1];
        const float z = rest[3 * f.vertex + 2] + f.weight[0] * a[2] + f.weight[1] * b[2] + f.weight[2] * c[2];
        float* o = out + 3 * f.vertex;
        o[0] = x, o[1] = y, o[2] = z;
    }
    if (!offsetFollowers_.empty()) {
        // A vertex off the surface keeps its distance along the turning normal.
        for (std::uint32_t t : offsetTriangles_) {
            const std::uint32_t* v = &triangles_[3 * t];
            float moved[3][3], before[3], after[3];
            for (int k = 0; k < 3; ++k)
                for (int c = 0; c < 3; ++c) moved[k][c] = registered_[3 * v[k] + c] + moved_[3 * v[k] + c];
            unitNormal(&registered_[3 * v[0]], &registered_[3 * v[1]], &registered_[3 * v[2]], before);
            unitNormal(moved[0], moved[1], moved[2], after);
            for (int c = 0; c < 3; ++c) normalDelta_[3 * t + c] = after[c] - before[c];
        }
        for (const OffsetFollower& f : offsetFollowers_)
            for (int c = 0; c < 3; ++c) out[3 * f.vertex + c] += f.offset * normalDelta_[3 * f.triangle + c];
    }
    if (!jawTargets_.empty()) {
        // The chin region's rigid motion (Kabsch, template frame) carried into the character's:
        // x' = x + (Q - I)(x - t) + s R t_jaw with Q = R R_jaw R^T.
        Eigen::Matrix3Xd from(3, jawSources_.size()), to(3, jawSources_.size());
        for (std::size_t k = 0; k < jawSources_.size(); ++k)
            for (int c = 0; c < 3; ++c) {
                from(c, Eigen::Index(k)) = sourceRest_[3 * jawSources_[k] + c];
                to(c, Eigen::Index(k)) = source[3 * jawSources_[k] + c];
            }
        const Eigen::Matrix4d m = Eigen::umeyama(from, to, false);
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(rotation_);
        const Eigen::Map<const Eigen::Vector3d> t(translation_);
        const Eigen::Matrix3d q = r * m.topLeftCorner<3, 3>() * r.transpose() - Eigen::Matrix3d::Identity();
        const Eigen::Vector3d shift = scale_ * (r * m.topRightCorner<3, 1>()) - q * t;
        for (std::uint32_t v : jawTargets_) {
            const Eigen::Vector3d x(targetRest_[3 * v], targetRest_[3 * v + 1], targetRest_[3 * v + 2]);
            const Eigen::Vector3d moved = q * x + shift;
            for (int c = 0; c < 3; ++c) out[3 * v + c] = float(x[c] + moved[c]);
        }
    }
}

}  // namespace parley::character
