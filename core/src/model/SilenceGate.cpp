#include "parley/model/SilenceGate.h"
#include "model/SpeechPresence.h"

#include <algorithm>
#include <cmath>

#include "parley/base/Error.h"
#include "parley/base/RankPercentile.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::model {
namespace {

double smoothstep(double a, double b, double x) {
    const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

}  // namespace

LevelWindow levelWindow(long frame, double fps) {
    const double rate = kModelSampleRate;
    return {long(std::lround(double(frame) / fps * rate)), long(std::lround(rate / fps))};
}

std::vector<double> frameLevels(const float* mono, std::size_t size, double fps, std::size_t first, std::size_t count,
                                long sampleOffset) {
    std::vector<double> level(count, -120.0);
    for (std::size_t k = 0; k < count; ++k) {
        const LevelWindow w = levelWindow(long(first + k), fps);
        // The window in clip samples, clipped to the clip [0, sampleOffset + size).
        const long a = std::max(0L, w.begin()), b = std::min(sampleOffset + long(size), w.end());
        double sum = 0;
        for (long i = a; i < b; ++i) sum += double(mono[i - sampleOffset]) * mono[i - sampleOffset];
        if (b > a && sum > 0) level[k] = 10 * std::log10(sum / double(b - a));
    }
    return level;
}

double speechThreshold(std::vector<double> levels, const SilenceGateOptions& o) {
    if (levels.empty()) return o.floorDb;
    return std::max(o.floorDb, rankPercentile(std::move(levels), 0.95) - o.relativeDb);
}

std::vector<float> presenceFromLevels(const std::vector<double>& level, double threshold, double fps,
                                      const SilenceGateOptions& o) {
    const std::size_t frames = level.size();
    std::vector<double> raw(frames);
    for (std::size_t f = 0; f < frames; ++f) raw[f] = smoothstep(threshold - 3, threshold + 3, level[f]);
    // Hold: a frame counts as speech if speech is within holdSeconds of it.
    const long hold = presenceHoldFrames(fps, o);
    std::vector<double> held(frames);
    for (long f = 0; f < long(frames); ++f) {
        double m = 0;
        for (long g = std::max(0L, f - hold); g <= std::min(long(frames) - 1, f + hold); ++g)
            m = std::max(m, raw[std::size_t(g)]);
        held[std::size_t(f)] = m;
    }
    // Ramp: a centred moving average, so the mouth eases shut rather than snapping.
    const long ramp = presenceRampFrames(fps, o);
    std::vector<float> presence(frames);
    for (long f = 0; f < long(frames); ++f) {
        double sum = 0;
        long count = 0;
        for (long g = f - ramp; g <= f + ramp; ++g, ++count)
            sum += held[std::size_t(std::clamp(g, 0L, long(frames) - 1))];
        presence[std::size_t(f)] = float(sum / double(count));
    }
    return presence;
}

long presenceHoldFrames(double fps, const SilenceGateOptions& o) { return long(std::lround(o.holdSeconds * fps)); }
long presenceRampFrames(double fps, const SilenceGateOptions& o) {
    return std::max(0L, long(std::lround(0.5 * o.rampSeconds * fps)));
}

std::vector<float> speechPresence(const AudioClip& audio, double fps, std::size_t frames, const SilenceGateOptions& o) {
    if (frames == 0) return {};
    if (!(fps > 0)) throw Error(audio.path, "the frame rate must be positive");
    return presenceOfClip(frameLevels(audio.mono16k.data(), audio.mono16k.size(), fps, 0, frames, 0), fps, o);
}

std::vector<float> presenceOfClip(const std::vector<double>& levels, double fps, const SilenceGateOptions& o) {
    return presenceFromLevels(levels, speechThreshold(levels, o), fps, o);
}

std::vector<float> mouthRegionWeights(const Mesh& templ) {
    if (!synth::hasHeadTopology(templ)) return {};
    static const synth::HeadModel head = synth::buildHead();
    std::vector<float> weight(head.rest.size());
    for (std::size_t v = 0; v < head.rest.size(); ++v) {
        const synth::Vec3& p = head.rest[v];
        const auto& info = head.info[v];
        // Around the mouth (lips, cavity, perioral skin), and the jaw below the lip line in front.
        const double mouth = 1.0 - smoothstep(2.5, 5.0, synth::length(p - head.mouthCenter));
        const double jaw =
            (1.0 - info.upperness) * smoothstep(0.5, 3.0, p.z) * smoothstep(head.chin.y - 2.0, head.chin.y, p.y);
        weight[v] = float(std::max(mouth, jaw));
        if (info.part == synth::VertexPart::MouthCavity) weight[v] = 1.f;
    }
    return weight;
}

void restInSilence(float* frames, std::size_t first, std::size_t count, const Mesh& templ,
                   const std::vector<float>& presence, const std::vector<float>& mouth) {
    if (mouth.empty()) return;
    const std::size_t vertices = templ.vertexCount();
    if (mouth.size() != vertices || first + count > presence.size())
        throw Error("silence gate: the animation, template, weights and presence do not match");
    for (std::size_t i = 0; i < count; ++i) {
        const float p = presence[first + i];
        if (p >= 1.f) continue;
        float* frame = frames + i * vertices * 3;
        for (std::size_t v = 0; v < vertices; ++v) {
            const float keep = 1.f - mouth[v] * (1.f - p);
            for (int k = 0; k < 3; ++k) {
                const float rest = templ.positions[3 * v + k];
                frame[3 * v + k] = rest + keep * (frame[3 * v + k] - rest);
            }
        }
    }
}

void restInSilence(VertexSequence& seq, const Mesh& templ, const std::vector<float>& presence,
                   const std::vector<float>& mouth) {
    if (mouth.empty()) return;
    if (mouth.size() != seq.vertices || templ.vertexCount() != seq.vertices || presence.size() != seq.frames)
        throw Error("silence gate: the animation, template, weights and presence do not match");
    restInSilence(seq.data.data(), 0, seq.frames, templ, presence, mouth);
}

void restInSilence(VertexSequence& seq, const Mesh& templ, const AudioClip& audio, const SilenceGateOptions& options) {
    const auto mouth = mouthRegionWeights(templ);
    if (!mouth.empty()) restInSilence(seq, templ, speechPresence(audio, seq.fps, seq.frames, options), mouth);
}

}  // namespace parley::model
