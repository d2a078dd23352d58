#include "parley/character/MeshResampling.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <map>

#include "parley/render/SoftwareRenderer.h"

namespace parley::character {

ResampledMesh subdivideMidpoints(const Mesh& input) {
    ResampledMesh out;
    out.mesh.positions = input.positions;
    out.source.resize(input.vertexCount());
    for (std::uint32_t v = 0; v < input.vertexCount(); ++v) out.source[v] = {{v, 1.f}};
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto it = midpoints.find(key);
        if (it != midpoints.end()) return it->second;
        const std::uint32_t id = std::uint32_t(out.mesh.vertexCount());
        for (int k = 0; k < 3; ++k)
            out.mesh.positions.push_back(0.5f * (input.positions[3 * a + k] + input.positions[3 * b + k]));
        out.source.push_back({{a, 0.5f}, {b, 0.5f}});
        midpoints.emplace(key, id);
        return id;
    };
    const auto tri = render::triangulate(input);
    for (std::size_t i = 0; i < tri.size(); i += 3) {
        const std::uint32_t a = tri[i], b = tri[i + 1], c = tri[i + 2];
        const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        out.mesh.addFace({a, ab, ca});
        out.mesh.addFace({ab, b, bc});
        out.mesh.addFace({ca, bc, c});
        out.mesh.addFace({ab, bc, ca});
    }
    return out;
}

ResampledMesh decimateMesh(const Mesh& input, std::size_t vertices) {
    using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
    TriMesh mesh;
    OpenMesh::VPropHandleT<int> original;
    mesh.add_property(original);
    std::vector<TriMesh::VertexHandle> handles;
    for (std::size_t v = 0; v < input.vertexCount(); ++v) {
        handles.push_back(
            mesh.add_vertex({input.positions[3 * v], input.positions[3 * v + 1], input.positions[3 * v + 2]}));
        mesh.property(original, handles.back()) = int(v);
    }
    const auto tri = render::triangulate(input);
    for (std::size_t i = 0; i < tri.size(); i += 3)
        mesh.add_face(handles[tri[i]], handles[tri[i + 1]],
                      handles[tri[i + 2]]);  // OpenMesh refuses non-manifold faces
    OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.initialize();
    decimater.decimate_to(vertices);
    mesh.garbage_collection();

    ResampledMesh out;
    for (const auto& v : mesh.vertices()) {
        const auto p = mesh.point(v);
        out.mesh.positions.insert(out.mesh.positions.end(), {p[0], p[1], p[2]});
        out.source.push_back({{std::uint32_t(mesh.property(original, v)), 1.f}});
    }
    for (const auto& f : mesh.faces()) {
        std::vector<std::uint32_t> corners;
        for (const auto& v : mesh.fv_range(f)) corners.push_back(std::uint32_t(v.idx()));
        out.mesh.addFace({corners[0], corners[1], corners[2]});
    }
    return out;
}

}  // namespace parley::character
