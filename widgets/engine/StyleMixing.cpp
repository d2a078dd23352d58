#include "engine/StyleMixing.h"

#include "parley/base/SequenceIO.h"

namespace parley::widgets {

std::vector<parley::model::WeightedStyle> weightedStyles(const QVector<StyleEntry>& mix, const StyleLookup& lookup) {
    std::vector<parley::model::WeightedStyle> out;
    for (const StyleEntry& e : mix) {
        if (!(e.weight > 0)) continue;
        out.push_back({lookup(e), float(e.weight)});
    }
    return out;
}

parley::VertexSequence loadStyleClip(const StyleEntry& entry, std::size_t expectedVertices) {
    parley::VertexSequence full = parley::readSequence(entry.path.toStdString(), entry.fps, expectedVertices);
    if (entry.stride <= 1) return full;
    const std::size_t stride = std::size_t(entry.stride);
    parley::VertexSequence out((full.frames + stride - 1) / stride, full.vertices, full.fps / double(stride));
    for (std::size_t t = 0; t < out.frames; ++t)
        std::copy(full.frame(t * stride), full.frame(t * stride) + full.vertices * 3, out.frame(t));
    return out;
}

}  // namespace parley::widgets
