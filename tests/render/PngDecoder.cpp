#include "PngDecoder.h"

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "parley/base/Error.h"

namespace parley::test {

namespace {

std::uint32_t get32(const std::string& s, std::size_t at) {
    return std::uint32_t(std::uint8_t(s[at])) << 24 | std::uint32_t(std::uint8_t(s[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(s[at + 2])) << 8 | std::uint32_t(std::uint8_t(s[at + 3]));
}

int paeth(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// Undoes the per-row filters in place; `bpp` bytes per pixel, rows of `stride` bytes.
void unfilter(std::string& raw, int height, std::size_t stride, std::size_t bpp) {
    std::uint8_t* prev = nullptr;
    for (int y = 0; y < height; ++y) {
        auto* row = reinterpret_cast<std::uint8_t*>(raw.data()) + std::size_t(y) * (stride + 1);
        const int type = row[0];
        std::uint8_t* px = row + 1;
        for (std::size_t i = 0; i < stride; ++i) {
            const int a = i >= bpp ? px[i - bpp] : 0, b = prev ? prev[i] : 0, c = prev && i >= bpp ? prev[i - bpp] : 0;
            switch (type) {
                case 0: break;
                case 1: px[i] = std::uint8_t(px[i] + a); break;
                case 2: px[i] = std::uint8_t(px[i] + b); break;
                case 3: px[i] = std::uint8_t(px[i] + (a + b) / 2); break;
                case 4: px[i] = std::uint8_t(px[i] + paeth(a, b, c)); break;
                default: throw Error("PNG decoder: unknown filter type " + std::to_string(type));
            }
        }
        prev = px;
    }
}

}  // namespace

render::Image decodePng(const std::string& bytes) {
    if (bytes.size() < 8 || bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0)
        throw Error("PNG decoder: not a PNG file");
    int width = 0, height = 0, colorType = -1;
    std::string packed;
    for (std::size_t at = 8; at + 12 <= bytes.size();) {
        const std::uint32_t length = get32(bytes, at);
        if (length > bytes.size() - at - 12) throw Error("PNG decoder: truncated chunk");
        const std::string type = bytes.substr(at + 4, 4);
        const std::size_t data = at + 8;
        if (type == "IHDR") {
            if (length != 13) throw Error("PNG decoder: bad IHDR");
            width = int(get32(bytes, data));
            height = int(get32(bytes, data + 4));
            const int depth = std::uint8_t(bytes[data + 8]), interlace = std::uint8_t(bytes[data + 12]);
            colorType = std::uint8_t(bytes[data + 9]);
            if (depth != 8 || (colorType != 2 && colorType != 6) || interlace != 0)
                throw Error("PNG decoder: only 8-bit RGB/RGBA without interlacing (depth " + std::to_string(depth) +
                            ", colour type " + std::to_string(colorType) + ")");
        } else if (type == "IDAT") {
            packed.append(bytes, data, length);
        } else if (type == "IEND") {
            break;
        }
        at = data + length + 4;  // past the CRC
    }
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384 || packed.empty())
        throw Error("PNG decoder: no IHDR or no image data");
    const std::size_t bpp = colorType == 6 ? 4 : 3, stride = std::size_t(width) * bpp;
    std::string raw((stride + 1) * std::size_t(height), '\0');
    uLongf rawSize = uLongf(raw.size());
    if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &rawSize, reinterpret_cast<const Bytef*>(packed.data()),
                   uLong(packed.size())) != Z_OK ||
        rawSize != raw.size())
        throw Error("PNG decoder: corrupt or short image data");
    unfilter(raw, height, stride, bpp);

    render::Image image(width, height);
    for (int y = 0; y < height; ++y) {
        const char* row = raw.data() + std::size_t(y) * (stride + 1) + 1;
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) image.pixel(x, y)[c] = std::uint8_t(row[std::size_t(x) * bpp + std::size_t(c)]);
    }
    return image;
}

render::Image readPng(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    std::ostringstream content;
    content << in.rdbuf();
    try {
        return decodePng(content.str());
    } catch (const Error& e) {
        throw Error(path, e.what());
    }
}

}  // namespace parley::test
