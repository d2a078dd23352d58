#pragma once
// A lighter stand-in for a big mesh, drawn by the viewport while its picture moves on a software
// renderer: at 85k-100k vertices llvmpipe's own per-triangle work caps the frame rate (issue 17),
// and triangles of a pixel or two are not missed in motion. Its vertices are a subset of the full
// mesh's (OpenMesh's halfedge collapses leave the survivors where they were), so every frame and
// every per-vertex attribute of the full mesh becomes the LOD's by indexing, without re-fitting.
// Borders and seams keep all their vertices (no cracks) and no triangle is turned over. Plain
// C++, no Qt: the viewport builds it on a worker thread.
#include <cstdint>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"

namespace parley::widgets {

class LevelOfDetail {
public:
    // Below this a full mesh draws at 60+ fps on llvmpipe (21k vertices: 105 fps) and is left alone.
    static constexpr std::size_t kMinVertices = 30000;
    // About the 21k head's triangle count, which llvmpipe draws at 100 fps.
    static constexpr std::size_t kTargetVertices = 20000;

    static bool worthBuilding(const parley::Mesh& full) {
        return full.vertexCount() >= kMinVertices && full.faceCount() > 0;
    }
    // Decimates `full` to about `targetVertices`. Empty (!valid()) when that would not remove at
    // least a quarter of its vertices. Throws parley::Cancelled when `progress` is cancelled.
    static LevelOfDetail build(const parley::Mesh& full, std::size_t targetVertices = kTargetVertices,
                               const parley::Progress& progress = {});

    bool valid() const { return !fullVertices_.empty(); }
    // Triangles over the LOD's own vertex indices; positions are the full mesh's rest pose.
    const parley::Mesh& mesh() const { return mesh_; }
    std::size_t vertexCount() const { return fullVertices_.size(); }
    std::size_t fullVertexCount() const { return fullVertexCount_; }
    // LOD vertex i is full vertex fullVertices()[i]; ascending.
    const std::vector<std::uint32_t>& fullVertices() const { return fullVertices_; }

    // `components` floats per vertex (3 for positions and colours, 1 for scalars), from the full
    // mesh's vertices to the LOD's: lod[i * components + k] = full[fullVertices()[i] * components + k].
    void gather(const float* full, std::size_t components, float* lod) const;
    // The same for a whole attribute; one of another size than the full mesh's gives an empty one,
    // which the renderer reads as "none", as it does for the full mesh.
    std::vector<float> gather(const std::vector<float>& full, std::size_t components) const;

private:
    parley::Mesh mesh_;
    std::vector<std::uint32_t> fullVertices_;
    std::size_t fullVertexCount_ = 0;
};

}  // namespace parley::widgets
