#include "parley/character/Similarity.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "parley/base/Error.h"

namespace parley::character {

Similarity Similarity::inverse() const {
    Similarity inv;
    inv.scale = 1.0 / scale;
    inv.rotation = rotation.transpose();
    inv.translation = -(inv.scale * (inv.rotation * translation));
    return inv;
}

Similarity fitSimilarity(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst) {
    if (src.size() != dst.size() || src.size() < 3)
        throw Error("a similarity fit needs at least three point pairs, got " + std::to_string(src.size()));
    Eigen::Matrix3Xd a(3, src.size()), b(3, dst.size());
    for (std::size_t i = 0; i < src.size(); ++i) {
        a.col(Eigen::Index(i)) = src[i];
        b.col(Eigen::Index(i)) = dst[i];
    }
    // Collinear points leave a rotation about their line undetermined.
    const Eigen::Matrix3Xd centred = a.colwise() - a.rowwise().mean();
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
    const auto& sv = svd.singularValues();
    if (sv(0) <= 0 || sv(1) < 1e-6 * sv(0)) throw Error("the landmarks are (nearly) collinear: cannot align");
    const Eigen::Matrix4d m = Eigen::umeyama(a, b, true);
    Similarity s;
    const Eigen::Matrix3d sr = m.topLeftCorner<3, 3>();
    s.scale = std::cbrt(sr.determinant());
    if (!(s.scale > 0)) throw Error("the landmarks give a degenerate alignment (mirrored or zero scale)");
    s.rotation = sr / s.scale;
    s.translation = m.topRightCorner<3, 1>();
    return s;
}

}  // namespace parley::character
