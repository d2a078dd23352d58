#pragma once
// Reads an exported glTF back through tinygltf's own loader, the way an importer sees it: dense
// and sparse accessors expanded, the weights animation sampled, frames rebuilt per mesh vertex
// through the seam split (by matching glTF vertices to the nearest rest position).
#include <tiny_gltf.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace parley::test {

inline tinygltf::Model loadGltf(const std::string& path) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = path.size() > 4 && path.substr(path.size() - 4) == ".glb";
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) throw std::runtime_error("tinygltf: " + err);
    return model;
}

// The accessor's elements as floats (count x components), sparse substitution applied.
inline std::vector<float> accessorFloats(const tinygltf::Model& m, int index) {
    const auto& a = m.accessors.at(std::size_t(index));
    const std::size_t comps = std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(a.type)));
    std::vector<float> out(a.count * comps, 0.f);
    auto read = [&](int viewIndex, std::size_t offset, std::size_t bytes, void* dst) {
        const auto& v = m.bufferViews.at(std::size_t(viewIndex));
        if (offset + bytes > v.byteLength) throw std::runtime_error("accessor runs past its buffer view");
        std::memcpy(dst, m.buffers.at(std::size_t(v.buffer)).data.data() + v.byteOffset + offset, bytes);
    };
    if (a.bufferView >= 0) read(a.bufferView, a.byteOffset, out.size() * 4, out.data());
    if (a.sparse.isSparse) {
        std::vector<std::uint32_t> idx(std::size_t(a.sparse.count));
        if (a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::vector<std::uint16_t> s(idx.size());
            read(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), s.size() * 2, s.data());
            idx.assign(s.begin(), s.end());
        } else {
            read(a.sparse.indices.bufferView, std::size_t(a.sparse.indices.byteOffset), idx.size() * 4, idx.data());
        }
        std::vector<float> values(idx.size() * comps);
        read(a.sparse.values.bufferView, std::size_t(a.sparse.values.byteOffset), values.size() * 4, values.data());
        for (std::size_t k = 0; k < idx.size(); ++k) {
            if (k > 0 && idx[k] <= idx[k - 1]) throw std::runtime_error("sparse indices do not strictly increase");
            if (idx[k] >= a.count) throw std::runtime_error("sparse index out of range");
            std::memcpy(&out[idx[k] * comps], &values[k * comps], comps * 4);
        }
    }
    return out;
}

// Every frame of the file's animation as glTF-vertex positions: POSITION + sum_c w_c x target_c.
inline std::vector<std::vector<float>> gltfFrames(const tinygltf::Model& m) {
    const auto& prim = m.meshes.at(0).primitives.at(0);
    const std::vector<float> rest = accessorFloats(m, prim.attributes.at("POSITION"));
    std::vector<std::vector<float>> targets;
    for (const auto& t : prim.targets) targets.push_back(accessorFloats(m, t.at("POSITION")));
    const auto& sampler = m.animations.at(0).samplers.at(0);
    const std::vector<float> weights = accessorFloats(m, sampler.output);
    const std::size_t frames = m.accessors.at(std::size_t(sampler.input)).count, C = targets.size();
    std::vector<std::vector<float>> out(frames, rest);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t c = 0; c < C; ++c)
            for (std::size_t k = 0; k < rest.size(); ++k) out[t][k] += weights[t * C + c] * targets[c][k];
    return out;
}

}  // namespace parley::test
