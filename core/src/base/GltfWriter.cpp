// glTF 2.0 blend-shape export through tinygltf. The whole file is built in memory and written
// atomically. Layout choices follow what validators check: every buffer view starts on a 4-byte
// boundary, POSITION accessors (morph targets included) carry exact min/max, sparse indices
// strictly increase, and the animation's input accessor has its min/max.
#include "parley/base/GltfExport.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "GltfVertices.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

class ModelBuilder {
public:
    tinygltf::Model model;

    ModelBuilder() { model.buffers.emplace_back(); }

    // Appends bytes as a new buffer view (4-byte aligned); target 0 = none.
    int view(const void* data, std::size_t bytes, int target = 0) {
        auto& buffer = model.buffers[0].data;
        buffer.resize((buffer.size() + 3) & ~std::size_t(3), 0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model.bufferViews.push_back(v);
        return int(model.bufferViews.size() - 1);
    }

    int accessor(int bufferView, int componentType, std::size_t count, int type) {
        tinygltf::Accessor a;
        a.bufferView = bufferView;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        model.accessors.push_back(a);
        return int(model.accessors.size() - 1);
    }

    // A VEC3 float accessor with its exact bounds.
    int vec3(const std::vector<float>& xyz, int target) {
        const int a = accessor(view(xyz.data(), xyz.size() * sizeof(float), target), TINYGLTF_COMPONENT_TYPE_FLOAT,
                               xyz.size() / 3, TINYGLTF_TYPE_VEC3);
        bounds(model.accessors[std::size_t(a)], xyz);
        return a;
    }

    static void bounds(tinygltf::Accessor& a, const std::vector<float>& xyz) {
        a.minValues.assign(3, std::numeric_limits<double>::max());
        a.maxValues.assign(3, std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < xyz.size(); ++i) {
            a.minValues[i % 3] = std::min(a.minValues[i % 3], double(xyz[i]));
            a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(xyz[i]));
        }
        if (xyz.empty()) a.minValues.assign(3, 0.0), a.maxValues.assign(3, 0.0);
    }
};

tinygltf::Value stringArray(const std::vector<std::string>& names) {
    tinygltf::Value::Array a;
    for (const auto& n : names) a.emplace_back(n);
    return tinygltf::Value(std::move(a));
}

}  // namespace

bool isGltfPath(const std::string& path) {
    const auto ext = lowerExtension(path);
    return ext == ".glb" || ext == ".gltf";
}

GltfExportStats writeGltf(const std::string& path, const Mesh& mesh, const BlendShapes& shapes,
                          const BlendShapeWeights& weights, const GltfExportOptions& options) {
    const auto ext = lowerExtension(path);
    if (ext != ".glb" && ext != ".gltf") throw Error(path, "a glTF file ends in .glb or .gltf");
    const std::size_t n = mesh.vertexCount(), C = shapes.count();
    if (shapes.vertices != n)
        throw Error(path, "the blend shapes have " + std::to_string(shapes.vertices) + " vertices, the mesh " +
                              std::to_string(n));
    if (weights.count() != C || weights.values.size() != weights.frames * C)
        throw Error(path,
                    std::to_string(weights.count()) + " weight columns for " + std::to_string(C) + " blend shapes");
    if (!(weights.fps > 0)) throw Error(path, "the frame rate must be positive");
    if (mesh.faceCount() == 0) throw Error(path, "the mesh has no faces");

    std::vector<float> scales(C, 1.f);
    if (options.normaliseWeights)
        for (std::size_t c = 0; c < C; ++c) {
            float peak = 0.f;
            for (std::size_t t = 0; t < weights.frames; ++t) peak = std::max(peak, std::abs(weights.values[t * C + c]));
            if (peak > 0.f && std::isfinite(peak)) scales[c] = peak;
        }
    std::vector<float> animated(weights.values);
    for (std::size_t t = 0; t < weights.frames; ++t)
        for (std::size_t c = 0; c < C; ++c) animated[t * C + c] /= scales[c];

    const gltf::GltfVertices verts = gltf::gltfVertices(mesh);
    const std::size_t G = verts.source.size();
    GltfExportStats stats;
    stats.vertices = G;
    stats.triangles = verts.triangles.size() / 3;
    ModelBuilder b;
    auto& m = b.model;
    m.asset.version = "2.0";
    m.asset.generator = options.generator;

    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    std::vector<float> positions(3 * G);
    for (std::size_t g = 0; g < G; ++g) std::copy_n(&mesh.positions[3 * verts.source[g]], 3, &positions[3 * g]);
    prim.attributes["POSITION"] = b.vec3(positions, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["NORMAL"] = b.vec3(verts.normals, TINYGLTF_TARGET_ARRAY_BUFFER);
    if (!verts.uvs.empty())
        prim.attributes["TEXCOORD_0"] =
            b.accessor(b.view(verts.uvs.data(), verts.uvs.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                       TINYGLTF_COMPONENT_TYPE_FLOAT, G, TINYGLTF_TYPE_VEC2);
    // 16-bit indices where they fit: a quarter less index data for the usual face meshes.
    const bool shortIndices = G < 65535;
    if (shortIndices) {
        std::vector<std::uint16_t> idx(verts.triangles.begin(), verts.triangles.end());
        prim.indices = b.accessor(b.view(idx.data(), idx.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, idx.size(), TINYGLTF_TYPE_SCALAR);
    } else {
        prim.indices =
            b.accessor(b.view(verts.triangles.data(), verts.triangles.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, verts.triangles.size(), TINYGLTF_TYPE_SCALAR);
    }

    // One morph target per blend shape. Sparse storage costs an index (2 or 4 bytes) plus 12 bytes
    // per moving vertex against 12 bytes per vertex dense, so it pays below ~85% (~75%) moving.
    const std::size_t indexBytes = shortIndices ? 2 : 4;
    std::vector<float> dense(3 * G);
    for (std::size_t c = 0; c < C; ++c) {
        const float* d = shapes.target(c);
        for (std::size_t g = 0; g < G; ++g)
            for (int a = 0; a < 3; ++a) dense[3 * g + a] = d[3 * verts.source[g] + a] * scales[c];
        double peak = 0;
        for (std::size_t g = 0; g < G; ++g)
            peak = std::max(peak, std::sqrt(double(dense[3 * g]) * dense[3 * g] +
                                            double(dense[3 * g + 1]) * dense[3 * g + 1] +
                                            double(dense[3 * g + 2]) * dense[3 * g + 2]));
        const double threshold = options.sparseThreshold * peak;
        std::vector<std::uint32_t> moving;
        double dropped = 0;
        for (std::size_t g = 0; g < G; ++g) {
            const double len =
                std::sqrt(double(dense[3 * g]) * dense[3 * g] + double(dense[3 * g + 1]) * dense[3 * g + 1] +
                          double(dense[3 * g + 2]) * dense[3 * g + 2]);
            if (len > threshold && len > 0) moving.push_back(std::uint32_t(g));
            else dropped = std::max(dropped, len);
        }
        const std::size_t denseBytes = 12 * G;
        const std::size_t sparseBytes = ((moving.size() * indexBytes + 3) & ~std::size_t(3)) + 12 * moving.size();
        stats.denseTargetBytes += denseBytes;
        int acc;
        if (options.sparse && sparseBytes < denseBytes) {
            // No bufferView: the base is all zeros and only the moving vertices are stored.
            std::vector<float> values;
            values.reserve(3 * moving.size());
            for (std::uint32_t g : moving) values.insert(values.end(), &dense[3 * g], &dense[3 * g] + 3);
            for (std::size_t g = 0, k = 0; g < G; ++g) {  // the bounds of what a reader reconstructs
                if (k < moving.size() && moving[k] == g) {
                    ++k;
                    continue;
                }
                std::fill_n(&dense[3 * g], 3, 0.f);
            }
            acc = b.accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, G, TINYGLTF_TYPE_VEC3);
            auto& a = m.accessors[std::size_t(acc)];
            ModelBuilder::bounds(a, dense);
            a.sparse.isSparse = true;
            a.sparse.count = int(moving.size());
            if (shortIndices) {
                std::vector<std::uint16_t> idx(moving.begin(), moving.end());
                a.sparse.indices.bufferView = b.view(idx.data(), idx.size() * 2);
                a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
            } else {
                a.sparse.indices.bufferView = b.view(moving.data(), moving.size() * 4);
                a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            }
            a.sparse.indices.byteOffset = 0;
            a.sparse.values.bufferView = b.view(values.data(), values.size() * 4);
            a.sparse.values.byteOffset = 0;
            ++stats.sparseTargets;
            stats.targetBytes += sparseBytes;
            stats.maxDroppedDisplacement = std::max(stats.maxDroppedDisplacement, dropped);
        } else {
            acc = b.vec3(dense, TINYGLTF_TARGET_ARRAY_BUFFER);
            ++stats.denseTargets;
            stats.targetBytes += denseBytes;
        }
        m.accessors[std::size_t(acc)].name = shapes.names[c];
        prim.targets.push_back({{"POSITION", acc}});
    }

    // A skin-toned, non-metallic material: without one, viewers and engines draw their default
    // (often flat white or checkerboard), which hides the shading of the lips and folds.
    tinygltf::Material skin;
    skin.name = "skin";
    skin.pbrMetallicRoughness.baseColorFactor = {0.80, 0.62, 0.55, 1.0};
    skin.pbrMetallicRoughness.metallicFactor = 0.0;
    skin.pbrMetallicRoughness.roughnessFactor = 0.6;
    m.materials.push_back(skin);
    prim.material = 0;

    tinygltf::Mesh gm;
    gm.name = "face";
    gm.primitives.push_back(prim);
    gm.weights.assign(C, 0.0);
    // targetNames is the de-facto convention (Blender, three.js, Babylon) for morph target names.
    tinygltf::Value::Object meshExtras;
    meshExtras["targetNames"] = stringArray(shapes.names);
    tinygltf::Value::Array scaleValues;
    for (float f : scales) scaleValues.emplace_back(double(f));
    meshExtras["weightScales"] = tinygltf::Value(std::move(scaleValues));
    gm.extras = tinygltf::Value(std::move(meshExtras));
    m.meshes.push_back(gm);

    tinygltf::Node node;
    node.name = "face";
    node.mesh = 0;
    m.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    m.scenes.push_back(scene);
    m.defaultScene = 0;

    tinygltf::Value::Object extras;
    extras["fps"] = tinygltf::Value(weights.fps);
    extras["frames"] = tinygltf::Value(int(weights.frames));
    if (!options.audioName.empty()) extras["audio"] = tinygltf::Value(options.audioName);
    m.asset.extras = tinygltf::Value(extras);

    if (weights.frames > 0) {
        std::vector<float> times(weights.frames);
        for (std::size_t t = 0; t < weights.frames; ++t) times[t] = float(double(t) / weights.fps);
        const int input = b.accessor(b.view(times.data(), times.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                     times.size(), TINYGLTF_TYPE_SCALAR);
        m.accessors[std::size_t(input)].minValues = {double(times.front())};
        m.accessors[std::size_t(input)].maxValues = {double(times.back())};
        const int output = b.accessor(b.view(animated.data(), animated.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                      animated.size(), TINYGLTF_TYPE_SCALAR);
        tinygltf::Animation anim;
        anim.name = options.audioName.empty() ? "speech" : std::filesystem::path(options.audioName).stem().string();
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = output;
        sampler.interpolation = "LINEAR";
        anim.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = 0;
        channel.target_path = "weights";
        anim.channels.push_back(channel);
        anim.extras = tinygltf::Value(extras);
        m.animations.push_back(anim);
    }
    m.buffers[0].data.resize((m.buffers[0].data.size() + 3) & ~std::size_t(3), 0);

    tinygltf::TinyGLTF writer;
    std::ostringstream out;
    const bool binary = ext == ".glb";
    if (!writer.WriteGltfSceneToStream(&m, out, /*prettyPrint=*/!binary, binary))
        throw Error(path, "tinygltf could not serialise the model");
    const std::string bytes = out.str();
    writeFileAtomically(path, bytes);
    stats.fileBytes = bytes.size();
    return stats;
}

}  // namespace parley
