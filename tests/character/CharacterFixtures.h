#pragma once
// Targets made from the procedural head for the character tests, each with the ground truth of
// where its vertices lie on the head: a decimated copy (OpenMesh's quadric decimater; surviving
// vertices keep their positions), a 1-to-4 subdivided copy (new vertices at edge midpoints), both
// from MeshResampling, and a re-triangulated copy with shuffled vertex order. All are moved into another frame
// (centimetres, Z-up, turned, shifted), as a character from another tool arrives.
#include <Eigen/Geometry>
#include <map>
#include <random>

#include "character/TriangleBvh.h"
#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"
#include "parley/character/CharacterFitter.h"
#include "parley/character/Landmarks.h"
#include "parley/character/MeshResampling.h"
#include "parley/character/Similarity.h"
#include "parley/character/SourceRig.h"
#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::test {

// A target and, per target vertex, the head vertices (with weights) it is made from.
using DerivedTarget = character::ResampledMesh;

inline character::Similarity characterFrame() {
    character::Similarity s;
    s.scale = 100;  // metres -> centimetres
    // Z-up (the head's +y becomes +z), then turned 25 degrees about the new up axis.
    s.rotation = (Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    s.translation = {12, -5, 140};
    return s;
}

inline void moveInto(Mesh& mesh, const character::Similarity& s) {
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const Eigen::Vector3d p =
            s.apply({mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]});
        for (int k = 0; k < 3; ++k) mesh.positions[3 * v + k] = float(p[k]);
    }
}

inline DerivedTarget subdividedTarget(const Mesh& head) { return character::subdivideMidpoints(head); }
inline DerivedTarget decimatedTarget(const Mesh& head, std::size_t keep) { return character::decimateMesh(head, keep); }

// Only the front of the head, as a face scan arrives: an open surface with a rim (faces whose
// vertices all lie in front of the ears), re-indexed.
inline DerivedTarget faceMaskTarget(const Mesh& head) {
    const auto tri = render::triangulate(head);
    std::vector<long> newIndex(head.vertexCount(), -1);
    DerivedTarget t;
    for (std::size_t i = 0; i < tri.size(); i += 3) {
        bool front = true;
        for (int k = 0; k < 3; ++k)
            front = front && head.positions[3 * tri[i + k] + 2] > 0.02f;  // 2 cm in front of the ears
        if (!front) continue;
        std::uint32_t corner[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = tri[i + k];
            if (newIndex[v] < 0) {
                newIndex[v] = long(t.mesh.vertexCount());
                for (int c = 0; c < 3; ++c) t.mesh.positions.push_back(head.positions[3 * v + c]);
                t.source.push_back({{v, 1.f}});
            }
            corner[k] = std::uint32_t(newIndex[v]);
        }
        t.mesh.addFace({corner[0], corner[1], corner[2]});
    }
    return t;
}

// The same vertices in a shuffled order, each quad of two triangles cut along its other diagonal
// where the pair shares an edge.
inline DerivedTarget retriangulatedTarget(const Mesh& head, unsigned seed = 7) {
    const std::size_t n = head.vertexCount();
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t v = 0; v < n; ++v) order[v] = v;
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    std::vector<std::uint32_t> newIndex(n);
    DerivedTarget t;
    t.source.resize(n);
    t.mesh.positions.resize(3 * n);
    for (std::uint32_t i = 0; i < n; ++i) {
        newIndex[order[i]] = i;
        t.source[i] = {{order[i], 1.f}};
        for (int k = 0; k < 3; ++k) t.mesh.positions[3 * i + k] = head.positions[3 * order[i] + k];
    }
    auto tri = render::triangulate(head);
    // Flip the shared diagonal of consecutive triangle pairs (a b c)(a c d) -> (a b d)(b c d).
    for (std::size_t i = 0; i + 5 < tri.size(); i += 6) {
        const std::uint32_t a = tri[i], b = tri[i + 1], c = tri[i + 2];
        const std::uint32_t* s = &tri[i + 3];
        if (s[0] == a && s[1] == c) {
            const std::uint32_t d = s[2];
            const std::uint32_t flipped[6] = {a, b, d, b, c, d};
            std::copy(flipped, flipped + 6, tri.begin() + long(i));
        }
    }
    for (std::size_t i = 0; i < tri.size(); i += 3)
        t.mesh.addFace({newIndex[tri[i]], newIndex[tri[i + 1]], newIndex[tri[i + 2]]});
    return t;
}

// Landmarks on a target: the template's, moved by `frame` and snapped to the target's surface.
inline character::LandmarkSet landmarksOnTarget(const Mesh& target, const character::SourceRig& rig,
                                                const character::Similarity& frame,
                                                const std::vector<std::string>& only = {}) {
    std::vector<Eigen::Vector3d> points(target.vertexCount());
    for (std::size_t v = 0; v < points.size(); ++v)
        points[v] = {target.positions[3 * v], target.positions[3 * v + 1], target.positions[3 * v + 2]};
    const auto tri = render::triangulate(target);
    const character::TriangleBvh surface(points, tri);
    character::LandmarkSet set;
    for (const auto& l : rig.landmarks.landmarks) {
        if (!only.empty() && std::find(only.begin(), only.end(), l.name) == only.end()) continue;
        const auto hit = surface.closest(frame.apply({l.position[0], l.position[1], l.position[2]}));
        character::Landmark placed;
        placed.name = l.name;
        for (int k = 0; k < 3; ++k) placed.position[k] = hit.point[k];
        set.landmarks.push_back(placed);
    }
    return set;
}

// One stiff ICP step instead of the full schedule, for tests that need a binding, not a good fit
// (file round trips, consistency of two transfer paths): the full fit costs ~45 s a test.
inline character::FitOptions quickFitOptions() {
    character::FitOptions quick;
    quick.stiffness = {50};
    quick.landmarkWeight = {10};
    quick.iterationsPerStage = 1;
    return quick;
}

// A performance on the head's rig: the jaw opening and closing, a smile, a pucker, raised brows,
// a blink, a bilabial press.
inline VertexSequence headPerformance(const synth::HeadModel& head, std::size_t frames = 24) {
    const synth::FaceRig rig(head);
    VertexSequence seq(frames, head.mesh.vertexCount(), 30.0);
    for (std::size_t f = 0; f < frames; ++f) {
        const double t = double(f) / double(frames - 1);
        synth::RigControls c;
        c.jawOpen = 0.8 * std::sin(M_PI * t);
        c.smile = 0.6 * std::sin(2 * M_PI * t);
        c.lipRound = 0.5 * std::max(0.0, std::sin(3 * M_PI * t));
        c.browRaise = 0.7 * std::sin(M_PI * t);
        c.blinkLeft = c.blinkRight = f == frames / 2 ? 1.0 : 0.0;
        c.lipPress = t > 0.8 ? 1.0 : 0.0;
        rig.evaluate(c, seq.frame(f));
    }
    return seq;
}

}  // namespace parley::test
