// The glTF blend-shape export read back through tinygltf's loader: valid structure, the frames it
// plays equal the blend-shape evaluation, with sparse and with dense targets.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "BlendShapeFixtures.h"
#include "GltfReadBack.h"
#include "parley/base/Error.h"
#include "parley/base/GltfExport.h"

namespace parley {
namespace {

using test::tempPath;

struct Fixture {
    Mesh mesh = test::seamedGrid();
    BlendShapes shapes = test::localShapes(mesh, 6);
    BlendShapeWeights weights = [this] {
        auto w = test::wavyWeights(shapes.count(), 25, 30.0);
        w.names = shapes.names;
        return w;
    }();
};

// Largest distance between the file's frames and the evaluated sequence, matching every glTF
// vertex to its mesh vertex by rest position (the grid has no two vertices at one place).
double maxFrameError(const tinygltf::Model& m, const Fixture& f) {
    const auto frames = test::gltfFrames(m);
    const auto expected = evaluateBlendShapes(f.mesh.positions, f.shapes, f.weights);
    const auto rest = test::accessorFloats(m, m.meshes[0].primitives[0].attributes.at("POSITION"));
    std::map<std::array<float, 3>, std::size_t> vertexAt;
    for (std::size_t v = 0; v < f.mesh.vertexCount(); ++v)
        vertexAt[{f.mesh.positions[3 * v], f.mesh.positions[3 * v + 1], f.mesh.positions[3 * v + 2]}] = v;
    EXPECT_EQ(frames.size(), expected.frames);
    double worst = 0;
    for (std::size_t g = 0; g < rest.size() / 3; ++g) {
        const std::size_t v = vertexAt.at({rest[3 * g], rest[3 * g + 1], rest[3 * g + 2]});
        for (std::size_t t = 0; t < frames.size(); ++t)
            for (int a = 0; a < 3; ++a)
                worst = std::max(worst, double(std::abs(frames[t][3 * g + a] - expected.frame(t)[3 * v + a])));
    }
    return worst;
}

TEST(GltfExport, GlbLoadsWithOneMorphTargetPerShapeAndTheAnimation) {
    Fixture f;
    GltfExportOptions o;
    o.audioName = "hello.wav";
    const auto path = tempPath("grid.glb");
    const auto stats = writeGltf(path, f.mesh, f.shapes, f.weights, o);
    const auto m = test::loadGltf(path);
    ASSERT_EQ(m.meshes.size(), 1u);
    const auto& prim = m.meshes[0].primitives.at(0);
    EXPECT_EQ(prim.targets.size(), f.shapes.count());
    EXPECT_EQ(m.meshes[0].weights.size(), f.shapes.count());
    EXPECT_TRUE(prim.attributes.count("NORMAL"));
    EXPECT_TRUE(prim.attributes.count("TEXCOORD_0"));
    // The seam column (9 vertices) is split: one more glTF vertex each.
    EXPECT_EQ(stats.vertices, f.mesh.vertexCount() + 9);
    EXPECT_EQ(m.accessors[std::size_t(prim.attributes.at("POSITION"))].count, stats.vertices);
    EXPECT_EQ(stats.triangles, 2 * f.mesh.faceCount());
    // A material, so viewers shade the face instead of drawing their default.
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(prim.material, 0);
    EXPECT_DOUBLE_EQ(m.materials[0].pbrMetallicRoughness.metallicFactor, 0.0);
    const auto& names = m.meshes[0].extras.Get("targetNames");
    ASSERT_TRUE(names.IsArray());
    ASSERT_EQ(names.ArrayLen(), f.shapes.count());
    EXPECT_EQ(names.Get(0).Get<std::string>(), "e0_bump");
    ASSERT_EQ(m.animations.size(), 1u);
    const auto& anim = m.animations[0];
    EXPECT_EQ(anim.channels.at(0).target_path, "weights");
    EXPECT_EQ(anim.channels.at(0).target_node, 0);
    EXPECT_EQ(m.accessors[std::size_t(anim.samplers[0].input)].count, f.weights.frames);
    EXPECT_EQ(m.accessors[std::size_t(anim.samplers[0].output)].count, f.weights.frames * f.shapes.count());
    EXPECT_NEAR(m.accessors[std::size_t(anim.samplers[0].input)].maxValues.at(0), 24.0 / 30.0, 1e-6);
    EXPECT_EQ(m.asset.extras.Get("audio").Get<std::string>(), "hello.wav");
    EXPECT_DOUBLE_EQ(m.asset.extras.Get("fps").GetNumberAsDouble(), 30.0);
    // The bumps are local and sparse; the global tilt stays dense.
    EXPECT_EQ(stats.sparseTargets, f.shapes.count() - 1);
    EXPECT_EQ(stats.denseTargets, 1u);
    EXPECT_LT(stats.targetBytes, stats.denseTargetBytes);
    EXPECT_LT(maxFrameError(m, f), 1e-6);
}

TEST(GltfExport, DenseAndSparseTargetsPlayTheSameFrames) {
    Fixture f;
    GltfExportOptions dense;
    dense.sparse = false;
    const auto densePath = tempPath("grid-dense.gltf");
    const auto stats = writeGltf(densePath, f.mesh, f.shapes, f.weights, dense);
    EXPECT_EQ(stats.sparseTargets, 0u);
    EXPECT_EQ(stats.targetBytes, stats.denseTargetBytes);
    const auto m = test::loadGltf(densePath);
    EXPECT_LT(maxFrameError(m, f), 1e-6);
    EXPECT_LT(maxFrameError(test::loadGltf(tempPath("grid.glb")), f), 1e-6);
}

TEST(GltfExport, AccessorsMeetTheValidatorRules) {
    Fixture f;
    const auto path = tempPath("grid-rules.glb");
    writeGltf(path, f.mesh, f.shapes, f.weights);
    const auto m = test::loadGltf(path);
    for (const auto& v : m.bufferViews) {
        EXPECT_EQ(v.byteOffset % 4, 0u);
        EXPECT_LE(v.byteOffset + v.byteLength, m.buffers[0].data.size());
    }
    const auto& prim = m.meshes[0].primitives[0];
    std::vector<int> positions{prim.attributes.at("POSITION")};
    for (const auto& t : prim.targets) positions.push_back(t.at("POSITION"));
    for (int index : positions) {  // min/max present and exact (accessorFloats checks sparse order)
        const auto& a = m.accessors[std::size_t(index)];
        const auto values = test::accessorFloats(m, index);
        ASSERT_EQ(a.minValues.size(), 3u);
        for (int k = 0; k < 3; ++k) {
            float lo = 1e30f, hi = -1e30f;
            for (std::size_t i = std::size_t(k); i < values.size(); i += 3)
                lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
            EXPECT_EQ(float(a.minValues[std::size_t(k)]), lo);
            EXPECT_EQ(float(a.maxValues[std::size_t(k)]), hi);
        }
    }
    const auto normals = test::accessorFloats(m, prim.attributes.at("NORMAL"));
    for (std::size_t i = 0; i < normals.size(); i += 3)
        EXPECT_NEAR(normals[i] * normals[i] + normals[i + 1] * normals[i + 1] + normals[i + 2] * normals[i + 2], 1.0,
                    1e-5);
}

TEST(GltfExport, SparseThresholdDropsOnlyTinyDisplacements) {
    Fixture f;
    for (std::size_t v = 0; v < f.shapes.vertices; ++v) f.shapes.target(0)[3 * v + 1] += 1e-9f;  // numerical dust
    GltfExportOptions exact, thresholded;
    thresholded.sparseThreshold = 1e-3f;
    const auto a = writeGltf(tempPath("dust-exact.glb"), f.mesh, f.shapes, f.weights, exact);
    const auto b = writeGltf(tempPath("dust-threshold.glb"), f.mesh, f.shapes, f.weights, thresholded);
    EXPECT_EQ(a.sparseTargets + 1, b.sparseTargets);
    EXPECT_LE(b.maxDroppedDisplacement, 1e-3 * 0.0045);
}

TEST(GltfExport, RejectsMismatchedInputs) {
    Fixture f;
    f.weights.names.pop_back();
    EXPECT_THROW(writeGltf(tempPath("bad.glb"), f.mesh, f.shapes, f.weights), Error);
    EXPECT_THROW(writeGltf(tempPath("bad.obj"), f.mesh, f.shapes, f.weights), Error);
    EXPECT_FALSE(std::filesystem::exists(tempPath("bad.glb")));
}

}  // namespace
}  // namespace parley
