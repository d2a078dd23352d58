// Region masks. Index lists are returned sorted and without repeats: a mask is a set, and a
// repeated index would silently weight one vertex twice in the regional metrics.
#include "parley/base/RegionMask.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "base/NumpyPickle.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley {
namespace {

void sortUnique(VertexIndices& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

VertexIndices readIndexList(const std::string& path, std::size_t vertexCount) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open index list");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    VertexIndices indices;
    std::size_t line = 1;
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
        const char c = *p;
        if (c == '\n') ++line;
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ';' || c == '[' || c == ']') {
            ++p;
            continue;
        }
        const char* start = p;
        while (p < end && !std::strchr(", \t\n\r;[]", *p)) ++p;
        const std::string token(start, p);
        long long value = 0;
        const char* digits = token.c_str() + (token[0] == '+' ? 1 : 0);
        auto [ptr, ec] = std::from_chars(digits, token.c_str() + token.size(), value);
        const std::string where = "line " + std::to_string(line) + ": ";
        if (ec != std::errc() || ptr != token.c_str() + token.size())
            throw Error(path, where + "'" + token + "' is not a vertex index");
        if (value < 0) throw Error(path, where + "negative vertex index " + token);
        if (vertexCount > 0 && static_cast<unsigned long long>(value) >= vertexCount)
            throw Error(path, where + "vertex index " + token + " is out of range for a mesh of " +
                                  std::to_string(vertexCount) + " vertices");
        if (value > 0xFFFFFFFFll) throw Error(path, where + "vertex index " + token + " is too large");
        indices.push_back(static_cast<std::uint32_t>(value));
    }
    if (indices.empty()) throw Error(path, "index list is empty");
    sortUnique(indices);
    return indices;
}

void writeIndexList(const std::string& path, const VertexIndices& indices) {
    std::string text;
    text.reserve(indices.size() * 7);
    for (std::size_t i = 0; i < indices.size(); ++i) {
        if (i) text += (i % 16 == 0) ? ",\n" : ", ";
        text += std::to_string(indices[i]);
    }
    text += '\n';
    writeFileAtomically(path, text);
}

std::map<std::string, VertexIndices> readFlameMasks(const std::string& path) {
    std::map<std::string, VertexIndices> masks;
    for (const auto& [name, array] : pickle::readArrayDict(path)) {
        if (array.kind != 'i' && array.kind != 'u')
            throw Error(path, "mask '" + name + "': expected an integer index array, found " + array.dtypeName() +
                                  " array of shape " + array.shapeText());
        VertexIndices indices;
        indices.reserve(array.count());
        for (std::int64_t v : array.toIntegers()) {
            if (v < 0 || v > 0xFFFFFFFFll)
                throw Error(path, "mask '" + name + "': invalid vertex index " + std::to_string(v));
            indices.push_back(static_cast<std::uint32_t>(v));
        }
        sortUnique(indices);
        masks[name] = std::move(indices);
    }
    // The paper's upper face: forehead and eye region together.
    const auto forehead = masks.find("forehead");
    const auto eyes = masks.find("eye_region");
    if (forehead != masks.end() && eyes != masks.end() && !masks.count("upper")) {
        VertexIndices upper;
        std::set_union(forehead->second.begin(), forehead->second.end(), eyes->second.begin(), eyes->second.end(),
                       std::back_inserter(upper));
        masks["upper"] = std::move(upper);
    }
    return masks;
}

}  // namespace parley
