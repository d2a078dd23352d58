// PLY walked element by element before OpenMesh reads it. OpenMesh sizes its loops by the
// header's counts and by each face's corner count, and keeps going on a failed or exhausted
// stream, so one hostile number (a billion faces, a face of four billion corners) grows memory
// without bound. Here every count must fit in the bytes that follow, and every ASCII value must be
// a number OpenMesh's stream can read, before anything is allocated.
#include <cctype>
#include <charconv>
#include <cstdint>
#include <vector>

#include "base/MeshFormats.h"
#include "base/TextScanner.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"

namespace parley::meshio {
namespace {

struct Property {
    int size = 0;       // bytes of a scalar, or of a list's items
    int countSize = 0;  // a list's count; 0 for a scalar
    bool countSigned = false;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
};

// Bytes of a PLY scalar type (0: unknown) and whether it is signed.
int typeSize(std::string_view type, bool& isSigned) {
    isSigned = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
               type == "int32" || type == "float" || type == "float32" || type == "double" || type == "float64";
    if (type == "char" || type == "int8" || type == "uchar" || type == "uint8") return 1;
    if (type == "short" || type == "int16" || type == "ushort" || type == "uint16") return 2;
    if (type == "int" || type == "int32" || type == "uint" || type == "uint32" || type == "float" || type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    return s;
}

bool equalsIgnoringCase(std::string_view s, std::string_view lower) {
    if (s.size() != lower.size()) return false;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[i])) != lower[i]) return false;
    return true;
}

long long readCount(std::string_view bytes, std::size_t at, const Property& p, bool bigEndian) {
    const std::uint64_t v =
        bytes::getUnsigned(reinterpret_cast<const unsigned char*>(bytes.data() + at), p.countSize, bigEndian);
    if (p.countSigned && (v >> (8 * p.countSize - 1)) & 1) return -1;  // negative
    return static_cast<long long>(v);
}

class PlyWalker {
public:
    PlyWalker(const std::string& path, std::string_view bytes, const DeclaredCounts& declared)
        : path_(path), bytes_(bytes), declared_(declared) {}

    [[noreturn]] void truncated(const Element& e, std::uint64_t item) const {
        shortFile("the data ends in " + e.name + " " + std::to_string(item) + " of " + std::to_string(e.count));
    }
    [[noreturn]] void shortFile(const std::string& detail) const {
        throw Error(path_, "corrupt or truncated ply mesh (header declares " + std::to_string(declared_.vertices) +
                               " vertices and " + std::to_string(declared_.faces) + " faces; " + detail + ")");
    }
    [[noreturn]] void corrupt(const Element& e, std::uint64_t item, const std::string& problem) const {
        throw Error(path_, "corrupt ply mesh (" + e.name + " " + std::to_string(item) + ": " + problem + ")");
    }

    void binary(const Element& e, std::size_t& pos, bool bigEndian) const {
        if (e.count > 0 && e.properties.empty()) corrupt(e, 0, "no properties");
        std::uint64_t fixed = 0;
        bool lists = false;
        for (const Property& p : e.properties) {
            fixed += p.countSize ? p.countSize : p.size;
            lists = lists || p.countSize;
        }
        const std::uint64_t left = bytes_.size() - pos;
        // Each item needs at least its scalars and list counts: a count beyond that is rejected at once.
        if (e.count == 0) return;
        if (e.count > left / fixed)
            shortFile(std::to_string(left) + " bytes of data cannot hold " + std::to_string(e.count) + " " + e.name +
                      " items of " + std::to_string(fixed) + " bytes or more");
        if (!lists) {
            pos += e.count * fixed;
            return;
        }
        for (std::uint64_t i = 0; i < e.count; ++i)
            for (const Property& p : e.properties) {
                if (!p.countSize) {
                    if (bytes_.size() - pos < std::size_t(p.size)) truncated(e, i);
                    pos += p.size;
                    continue;
                }
                if (bytes_.size() - pos < std::size_t(p.countSize)) truncated(e, i);
                const long long n = readCount(bytes_, pos, p, bigEndian);
                pos += p.countSize;
                if (n < 0) corrupt(e, i, "negative list length");
                if (std::uint64_t(n) > (bytes_.size() - pos) / std::uint64_t(p.size)) truncated(e, i);
                pos += std::size_t(n) * p.size;
            }
    }

    void ascii(const Element& e, TextScanner& s) const {
        if (e.count > 0 && e.properties.empty()) corrupt(e, 0, "no properties");
        std::string_view tok;
        for (std::uint64_t i = 0; i < e.count; ++i)
            for (const Property& p : e.properties) {
                if (!s.token(tok)) truncated(e, i);
                long long n = 1;
                if (p.countSize) {
                    if (!isInteger(tok, n))
                        corrupt(e, i, "list length '" + std::string(tok) + "' is not a whole number");
                    if (n < 0) corrupt(e, i, "negative list length");
                    if (std::uint64_t(n) > s.remaining()) truncated(e, i);  // each value takes a byte at least
                } else if (!isNumber(tok)) {
                    corrupt(e, i, "'" + std::string(tok) + "' is not a number");
                }
                for (long long k = 0; p.countSize && k < n; ++k) {
                    if (!s.token(tok)) truncated(e, i);
                    if (!isNumber(tok)) corrupt(e, i, "'" + std::string(tok) + "' is not a number");
                }
            }
    }

private:
    const std::string& path_;
    std::string_view bytes_;
    const DeclaredCounts& declared_;
};

}  // namespace

DeclaredCounts checkPlyStructure(const std::string& path, std::string_view bytes) {
    TextScanner header(bytes);
    std::string_view line;
    // OpenMesh takes "PLY" too (and then hangs on a header without end_header): any case is PLY.
    if (!header.line(line) || !equalsIgnoringCase(trimmed(line), "ply")) return {};  // OpenMesh rejects it by itself
    enum { Unknown, Ascii, Little, Big } format = Unknown;
    std::vector<Element> elements;
    bool ended = false;
    // OpenMesh reads the header with >>: a token it cannot parse (a version "ly", a stray word)
    // fails its stream inside a loop that never ends, so every line must be one it reads cleanly.
    auto corruptHeader = [&path](const std::string& problem) {
        return Error(path, "corrupt ply header (" + problem + ")");
    };
    while (!ended && header.line(line)) {
        TextScanner words(line);
        std::string_view keyword, a, b, c, name, extra;
        if (!words.token(keyword)) continue;
        if (keyword == "comment") continue;
        if (keyword == "obj_info") {
            // OpenMesh skips a comment's line but reads an obj_info's words as header keywords:
            // an 'element' there hung it and a 'property' crashed it (found by fuzzing).
            for (std::string_view word; words.token(word);)
                if (word == "element" || word == "property" || word == "format" || word == "end_header")
                    throw corruptHeader("obj_info line '" + std::string(trimmed(line)) +
                                        "' holds the header keyword '" + std::string(word) + "'");
            continue;
        }
        if (keyword == "end_header") {
            ended = true;
        } else if (keyword == "format") {
            // OpenMesh reads by the first format line and this check by the last: with two, an
            // ASCII file's counts went unchecked as binary ones and a huge vertex count ran
            // OpenMesh out of memory (found by fuzzing).
            if (format != Unknown) throw corruptHeader("more than one format line");
            // OpenMesh reads the version into a float: 1888...8.0 overflows it (and hangs it too).
            double version = 0;
            const bool read = words.token(a) && words.token(b) &&
                              std::from_chars(b.data(), b.data() + b.size(), version).ptr == b.data() + b.size();
            if (!read || !(version >= 0 && version <= 100))
                throw corruptHeader("the format line must be 'format TYPE VERSION' (version 1.0)");
            format = a == "ascii"                  ? Ascii
                     : a == "binary_little_endian" ? Little
                     : a == "binary_big_endian"    ? Big
                                                   : Unknown;
            if (format == Unknown)
                throw corruptHeader("format must be ascii, binary_little_endian or binary_big_endian, not '" +
                                    std::string(a) + "'");
        } else if (keyword == "element") {
            long long count = 0;
            if (!words.token(a) || !words.token(b) || !isInteger(b, count))
                throw corruptHeader("element '" + std::string(a) + "' has no count");
            if (count < 0)
                throw corruptHeader("element '" + std::string(a) + "' has a negative count, " + std::to_string(count));
            elements.push_back({std::string(a), std::uint64_t(count), {}});
        } else if (keyword == "property") {
            // OpenMesh adds it to the last element without checking there is one (a crash).
            if (elements.empty()) throw corruptHeader("a property comes before any element");
            Property p;
            bool isSigned = false;
            if (!words.token(a)) throw corruptHeader("a property has no type");
            if (a == "list") {
                if (!words.token(b) || !words.token(c)) throw corruptHeader("incomplete list property");
                p.countSize = typeSize(b, p.countSigned);
                p.size = typeSize(c, isSigned);
                if (!p.countSize || !p.size)
                    throw corruptHeader("unknown list type '" + std::string(b) + " " + std::string(c) + "'");
            } else {
                p.size = typeSize(a, isSigned);
                if (!p.size) throw corruptHeader("unknown property type '" + std::string(a) + "'");
            }
            if (!words.token(name)) throw corruptHeader("a property has no name");
            elements.back().properties.push_back(p);
        } else {
            throw corruptHeader("unknown header line '" + std::string(trimmed(line)) + "'");
        }
        if (words.token(extra))
            throw corruptHeader("unexpected '" + std::string(extra) + "' in '" + std::string(trimmed(line)) + "'");
    }
    if (!ended) throw Error(path, "corrupt or truncated ply header (no end_header line)");
    if (format == Unknown) throw corruptHeader("no format line");

    DeclaredCounts declared;
    declared.known = true;
    for (const Element& e : elements) {
        if (e.name == "vertex") declared.vertices = std::size_t(e.count);
        if (e.name == "face") declared.faces = std::size_t(e.count);
    }
    const PlyWalker walker(path, bytes, declared);
    std::size_t pos = header.position();
    TextScanner data(bytes, pos);
    std::size_t walked = 0;
    while (walked < elements.size()) {
        const Element& e = elements[walked++];
        if (format == Ascii) walker.ascii(e, data);
        else walker.binary(e, pos, format == Big);
        if (e.name == "face") break;  // OpenMesh stops reading after the faces
    }
    // ...but its header reading loops over every element's count: 5.6e17 items of an element
    // after the faces hung it and ran it out of memory (found by fuzzing). Each item of those
    // takes a byte at least, in either format.
    const std::uint64_t dataBytes = bytes.size() - header.position();
    for (std::size_t k = walked; k < elements.size(); ++k) {
        const Element& e = elements[k];
        if (e.count > 0 && e.properties.empty())
            throw corruptHeader("element '" + e.name + "' has " + std::to_string(e.count) + " items but no properties");
        if (e.count > dataBytes)
            throw Error(path, "corrupt or truncated ply mesh (element '" + e.name + "' declares " +
                                  std::to_string(e.count) + " items; " + std::to_string(dataBytes) +
                                  " bytes of data follow the header)");
    }
    return declared;
}

}  // namespace parley::meshio
