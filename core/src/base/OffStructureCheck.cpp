// OFF walked as OpenMesh's reader will walk it, before it does: the keyword line, the counts,
// every vertex and every face. OpenMesh reads the counts as unsigned (so "-1" is four billion),
// does not stop its face loop at the end of the file, and keeps looping on a failed stream; a
// 12-byte file claiming a million vertices grew `parley-cli info` to 8 GB. Every count must fit in
// the bytes that follow and every value must be a number before OpenMesh allocates anything.
#include <cstdint>
#include <cstring>

#include "base/MeshFormats.h"
#include "base/TextScanner.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

// The keyword line [ST][C][N][4][n]OFF [BINARY], as OpenMesh's can_u_read parses it.
struct OffKeyword {
    bool texCoords = false, colors = false, normals = false, binary = false, supported = false;
};

OffKeyword parseKeyword(std::string_view line) {
    OffKeyword k;
    auto take = [&line](std::string_view prefix) {
        if (line.substr(0, prefix.size()) != prefix) return false;
        line.remove_prefix(prefix.size());
        return true;
    };
    k.texCoords = take("ST");
    k.colors = take("C");
    k.normals = take("N");
    // Both prefixes are consumed ("4nOFF"), so no short-circuit.
    const bool four = take("4");
    const bool anyDimension = take("n");
    const bool higherDimension = four || anyDimension;
    if (!take("OFF") || higherDimension) return k;  // OpenMesh refuses these itself
    k.supported = true;
    k.binary = line.size() >= 7 && line.substr(1, 6) == "BINARY";
    return k;
}

class OffWalker {
public:
    OffWalker(const std::string& path, const OffKeyword& keyword) : path_(path), keyword_(keyword) {}

    [[noreturn]] void shortFile(const std::string& detail) const {
        throw Error(path_, "corrupt or truncated off mesh (header declares " + std::to_string(counts_.vertices) +
                               " vertices and " + std::to_string(counts_.faces) + " faces, " + detail + ")");
    }
    [[noreturn]] void corrupt(const std::string& detail) const {
        throw Error(path_, "corrupt off mesh (" + detail + ")");
    }

    DeclaredCounts ascii(std::string_view bytes, std::size_t pos) {
        TextScanner s(bytes, pos);
        std::string_view tok;
        long long n[3] = {0, 0, 0};
        const char* names[3] = {"vertex", "face", "edge"};
        for (int i = 0; i < 3; ++i) {
            if (!s.token(tok) || !isInteger(tok, n[i]))
                corrupt("the line after the keyword must hold the vertex, face and edge counts");
            if (n[i] < 0) corrupt(std::string("negative ") + names[i] + " count " + std::to_string(n[i]));
        }
        setCounts(std::uint64_t(n[0]), std::uint64_t(n[1]));
        // A vertex line is at least "0 0 0\n", a face line "3 0 1 2\n": reject impossible counts at once.
        if (counts_.vertices > s.remaining() / 6 || counts_.faces > s.remaining() / 8 ||
            counts_.vertices * 6 + counts_.faces * 8 > s.remaining() + 1)
            shortFile("more than the file's " + std::to_string(bytes.size()) + " bytes can hold");
        const int coordinates = keyword_.normals ? 6 : 3;
        for (std::size_t v = 0; v < counts_.vertices; ++v) {
            for (int c = 0; c < coordinates; ++c) {
                if (!s.token(tok)) shortFile("the file ends at vertex " + std::to_string(v));
                if (!isNumber(tok))
                    corrupt("vertex " + std::to_string(v) + ": '" + std::string(tok) + "' is not a number");
            }
            s.skipLine();  // colours and texture coordinates: OpenMesh parses the rest of the line apart
        }
        for (std::size_t f = 0; f < counts_.faces; ++f) {
            long long corners = 0;
            if (!s.token(tok)) shortFile("the file ends at face " + std::to_string(f));
            if (!isInteger(tok, corners) || corners < 0)
                corrupt("face " + std::to_string(f) + ": '" + std::string(tok) + "' is not a corner count");
            if (std::uint64_t(corners) > s.remaining() / 2)
                shortFile("face " + std::to_string(f) + " claims " + std::to_string(corners) + " corners");
            for (long long c = 0; c < corners; ++c) {
                long long index = 0;
                if (!s.token(tok)) shortFile("the file ends at face " + std::to_string(f));
                if (!isInteger(tok, index))
                    corrupt("face " + std::to_string(f) + ": '" + std::string(tok) + "' is not a vertex index");
            }
            if (keyword_.colors) s.skipLine();  // a face colour, read by OpenMesh from the rest of the line
        }
        return counts_;
    }

    // Binary OFF (OpenMesh's variant): three little-endian uint32 counts, then per vertex 3 floats,
    // 3 more for N, 3 colour values for C and 2 texture coordinates for ST, then per face a
    // uint32 corner count and the indices.
    DeclaredCounts binary(std::string_view bytes, std::size_t pos) {
        auto u32 = [&bytes](std::size_t at) {
            std::uint32_t v = 0;
            std::memcpy(&v, bytes.data() + at, 4);  // little-endian hosts only, like the writers
            return v;
        };
        if (bytes.size() - pos < 12) corrupt("the file ends inside the counts");
        setCounts(u32(pos), u32(pos + 4));
        pos += 12;
        const std::uint64_t vertexBytes =
            12 + (keyword_.normals ? 12 : 0) + (keyword_.colors ? 12 : 0) + (keyword_.texCoords ? 8 : 0);
        const std::string tooMany = "more than the file's " + std::to_string(bytes.size()) + " bytes can hold";
        if (counts_.vertices > (bytes.size() - pos) / vertexBytes) shortFile(tooMany);
        pos += counts_.vertices * vertexBytes;
        if (counts_.faces > (bytes.size() - pos) / 4) shortFile(tooMany);  // each face needs its corner count
        for (std::size_t f = 0; f < counts_.faces; ++f) {
            if (bytes.size() - pos < 4) shortFile("the file ends at face " + std::to_string(f));
            const std::uint64_t corners = u32(pos);
            pos += 4;
            if (corners > (bytes.size() - pos) / 4)
                shortFile("face " + std::to_string(f) + " claims " + std::to_string(corners) + " corners");
            pos += corners * 4;
        }
        return counts_;
    }

private:
    void setCounts(std::uint64_t vertices, std::uint64_t faces) {
        counts_.known = true;
        counts_.vertices = std::size_t(vertices);
        counts_.faces = std::size_t(faces);
    }

    const std::string& path_;
    OffKeyword keyword_;
    DeclaredCounts counts_;
};

}  // namespace

DeclaredCounts checkOffStructure(const std::string& path, std::string_view bytes) {
    TextScanner s(bytes);
    std::string_view line;
    if (!s.line(line)) return {};
    const OffKeyword keyword = parseKeyword(line);
    if (!keyword.supported) return {};
    OffWalker walker(path, keyword);
    return keyword.binary ? walker.binary(bytes, s.position()) : walker.ascii(bytes, s.position());
}

}  // namespace parley::meshio
