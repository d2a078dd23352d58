#include "FaceLandmarks.h"

namespace parley::character {

FaceLandmarks faceLandmarks(const SourceRig& rig, const std::vector<Eigen::Vector3d>& pose) {
    auto at = [&](const char* name, const Eigen::Vector3d& fallback) {
        const Landmark* l = rig.landmarks.find(name);
        return l ? pose[std::size_t(l->vertex)] : fallback;
    };
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    FaceLandmarks f;
    f.eye[0] = at("eye_left", zero);
    f.eye[1] = at("eye_right", zero);
    f.mouthLeft = at("mouth_corner_left", zero);
    f.mouthRight = at("mouth_corner_right", zero);
    f.noseTip = at("nose_tip", zero);
    const Eigen::Vector3d mouth = 0.5 * (f.mouthLeft + f.mouthRight);
    f.upperLip = at("upper_lip_mid", mouth);
    f.lowerLip = at("lower_lip_mid", mouth);
    f.mouthWidth = (f.mouthLeft - f.mouthRight).norm();
    f.chin = at("chin", mouth - (0.5 * (f.eye[0] + f.eye[1]) - mouth));
    f.axes = faceAxes(0.5 * (f.eye[0] + f.eye[1]), mouth, f.noseTip, f.mouthLeft - f.mouthRight);
    f.lips = OpeningCurve(f.mouthRight, f.mouthLeft, 0.5 * (f.upperLip + f.lowerLip), f.axes.up);
    const char* side[2] = {"left", "right"};
    for (int e = 0; e < 2; ++e) {
        const double guess = 0.25 * (f.eye[0] - f.eye[1]).norm();
        const Eigen::Vector3d out = (e == 0 ? 1.0 : -1.0) * guess * f.axes.left;
        f.eyeInner[e] = at((std::string("eye_inner_") + side[e]).c_str(), f.eye[e] - out);
        f.eyeOuter[e] = at((std::string("eye_outer_") + side[e]).c_str(), f.eye[e] + out);
        f.lids[e] = OpeningCurve(f.eyeInner[e], f.eyeOuter[e], f.eye[e], f.axes.up);
    }
    f.eyeWidth = 0.5 * ((f.eyeInner[0] - f.eyeOuter[0]).norm() + (f.eyeInner[1] - f.eyeOuter[1]).norm());
    return f;
}

}  // namespace parley::character
