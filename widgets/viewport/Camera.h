#pragma once
// An orbit camera in GLM: it circles a target at a distance. Mouse deltas are in pixels so the
// feel is the same at any window size. Y is up and the face looks down +Z (FLAME / VOCASET).
#include <glm/glm.hpp>

namespace parley::widgets {

class Camera {
public:
    enum class View { Front, Left, Right, Top };

    void orbit(float dxPixels, float dyPixels);
    void pan(float dxPixels, float dyPixels, float viewportHeight);
    void zoom(float steps);                             // > 0 moves closer
    void frame(const glm::vec3& center, float radius);  // fit a bounding sphere
    void setView(View view);                            // keeps target and distance

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::vec3 eye() const;
    const glm::vec3& target() const { return target_; }
    float distance() const { return distance_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    void setOrientation(float yaw, float pitch);

private:
    glm::vec3 target_{0.f};
    float distance_ = 1.f;
    float radius_ = 0.5f;   // of the framed object, sets clip planes
    float yaw_ = 0.f;       // around +Y; 0 = looking from +Z
    float pitch_ = 0.f;     // elevation, radians
    float fovY_ = 0.5236f;  // 30 degrees: little perspective distortion on faces
};

}  // namespace parley::widgets
