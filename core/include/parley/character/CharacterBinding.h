#pragma once
// How a user's character follows a model's topology, once fitted: every target vertex is bound to
// a triangle of the registered template (barycentric coordinates plus an offset along the
// triangle's normal) and moves with that triangle's displacement; separate rigid parts move as a
// whole: eyeballs and upper teeth stay with the head, lower teeth and tongue follow the jaw (a
// rigid transform fitted to the template's chin region each frame). Vertices far off the face
// (hair, a long neck) fade to rest. The rest pose is reproduced exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"
#include "parley/base/VertexSequence.h"
#include "parley/character/Landmarks.h"
#include "parley/character/Similarity.h"

namespace parley::character {

enum class PartMotion : std::uint8_t { Surface = 0, Head = 1, Jaw = 2 };
const char* partMotionName(PartMotion motion);

// One separate part of the target (a connected component or an imported object) and what it does.
struct TargetPart {
    std::string name;  // its group name, or "part N"
    PartMotion motion = PartMotion::Surface;
    std::string reason;  // why it was classified so ("name 'Eye_L'", "inside the mouth, below the lip line")
    std::size_t vertices = 0;
};

struct VertexBinding {
    std::uint32_t triangle = 0;  // index into sourceTriangles / 3
    float barycentric[3] = {1, 0, 0};
    float normalOffset = 0;  // along the registered triangle's unit normal, target units
    float weight = 1;        // 1 follows fully, 0 stays at rest
};

struct RegionResidual {
    std::string region;
    double rms = 0, max = 0;  // target units
    std::size_t vertices = 0;
};

struct FitReport {
    std::vector<RegionResidual> regions;  // distance of the registered template to the target surface
    double landmarkRms = 0;               // registered landmark vertices to the placed landmarks
    std::size_t unmatched = 0;            // template vertices with no counterpart (the back of a face mask)
    double headSize = 0;                  // the target's face size in its units (for relative figures)
    double seconds = 0;
    int iterations = 0;
    std::vector<float> targetResidual;  // per target vertex: distance to the registered template
};

class CharacterBinding {
public:
    Mesh target;                    // the character as imported (its units, orientation, UVs, groups)
    LandmarkSet targetLandmarks;    // as placed by the user
    LandmarkSet sourceLandmarks;    // the template's
    Similarity sourceToTarget;      // template coordinates -> target coordinates
    std::vector<float> sourceRest;  // the template positions the fit used (3 Ns)
    std::vector<std::uint32_t> sourceTriangles;
    std::vector<float> registered;        // the template fitted onto the target, target coordinates (3 Ns)
    std::vector<VertexBinding> bindings;  // per target vertex
    std::vector<PartMotion> motion;       // per target vertex
    std::vector<TargetPart> parts;
    std::vector<std::uint32_t> jawVertices;
    std::string modelFingerprint;  // the checkpoint's topology fingerprint (empty: not checked)
    FitReport report;

    std::size_t sourceVertexCount() const { return sourceRest.size() / 3; }
    std::size_t targetVertexCount() const { return target.vertexCount(); }

    // Throws parley::Error naming `where` unless the arrays agree with each other.
    void validate(const std::string& where) const;

    // Source frames (the model's topology, absolute positions) to target frames. Frames whose
    // source equals sourceRest give exactly target.positions.
    VertexSequence transfer(const VertexSequence& source, const Progress& progress = {}) const;
    // One frame. It prepares the per-frame arrays each call: for playback, keep a Retargeter.
    void transferFrame(const float* sourceFrame, float* targetFrame) const;
};

}  // namespace parley::character
