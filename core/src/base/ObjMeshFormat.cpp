// Native OBJ: OpenMesh's OBJ reader builds halfedge topology, which drops non-manifold faces and
// can reorder texture coordinates; reading the text directly keeps every vertex (referenced or
// not) in file order, polygons as written, and one UV per face corner. Groups (`g`, else `o`),
// materials (`usemtl`) and the material library are kept too, so a character exported from
// another tool comes back out of Parley's OBJ exports with its parts and materials.
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "base/MeshFormats.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

class LineParser {
public:
    LineParser(const char* begin, const char* end) : p_(begin), end_(end) {}

    bool token(std::string_view& out) {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
        if (p_ >= end_) return false;
        const char* start = p_;
        while (p_ < end_ && *p_ != ' ' && *p_ != '\t') ++p_;
        out = std::string_view(start, static_cast<std::size_t>(p_ - start));
        return true;
    }
    // The rest of the line without surrounding blanks: names may contain spaces.
    std::string rest() {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t')) ++p_;
        const char* e = end_;
        while (e > p_ && (e[-1] == ' ' || e[-1] == '\t')) --e;
        return std::string(p_, e);
    }

private:
    const char* p_;
    const char* end_;
};

bool parseFloat(std::string_view text, float& value) {
    const char* begin = text.data();
    if (!text.empty() && text.front() == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size();
}

bool parseInt(std::string_view text, long long& value) {
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && ptr == text.data() + text.size();
}

// OBJ indices are 1-based, negative ones count back from the newest element.
std::uint32_t resolveIndex(long long raw, std::size_t count, const std::string& path, std::size_t line,
                           const char* what) {
    long long index = raw > 0 ? raw - 1 : static_cast<long long>(count) + raw;
    if (raw == 0 || index < 0 || index >= static_cast<long long>(count))
        throw Error(path, "line " + std::to_string(line) + ": " + what + " index " + std::to_string(raw) +
                              " is out of range (" + std::to_string(count) + " defined so far)");
    return static_cast<std::uint32_t>(index);
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void appendFloat(std::string& out, float v) {
    char buf[32];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that round-trips
    out.append(buf, ptr);
}

// Per-face names (groups or materials) as an index list plus a table of distinct names. Faces
// that precede every name statement get OBJ's own "default", but only if some face has a name:
// a file without any keeps the lists empty.
class FaceNames {
public:
    void setCurrent(std::string name) { current_ = std::move(name); }
    void clearCurrent() { current_.reset(); }
    const std::optional<std::string>& current() const { return current_; }
    void addFace(const std::optional<std::string>& name) {
        if (!name) {
            faces_.push_back(kUnnamed);
            return;
        }
        auto [it, inserted] = index_.emplace(*name, std::uint32_t(names_.size()));
        if (inserted) names_.push_back(*name);
        faces_.push_back(it->second);
    }
    void moveInto(std::vector<std::string>& names, std::vector<std::uint32_t>& faces) {
        if (names_.empty()) return;
        for (std::uint32_t& f : faces_)
            if (f == kUnnamed) {
                const auto [it, inserted] = index_.emplace("default", std::uint32_t(names_.size()));
                if (inserted) names_.push_back("default");
                f = it->second;
            }
        names = std::move(names_);
        faces = std::move(faces_);
    }

private:
    static constexpr std::uint32_t kUnnamed = 0xffffffffu;
    std::optional<std::string> current_;
    std::map<std::string, std::uint32_t> index_;
    std::vector<std::string> names_;
    std::vector<std::uint32_t> faces_;
};

}  // namespace

Mesh readObj(const std::string& path) {
    const std::string text = readAll(path);
    if (std::memchr(text.data(), '\0', text.size())) throw Error(path, "not a text OBJ file (contains binary data)");
    Mesh mesh;
    FaceNames groups, materials;
    std::optional<std::string> object;
    bool everyCornerHasUv = true;
    std::vector<std::uint32_t> corners, cornerUvs;
    std::size_t lineNumber = 0;
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
        if (!eol) eol = end;
        const char* lineEnd = (eol > p && eol[-1] == '\r') ? eol - 1 : eol;
        ++lineNumber;
        LineParser line(p, lineEnd);
        p = eol + 1;
        std::string_view keyword;
        if (!line.token(keyword) || keyword.front() == '#') continue;
        const std::string where = "line " + std::to_string(lineNumber) + ": ";
        if (keyword == "v") {
            float xyz[3];
            for (float& c : xyz) {
                std::string_view tok;
                if (!line.token(tok) || !parseFloat(tok, c)) throw Error(path, where + "malformed vertex");
            }
            mesh.positions.insert(mesh.positions.end(), xyz, xyz + 3);  // optional w / colour ignored
        } else if (keyword == "vt") {
            float uv[2] = {0.f, 0.f};
            std::string_view tok;
            if (!line.token(tok) || !parseFloat(tok, uv[0])) throw Error(path, where + "malformed texture coordinate");
            if (line.token(tok) && !parseFloat(tok, uv[1])) throw Error(path, where + "malformed texture coordinate");
            mesh.uvs.insert(mesh.uvs.end(), uv, uv + 2);
        } else if (keyword == "f") {
            corners.clear();
            cornerUvs.clear();
            bool faceHasUvs = true;
            std::string_view tok;
            while (line.token(tok)) {
                const std::size_t slash = tok.find('/');
                long long v = 0;
                if (!parseInt(tok.substr(0, slash), v))
                    throw Error(path, where + "malformed face corner '" + std::string(tok) + "'");
                corners.push_back(resolveIndex(v, mesh.vertexCount(), path, lineNumber, "vertex"));
                std::string_view rest = slash == std::string_view::npos ? std::string_view{} : tok.substr(slash + 1);
                std::string_view uvText = rest.substr(0, rest.find('/'));
                if (uvText.empty()) {
                    faceHasUvs = false;
                } else {
                    long long t = 0;
                    if (!parseInt(uvText, t))
                        throw Error(path, where + "malformed face corner '" + std::string(tok) + "'");
                    cornerUvs.push_back(resolveIndex(t, mesh.uvs.size() / 2, path, lineNumber, "texture coordinate"));
                }
            }
            if (corners.size() < 3) throw Error(path, where + "face with fewer than 3 corners");
            if (mesh.faceStart.empty()) mesh.faceStart.push_back(0);
            mesh.faceVertices.insert(mesh.faceVertices.end(), corners.begin(), corners.end());
            mesh.faceStart.push_back(static_cast<std::uint32_t>(mesh.faceVertices.size()));
            if (faceHasUvs && cornerUvs.size() == corners.size())
                mesh.faceUvs.insert(mesh.faceUvs.end(), cornerUvs.begin(), cornerUvs.end());
            else everyCornerHasUv = false;
            // A face's group is its `g`, or the object it belongs to when no `g` names it.
            groups.addFace(groups.current() ? groups.current() : object);
            materials.addFace(materials.current());
        } else if (keyword == "g") {
            std::string name = line.rest();
            groups.setCurrent(name.empty() ? "default" : std::move(name));
        } else if (keyword == "o") {
            std::string name = line.rest();
            object = name.empty() ? std::nullopt : std::optional<std::string>(std::move(name));
            groups.clearCurrent();  // a new object starts outside the previous object's groups
        } else if (keyword == "usemtl") {
            std::string name = line.rest();
            if (name.empty()) materials.clearCurrent();
            else materials.setCurrent(std::move(name));
        } else if (keyword == "mtllib") {
            const std::string files = line.rest();
            if (!files.empty()) mesh.materialLibrary += (mesh.materialLibrary.empty() ? "" : " ") + files;
        }
        // Other statements (vn, s, l, p, ...) do not affect a template.
    }
    groups.moveInto(mesh.groupNames, mesh.faceGroup);
    materials.moveInto(mesh.materialNames, mesh.faceMaterial);
    // UVs are kept only when every corner has one: a half-textured mesh cannot be exported faithfully.
    if (!everyCornerHasUv || mesh.faceUvs.empty()) {
        mesh.faceUvs.clear();
        if (!everyCornerHasUv) mesh.uvs.clear();
    }
    return mesh;
}

std::string encodeObj(const Mesh& mesh) {
    std::string out;
    out.reserve(mesh.positions.size() * 12 + mesh.faceVertices.size() * 12 + 64);
    out += "# written by Parley\n";
    appendObjMaterialLibrary(out, mesh);
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        out += "v";
        for (int c = 0; c < 3; ++c) {
            out += ' ';
            appendFloat(out, mesh.positions[3 * i + c]);
        }
        out += '\n';
    }
    appendObjTopology(out, mesh);
    return out;
}

void appendObjMaterialLibrary(std::string& out, const Mesh& mesh) {
    if (mesh.materialLibrary.empty()) return;
    out += "mtllib ";
    out += mesh.materialLibrary;
    out += '\n';
}

void appendObjTopology(std::string& out, const Mesh& mesh) {
    const bool uvs = mesh.hasUvs();
    const bool groups = mesh.hasGroups();
    const bool materials = mesh.hasMaterials();
    if (uvs)
        for (std::size_t i = 0; i + 1 < mesh.uvs.size(); i += 2) {
            out += "vt ";
            appendFloat(out, mesh.uvs[i]);
            out += ' ';
            appendFloat(out, mesh.uvs[i + 1]);
            out += '\n';
        }
    // `g` and `usemtl` are states that hold until changed, so each is written where it changes.
    std::uint32_t group = 0xffffffffu, material = 0xffffffffu;
    char buf[16];
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        if (groups && mesh.faceGroup[f] != group) {
            group = mesh.faceGroup[f];
            out += "g " + mesh.groupNames[group] + '\n';
        }
        if (materials && mesh.faceMaterial[f] != material) {
            material = mesh.faceMaterial[f];
            out += "usemtl " + mesh.materialNames[material] + '\n';
        }
        out += 'f';
        for (std::uint32_t i = mesh.faceStart[f]; i < mesh.faceStart[f + 1]; ++i) {
            out += ' ';
            out.append(buf, std::to_chars(buf, buf + sizeof buf, std::uint64_t(mesh.faceVertices[i]) + 1).ptr);
            if (uvs) {
                out += '/';
                out.append(buf, std::to_chars(buf, buf + sizeof buf, std::uint64_t(mesh.faceUvs[i]) + 1).ptr);
            }
        }
        out += '\n';
    }
}

}  // namespace parley::meshio
