// Reading PC2 and MDD point caches (layouts in PointCacheLayout.h; written by CacheSink.cpp): a
// fixed topology's vertex positions per frame, as Blender's Mesh Cache modifier, 3ds Max and
// Houdini read them.
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "FrameSpan.h"
#include "PointCacheLayout.h"
#include "SequenceSink.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"
#include "parley/base/SequenceIO.h"

namespace parley {
namespace {

using pointcache::kPc2HeaderSize;
using pointcache::kPc2Magic;

// Opens a cache and checks that header + payload is exactly the file's size.
std::ifstream openSized(const std::string& path, std::size_t& size) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open for reading");
    in.seekg(0, std::ios::end);
    size = static_cast<std::size_t>(in.tellg());
    in.seekg(0);
    return in;
}

void checkPayload(const std::string& path, std::size_t fileSize, std::size_t headerSize, std::size_t frames,
                  std::size_t points, const char* framesWord) {
    // Limits the product before multiplying: a corrupt header must not overflow the check.
    const std::size_t available = fileSize - headerSize;
    if (points != 0 && frames > available / (points * 12) + 1)
        throw Error(path, "truncated data (header says " + std::to_string(frames) + " " + framesWord + " of " +
                              std::to_string(points) + " points, the file has " + std::to_string(available) +
                              " bytes of data)");
    const std::size_t expected = frames * points * 12;
    if (available < expected)
        throw Error(path, "truncated data (expected " + std::to_string(expected) + " bytes after the header, got " +
                              std::to_string(available) + ")");
    if (available > expected)
        throw Error(path, "file has " + std::to_string(available - expected) + " unexpected bytes after the data");
}

void readPayload(std::ifstream& in, const std::string& path, VertexSequence& s, bool bigEndian) {
    s.data.resize(s.frames * s.vertices * 3);
    in.read(reinterpret_cast<char*>(s.data.data()), static_cast<std::streamsize>(s.data.size() * 4));
    if (static_cast<std::size_t>(in.gcount()) != s.data.size() * 4) throw Error(path, "read error in vertex data");
    const bool hostBig = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
    if (bigEndian == hostBig) return;
    auto* raw = reinterpret_cast<unsigned char*>(s.data.data());
    for (std::size_t i = 0; i < s.data.size(); ++i) s.data[i] = bytes::getF32(raw + 4 * i, bigEndian);
}

void checkExpected(const std::string& path, std::size_t vertices, std::size_t expected) {
    if (expected > 0 && vertices != expected)
        throw Error(path, "has " + std::to_string(vertices) + " points, the template has " + std::to_string(expected) +
                              " vertices");
}

}  // namespace

void checkSequenceShape(const std::string& path, const VertexSequence& s) {
    if (s.data.size() != s.frames * s.vertices * 3)
        throw Error(path, "sequence holds " + std::to_string(s.data.size()) + " floats, not " +
                              std::to_string(s.frames) + " frames x " + std::to_string(s.vertices) + " vertices x 3");
}

void writePc2(const std::string& path, const VertexSequence& s, float startFrame) {
    checkSequenceShape(path, s);
    auto sink = makeCacheSink(SequenceFormat::Pc2, path, s.frames, s.vertices, s.fps, startFrame);
    sink->append(s.data.data(), s.frames);
    sink->commit();
}

void writeMdd(const std::string& path, const VertexSequence& s) {
    checkSequenceShape(path, s);
    auto sink = makeCacheSink(SequenceFormat::Mdd, path, s.frames, s.vertices, s.fps, 0.f);
    sink->append(s.data.data(), s.frames);
    sink->commit();
}

VertexSequence readPc2(const std::string& path, double fps, std::size_t expectedVertices) {
    std::size_t size = 0;
    std::ifstream in = openSized(path, size);
    unsigned char h[kPc2HeaderSize];
    in.read(reinterpret_cast<char*>(h), kPc2HeaderSize);
    if (in.gcount() < 12 || std::memcmp(h, kPc2Magic, 12) != 0)
        throw Error(path, "not a PC2 point cache (bad magic, expected \"POINTCACHE2\")");
    if (static_cast<std::size_t>(in.gcount()) < kPc2HeaderSize) throw Error(path, "truncated PC2 header");
    const std::int32_t version = bytes::getI32(h + 12, false);
    const std::int32_t points = bytes::getI32(h + 16, false);
    const float sampleRate = bytes::getF32(h + 24, false);
    const std::int32_t samples = bytes::getI32(h + 28, false);
    if (version != 1) throw Error(path, "unsupported PC2 version " + std::to_string(version) + " (expected 1)");
    if (points < 0 || samples < 0) throw Error(path, "corrupt PC2 header (negative point or sample count)");
    // A cache of no points is no animation; read on, it would convert to a (T, 0) array.
    if (points == 0) throw Error(path, "PC2 header says 0 points (an empty point cache)");
    if (!(sampleRate > 0) || !std::isfinite(sampleRate))
        throw Error(path, "corrupt PC2 header (sample rate " + std::to_string(sampleRate) + ")");
    checkPayload(path, size, kPc2HeaderSize, std::size_t(samples), std::size_t(points), "samples");
    checkExpected(path, std::size_t(points), expectedVertices);
    VertexSequence s;
    s.frames = std::size_t(samples);
    s.vertices = std::size_t(points);
    s.fps = fps / sampleRate;  // one sample every `sampleRate` frames of the scene
    readPayload(in, path, s, false);
    requireFinite(path, s);
    return s;
}

VertexSequence readMdd(const std::string& path, double fallbackFps, std::size_t expectedVertices) {
    std::size_t size = 0;
    std::ifstream in = openSized(path, size);
    unsigned char h[8];
    in.read(reinterpret_cast<char*>(h), 8);
    if (in.gcount() < 8) throw Error(path, "truncated MDD header");
    const std::int32_t frames = bytes::getI32(h, true);
    const std::int32_t points = bytes::getI32(h + 4, true);
    // MDD has no magic: a negative count or a size that disagrees is how a wrong file shows.
    if (frames < 0 || points < 0) throw Error(path, "not an MDD cache (negative frame or point count)");
    if (points == 0) throw Error(path, "MDD header says 0 points (an empty point cache)");
    if (std::size_t(frames) > (size - 8) / 4) throw Error(path, "truncated MDD header (frame times missing)");
    const std::size_t headerSize = 8 + std::size_t(frames) * 4;
    checkPayload(path, size, headerSize, std::size_t(frames), std::size_t(points), "frames");
    checkExpected(path, std::size_t(points), expectedVertices);
    std::vector<unsigned char> timeBytes(std::size_t(frames) * 4);
    in.read(reinterpret_cast<char*>(timeBytes.data()), static_cast<std::streamsize>(timeBytes.size()));
    VertexSequence s;
    s.frames = std::size_t(frames);
    s.vertices = std::size_t(points);
    s.fps = fallbackFps;
    if (frames >= 2) {
        double previous = bytes::getF32(timeBytes.data(), true);
        const double first = previous;
        for (std::int32_t t = 0; t < frames; ++t) {
            const double now = bytes::getF32(timeBytes.data() + 4 * t, true);
            // An infinite first time makes every span infinite and the rate 0 (found by fuzzing).
            if (!std::isfinite(now)) throw Error(path, "frame time " + std::to_string(t) + " is not a finite number");
            if (t > 0 && !(now > previous))
                throw Error(path, "frame times are not increasing at frame " + std::to_string(t));
            previous = now;
        }
        // Times are float32: snap 29.99998 back to 30 but keep genuinely fractional rates.
        double rate = double(frames - 1) / (previous - first);
        if (!std::isfinite(rate) || !(rate > 0))
            throw Error(path, "frame times give no usable frame rate (" + std::to_string(rate) + " fps)");
        if (std::abs(rate - std::round(rate)) < 1e-4 * rate) rate = std::round(rate);
        s.fps = rate;
    }
    readPayload(in, path, s, true);
    requireFinite(path, s);
    return s;
}

}  // namespace parley
