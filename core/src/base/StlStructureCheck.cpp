// STL checked before OpenMesh reads it. OpenMesh takes a file for binary exactly when its size is
// 84 + 50 x the triangle count in its header, and for ASCII otherwise; it reads ASCII vertices
// through a stringstream whose failures it never looks at, so "vertex 1 two 3" became a vertex
// made of whatever the previous one left behind. Both are checked here.
#include <cstdint>
#include <cstring>

#include "base/MeshFormats.h"
#include "base/TextScanner.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

bool contains(std::string_view line, std::string_view word) { return line.find(word) != std::string_view::npos; }

// OpenMesh's ASCII reader: a line containing "outer" starts a triangle whose three vertices are
// the next three lines, each a keyword and three coordinates.
void checkAsciiStl(const std::string& path, std::string_view bytes) {
    TextScanner lines(bytes);
    std::string_view line;
    std::size_t number = 0;
    while (lines.line(line)) {
        ++number;
        if (!contains(line, "outer") && !contains(line, "OUTER")) continue;
        for (int corner = 0; corner < 3; ++corner) {
            if (!lines.line(line))
                throw Error(path, "truncated ASCII STL (the facet at line " + std::to_string(number - corner) +
                                      " ends after " + std::to_string(corner) + " vertices)");
            ++number;
            TextScanner words(line);
            std::string_view keyword, value;
            words.token(keyword);
            for (int axis = 0; axis < 3; ++axis)
                if (!words.token(value) || !isNumber(value)) {
                    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
                        line.remove_suffix(1);
                    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front())))
                        line.remove_prefix(1);
                    throw Error(path, "line " + std::to_string(number) +
                                          ": a vertex needs three numeric coordinates, got '" +
                                          std::string(line.substr(0, 80)) + "'");
                }
        }
    }
}

}  // namespace

void checkStlStructure(const std::string& path, std::string_view bytes) {
    std::uint32_t triangles = 0;
    if (bytes.size() >= 84) std::memcpy(&triangles, bytes.data() + 80, 4);
    const std::uint64_t binarySize = 84 + std::uint64_t(triangles) * 50;
    if (bytes.size() >= 84 && bytes.size() == binarySize) return;  // binary, holding exactly its triangles
    // Not "solid": a binary file whose size disagrees with its header, which OpenMesh would parse
    // as text. Shorter than declared means truncated (longer is garbage, found as no vertices).
    const bool ascii = bytes.substr(0, 5) == "solid";
    if (!ascii && bytes.size() >= 84 && bytes.size() < binarySize)
        throw Error(path, "truncated binary STL (header declares " + std::to_string(triangles) + " triangles, " +
                              std::to_string(binarySize) + " bytes; the file has " + std::to_string(bytes.size()) +
                              ")");
    checkAsciiStl(path, bytes);
}

}  // namespace parley::meshio
