#include "parley/character/MeshResampling.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>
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

namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Stops the decimater at a consistent state once the job is cancelled.
class CancelObserver : public OpenMesh::Decimater::Observer {
public:
    explicit CancelObserver(const Progress& progress) : Observer(4096), progress_(progress) {}
    void notify(std::size_t) override {}
    bool abort() const override { return progress_.cancelled(); }

private:
    const Progress& progress_;
};

}  // namespace

ResampledMesh decimateMesh(const Mesh& input, std::size_t vertices, const DecimationOptions& options,
                           const Progress& progress) {
    progress.checkCancelled();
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
    std::vector<std::uint32_t> refused;  // triangles OpenMesh would not take (non-manifold)
    for (std::size_t i = 0; i < tri.size(); i += 3)
        if (!mesh.add_face(handles[tri[i]], handles[tri[i + 1]], handles[tri[i + 2]]).is_valid())
            refused.insert(refused.end(), {tri[i], tri[i + 1], tri[i + 2]});
    OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);  // requests the status flags locked below
    if (options.keepBorders) {
        for (const auto& v : mesh.vertices())
            if (mesh.is_boundary(v)) mesh.status(v).set_locked(true);  // a locked vertex is never removed
        for (std::uint32_t v : refused) mesh.status(handles[v]).set_locked(true);
    }
    OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
    decimater.add(quadric);
    OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
    OpenMesh::Decimater::ModAspectRatioT<TriMesh>::Handle aspect;
    if (options.wellShaped) {
        mesh.request_face_normals();  // the flipping module compares them before and after each collapse
        mesh.update_face_normals();
        decimater.add(flipping);
        decimater.module(flipping).set_max_normal_deviation(45.0);
        decimater.add(aspect);  // binary, refuses triangles thinner than 1:5 unless a collapse improves them
    }
    CancelObserver observer(progress);
    decimater.set_observer(&observer);
    decimater.initialize();
    decimater.decimate_to(vertices);
    progress.checkCancelled();
    mesh.garbage_collection();  // moves vertices around: the output is sorted back into input order

    std::vector<std::pair<std::uint32_t, int>> survivors;  // (input vertex, OpenMesh index)
    for (const auto& v : mesh.vertices()) survivors.emplace_back(std::uint32_t(mesh.property(original, v)), v.idx());
    std::sort(survivors.begin(), survivors.end());
    std::vector<std::uint32_t> fromOpenMesh(mesh.n_vertices());
    std::map<std::uint32_t, std::uint32_t> fromInput;  // only for the refused faces' vertices
    ResampledMesh out;
    for (std::size_t i = 0; i < survivors.size(); ++i) {
        const auto p = mesh.point(TriMesh::VertexHandle(survivors[i].second));
        out.mesh.positions.insert(out.mesh.positions.end(), {p[0], p[1], p[2]});
        out.source.push_back({{survivors[i].first, 1.f}});
        fromOpenMesh[std::size_t(survivors[i].second)] = std::uint32_t(i);
        if (!refused.empty()) fromInput.emplace(survivors[i].first, std::uint32_t(i));
    }
    for (const auto& f : mesh.faces()) {
        std::vector<std::uint32_t> corners;
        for (const auto& v : mesh.fv_range(f)) corners.push_back(fromOpenMesh[std::size_t(v.idx())]);
        out.mesh.addFace({corners[0], corners[1], corners[2]});
    }
    if (options.keepBorders)
        for (std::size_t i = 0; i < refused.size(); i += 3)
            out.mesh.addFace({fromInput.at(refused[i]), fromInput.at(refused[i + 1]), fromInput.at(refused[i + 2])});
    return out;
}

}  // namespace parley::character
