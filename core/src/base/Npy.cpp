// NumPy .npy reading and writing (format versions 1.0, 2.0 and 3.0).
// Layout: 6-byte magic "\x93NUMPY", major and minor version bytes, the header length
// (uint16 little-endian for 1.0, uint32 for 2.0/3.0; 3.0 only allows a UTF-8 header), the header
// dict, then the raw array data in C order.
#include "parley/base/Npy.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include "NpyHeader.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"

namespace parley {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
constexpr std::size_t kMaxHeader = 1u << 20;  // real headers are ~100 bytes; refuse absurd ones
constexpr std::size_t kAlign = 64;            // numpy aligns the data start to 64 bytes
// Converts raw elements of one float width and the file's byte order to host float32.
template <typename F>
void convert(const char* raw, std::size_t count, bool bigEndian, float* out) {
    for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<float>(bytes::load<F>(raw + i * sizeof(F), bigEndian));
}

std::string shapeText(const std::vector<std::size_t>& shape) {
    std::string s = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + (shape.size() == 1 ? ",)" : ")");
}

// Reads the magic, version and header dict; leaves `in` at the data, whose offset it returns.
npy::Header readHeader(std::ifstream& in, const std::string& path, std::size_t fileSize, int& version,
                       std::size_t& dataOffsetOut) {
    unsigned char prefix[12] = {};
    in.read(reinterpret_cast<char*>(prefix), 10);
    if (in.gcount() < 10 || std::memcmp(prefix, kMagic, kMagicSize) != 0)
        throw Error(path, "not a NumPy .npy file (bad magic)");
    version = prefix[6];
    if ((version < 1 || version > 3) || prefix[7] != 0)
        throw Error(path, "unsupported npy format version " + std::to_string(prefix[6]) + "." +
                              std::to_string(prefix[7]) + " (Parley reads 1.0, 2.0 and 3.0)");
    std::size_t headerLength = bytes::getU16(prefix + 8, false);
    std::size_t dataOffset = 10;
    if (version >= 2) {
        in.read(reinterpret_cast<char*>(prefix + 10), 2);
        if (in.gcount() < 2) throw Error(path, "truncated npy header");
        headerLength = bytes::getU32(prefix + 8, false);
        dataOffset = 12;
    }
    if (headerLength > kMaxHeader)
        throw Error(path, "npy header too large (" + std::to_string(headerLength) + " bytes)");
    if (dataOffset + headerLength > fileSize)
        throw Error(path, "truncated npy header (needs " + std::to_string(headerLength) + " bytes)");
    std::string headerText(headerLength, '\0');
    in.read(headerText.data(), static_cast<std::streamsize>(headerLength));
    dataOffset += headerLength;
    // Version 1/2 headers are latin-1, 3 is UTF-8; either way a valid header is plain ASCII
    // outside its strings, which the strict parser enforces.
    dataOffsetOut = dataOffset;
    return npy::parseHeader(headerText, path);
}

}  // namespace

std::vector<std::size_t> readNpyShape(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    in.seekg(0, std::ios::end);
    const auto fileSize = static_cast<std::size_t>(in.tellg());
    in.seekg(0);
    int version = 0;
    std::size_t dataOffset = 0;
    return readHeader(in, path, fileSize, version, dataOffset).shape;
}

NpyArray readNpy(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    in.seekg(0, std::ios::end);
    const auto fileSize = static_cast<std::size_t>(in.tellg());
    in.seekg(0);

    NpyArray array;
    std::size_t dataOffset = 0;
    const npy::Header header = readHeader(in, path, fileSize, array.version, dataOffset);
    array.dtype = header.descr;
    array.shape = header.shape;

    if (header.descr.size() != 3 || header.descr[1] != 'f' || (header.descr[2] != '4' && header.descr[2] != '8'))
        throw Error(path, "unsupported dtype '" + header.descr + "' (Parley reads float32 and float64 arrays)");
    const char order = header.descr[0];
    if (order != '<' && order != '>' && order != '=')
        throw Error(path, "unsupported byte order in dtype '" + header.descr + "'");
    if (header.fortranOrder)
        throw Error(path,
                    "array is in Fortran (column-major) order; save it in C order "
                    "(numpy.ascontiguousarray) and try again");
    const std::size_t itemSize = header.descr[2] == '4' ? 4 : 8;

    std::size_t count = 1;
    for (std::size_t d : header.shape) {
        if (d != 0 && count > std::numeric_limits<std::size_t>::max() / itemSize / d)
            throw Error(path, "array shape " + shapeText(header.shape) + " is too large");
        count *= d;
    }
    const std::size_t expected = count * itemSize;
    const std::size_t available = fileSize - dataOffset;
    if (available < expected)
        throw Error(path, "truncated data (shape " + shapeText(header.shape) + " needs " + std::to_string(expected) +
                              " bytes, file has " + std::to_string(available) + ")");
    if (available > expected)
        throw Error(path, "file has " + std::to_string(available - expected) + " bytes beyond the data of shape " +
                              shapeText(header.shape) + " (corrupt or not a plain array)");

    const bool bigEndian = order == '=' ? bytes::hostIsBigEndian() : order == '>';
    const bool swap = bigEndian != bytes::hostIsBigEndian();
    array.data.resize(count);
    if (itemSize == 4) {
        // float32 is read straight into place (sequences can be hundreds of MB) and swapped there.
        char* raw = reinterpret_cast<char*>(array.data.data());
        in.read(raw, static_cast<std::streamsize>(expected));
        if (static_cast<std::size_t>(in.gcount()) != expected) throw Error(path, "read error in array data");
        if (swap) convert<float>(raw, count, bigEndian, array.data.data());
    } else {
        std::vector<char> raw(expected);
        in.read(raw.data(), static_cast<std::streamsize>(expected));
        if (static_cast<std::size_t>(in.gcount()) != expected) throw Error(path, "read error in array data");
        convert<double>(raw.data(), count, bigEndian, array.data.data());
    }
    return array;
}

namespace npy {

std::string fileHeader(const std::vector<std::size_t>& shape) {
    const std::string dict = npy::formatHeader(shape);
    // Exactly numpy's padding: spaces then '\n' so that the data starts on a 64-byte boundary.
    auto wrap = [&](std::size_t lengthBytes) {
        const std::size_t used = kMagicSize + 2 + lengthBytes + dict.size() + 1;
        return dict + std::string(kAlign - used % kAlign, ' ') + "\n";
    };
    std::string header = wrap(2);
    std::string prefix(kMagic, kMagicSize);
    if (header.size() <= 0xffff) {
        prefix += {'\x01', '\x00', char(header.size() & 0xff), char(header.size() >> 8)};
    } else {
        header = wrap(4);
        const std::size_t n = header.size();
        prefix +=
            {'\x02', '\x00', char(n & 0xff), char((n >> 8) & 0xff), char((n >> 16) & 0xff), char((n >> 24) & 0xff)};
    }
    return prefix + header;
}

}  // namespace npy

void writeNpy(const std::string& path, const float* data, const std::vector<std::size_t>& shape) {
    std::size_t count = 1;
    for (std::size_t d : shape) count *= d;
    AtomicFile file(path);
    file.write(npy::fileHeader(shape));
    if (!bytes::hostIsBigEndian()) {
        file.write(data, count * sizeof(float));
    } else {
        std::vector<char> encoded(count * sizeof(float));
        bytes::encodeF32(data, count, false, encoded.data());
        file.write(encoded.data(), encoded.size());
    }
    file.commit();
}

VertexSequence readSequenceNpy(const std::string& path, double fps, std::size_t expectedVertices) {
    NpyArray a = readNpy(path);
    VertexSequence s;
    s.fps = fps;
    if (a.shape.size() == 2 && a.shape[1] % 3 == 0) {
        s.frames = a.shape[0];
        s.vertices = a.shape[1] / 3;
    } else if (a.shape.size() == 3 && a.shape[2] == 3) {
        s.frames = a.shape[0];
        s.vertices = a.shape[1];
    } else {
        throw Error(path, "shape " + shapeText(a.shape) + " is not a vertex sequence (expected (T, 3N) or (T, N, 3))");
    }
    if (s.vertices == 0) throw Error(path, "shape " + shapeText(a.shape) + " has no vertices");
    if (expectedVertices > 0 && s.vertices != expectedVertices)
        throw Error(path, "has " + std::to_string(s.vertices) + " vertices per frame, the template has " +
                              std::to_string(expectedVertices));
    s.data = std::move(a.data);
    requireFinite(path, s);
    return s;
}

void writeSequenceNpy(const std::string& path, const VertexSequence& sequence) {
    if (sequence.data.size() != sequence.frames * sequence.vertices * 3)
        throw Error(path, "sequence data size disagrees with its frame and vertex counts");
    writeNpy(path, sequence.data.data(), {sequence.frames, sequence.vertices * 3});
}

}  // namespace parley
