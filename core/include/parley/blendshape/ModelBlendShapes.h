#pragma once
// A trained model's output as blend shapes, shared by the CLI and the GUI's export: the elements
// of W as named targets (on the model's template, or carried onto a character), the decoded
// weights, and one writer that picks .glb/.gltf or a .csv/.json weights table by extension.
#include <string>

#include "parley/base/BlendShapes.h"
#include "parley/base/GltfExport.h"
#include "parley/base/Mesh.h"
#include "parley/character/CharacterBinding.h"
#include "parley/model/Animator.h"

namespace parley::blendshape {

// alpha * W row c for every element, named e<c>_<region> where the template's regions are known.
BlendShapes modelBlendShapes(const model::Animator& animator, const Mesh& templ);

// The decoded weights as a table with the shapes' names (gains and style baked in).
BlendShapeWeights decodedWeights(const model::Animator& animator, const model::AudioFeatures& features,
                                 const model::StyleStats& style, const Mesh& templ, const model::ElementGains& gains,
                                 const std::vector<std::string>& names, const Progress& progress = {});

// .glb, .gltf, .csv or .json.
bool isBlendShapePath(const std::string& path);

struct BlendShapeWrite {
    bool table = false;    // a weights table was written (no mesh)
    GltfExportStats gltf;  // for .glb/.gltf
};

// `mesh` (the template, or a character's mesh with `shapes` transferred onto it) is used by glTF
// only. Throws parley::Error naming the file.
BlendShapeWrite writeBlendShapeAnimation(const std::string& path, const Mesh& mesh, const BlendShapes& shapes,
                                         const BlendShapeWeights& weights, const GltfExportOptions& options = {});

}  // namespace parley::blendshape
