#pragma once
// The face's own axes and opening lines, from landmark points in any frame: "up" (mouth to eyes),
// "forward" (out of the face, toward the nose tip), and the curve of the lip line (or a lid line)
// through its two corners and its middle. Binding and part classification ask which side of an
// opening a point lies on, which holds whatever the character's orientation and units.
#include <Eigen/Core>

namespace parley::character {

struct FaceAxes {
    Eigen::Vector3d up, forward, left;
};

// eyes/mouth: the midpoints of the eye centres and of the mouth corners; left: toward the
// character's left (mouth_corner_left - mouth_corner_right).
FaceAxes faceAxes(const Eigen::Vector3d& eyes, const Eigen::Vector3d& mouth, const Eigen::Vector3d& noseTip,
                  const Eigen::Vector3d& left);

class OpeningCurve {
public:
    OpeningCurve() = default;
    // cornerA/cornerB: the two corners; middle: a point on the line between them at the centre
    // (between the upper and lower lip, the centre of the eye opening); up: the face's up.
    OpeningCurve(const Eigen::Vector3d& cornerA, const Eigen::Vector3d& cornerB, const Eigen::Vector3d& middle,
                 const Eigen::Vector3d& up);
    // Signed height of p above the curve along `up` (positive: the upper side).
    double height(const Eigen::Vector3d& p) const;
    // Position along the opening: -1 and 1 at the corners.
    double across(const Eigen::Vector3d& p) const;
    double halfWidth() const { return halfWidth_; }

private:
    Eigen::Vector3d centre_{0, 0, 0}, along_{1, 0, 0}, up_{0, 1, 0};
    double halfWidth_ = 1, sag_ = 0;
};

}  // namespace parley::character
