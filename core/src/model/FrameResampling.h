#pragma once
// Encoder frames (50 Hz) to mesh frames by linear interpolation at the two rates' fixed ratio.
// Mesh frame j reads encoder position (j + 0.5) * ratio - 0.5 (pixel-centre convention, clamped
// to the first and last encoder frame). The ratio is the rates' (50 / fps), not the clip's frame
// counts', so a frame's features never depend on how long the clip is: what lets a live stream,
// which cannot know its length, reproduce the offline result.
#include <cstdint>

#include <torch/torch.h>

namespace parley::model {

struct FrameTap {
    int64_t first = 0, second = 0;  // encoder frames, second = first + 1 except at the end
    float weight = 0.f;             // of `second`
};

// Where mesh frame j reads from, for a clip of `inputFrames` encoder frames.
FrameTap frameTap(int64_t j, double ratio, int64_t inputFrames);

// Mesh frames [first, first + count) from `z` (B, C, n), which holds encoder frames
// [inputOffset, inputOffset + n) of a clip of `inputFrames` of them; every tap must lie inside.
torch::Tensor resampleFrames(const torch::Tensor& z, int64_t first, int64_t count, double ratio, int64_t inputOffset,
                             int64_t inputFrames);

}  // namespace parley::model
