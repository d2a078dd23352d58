#pragma once
// Explicit-endian encoding for the binary formats Parley reads and writes (PC2 and npy are
// little-endian, MDD and PNG big-endian, npy and pickled arrays may be either), so values are
// assembled byte by byte whatever the host is, rather than memcpy'd and hoped for.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

namespace parley::bytes {

inline bool hostIsBigEndian() {
    const std::uint32_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 0;
}

// An unsigned value of `width` bytes (1..8) stored in the given byte order.
inline std::uint64_t getUnsigned(const unsigned char* p, int width, bool bigEndian) {
    std::uint64_t v = 0;
    for (int i = 0; i < width; ++i) v |= std::uint64_t(p[bigEndian ? width - 1 - i : i]) << (8 * i);
    return v;
}
inline std::uint16_t getU16(const unsigned char* p, bool bigEndian) {
    return std::uint16_t(getUnsigned(p, 2, bigEndian));
}
inline std::uint32_t getU32(const unsigned char* p, bool bigEndian) {
    return std::uint32_t(getUnsigned(p, 4, bigEndian));
}
inline std::uint64_t getU64(const unsigned char* p, bool bigEndian) { return getUnsigned(p, 8, bigEndian); }
inline std::int32_t getI32(const unsigned char* p, bool bigEndian) { return std::int32_t(getU32(p, bigEndian)); }
inline float getF32(const unsigned char* p, bool bigEndian) {
    const std::uint32_t bits = getU32(p, bigEndian);
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
}

// A value of any trivially copyable type T stored in the given byte order (memcpy keeps it
// alignment-safe).
template <typename T>
T load(const void* p, bool bigEndian) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, p, sizeof(T));
    if (bigEndian != hostIsBigEndian())
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
}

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

}  // namespace parley::bytes
