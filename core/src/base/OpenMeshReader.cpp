// PLY, OFF and STL parsed by OpenMesh's readers into a recording importer: every vertex and face
// is stored exactly as the reader delivers it (file order), with no halfedge topology built, so
// nothing is dropped, merged or duplicated beyond what the format itself implies (STL's vertex
// merging, done by OpenMesh in first-seen order). The file's structure is checked first, since
// OpenMesh's readers trust the counts they find.
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/MeshFormats.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

using namespace OpenMesh;
using IO::BaseImporter;

class RecordingImporter final : public BaseImporter {
public:
    Mesh mesh;
    std::vector<float> vertexUvs;  // per-vertex texture coordinates (PLY), 2 per vertex
    bool anyVertexUv = false;
    bool unsupportedFace = false;

    VertexHandle add_vertex(const Vec3f& p) override {
        mesh.positions.insert(mesh.positions.end(), {p[0], p[1], p[2]});
        vertexUvs.insert(vertexUvs.end(), {0.f, 0.f});
        return VertexHandle(static_cast<int>(mesh.vertexCount() - 1));
    }
    VertexHandle add_vertex() override { return add_vertex(Vec3f(0.f, 0.f, 0.f)); }
    HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
    FaceHandle add_face(const VHandles& indices) override {
        if (mesh.faceStart.empty()) mesh.faceStart.push_back(0);
        for (const auto& vh : indices) {
            if (vh.idx() < 0) unsupportedFace = true;
            mesh.faceVertices.push_back(static_cast<std::uint32_t>(vh.idx()));
        }
        mesh.faceStart.push_back(static_cast<std::uint32_t>(mesh.faceVertices.size()));
        return FaceHandle(static_cast<int>(mesh.faceCount() - 1));
    }
    FaceHandle add_face(HalfedgeHandle) override {
        unsupportedFace = true;
        return FaceHandle();
    }
    void set_point(VertexHandle vh, const Vec3f& p) override {
        if (vh.idx() < 0 || std::size_t(vh.idx()) >= mesh.vertexCount()) return;
        for (int c = 0; c < 3; ++c) mesh.positions[3 * vh.idx() + c] = p[c];
    }
    void set_texcoord(VertexHandle vh, const Vec2f& t) override {
        if (vh.idx() < 0 || std::size_t(vh.idx()) >= mesh.vertexCount()) return;
        vertexUvs[2 * vh.idx()] = t[0];
        vertexUvs[2 * vh.idx() + 1] = t[1];
        anyVertexUv = true;
    }
    size_t n_vertices() const override { return mesh.vertexCount(); }
    size_t n_faces() const override { return mesh.faceCount(); }
    size_t n_edges() const override { return 0; }

    // Attributes a template does not keep.
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
    void set_face_texindex(FaceHandle, int) override {}
    void set_halfedge(VertexHandle, HalfedgeHandle) override {}
    void set_normal(VertexHandle, const Vec3f&) override {}
    void set_normal(VertexHandle, const Vec3d&) override {}
    void set_color(VertexHandle, const Vec3uc&) override {}
    void set_color(VertexHandle, const Vec4uc&) override {}
    void set_color(VertexHandle, const Vec3f&) override {}
    void set_color(VertexHandle, const Vec4f&) override {}
    void set_status(VertexHandle, const Attributes::StatusInfo&) override {}
    void set_next(HalfedgeHandle, HalfedgeHandle) override {}
    void set_face(HalfedgeHandle, FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
    void set_texcoord(VertexHandle, const Vec3f&) override {}
    void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
    void set_status(HalfedgeHandle, const Attributes::StatusInfo&) override {}
    void set_color(EdgeHandle, const Vec3uc&) override {}
    void set_color(EdgeHandle, const Vec4uc&) override {}
    void set_color(EdgeHandle, const Vec3f&) override {}
    void set_color(EdgeHandle, const Vec4f&) override {}
    void set_status(EdgeHandle, const Attributes::StatusInfo&) override {}
    void set_normal(FaceHandle, const Vec3f&) override {}
    void set_normal(FaceHandle, const Vec3d&) override {}
    void set_color(FaceHandle, const Vec3uc&) override {}
    void set_color(FaceHandle, const Vec4uc&) override {}
    void set_color(FaceHandle, const Vec3f&) override {}
    void set_color(FaceHandle, const Vec4f&) override {}
    void set_status(FaceHandle, const Attributes::StatusInfo&) override {}
    void add_texture_information(int, std::string) override {}
};

// OpenMesh reports parse problems on its own log streams; ours is the exception we throw.
class QuietOpenMesh {
public:
    QuietOpenMesh() {
        omerr().disable();
        omlog().disable();
        omout().disable();
    }
    ~QuietOpenMesh() {
        omerr().enable();
        omlog().enable();
        omout().enable();
    }
};

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The structure checks (PlyStructureCheck, OffStructureCheck, StlStructureCheck) walk the bytes
// before OpenMesh may allocate by the file's counts.
DeclaredCounts checkStructure(const std::string& path, const std::string& format) {
    const std::string bytes = readAll(path);
    if (format == "ply") return checkPlyStructure(path, bytes);
    if (format == "off") return checkOffStructure(path, bytes);
    checkStlStructure(path, bytes);
    return {};
}

}  // namespace

Mesh readWithOpenMesh(const std::string& path) {
    std::string format = std::filesystem::path(path).extension().string().substr(1);
    std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return std::tolower(c); });
    const DeclaredCounts declared = checkStructure(path, format);
    RecordingImporter importer;
    IO::Options options;
    options += IO::Options::VertexTexCoord;
    bool ok = false;
    try {
        QuietOpenMesh quiet;
        ok = IO::IOManager().read(path, importer, options);
    } catch (const std::exception& e) {
        throw Error(path, std::string("cannot parse mesh: ") + e.what());
    }
    if (!ok) throw Error(path, "not a readable " + format + " mesh (corrupt, truncated or an unsupported variant)");
    if (importer.mesh.vertexCount() == 0)
        throw Error(path, "not a readable " + format + " mesh (no vertices: empty, corrupt or truncated)");
    // OpenMesh's readers stop quietly at a short file; the header's own counts reveal it.
    if (declared.known &&
        (declared.vertices != importer.mesh.vertexCount() || declared.faces != importer.mesh.faceCount()))
        throw Error(path, "corrupt or truncated " + format + " mesh (header declares " +
                              std::to_string(declared.vertices) + " vertices and " + std::to_string(declared.faces) +
                              " faces, the file holds " + std::to_string(importer.mesh.vertexCount()) + " and " +
                              std::to_string(importer.mesh.faceCount()) + ")");
    if (importer.unsupportedFace) throw Error(path, "mesh has faces OpenMesh could not index");
    Mesh mesh = std::move(importer.mesh);
    // Per-vertex texture coordinates (PLY s/t or u/v) become per-corner ones, as OBJ export needs.
    if (importer.anyVertexUv && options.vertex_has_texcoord() && mesh.faceCount() > 0) {
        mesh.uvs = std::move(importer.vertexUvs);
        mesh.faceUvs = mesh.faceVertices;
    }
    return mesh;
}

}  // namespace parley::meshio
