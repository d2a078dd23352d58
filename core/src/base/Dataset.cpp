#include "parley/base/Dataset.h"

#include <algorithm>

#include "base/DatasetLoader.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"

namespace parley {

Dataset Dataset::open(const std::string& root) { return open(root, DatasetOptions{}); }

Dataset Dataset::open(const std::string& root, const DatasetOptions& options) {
    return DatasetLoader(root, options).load();
}

std::string Dataset::kindName() const {
    switch (kind_) {
        case DatasetKind::Vocaset: return "VOCASET";
        case DatasetKind::Biwi: return "BIWI";
        case DatasetKind::Synthetic: return "synthetic";
        case DatasetKind::Custom: return "custom";
    }
    return "custom";
}

const Mesh& Dataset::templateOf(const std::string& subject) const {
    const auto it = templates_.find(subject);
    if (it == templates_.end()) throw Error(root_, "no subject '" + subject + "' in this dataset");
    return it->second;
}

VertexSequence Dataset::loadVertices(const ClipRef& clip) const {
    const Mesh& mesh = templateOf(clip.subject);
    VertexSequence raw = readSequenceNpy(clip.verticesPath, sourceFps());
    if (raw.vertices != mesh.vertexCount())
        throw Error(clip.verticesPath, std::to_string(raw.vertices) + " vertices per frame, but the template of " +
                                           clip.subject + " has " + std::to_string(mesh.vertexCount()));
    if (raw.frames == 0) throw Error(clip.verticesPath, "the sequence has no frames");
    if (stride_ <= 1) {
        raw.fps = fps_;
        return raw;
    }
    // VOCASET: frames 0, 2, 4, ... of the 60 fps capture.
    const std::size_t frames = (raw.frames + stride_ - 1) / stride_;
    VertexSequence out(frames, raw.vertices, fps_);
    const std::size_t frameFloats = raw.vertices * 3;
    for (std::size_t t = 0; t < frames; ++t)
        std::copy(raw.frame(t * stride_), raw.frame(t * stride_) + frameFloats, out.frame(t));
    return out;
}

}  // namespace parley
