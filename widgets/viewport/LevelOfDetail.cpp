#include "viewport/LevelOfDetail.h"

#include "parley/character/MeshResampling.h"

namespace parley::widgets {

LevelOfDetail LevelOfDetail::build(const parley::Mesh& full, std::size_t targetVertices,
                                   const parley::Progress& progress) {
    LevelOfDetail lod;
    if (full.faceCount() == 0 || targetVertices * 4 > full.vertexCount() * 3) return lod;
    character::DecimationOptions options;
    options.keepBorders = true;
    options.wellShaped = true;
    character::ResampledMesh decimated = character::decimateMesh(full, targetVertices, options, progress);
    // Borders, seams or a mesh OpenMesh could take little of may leave too little to gain.
    if (decimated.mesh.faceCount() == 0 || decimated.mesh.vertexCount() * 4 > full.vertexCount() * 3) return lod;
    lod.fullVertices_.reserve(decimated.source.size());
    for (const auto& source : decimated.source) lod.fullVertices_.push_back(source.front().first);
    lod.mesh_ = std::move(decimated.mesh);
    lod.fullVertexCount_ = full.vertexCount();
    return lod;
}

void LevelOfDetail::gather(const float* full, std::size_t components, float* lod) const {
    for (std::size_t i = 0; i < fullVertices_.size(); ++i) {
        const float* from = full + std::size_t(fullVertices_[i]) * components;
        for (std::size_t k = 0; k < components; ++k) lod[i * components + k] = from[k];
    }
}

std::vector<float> LevelOfDetail::gather(const std::vector<float>& full, std::size_t components) const {
    if (full.size() != fullVertexCount_ * components) return {};
    std::vector<float> lod(fullVertices_.size() * components);
    gather(full.data(), components, lod.data());
    return lod;
}

}  // namespace parley::widgets
