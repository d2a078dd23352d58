#pragma once
// The per-frame half of a character binding, laid out for speed: for every moving target vertex
// the three template vertices it follows with their weights (barycentric x falloff) in one flat
// array, the normal-offset term only where the offset is not negligible, and the jaw parts apart.
// One frame of a 50,000-vertex character is a single pass over these arrays.
#include <cstdint>
#include <vector>

#include "parley/character/CharacterBinding.h"

namespace parley::character {

class Retargeter {
public:
    explicit Retargeter(const CharacterBinding& binding);

    std::size_t sourceVertices() const { return sourceRest_.size() / 3; }
    std::size_t targetVertices() const { return targetRest_.size() / 3; }
    // sourceFrame: 3 Ns floats of the template's topology; out: 3 Nt floats. Not const: it
    // reuses scratch buffers, so one Retargeter serves one thread.
    void apply(const float* sourceFrame, float* out);

private:
    struct Follower {
        std::uint32_t vertex;
        std::uint32_t source[3];
        float weight[3];
    };
    struct OffsetFollower {
        std::uint32_t vertex, triangle;
        float offset;  // normal offset x falloff
    };
    std::vector<float> sourceRest_, targetRest_, registered_;
    std::vector<std::uint32_t> triangles_;
    std::vector<Follower> followers_;
    std::vector<OffsetFollower> offsetFollowers_;
    std::vector<std::uint32_t> offsetTriangles_;  // the triangles offset followers use, once each
    std::vector<std::uint32_t> jawTargets_, jawSources_;
    std::vector<std::uint32_t> staticVertices_;  // rigid with the head, or faded out: always at rest
    float linear_[9];                            // s R, template to character
    double rotation_[9], translation_[3], scale_ = 1;
    std::vector<float> moved_, normalDelta_;
};

}  // namespace parley::character
