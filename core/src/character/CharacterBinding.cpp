#include "parley/character/CharacterBinding.h"

#include <cmath>

#include "base/MeshFormats.h"
#include "parley/base/Error.h"
#include "parley/character/Retargeter.h"

namespace parley::character {
namespace {}  // namespace

const char* partMotionName(PartMotion motion) {
    switch (motion) {
        case PartMotion::Surface: return "follows the surface";
        case PartMotion::Head: return "rigid with the head";
        case PartMotion::Jaw: return "follows the jaw";
    }
    return "?";
}

void CharacterBinding::validate(const std::string& where) const {
    const std::size_t ns = sourceVertexCount(), nt = targetVertexCount();
    auto fail = [&](const std::string& what) { throw Error(where, "inconsistent character binding: " + what); };
    if (sourceRest.size() % 3 || ns == 0) fail("no template positions");
    if (registered.size() != sourceRest.size()) fail("the registered template has another vertex count");
    if (sourceTriangles.empty() || sourceTriangles.size() % 3) fail("no template triangles");
    for (auto i : sourceTriangles)
        if (i >= ns) fail("a template triangle refers to a missing vertex");
    for (auto i : jawVertices)
        if (i >= ns) fail("a jaw vertex is out of range");
    if (target.positions.size() % 3 || nt == 0) fail("no character vertices");
    if (target.faceCount() == 0) fail("the character has no faces");
    meshio::validateMesh(where, target);  // faces, UVs, groups and materials address what exists
    if (bindings.size() != nt || motion.size() != nt) fail("the binding does not cover every character vertex");
    const std::size_t triangles = sourceTriangles.size() / 3;
    for (const auto& b : bindings) {
        if (b.triangle >= triangles) fail("a vertex is bound to a missing triangle");
        if (!std::isfinite(b.barycentric[0] + b.barycentric[1] + b.barycentric[2] + b.normalOffset + b.weight))
            fail("a vertex binding is not finite");
    }
    for (auto m : motion)
        if (m != PartMotion::Surface && m != PartMotion::Head && m != PartMotion::Jaw) fail("unknown part motion");
    for (float x : sourceRest)
        if (!std::isfinite(x)) fail("non-finite template position");
    for (float x : target.positions)
        if (!std::isfinite(x)) fail("non-finite character position");
}

void CharacterBinding::transferFrame(const float* sourceFrame, float* targetFrame) const {
    Retargeter(*this).apply(sourceFrame, targetFrame);
}

VertexSequence CharacterBinding::transfer(const VertexSequence& source, const Progress& progress) const {
    if (source.vertices != sourceVertexCount())
        throw Error("the animation has " + std::to_string(source.vertices) +
                    " vertices, the character was fitted to a template with " + std::to_string(sourceVertexCount()));
    VertexSequence out(source.frames, targetVertexCount(), source.fps);
    Retargeter retargeter(*this);
    for (std::size_t f = 0; f < source.frames; ++f) {
        if (f % 64 == 0) {
            progress.checkCancelled();
            progress.report(double(f) / double(std::max<std::size_t>(source.frames, 1)),
                            "retargeting to the character");
        }
        retargeter.apply(source.frame(f), out.frame(f));
    }
    progress.report(1.0, "retargeted");
    return out;
}

}  // namespace parley::character
