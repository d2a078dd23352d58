#include "base/WavTruncation.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "parley/base/ByteOrder.h"

namespace parley {

std::optional<std::string> wavTruncation(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    in.seekg(0, std::ios::end);
    const std::uint64_t fileSize = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    unsigned char riff[12];
    if (!in.read(reinterpret_cast<char*>(riff), 12) || std::memcmp(riff, "RIFF", 4) != 0 ||
        std::memcmp(riff + 8, "WAVE", 4) != 0)
        return std::nullopt;
    std::uint64_t offset = 12;
    std::uint32_t byteRate = 0;
    // Chunks are walked, never loaded: a hostile size only moves the offset past the end.
    while (offset + 8 <= fileSize) {
        unsigned char chunk[8];
        in.seekg(std::streamoff(offset));
        if (!in.read(reinterpret_cast<char*>(chunk), 8)) return std::nullopt;
        const std::uint32_t size = bytes::getU32(chunk + 4, false);
        unsigned char fmt[12];  // format tag (2), channels (2), sample rate (4), byte rate (4)
        if (std::memcmp(chunk, "fmt ", 4) == 0 && size >= 12 && in.read(reinterpret_cast<char*>(fmt), 12))
            byteRate = bytes::getU32(fmt + 8, false);
        if (std::memcmp(chunk, "data", 4) == 0) {
            const std::uint64_t present = fileSize - (offset + 8);
            if (size == 0 || size == 0xFFFFFFFFu || size <= present) return std::nullopt;
            char text[200];
            if (byteRate > 0)
                std::snprintf(text, sizeof text,
                              "truncated WAV: the header promises %.3f s of audio, the file holds %.3f s "
                              "(copy it again, or re-export it)",
                              double(size) / byteRate, double(present) / byteRate);
            else
                std::snprintf(text, sizeof text,
                              "truncated WAV: the header promises %u bytes of audio, the file holds %llu", size,
                              static_cast<unsigned long long>(present));
            return std::string(text);
        }
        offset += 8 + std::uint64_t(size) + (size & 1u);  // chunks are padded to even sizes
    }
    return std::nullopt;
}

}  // namespace parley
