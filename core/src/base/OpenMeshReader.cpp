// PLY, OFF and STL parsed by OpenMesh's readers into a recording importer: every vertex and face
// is stored exactly as the reader delivers it (file order), with no halfedge topology built, so
// nothing is dropped, merged or duplicated beyond what the format itself implies (STL's vertex
// merging, done by OpenMesh in first-seen order).
#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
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

// The element counts a PLY header or an ASCII OFF header declares; for binary STL, the triangle
// count the file size implies must match the header's (a mismatch is a truncated file).
std::optional<std::pair<std::size_t, std::size_t>> declaredCounts(const std::string& path, const std::string& format) {
    std::ifstream in(path, std::ios::binary);
    if (format == "ply") {
        std::size_t vertices = 0, faces = 0;
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream words(line);
            std::string keyword, element;
            std::size_t count = 0;
            words >> keyword;
            if (keyword == "end_header") return std::pair{vertices, faces};
            if (keyword == "element" && words >> element >> count) {
                if (element == "vertex") vertices = count;
                if (element == "face") faces = count;
            }
        }
        return std::nullopt;
    }
    if (format == "off") {
        std::string token;
        in >> token;
        if (token.find("OFF") == std::string::npos || token.find('4') != std::string::npos ||
            token.find('n') != std::string::npos)
            return std::nullopt;  // only plain [ST][C][N]OFF; not nOFF / 4OFF
        // Skip comment lines between the keyword and the counts.
        std::string next;
        while (in >> next && next[0] == '#') std::getline(in, token);
        if (next == "BINARY") return std::nullopt;
        std::size_t vertices = 0, faces = 0;
        try {
            vertices = std::stoul(next);
        } catch (const std::exception&) {
            return std::nullopt;
        }
        if (!(in >> faces)) return std::nullopt;
        return std::pair{vertices, faces};
    }
    return std::nullopt;
}

void checkBinaryStlSize(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char header[84];
    if (!in.read(header, 84)) return;
    if (std::string(header, 5) == "solid") return;  // ASCII (or a binary file with an unlucky title)
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, header + 80, 4);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    const std::uint64_t expected = 84 + std::uint64_t(triangles) * 50;
    if (!ec && size < expected)
        throw Error(path, "truncated binary STL (header declares " + std::to_string(triangles) + " triangles, " +
                              std::to_string(expected) + " bytes; the file has " + std::to_string(size) + ")");
}

}  // namespace

Mesh readWithOpenMesh(const std::string& path) {
    std::string format = std::filesystem::path(path).extension().string().substr(1);
    std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return std::tolower(c); });
    if (format == "stl") checkBinaryStlSize(path);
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
    if (const auto declared = declaredCounts(path, format)) {
        if (declared->first != importer.mesh.vertexCount() || declared->second != importer.mesh.faceCount())
            throw Error(path, "corrupt or truncated " + format + " mesh (header declares " +
                                  std::to_string(declared->first) + " vertices and " + std::to_string(declared->second) +
                                  " faces, the file holds " + std::to_string(importer.mesh.vertexCount()) + " and " +
                                  std::to_string(importer.mesh.faceCount()) + ")");
    }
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
