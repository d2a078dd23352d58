#pragma once
// Changing an animation's frame rate by resampling it in time, so the motion keeps its duration:
// 93 frames at 30 fps become 186 frames at 60 fps (relabelling them would halve the duration).
#include <cstddef>

#include "parley/base/VertexSequence.h"

namespace parley {

// Frames a sequence of `frames` at `fromFps` has at `toFps` over the same duration (at least 1).
std::size_t resampledFrameCount(std::size_t frames, double fromFps, double toFps);

// Frame i of the result is the source at time i / toFps, linearly interpolated between the two
// nearest source frames (held at the last frame). Throws Error for a rate that is not positive.
VertexSequence resampleInTime(const VertexSequence& sequence, double toFps);

}  // namespace parley
