#pragma once
// Least-squares weights of blend shapes for an arbitrary vertex sequence: per frame,
// argmin_z |frame - rest - targets^T z|^2, so ground-truth or edited clips (not only the model's
// own output) can be exported as blend shapes. What the targets cannot express is reported.
#include <vector>

#include "parley/base/BlendShapes.h"
#include "parley/base/Progress.h"

namespace parley {

struct BlendShapeProjection {
    BlendShapeWeights weights;
    double residualRms = 0;  // per-vertex distance, RMS over all frames and vertices (data units)
    double residualMax = 0;  // the largest per-vertex distance
    double motionRms = 0;    // RMS of the input's own displacement from rest, for scale
};

// Throws parley::Error when the sequence's vertex count differs from the shapes'.
BlendShapeProjection projectOntoBlendShapes(const VertexSequence& sequence, const std::vector<float>& rest,
                                            const BlendShapes& shapes, const Progress& progress = {});

}  // namespace parley
