// parley-cli animate: speech in, vertex animation out, with the bundled default model unless
// --model names another checkpoint.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "PrecisionOption.h"
#include "ResourcePaths.h"
#include "StyleOptions.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"
#include "parley/base/MeshIO.h"
#include "parley/base/ModelAudioReader.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/SequenceStream.h"
#include "parley/blendshape/ModelBlendShapes.h"
#include "parley/blendshape/SilentWeights.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/MorphTransfer.h"
#include "parley/hubert/Precision.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"

namespace {

int runAnimate(parley::cli::Arguments& args) {
    const std::string audioPath = args.required("audio");
    const std::string outPath = args.required("out");
    const std::string modelPath = args.option("model", "");
    const std::string templatePath = args.option("template", "");
    const std::string characterPath = args.option("character", "");
    const auto styles = args.repeated("style");
    const std::string gainsPath = args.option("gains", "");
    const std::string hubert = args.option("hubert", "");
    const int threads = args.threads();
    const std::string device = parley::cli::deviceOption(args);
    const bool dense = args.flag("dense");
    const bool keepSilenceMotion = args.flag("keep-silence-motion");
    const auto requestedPrecision = parley::hubert::parsePrecision(args.option("precision", "fp32"));
    const double sparseThreshold = args.number("sparse-threshold", 0.0);
    args.finish();
    if (!(sparseThreshold >= 0) || sparseThreshold >= 1) throw parley::Error("--sparse-threshold must be in [0, 1)");
    if (!templatePath.empty() && !characterPath.empty())
        throw parley::Error(
            "give --template or --character, not both (a character carries the template it was fitted to)");

    const auto precision = parley::cli::precisionFor(requestedPrecision, device);
    parley::model::setComputeThreads(threads);
    const std::string checkpoint = modelPath.empty() ? parley::cli::defaultModelPath() : modelPath;
    parley::model::Animator animator(checkpoint, hubert, device);
    animator.setRestInSilence(!keepSilenceMotion);
    animator.setPrecision(precision);
    std::optional<parley::character::CharacterBinding> character;
    parley::Mesh templ = templatePath.empty() ? animator.defaultTemplate() : parley::readMesh(templatePath);
    // A point cloud has the right vertices but exports faceless OBJ frames and renders blank.
    if (!templatePath.empty() && templ.faceCount() == 0)
        throw parley::Error(templatePath,
                            "has no faces; a template must be a surface mesh (its faces are what "
                            "OBJ frames, the GUI and renders draw)");
    if (!characterPath.empty()) {
        character = parley::character::readCharacter(characterPath);
        if (!character->modelFingerprint.empty() && character->modelFingerprint != animator.info().topologyFingerprint)
            throw parley::Error(characterPath, "was fitted to another model's topology than " + checkpoint + "'s");
        if (character->sourceVertexCount() != animator.info().vertexCount)
            throw parley::Error(characterPath, "was fitted to a template of " +
                                                   std::to_string(character->sourceVertexCount()) + " vertices; " +
                                                   checkpoint + " has " + std::to_string(animator.info().vertexCount));
        // The model animates the template the character was fitted to; the binding carries it over.
        templ.positions = character->sourceRest;
    }
    animator.checkTopology(templ);

    const parley::model::StyleStats style = parley::cli::styleMix(animator, styles, templ);
    const auto gains =
        gainsPath.empty() ? parley::model::ElementGains{} : parley::cli::readGains(gainsPath, animator.info().channels);

    if (parley::blendshape::isBlendShapePath(outPath)) {
        // Blend shapes: W's elements as targets and their decoded weights, gains and style baked in.
        const parley::AudioClip audio = parley::loadAudio(audioPath, 0.1, parley::AudioKeep::ModelInputOnly);
        const auto features = animator.encodeAudio(audio);
        auto shapes = parley::blendshape::modelBlendShapes(animator, templ);
        auto weights = parley::blendshape::decodedWeights(animator, features, style, templ, gains, shapes.names);
        // The mouth rests in silence here too, so the .glb plays what the .npy of this audio does.
        if (!keepSilenceMotion) parley::blendshape::restWeightsInSilence(weights, shapes, templ, audio);
        if (character) shapes = parley::character::transferBlendShapes(*character, shapes);
        parley::GltfExportOptions options;
        options.sparse = !dense;
        options.sparseThreshold = float(sparseThreshold);
        options.audioName = std::filesystem::path(audioPath).filename().string();
        const auto written = parley::blendshape::writeBlendShapeAnimation(
            outPath, character ? character->target : templ, shapes, weights, options);
        std::cout << "wrote " << outPath << ": " << weights.frames << " frames at " << weights.fps << " fps, "
                  << shapes.count() << " blend shapes";
        if (!written.table)
            std::cout << " on " << shapes.vertices << " vertices (" << written.gltf.sparseTargets << " sparse, "
                      << written.gltf.denseTargets << " dense; morph data " << written.gltf.targetBytes / 1024
                      << " KiB of " << written.gltf.denseTargetBytes / 1024 << " KiB dense)";
        std::cout << " (model " << checkpoint << ")\n";
        return 0;
    }
    // Streamed both ways: the audio is encoded as it is read and dropped, then each decoded
    // window goes to the file (carried onto the character first), so memory stays flat however
    // long the audio is.
    parley::ModelAudioReader reader(audioPath, 0.1);
    const auto features = animator.encodeAudio(reader);
    const parley::Mesh& outMesh = character ? character->target : templ;
    const double fps = animator.info().fps;
    parley::SequenceStream stream(outPath, features.frames(), outMesh.vertexCount(), fps, &outMesh);
    animator.animateStreaming(features, style, templ, gains, [&](const float* rows, std::size_t, std::size_t count) {
        if (!character) return stream.append(rows, count);
        parley::VertexSequence chunk(count, templ.vertexCount(), fps);
        std::copy(rows, rows + chunk.data.size(), chunk.data.begin());
        stream.append(character->transfer(chunk).data.data(), count);
    });
    stream.commit();
    std::cout << "wrote " << outPath << ": " << stream.frames() << " frames at " << fps << " fps, " << stream.vertices()
              << " vertices (model " << checkpoint << ")\n";
    return 0;
}

const parley::cli::RegisterCommand reg{
    {"animate", "animate a face mesh from speech",
     "usage: parley-cli animate --audio WAV --out FILE [options]\n"
     "\n"
     "Runs a trained model on speech and writes the vertex animation. The output format follows the\n"
     "extension: .npy (T x 3N float32), .pc2, .mdd, or anything else as a folder of OBJ frames.\n"
     "Blend shapes instead: .glb / .gltf writes the mesh with one morph target per element of W\n"
     "(named e<index>_<region>) and the animation of their weights; .csv / .json writes only the\n"
     "weights table (time, one column per element). Style mix and gains are baked into the weights.\n"
     "Any audio libsndfile reads, at any rate; long audio runs in overlapping windows.\n"
     "\n"
     "options:\n"
     "  --audio FILE          speech to animate (required)\n"
     "  --out FILE            output sequence (required)\n"
     "  --model CKPT          checkpoint (default: the bundled resources/models/default.parleymodel,\n"
     "                        searched in $PARLEY_RESOURCE_DIR, the build's and the installed share dir,\n"
     "                        and beside the executable)\n"
     "  --template MESH       the face to animate (default: the checkpoint's template); same vertex\n"
     "                        count and order as the training data\n"
     "  --character CHAR      a .parleychar binding (parley-cli character fit): writes the animation in\n"
     "                        the character's own topology, OBJ frames with its UVs, groups and materials\n"
     "  --style CLIP[:W]      a reference clip (.npy/.pc2/.mdd/OBJ sequence) whose talking style to use,\n"
     "                        repeatable: styles mix by weight W (default 1). Without one: the\n"
     "                        checkpoint's neutral style (the mean over its training set)\n"
     "  --gains FILE          one gain per motion element (C numbers; JSON array or plain list)\n"
     "  --hubert DIR|FILE     HuBERT weights, for checkpoints with the hubert audio encoder\n"
     "  --keep-silence-motion leave the mouth as the model has it where the audio is silent (by\n"
     "                        default it returns to the template's rest pose there)\n"
     "  --threads N           compute threads (default: all cores)\n"
     "  --device D            auto | cpu | cuda | cuda:N (default auto: CUDA when libtorch has it)\n"
     "  --precision P         fp32 (default) | bf16: the audio encoder's and decoder's convolutions in\n"
     "                        bf16 (faster on CPUs with AVX-512 BF16; vertices within about 2% of\n"
     "                        the largest fp32 motion, see parley-cli bench). A CPU without bf16\n"
     "                        instructions runs fp32 instead (emulated bf16 is several times slower)\n"
     "                        | int8: a HuBERT-encoder checkpoint's linear layers as int8 GEMMs (CPU)\n"
     "  --dense               glTF: store every morph target densely (default: sparse where smaller)\n"
     "  --sparse-threshold F  glTF: leave out of sparse targets the vertices that move less than F x\n"
     "                        the element's largest displacement (default 0: only exact zeros)\n",
     runAnimate}};

}  // namespace
