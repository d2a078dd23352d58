// The model's own output as blend shapes, on the bundled default model: template + weights x
// targets reproduces Animator::decode, through a written .glb too, and projecting a decoded clip
// back onto W gives its weights with no residual.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "GltfReadBack.h"
#include "parley/base/Audio.h"
#include "parley/base/BlendShapeProjection.h"
#include "parley/base/GltfExport.h"
#include "parley/character/TemplateRegions.h"
#include "parley/model/Animator.h"

namespace parley {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
const std::string kAudio = std::string(PARLEY_RESOURCE_DIR) + "/samples/hello.wav";

struct Decoded {
    model::Animator animator{kModel};
    Mesh templ = animator.defaultTemplate();
    BlendShapes shapes;
    BlendShapeWeights weights;
    VertexSequence reference;
    Decoded() {
        animator.setWindowFrames(40);  // several windows: the crossfade must carry over too
        const auto features = animator.encodeAudio(loadAudio(kAudio));
        const auto style = animator.neutralStyle();
        std::vector<float> gains(animator.info().channels, 1.f);
        for (std::size_t c = 0; c < gains.size(); c += 3) gains[c] = 1.7f;  // regional gains baked in
        reference = animator.decode(features, style, templ, gains);
        shapes.vertices = templ.vertexCount();
        shapes.targets = animator.morphTargets();
        shapes.names = elementNames(shapes, character::templateRegionMasks(templ));
        weights.names = shapes.names;
        weights.values = animator.decodeWeights(features, style, templ, gains);
        weights.frames = reference.frames;
        weights.fps = reference.fps;
    }
};

const Decoded& decoded() {
    static const Decoded d;
    return d;
}

double maxAbsDiff(const VertexSequence& a, const VertexSequence& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.data.size(); ++i) d = std::max(d, double(std::abs(a.data[i] - b.data[i])));
    return d;
}

TEST(AnimatorBlendShapes, TemplatePlusWeightedTargetsIsTheDecodedSequence) {
    const auto& d = decoded();
    ASSERT_EQ(d.shapes.count(), d.animator.info().channels);
    ASSERT_EQ(d.weights.values.size(), d.reference.frames * d.shapes.count());
    const auto rebuilt = evaluateBlendShapes(d.templ.positions, d.shapes, d.weights);
    const double err = maxAbsDiff(rebuilt, d.reference);
    std::cout << "  blend-shape reconstruction: max |error| " << err << " over " << d.reference.frames << " frames\n";
    EXPECT_LT(err, 1e-4);
    // Named after their regions: at least a lips element on the procedural head.
    bool lips = false;
    for (const auto& n : d.shapes.names) lips = lips || n.find("_lips") != std::string::npos;
    EXPECT_TRUE(lips);
}

TEST(AnimatorBlendShapes, GlbPlaysTheDecodedSequence) {
    const auto& d = decoded();
    const auto path = (std::filesystem::temp_directory_path() / "parley-animator-blendshapes.glb").string();
    GltfExportOptions o;
    o.audioName = "hello.wav";
    const auto stats = writeGltf(path, d.templ, d.shapes, d.weights, o);
    std::cout << "  targets " << stats.sparseTargets << " sparse, " << stats.denseTargets << " dense; target bytes "
              << stats.targetBytes << " of " << stats.denseTargetBytes << " dense; file " << stats.fileBytes
              << " bytes\n";
    const auto m = test::loadGltf(path);
    const auto& prim = m.meshes.at(0).primitives.at(0);
    EXPECT_EQ(prim.targets.size(), d.shapes.count());
    EXPECT_EQ(m.accessors.at(std::size_t(m.animations.at(0).samplers.at(0).input)).count, d.reference.frames);
    // The template has no UVs: glTF vertices are the mesh's, in order.
    ASSERT_EQ(m.accessors.at(std::size_t(prim.attributes.at("POSITION"))).count, d.templ.vertexCount());
    const auto frames = test::gltfFrames(m);
    double err = 0;
    for (std::size_t t = 0; t < frames.size(); ++t)
        for (std::size_t k = 0; k < frames[t].size(); ++k)
            err = std::max(err, double(std::abs(frames[t][k] - d.reference.frame(t)[k])));
    std::cout << "  glb frames vs decode: max |error| " << err << "\n";
    EXPECT_LT(err, 1e-4);
}

TEST(AnimatorBlendShapes, ProjectingADecodedClipOntoWLeavesNoResidual) {
    const auto& d = decoded();
    const auto p = projectOntoBlendShapes(d.reference, d.templ.positions, d.shapes);
    std::cout << "  projection residual RMS " << p.residualRms << " (max " << p.residualMax << ") for motion RMS "
              << p.motionRms << "\n";
    EXPECT_LT(p.residualRms, 1e-3 * p.motionRms + 1e-7);
    const auto rebuilt = evaluateBlendShapes(d.templ.positions, d.shapes, p.weights);
    EXPECT_LT(maxAbsDiff(rebuilt, d.reference), 1e-4);
}

}  // namespace
}  // namespace parley

namespace parley {
namespace {

// The trained W is small but never exactly zero away from its region (L1 by gradient steps), so
// sparse targets need a threshold: measured here, bounded against the clip's motion.
TEST(AnimatorBlendShapes, SparseThresholdSavesSpaceAtASmallError) {
    const auto& d = decoded();
    double motion = 0;
    for (std::size_t t = 0; t < d.reference.frames; ++t)
        for (std::size_t k = 0; k < d.templ.positions.size(); ++k)
            motion = std::max(motion, double(std::abs(d.reference.frame(t)[k] - d.templ.positions[k])));
    for (float threshold : {0.001f, 0.01f, 0.05f}) {
        GltfExportOptions o;
        o.sparseThreshold = threshold;
        const auto path = (std::filesystem::temp_directory_path() / "parley-animator-sparse.glb").string();
        const auto stats = writeGltf(path, d.templ, d.shapes, d.weights, o);
        const auto frames = test::gltfFrames(test::loadGltf(path));
        double err = 0;
        for (std::size_t t = 0; t < frames.size(); ++t)
            for (std::size_t k = 0; k < frames[t].size(); ++k)
                err = std::max(err, double(std::abs(frames[t][k] - d.reference.frame(t)[k])));
        std::cout << "  threshold " << threshold << ": " << stats.sparseTargets << " of " << d.shapes.count()
                  << " targets sparse, morph data " << stats.targetBytes << " of " << stats.denseTargetBytes
                  << " bytes (" << 100.0 * double(stats.targetBytes) / double(stats.denseTargetBytes) << "%), file "
                  << stats.fileBytes << " bytes, max |error| " << err << " (" << 100.0 * err / motion
                  << "% of the largest motion " << motion << ")\n";
        if (threshold <= 0.01f) {
            EXPECT_LT(err, 0.02 * motion);
        }
    }
}

}  // namespace
}  // namespace parley
