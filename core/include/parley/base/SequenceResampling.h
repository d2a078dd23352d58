#pragma once
// Changing an animation's frame rate by resampling it in time, so the motion keeps its duration:
// 93 frames at 30 fps become 186 frames at 60 fps (relabelling them would halve the duration).
#include <cstddef>

#include <vector>

#include "parley/base/BlendShapes.h"
#include "parley/base/VertexSequence.h"

namespace parley {

// Frames a sequence of `frames` at `fromFps` has at `toFps` over the same duration (at least 1).
std::size_t resampledFrameCount(std::size_t frames, double fromFps, double toFps);

// Frame i of the result is the source at time i / toFps, linearly interpolated between the two
// nearest source frames (held at the last frame). Throws Error for a rate that is not positive.
VertexSequence resampleInTime(const VertexSequence& sequence, double toFps);
// The same for blend-shape weights: interpolating the weights linearly is interpolating the
// frames they make linearly, so both exports of one animation stay in step.
BlendShapeWeights resampleInTime(const BlendShapeWeights& weights, double toFps);

// Rows [outFirst, outFirst + count) of resampling `frames` rows of `width` floats from fromFps
// to toFps as resampleInTime() does, into `out`: a chunk of a resampled export, without the rest.
void resampleRowsInTime(const float* rows, std::size_t frames, std::size_t width, double fromFps, double toFps,
                        std::size_t outFirst, std::size_t count, float* out);

// Frames [first, last) of the weights. Throws Error for a range outside them.
BlendShapeWeights framesOf(const BlendShapeWeights& weights, std::size_t first, std::size_t last);

}  // namespace parley
