#include "character/CharacterOrientation.h"

#include <vector>

namespace parley::widgets {

glm::mat3 uprightRotation(const parley::character::Similarity& sourceToTarget) {
    // R maps template directions to target ones; its transpose brings the target back.
    const Eigen::Matrix3d& r = sourceToTarget.rotation;
    glm::mat3 m(1.f);
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row)
            m[col][row] = float(r(col, row));  // glm is column-major: m[col][row] = R^T(row, col)
    return m;
}

std::optional<glm::mat3> uprightFromLandmarks(const parley::character::SourceRig& rig,
                                              const QVector<CharacterLandmark>& placed) {
    std::vector<Eigen::Vector3d> src, dst;
    for (const CharacterLandmark& l : placed) {
        const auto* t = rig.landmarks.find(l.name.toStdString());
        if (!t) continue;
        src.emplace_back(t->position[0], t->position[1], t->position[2]);
        dst.emplace_back(l.position[0], l.position[1], l.position[2]);
    }
    if (src.size() < 3) return std::nullopt;
    try {
        return uprightRotation(parley::character::fitSimilarity(src, dst));
    } catch (const std::exception&) {
        return std::nullopt;  // collinear so far: keep the current view
    }
}

glm::mat3 rotationForUpAxis(CharacterUp up) {
    if (up != CharacterUp::Z) return glm::mat3(1.f);
    // Columns are the images of the mesh's x, y, z: x stays, +z becomes up, -y comes towards the camera.
    return glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

}  // namespace parley::widgets
