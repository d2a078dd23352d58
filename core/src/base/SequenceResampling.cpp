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

namespace {

void checkRates(double fromFps, double toFps) {
    if (!(toFps > 0) || !std::isfinite(toFps) || !(fromFps > 0))
        throw Error("resample", "frame rates must be positive (from " + std::to_string(fromFps) + " to " +
                                    std::to_string(toFps) + ")");
}

}  // namespace

void resampleRowsInTime(const float* rows, std::size_t frames, std::size_t width, double fromFps, double toFps,
                        std::size_t outFirst, std::size_t count, float* out) {
    checkRates(fromFps, toFps);
    for (std::size_t i = outFirst; i < outFirst + count; ++i) {
        const double at = std::min(double(i) * fromFps / toFps, double(frames - 1));
        const std::size_t a = std::size_t(std::floor(at));
        const std::size_t b = std::min(a + 1, frames - 1);
        const float w = float(at - double(a));
        const float* fa = rows + a * width;
        const float* fb = rows + b * width;
        float* o = out + (i - outFirst) * width;
        for (std::size_t k = 0; k < width; ++k) o[k] = fa[k] + w * (fb[k] - fa[k]);
    }
}

VertexSequence resampleInTime(const VertexSequence& s, double toFps) {
    checkRates(s.fps, toFps);
    VertexSequence out(resampledFrameCount(s.frames, s.fps, toFps), s.vertices, toFps);
    resampleRowsInTime(s.data.data(), s.frames, s.vertices * 3, s.fps, toFps, 0, out.frames, out.data.data());
    return out;
}

BlendShapeWeights resampleInTime(const BlendShapeWeights& w, double toFps) {
    checkRates(w.fps, toFps);
    BlendShapeWeights out;
    out.names = w.names;
    out.fps = toFps;
    out.frames = resampledFrameCount(w.frames, w.fps, toFps);
    out.values.resize(out.frames * w.count());
    resampleRowsInTime(w.values.data(), w.frames, w.count(), w.fps, toFps, 0, out.frames, out.values.data());
    return out;
}

BlendShapeWeights framesOf(const BlendShapeWeights& w, std::size_t first, std::size_t last) {
    if (first >= last || last > w.frames)
        throw Error("weights", "frames " + std::to_string(first) + " to " + std::to_string(last) +
                                   " are not inside the " + std::to_string(w.frames) + " frames");
    BlendShapeWeights out;
    out.names = w.names;
    out.fps = w.fps;
    out.frames = last - first;
    out.values.assign(w.values.begin() + std::ptrdiff_t(first * w.count()),
                      w.values.begin() + std::ptrdiff_t(last * w.count()));
    return out;
}

}  // namespace parley
