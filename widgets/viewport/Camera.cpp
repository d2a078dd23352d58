#include "viewport/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace parley::widgets {

namespace {
constexpr float kOrbitRadiansPerPixel = 0.008f;
constexpr float kPitchLimit = 1.55f;  // just short of straight up/down, where yaw degenerates
}  // namespace

void Camera::orbit(float dx, float dy) {
    yaw_ -= dx * kOrbitRadiansPerPixel;
    pitch_ = std::clamp(pitch_ + dy * kOrbitRadiansPerPixel, -kPitchLimit, kPitchLimit);
}

void Camera::pan(float dx, float dy, float viewportHeight) {
    // Move the target so the point under the cursor follows it.
    const float worldPerPixel = 2.f * distance_ * std::tan(fovY_ / 2.f) / std::max(1.f, viewportHeight);
    const glm::mat4 v = view();
    const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
    const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
    target_ += (-dx * right + dy * up) * worldPerPixel;
}

void Camera::zoom(float steps) {
    distance_ = std::clamp(distance_ * std::pow(0.85f, steps), radius_ * 0.05f, radius_ * 50.f);
}

void Camera::frame(const glm::vec3& center, float radius) {
    target_ = center;
    radius_ = std::max(radius, 1e-6f);
    distance_ = radius_ / std::sin(fovY_ / 2.f) * 1.05f;
}

void Camera::setView(View view) {
    switch (view) {
        case View::Front: setOrientation(0.f, 0.f); break;
        case View::Left: setOrientation(-1.5707963f, 0.f); break;
        case View::Right: setOrientation(1.5707963f, 0.f); break;
        case View::Top: setOrientation(0.f, 1.2f); break;
    }
}

void Camera::setOrientation(float yaw, float pitch) {
    yaw_ = yaw;
    pitch_ = std::clamp(pitch, -kPitchLimit, kPitchLimit);
}

glm::vec3 Camera::eye() const {
    const glm::vec3 dir(std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), std::cos(yaw_) * std::cos(pitch_));
    return target_ + dir * distance_;
}

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target_, glm::vec3(0.f, 1.f, 0.f)); }

glm::mat4 Camera::projection(float aspect) const {
    const float nearPlane = std::max(distance_ - radius_ * 4.f, distance_ * 0.01f);
    const float farPlane = distance_ + radius_ * 4.f;
    return glm::perspective(fovY_, std::max(aspect, 1e-3f), nearPlane, farPlane);
}

}  // namespace parley::widgets
