#include "parley/blendshape/ModelBlendShapes.h"

#include "parley/base/Error.h"
#include "parley/base/WeightsTable.h"
#include "parley/character/TemplateRegions.h"

namespace parley::blendshape {

BlendShapes modelBlendShapes(const model::Animator& animator, const Mesh& templ) {
    animator.checkTopology(templ);
    BlendShapes s;
    s.vertices = templ.vertexCount();
    s.targets = animator.morphTargets();
    s.names = elementNames(s, character::templateRegionMasks(templ));
    return s;
}

BlendShapeWeights decodedWeights(const model::Animator& animator, const model::AudioFeatures& features,
                                 const model::StyleStats& style, const Mesh& templ, const model::ElementGains& gains,
                                 const std::vector<std::string>& names, const Progress& progress) {
    BlendShapeWeights w;
    w.values = animator.decodeWeights(features, style, templ, gains, progress);
    w.names = names;
    w.frames = features.frames();
    w.fps = features.fps();
    if (w.values.size() != w.frames * names.size())
        throw Error("decoded weights: " + std::to_string(names.size()) + " names for " +
                    std::to_string(animator.info().channels) + " elements");
    return w;
}

bool isBlendShapePath(const std::string& path) { return isGltfPath(path) || isWeightsTablePath(path); }

BlendShapeWrite writeBlendShapeAnimation(const std::string& path, const Mesh& mesh, const BlendShapes& shapes,
                                         const BlendShapeWeights& weights, const GltfExportOptions& options) {
    BlendShapeWrite out;
    if (isWeightsTablePath(path)) {
        writeWeightsTable(path, weights, options.audioName);
        out.table = true;
    } else if (isGltfPath(path)) {
        out.gltf = writeGltf(path, mesh, shapes, weights, options);
    } else {
        throw Error(path, "blend shapes are written as .glb, .gltf, .csv or .json");
    }
    return out;
}

}  // namespace parley::blendshape
