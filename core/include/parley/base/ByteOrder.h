#pragma once
// Explicit-endian encoding for the binary caches: PC2 is little-endian and MDD big-endian
// whatever the host is, so values are assembled byte by byte rather than memcpy'd.
#include <cstdint>
#include <cstring>
#include <string>

namespace parley::bytes {

inline void putU32(std::string& out, std::uint32_t v, bool bigEndian) {
    char b[4];
    for (int i = 0; i < 4; ++i) b[bigEndian ? 3 - i : i] = char((v >> (8 * i)) & 0xff);
    out.append(b, 4);
}
inline void putI32(std::string& out, std::int32_t v, bool bigEndian) { putU32(out, std::uint32_t(v), bigEndian); }
inline void putF32(std::string& out, float v, bool bigEndian) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    putU32(out, bits, bigEndian);
}

inline bool hostIsBigEndian() {
    const std::uint32_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
}

// Encodes `count` floats into `out` (4 bytes each) in the file's byte order.
inline void encodeF32(const float* values, std::size_t count, bool bigEndian, char* out) {
    std::memcpy(out, values, count * 4);
    if (hostIsBigEndian() == bigEndian) return;
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t bits;
        std::memcpy(&bits, out + 4 * i, 4);
        bits = (bits >> 24) | ((bits >> 8) & 0xff00u) | ((bits << 8) & 0xff0000u) | (bits << 24);
        std::memcpy(out + 4 * i, &bits, 4);
    }
}

inline std::uint32_t getU32(const unsigned char* p, bool bigEndian) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t(p[bigEndian ? 3 - i : i]) << (8 * i);
    return v;
}
inline std::int32_t getI32(const unsigned char* p, bool bigEndian) { return std::int32_t(getU32(p, bigEndian)); }
inline float getF32(const unsigned char* p, bool bigEndian) {
    const std::uint32_t bits = getU32(p, bigEndian);
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
}

}  // namespace parley::bytes
