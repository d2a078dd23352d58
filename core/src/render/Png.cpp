#include "parley/render/Png.h"

#include <zlib.h>

#include <cstdint>
#include <cstdlib>

#include "parley/base/AtomicFile.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"

namespace parley::render {

namespace {

void put32(std::string& out, std::uint32_t v) { bytes::putU32(out, v, true); }  // PNG is big-endian

void chunk(std::string& out, const char* type, const std::string& data) {
    put32(out, std::uint32_t(data.size()));
    const std::size_t start = out.size();
    out.append(type, 4);
    out += data;
    const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), uInt(out.size() - start));
    put32(out, std::uint32_t(crc));
}

// Chooses per row the filter (None, Sub or Up) with the smallest sum of absolute residuals,
// the usual heuristic that makes rendered images compress well.
std::string filteredRows(const Image& image) {
    const std::size_t stride = std::size_t(image.width) * 3;
    std::string raw;
    raw.reserve((stride + 1) * image.height);
    std::string candidate[3];
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* row = image.pixel(0, y);
        const std::uint8_t* above = y > 0 ? image.pixel(0, y - 1) : nullptr;
        long best = -1;
        int bestType = 0;
        for (int type = 0; type < 3; ++type) {
            std::string& c = candidate[type];
            c.assign(stride, '\0');
            long score = 0;
            for (std::size_t i = 0; i < stride; ++i) {
                int predictor = 0;
                if (type == 1 && i >= 3) predictor = row[i - 3];
                if (type == 2 && above) predictor = above[i];
                const std::uint8_t r = std::uint8_t(row[i] - predictor);
                c[i] = char(r);
                score += r < 128 ? r : 256 - r;
            }
            if (best < 0 || score < best) best = score, bestType = type;
        }
        raw.push_back(char(bestType));
        raw += candidate[bestType];
    }
    return raw;
}

}  // namespace

std::string encodePng(const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
        throw Error("PNG encoder: image has no pixels or a wrong buffer size");
    const std::string raw = filteredRows(image);
    uLongf bound = compressBound(uLong(raw.size()));
    std::string packed(bound, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &bound, reinterpret_cast<const Bytef*>(raw.data()),
                  uLong(raw.size()), 9) != Z_OK)
        throw Error("PNG encoder: zlib compression failed");
    packed.resize(bound);

    std::string out("\x89PNG\r\n\x1a\n", 8);
    std::string header;
    put32(header, std::uint32_t(image.width));
    put32(header, std::uint32_t(image.height));
    header += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit, RGB, deflate, adaptive, no interlace
    chunk(out, "IHDR", header);
    chunk(out, "IDAT", packed);
    chunk(out, "IEND", std::string());
    return out;
}

void writePng(const std::string& path, const Image& image) { writeFileAtomically(path, encodePng(image)); }

}  // namespace parley::render
