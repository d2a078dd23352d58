#include "parley/base/SequenceResampling.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"

namespace parley {

std::size_t resampledFrameCount(std::size_t frames, double fromFps, double toFps) {
    if (frames == 0) return 0;
    if (!(fromFps > 0) || !(toFps > 0)) return frames;
    return std::max<std::size_t>(1, std::size_t(std::llround(double(frames) * toFps / fromFps)));
}

VertexSequence resampleInTime(const VertexSequence& s, double toFps) {
    if (!(toFps > 0) || !std::isfinite(toFps) || !(s.fps > 0))
        throw Error("resample", "frame rates must be positive (from " + std::to_string(s.fps) + " to " + std::to_string(toFps) + ")");
    const std::size_t frames = resampledFrameCount(s.frames, s.fps, toFps);
    VertexSequence out(frames, s.vertices, toFps);
    const std::size_t width = s.vertices * 3;
    for (std::size_t i = 0; i < frames; ++i) {
        const double at = std::min(double(i) * s.fps / toFps, double(s.frames - 1));
        const std::size_t a = std::size_t(std::floor(at));
        const std::size_t b = std::min(a + 1, s.frames - 1);
        const float w = float(at - double(a));
        const float* fa = s.frame(a);
        const float* fb = s.frame(b);
        float* o = out.frame(i);
        for (std::size_t k = 0; k < width; ++k) o[k] = fa[k] + w * (fb[k] - fa[k]);
    }
    return out;
}

}  // namespace parley
