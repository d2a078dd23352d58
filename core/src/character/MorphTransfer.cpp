#include "parley/character/MorphTransfer.h"

#include <Eigen/Dense>
#include <memory>

#include "parley/base/Error.h"

namespace parley::character {
namespace {

// The rigid motion that best fits displacements d_k of points x_k, to first order: translation
// = mean d, rotation vector w = J^-1 sum (x_k - c) x d_k with J the points' inertia tensor about
// their centroid c. Returns the displacement it gives at `p`.
class LinearRigidFit {
public:
    LinearRigidFit(const std::vector<float>& rest, const std::vector<std::uint32_t>& points) : points_(points) {
        centroid_.setZero();
        for (std::uint32_t v : points) centroid_ += point(rest, v);
        centroid_ /= double(points.size());
        Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
        for (std::uint32_t v : points) {
            const Eigen::Vector3d r = point(rest, v) - centroid_;
            inertia += r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
            arms_.push_back(r);
        }
        inverse_ = inertia.completeOrthogonalDecomposition().pseudoInverse();
    }

    void fit(const float* displacement) {
        translation_.setZero();
        Eigen::Vector3d torque = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const Eigen::Vector3d d = point(displacement, points_[k]);
            translation_ += d;
            torque += arms_[k].cross(d);
        }
        translation_ /= double(points_.size());
        rotation_ = inverse_ * torque;
    }
    Eigen::Vector3d at(const Eigen::Vector3d& p) const { return translation_ + rotation_.cross(p - centroid_); }

private:
    static Eigen::Vector3d point(const std::vector<float>& a, std::uint32_t v) { return point(a.data(), v); }
    static Eigen::Vector3d point(const float* a, std::uint32_t v) { return {a[3 * v], a[3 * v + 1], a[3 * v + 2]}; }
    std::vector<std::uint32_t> points_;
    std::vector<Eigen::Vector3d> arms_;
    Eigen::Vector3d centroid_, translation_, rotation_;
    Eigen::Matrix3d inverse_;
};

}  // namespace

BlendShapes transferBlendShapes(const CharacterBinding& b, const BlendShapes& shapes, JawMorph jaw) {
    b.validate("character");
    if (shapes.vertices != b.sourceVertexCount())
        throw Error("character: the blend shapes have " + std::to_string(shapes.vertices) +
                    " vertices, the binding's template " + std::to_string(b.sourceVertexCount()));
    const std::size_t nt = b.targetVertexCount();
    BlendShapes out;
    out.names = shapes.names;
    out.vertices = nt;
    out.targets.assign(shapes.count() * nt * 3, 0.f);
    const Eigen::Matrix3d linear = b.sourceToTarget.scale * b.sourceToTarget.rotation;
    const Eigen::Matrix3f linearF = linear.cast<float>();

    const bool jawMoves = jaw == JawMorph::Linearised && b.jawVertices.size() >= 3;
    std::vector<std::uint32_t> jawTargets;
    std::vector<Eigen::Vector3d> jawInSource;  // the jaw vertices' rest positions in template coordinates
    if (jawMoves) {
        const Eigen::Matrix3d back = linear.inverse();
        for (std::uint32_t v = 0; v < nt; ++v)
            if (b.motion[v] == PartMotion::Jaw) {
                const Eigen::Vector3d x(b.target.positions[3 * v], b.target.positions[3 * v + 1],
                                        b.target.positions[3 * v + 2]);
                jawTargets.push_back(v);
                jawInSource.emplace_back(back * (x - b.sourceToTarget.translation));
            }
    }
    std::unique_ptr<LinearRigidFit> rigid;
    if (jawMoves) rigid = std::make_unique<LinearRigidFit>(b.sourceRest, b.jawVertices);

    for (std::size_t c = 0; c < shapes.count(); ++c) {
        const float* d = shapes.target(c);
        float* o = out.target(c);
        for (std::uint32_t v = 0; v < nt; ++v) {
            const VertexBinding& vb = b.bindings[v];
            if (b.motion[v] != PartMotion::Surface || vb.weight <= 0) continue;
            Eigen::Vector3f sum = Eigen::Vector3f::Zero();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t s = b.sourceTriangles[3 * vb.triangle + std::size_t(k)];
                sum += (vb.barycentric[k] * vb.weight) * Eigen::Vector3f(d[3 * s], d[3 * s + 1], d[3 * s + 2]);
            }
            const Eigen::Vector3f moved = linearF * sum;
            for (int a = 0; a < 3; ++a) o[3 * v + a] = moved[a];
        }
        if (!jawTargets.empty()) {
            rigid->fit(d);
            for (std::size_t k = 0; k < jawTargets.size(); ++k) {
                const Eigen::Vector3d moved = linear * rigid->at(jawInSource[k]);
                for (int a = 0; a < 3; ++a) o[3 * jawTargets[k] + a] = float(moved[a]);
            }
        }
    }
    return out;
}

}  // namespace parley::character
