#pragma once
// glTF 2.0 export of a blend-shape animation (.glb binary or .gltf with the buffer embedded):
// the rest mesh, triangulated, with normals and, where it has UVs, vertices split at UV seams
// (glTF has one UV per vertex); one morph target per blend shape, named in mesh.extras.targetNames
// (which Blender and three.js read), stored as a sparse accessor where that is smaller; one
// animation with a LINEAR `weights` channel at the frame rate. Written through tinygltf.
#include <cstddef>
#include <string>

#include "parley/base/BlendShapes.h"
#include "parley/base/Mesh.h"

namespace parley {

struct GltfExportOptions {
    bool sparse = true;  // sparse accessors for targets where they save bytes
    // Target vertices whose displacement is at most this fraction of the target's largest one are
    // stored as zero in sparse targets (0: only exact zeros are left out; dense targets keep all).
    float sparseThreshold = 0.f;
    // Scale every target by its weight's largest |value| in the clip and the weights down by the
    // same factor, so weights lie in [-1, 1] (1 = the clip's strongest pose of that element).
    // The model's raw weights reach tens, and Blender clamps shape-key values to [-10, 10]. The
    // factors are kept in mesh.extras.weightScales (raw weight = glTF weight x scale).
    bool normaliseWeights = true;
    std::string audioName;  // file name of the speech, in the extras
    std::string generator = "Parley";
};

struct GltfExportStats {
    std::size_t vertices = 0, triangles = 0;  // after triangulation and the UV-seam split
    std::size_t sparseTargets = 0, denseTargets = 0;
    std::size_t targetBytes = 0;       // morph target data as written (indices + values)
    std::size_t denseTargetBytes = 0;  // the same targets, all dense
    std::size_t fileBytes = 0;
    double maxDroppedDisplacement = 0;  // largest displacement a sparse target left out
};

bool isGltfPath(const std::string& path);  // .glb or .gltf

// `mesh` gives the rest positions, faces and UVs; `shapes` and `weights` share its vertex count
// and their target count. Atomic; throws parley::Error naming the file.
GltfExportStats writeGltf(const std::string& path, const Mesh& mesh, const BlendShapes& shapes,
                          const BlendShapeWeights& weights, const GltfExportOptions& options = {});

}  // namespace parley
