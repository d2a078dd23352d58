#include "BlendShapeConvert.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "ResourcePaths.h"
#include "parley/base/BlendShapeProjection.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/WeightsTable.h"
#include "parley/blendshape/ModelBlendShapes.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/MorphTransfer.h"

namespace parley::cli {

bool isBlendShapeConversion(const std::string& in, const std::string& out) {
    return isWeightsTablePath(in) || blendshape::isBlendShapePath(out);
}

int runBlendShapeConvert(const std::string& in, const std::string& out, Arguments& args) {
    const std::string modelPath = args.option("model", "");
    const auto templatePath = args.option("template");
    const std::string characterPath = args.option("character", "");
    const std::string hubert = args.option("hubert", "");
    const double fps = args.number("fps", 0.0);
    const bool dense = args.flag("dense");
    const bool quiet = args.flag("quiet");
    args.positionals();  // in and out, taken by the caller
    args.finish();
    if (isGltfPath(in)) throw Error(in, "convert reads blend-shape weights from a .csv/.json table, not from glTF");
    if (templatePath && !characterPath.empty()) throw Error("give --template or --character, not both");
    if (!(fps >= 0) || fps > 1e6) throw Error("option --fps must be a positive frame rate");
    // W lives in the checkpoint; the bundled model's is used only when asked for by omission, as
    // everywhere else in parley-cli.
    const std::string checkpoint = modelPath.empty() ? defaultModelPath() : modelPath;
    const model::Animator animator(checkpoint, hubert);
    Mesh templ = templatePath ? readMesh(*templatePath) : animator.defaultTemplate();
    std::optional<character::CharacterBinding> binding;
    if (!characterPath.empty()) {
        binding = character::readCharacter(characterPath);
        if (binding->sourceVertexCount() != animator.info().vertexCount)
            throw Error(characterPath, "was fitted to a template of " + std::to_string(binding->sourceVertexCount()) +
                                           " vertices; " + checkpoint + " has " +
                                           std::to_string(animator.info().vertexCount));
        templ.positions = binding->sourceRest;
    }
    animator.checkTopology(templ);
    BlendShapes shapes = blendshape::modelBlendShapes(animator, templ);

    BlendShapeWeights weights;
    if (isWeightsTablePath(in)) {
        std::vector<std::string> missing;
        weights = matchWeightColumns(readWeightsTable(in, fps > 0 ? fps : animator.info().fps), shapes.names, &missing);
        if (!missing.empty() && !quiet)
            std::cerr << "note: " << in << " has no column for " << missing.size() << " of " << shapes.count()
                      << " elements (first: " << missing.front() << "); they stay at weight 0\n";
    } else {
        const VertexSequence seq = readSequence(in, fps > 0 ? fps : animator.info().fps, templ.vertexCount());
        const BlendShapeProjection p = projectOntoBlendShapes(seq, templ.positions, shapes);
        weights = p.weights;
        if (!quiet) {
            char line[200];
            std::snprintf(line, sizeof line,
                          "projected %zu frames onto %zu elements of W: residual RMS %.3g (max %.3g) for motion RMS "
                          "%.3g (%.1f%%)\n",
                          seq.frames, shapes.count(), p.residualRms, p.residualMax, p.motionRms,
                          p.motionRms > 0 ? 100.0 * p.residualRms / p.motionRms : 0.0);
            std::cout << line;
        }
    }
    if (fps > 0) weights.fps = fps;

    if (binding) shapes = character::transferBlendShapes(*binding, shapes);
    const Mesh& mesh = binding ? binding->target : templ;
    if (blendshape::isBlendShapePath(out)) {
        GltfExportOptions options;
        options.sparse = !dense;
        const auto written = blendshape::writeBlendShapeAnimation(out, mesh, shapes, weights, options);
        if (!quiet) {
            std::cout << "wrote " << out << ": " << weights.frames << " frames, " << shapes.count() << " blend shapes";
            if (!written.table)
                std::cout << " (" << written.gltf.sparseTargets << " sparse; morph data "
                          << written.gltf.targetBytes / 1024 << " KiB of " << written.gltf.denseTargetBytes / 1024
                          << " KiB dense)";
            std::cout << "\n";
        }
        return 0;
    }
    // A vertex cache: evaluate the blend shapes (on the character's own mesh with --character).
    const VertexSequence seq = evaluateBlendShapes(mesh.positions, shapes, weights);
    writeSequence(out, seq, &mesh);
    if (!quiet)
        std::cout << "wrote " << out << ": " << seq.frames << " frames x " << seq.vertices << " vertices at " << seq.fps
                  << " fps\n";
    return 0;
}

}  // namespace parley::cli
