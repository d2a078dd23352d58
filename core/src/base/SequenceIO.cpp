// Choosing a vertex-sequence format by path and applying frame range / rate options.
#include "parley/base/SequenceIO.h"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "FramePattern.h"
#include "FrameSpan.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"

namespace fs = std::filesystem;

namespace parley {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

// Where an OBJ sequence written to `path` goes: a pattern as given; "dir/name.obj" becomes
// dir/name_0001.obj ...; any other path is a folder whose files are named after it.
FramePattern objPatternFor(const std::string& path) {
    if (auto p = parseFramePattern(path)) return *p;
    FramePattern p;
    fs::path target(path);
    if (hasObjExtension(path)) {
        p.folder = target.parent_path();
        p.prefix = target.stem().string() + "_";
        return p;
    }
    if (target.filename().empty()) target = target.parent_path();  // "frames/"
    p.folder = target;
    const std::string base = fs::absolute(target).lexically_normal().filename().string();
    p.prefix = (base.empty() || base == "." ? std::string("frame") : base) + "_";
    return p;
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

    switch (sequenceFormatFor(path)) {
    case SequenceFormat::Npy:
        progress.checkCancelled();
        writeNpy(path, span.data, {span.frames, span.vertices * 3});
        progress.report(1.0);
        return;
    case SequenceFormat::Pc2:
        writePc2Span(path, span, float(options.startFrameNumber), progress);
        return;
    case SequenceFormat::Mdd:
        writeMddSpan(path, span, progress);
        return;
    case SequenceFormat::ObjSequence: {
        if (!topology) throw Error(path, "an OBJ sequence needs a template mesh for its faces");
        if (topology->faceCount() == 0) throw Error(path, "the template has no faces: OBJ frames would be faceless");
        if (span.frames == 0) throw Error(path, "no frames to write");
        const double first = 1.0 + options.startFrameNumber;
        if (first < 0 || first != std::floor(first)) throw Error(path, "OBJ frame numbers must be whole and not negative");
        writeObjSpan(objPatternFor(path), span, *topology, long(first), progress);
        return;
    }
    }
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
