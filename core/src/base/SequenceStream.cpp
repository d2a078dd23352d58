#include "parley/base/SequenceStream.h"

#include <cmath>
#include <filesystem>

#include "FramePattern.h"
#include "SequenceSink.h"
#include "parley/base/Error.h"
#include "parley/base/SequenceIO.h"

namespace fs = std::filesystem;

namespace parley {
namespace {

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

SequenceStream::SequenceStream(const std::string& path, std::size_t frames, std::size_t vertices, double fps,
                               const Mesh* topology, double startFrameNumber)
    : path_(path), frames_(frames), vertices_(vertices) {
    if (path.empty()) throw Error("the output path is empty");
    if (!std::isfinite(startFrameNumber)) throw Error(path, "start frame must be a finite number");
    const SequenceFormat format = sequenceFormatFor(path);
    if (format != SequenceFormat::ObjSequence) {
        sink_ = makeCacheSink(format, path, frames, vertices, fps, float(startFrameNumber));
        return;
    }
    if (!topology) throw Error(path, "an OBJ sequence needs a template mesh for its faces");
    if (topology->faceCount() == 0) throw Error(path, "the template has no faces: OBJ frames would be faceless");
    if (frames == 0) throw Error(path, "no frames to write");
    const double first = 1.0 + startFrameNumber;
    if (first < 0 || first != std::floor(first)) throw Error(path, "OBJ frame numbers must be whole and not negative");
    sink_ = makeObjSink(objPatternFor(path), frames, vertices, *topology, long(first));
}

SequenceStream::~SequenceStream() = default;

void SequenceStream::append(const float* frames, std::size_t count) {
    if (committed_) throw Error(path_, "frames appended after the sequence was committed");
    if (count > frames_ - appended_)
        throw Error(path_, "more frames than the " + std::to_string(frames_) + " announced");
    sink_->append(frames, count);
    appended_ += count;
}

void SequenceStream::commit() {
    if (committed_) throw Error(path_, "committed twice");
    if (appended_ != frames_)
        throw Error(path_, "only " + std::to_string(appended_) + " of the " + std::to_string(frames_) +
                               " frames were written");
    sink_->commit();
    committed_ = true;
}

}  // namespace parley
