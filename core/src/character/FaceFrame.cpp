#include "FaceFrame.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace parley::character {

FaceAxes faceAxes(const Eigen::Vector3d& eyes, const Eigen::Vector3d& mouth, const Eigen::Vector3d& noseTip,
                  const Eigen::Vector3d& left) {
    FaceAxes axes;
    axes.left = left.normalized();
    axes.up = (eyes - mouth) - (eyes - mouth).dot(axes.left) * axes.left;
    axes.up.normalize();
    axes.forward = axes.left.cross(axes.up);
    // The nose stands out of the face: that fixes the sign whatever the handedness of the file.
    if (axes.forward.dot(noseTip - 0.5 * (eyes + mouth)) < 0) axes.forward = -axes.forward;
    return axes;
}

OpeningCurve::OpeningCurve(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& middle,
                           const Eigen::Vector3d& up) {
    centre_ = 0.5 * (a + b);
    along_ = b - a;
    halfWidth_ = std::max(0.5 * along_.norm(), 1e-12);
    along_.normalize();
    up_ = up - up.dot(along_) * along_;
    up_.normalize();
    sag_ = (middle - centre_).dot(up_);
}

double OpeningCurve::across(const Eigen::Vector3d& p) const { return (p - centre_).dot(along_) / halfWidth_; }

double OpeningCurve::height(const Eigen::Vector3d& p) const {
    const double t = std::clamp(across(p), -1.0, 1.0);
    return (p - centre_).dot(up_) - sag_ * (1 - t * t);
}

}  // namespace parley::character
