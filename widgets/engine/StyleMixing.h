#pragma once
// From the document's style mix to the model's weighted styles: clips with weight 0 drop out,
// and an empty or all-zero mix means "no reference" (the checkpoint's neutral style).
#include <QVector>
#include <functional>
#include <vector>

#include "document/ProjectState.h"
#include "parley/base/VertexSequence.h"
#include "parley/model/Animator.h"

namespace parley::widgets {

using StyleLookup = std::function<parley::model::StyleStats(const StyleEntry&)>;

std::vector<parley::model::WeightedStyle> weightedStyles(const QVector<StyleEntry>& mix, const StyleLookup& lookup);

// Reads a style clip's vertices (any SequenceIO format), applying its frame stride.
parley::VertexSequence loadStyleClip(const StyleEntry& entry, std::size_t expectedVertices = 0);

}  // namespace parley::widgets
