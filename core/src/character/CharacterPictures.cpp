#include "parley/character/CharacterPictures.h"

#include <Eigen/Core>

namespace parley::character {
namespace {

std::vector<float> toFrontPositions(const float* positions, std::size_t n, const Similarity& toFront) {
    std::vector<float> out(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
        const Eigen::Vector3d p = toFront.apply({positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
        for (int k = 0; k < 3; ++k) out[3 * v + k] = float(p[k]);
    }
    return out;
}

render::RenderOptions frontal(int width, int height, double yaw = 0) {
    render::RenderOptions o;
    o.width = width;
    o.height = height;
    o.view.yawDegrees = yaw;
    return o;
}

}  // namespace

render::Image renderLandmarks(const Mesh& mesh, const LandmarkSet& landmarks, const Similarity& toFront, int width,
                              int height) {
    const std::size_t n = mesh.vertexCount();
    const auto front = toFrontPositions(mesh.positions.data(), n, toFront);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (std::size_t v = 0; v < n; ++v) {
        lo = lo.cwiseMin(Eigen::Vector3f(front[3 * v], front[3 * v + 1], front[3 * v + 2]));
        hi = hi.cwiseMax(Eigen::Vector3f(front[3 * v], front[3 * v + 1], front[3 * v + 2]));
    }
    const float radius = 0.018f * (hi - lo).norm();
    std::vector<float> colors(3 * n, 0.72f);
    for (const auto& l : landmarks.landmarks) {
        const Eigen::Vector3d p = toFront.apply({l.position[0], l.position[1], l.position[2]});
        const LandmarkDefinition* d = findLandmarkDefinition(l.name);
        const bool seed = d && d->guessSeed;
        for (std::size_t v = 0; v < n; ++v) {
            const float dist =
                (Eigen::Vector3f(front[3 * v], front[3 * v + 1], front[3 * v + 2]) - p.cast<float>()).norm();
            if (dist > radius) continue;
            colors[3 * v] = seed ? 0.9f : 0.1f;
            colors[3 * v + 1] = seed ? 0.15f : 0.35f;
            colors[3 * v + 2] = seed ? 0.1f : 0.95f;
        }
    }
    return render::renderTriangles(front, render::triangulate(mesh), colors, frontal(width, height));
}

render::Image renderFitSheet(const CharacterBinding& binding, int tileWidth, int tileHeight, double residualScale) {
    const Similarity toFront = binding.sourceToTarget.inverse();
    render::Image sheet(3 * tileWidth, tileHeight);
    sheet.paste(renderLandmarks(binding.target, binding.targetLandmarks, toFront, tileWidth, tileHeight), 0, 0);

    const auto registered = toFrontPositions(binding.registered.data(), binding.sourceVertexCount(), toFront);
    std::vector<float> tint(registered.size());
    for (std::size_t i = 0; i < tint.size(); i += 3) tint[i] = 0.55f, tint[i + 1] = 0.75f, tint[i + 2] = 0.55f;
    sheet.paste(render::renderTriangles(registered, binding.sourceTriangles, tint, frontal(tileWidth, tileHeight)),
                tileWidth, 0);

    const double scale = residualScale > 0 ? residualScale : 0.02 * binding.report.headSize;
    std::vector<float> heat = binding.report.targetResidual;
    if (heat.size() != binding.targetVertexCount()) heat.assign(binding.targetVertexCount(), 0.f);
    const auto front = toFrontPositions(binding.target.positions.data(), binding.targetVertexCount(), toFront);
    sheet.paste(render::renderTriangles(front, render::triangulate(binding.target),
                                        render::heatColors(heat, 0.f, float(scale)), frontal(tileWidth, tileHeight)),
                2 * tileWidth, 0);
    return sheet;
}

render::Image renderCharacter(const CharacterBinding& binding, const float* positions, int width, int height,
                              double yawDegrees) {
    const Similarity toFront = binding.sourceToTarget.inverse();
    const auto front = toFrontPositions(positions, binding.targetVertexCount(), toFront);
    // Framed by the rest pose, so the frames of an animation line up.
    const auto rest = toFrontPositions(binding.target.positions.data(), binding.targetVertexCount(), toFront);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
    for (std::size_t i = 0; i < rest.size(); i += 3) {
        lo = lo.cwiseMin(Eigen::Vector3d(rest[i], rest[i + 1], rest[i + 2]));
        hi = hi.cwiseMax(Eigen::Vector3d(rest[i], rest[i + 1], rest[i + 2]));
    }
    render::RenderOptions options = frontal(width, height, yawDegrees);
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    options.view.center = {centre.x(), centre.y(), centre.z()};
    options.view.radius = 0.5 * (hi - lo).maxCoeff();
    return render::renderTriangles(front, render::triangulate(binding.target), {}, options);
}

}  // namespace parley::character
