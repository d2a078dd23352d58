// Choosing a vertex-sequence format by path and applying frame range / rate options.
#include "parley/base/SequenceIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "FrameSpan.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceResampling.h"
#include "parley/base/SequenceStream.h"

namespace fs = std::filesystem;

namespace parley {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

SequenceFormat sequenceFormatFor(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".npy") return SequenceFormat::Npy;
    if (ext == ".pc2") return SequenceFormat::Pc2;
    if (ext == ".mdd") return SequenceFormat::Mdd;
    return SequenceFormat::ObjSequence;
}

void writeSequence(const std::string& path, const VertexSequence& sequence, const Mesh* topology,
                   const SequenceWriteOptions& options, const Progress& progress) {
    checkSequenceShape(path, sequence);
    const std::size_t last = options.lastFrame == 0 ? sequence.frames : options.lastFrame;
    if (options.firstFrame > last || last > sequence.frames)
        throw Error(path, "frame range " + std::to_string(options.firstFrame) + ":" + std::to_string(last) +
                              " is outside the sequence's " + std::to_string(sequence.frames) + " frames");
    FrameSpan span = FrameSpan::of(sequence);
    span.data = sequence.frame(options.firstFrame);
    span.frames = last - options.firstFrame;
    if (options.fps > 0) span.fps = options.fps;
    if (!std::isfinite(options.startFrameNumber)) throw Error(path, "start frame must be a finite number");

    // Through the stream writer, in chunks: the cancel granularity and the write buffer's size.
    SequenceStream stream(path, span.frames, span.vertices, span.fps, topology, options.startFrameNumber);
    const std::size_t chunk = sequenceFormatFor(path) == SequenceFormat::ObjSequence ? 1 : 64;
    for (std::size_t t = 0; t < span.frames; t += chunk) {
        progress.checkCancelled();
        const std::size_t n = std::min(chunk, span.frames - t);
        stream.append(span.frame(t), n);
        progress.report(double(t + n) / double(span.frames), "frame " + std::to_string(t + n));
    }
    progress.checkCancelled();
    stream.commit();
    progress.report(1.0);
}

void writeFrames(const std::string& path, const VertexSequence& animation, std::size_t first, std::size_t last,
                 double fps, const Mesh* topology, const FrameMap& mapFrame, std::size_t mappedVertices,
                 const Progress& progress) {
    checkSequenceShape(path, animation);
    if (first >= last || last > animation.frames)
        throw Error(path, "frame range " + std::to_string(first) + ":" + std::to_string(last) +
                              " is outside the animation's " + std::to_string(animation.frames) + " frames");
    const double outFps = fps > 0 ? fps : animation.fps;
    const std::size_t frames = resampledFrameCount(last - first, animation.fps, outFps);
    const std::size_t width = animation.vertices * 3;
    const std::size_t outVertices = mapFrame ? mappedVertices : animation.vertices;
    SequenceStream stream(path, frames, outVertices, outFps, topology);
    const std::size_t chunk = sequenceFormatFor(path) == SequenceFormat::ObjSequence ? 1 : 64;
    std::vector<float> rows(chunk * width), mapped(mapFrame ? chunk * outVertices * 3 : 0);
    for (std::size_t t = 0; t < frames; t += chunk) {
        progress.checkCancelled();
        const std::size_t n = std::min(chunk, frames - t);
        resampleRowsInTime(animation.frame(first), last - first, width, animation.fps, outFps, t, n, rows.data());
        if (mapFrame) {
            for (std::size_t k = 0; k < n; ++k) mapFrame(rows.data() + k * width, mapped.data() + k * outVertices * 3);
            stream.append(mapped.data(), n);
        } else {
            stream.append(rows.data(), n);
        }
        progress.report(double(t + n) / double(frames), "frame " + std::to_string(t + n));
    }
    progress.checkCancelled();
    stream.commit();
    progress.report(1.0);
}

VertexSequence readSequence(const std::string& path, double fps, std::size_t expectedVertices) {
    switch (sequenceFormatFor(path)) {
        case SequenceFormat::Npy: return readSequenceNpy(path, fps, expectedVertices);
        case SequenceFormat::Pc2: return readPc2(path, fps, expectedVertices);
        case SequenceFormat::Mdd: return readMdd(path, fps, expectedVertices);
        case SequenceFormat::ObjSequence: break;
    }
    return readObjSequence(path, fps, expectedVertices);
}

}  // namespace parley
