// The live stream runs the offline network piece by piece. Every stage keeps the frames that no
// later audio can change ("final": all the input they read has been heard, none of it is end-of-
// clip padding) and recomputes only the tail that still reads padding: log-mel frames whose
// window reaches past the audio, encoder frames within its receptive field of those, mesh frames
// within the decoder's. A step for frame j therefore costs a few dozen frames of convolution,
// whatever the chunk size, and gives exactly what the offline pass gives for the clip cut at the
// step's sample count.
#include "parley/model/LiveAnimator.h"

#include <algorithm>
#include <cmath>

#include "model/AnimatorImpl.h"
#include "model/FrameResampling.h"
#include "model/MelAudioEncoder.h"
#include "model/RunningSpeechLevel.h"
#include "model/RunningTimeStats.h"
#include "model/SpeechPresence.h"
#include "model/VertexMap.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"

namespace parley::model {

namespace {

constexpr long kRate = kModelSampleRate;
constexpr long kHop = MelSpectrogram::kHop, kHalfWindow = MelSpectrogram::kWindow / 2;

torch::Tensor rowTensor(const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {1, int64_t(v.size())}, torch::kFloat32).clone();
}

// Columns [from, end) of a (C, n) cache whose first column is frame `base`.
torch::Tensor columnsFrom(const torch::Tensor& cache, long base, long from) {
    return cache.narrow(1, from - base, cache.size(1) - (from - base));
}

torch::Tensor appendColumns(const torch::Tensor& cache, const torch::Tensor& more) {
    if (more.size(1) == 0) return cache;
    return cache.defined() && cache.size(1) > 0 ? torch::cat({cache, more}, 1) : more.clone();
}

// Drops the columns before `keep` of a cache starting at `base` (both updated).
void trimColumns(torch::Tensor& cache, long& base, long keep) {
    if (!cache.defined() || keep <= base) return;
    const long drop = std::min<long>(keep - base, long(cache.size(1)));
    cache = cache.narrow(1, drop, cache.size(1) - drop).clone();
    base += drop;
}

}  // namespace

struct LiveAnimator::Impl {
    const Animator::Impl& a;
    FaceModelImpl& model;
    MelAudioEncoderImpl* enc = nullptr;
    Mesh templ;
    LiveOptions options;
    SilenceGateOptions gate;
    double fps = 30, ratio = 50.0 / 30;
    long E = 0, D = 0, hold = 0, ramp = 0;
    torch::Tensor templN, templEmbedding, sigma, mu, gain;
    std::unique_ptr<VertexMap> toVertices;
    std::vector<float> mouth;

    // Audio: samples [sampleBase, sampleBase + samples.size()) of the stream.
    std::vector<float> samples;
    long sampleBase = 0, total = 0;
    bool finished = false;
    // Final log-mel frames [melBase, melDone), (bins, n).
    torch::Tensor mel;
    long melBase = 0, melDone = 0;
    // Final projected encoder frames [z50Base, encDone), (C, n).
    torch::Tensor z50;
    long z50Base = 0, encDone = 0;
    // Mesh-rate features counted into the running statistics: [0, zCounted).
    long zCounted = 0;
    std::unique_ptr<RunningTimeStats> running;
    TimeStats fixedStats;
    // Final frame levels [levelBase, levelDone) for the gate, and its speech level.
    std::vector<double> levels;
    long levelBase = 0, levelDone = 0;
    RunningSpeechLevel speech{-25.0, 30.0};
    bool fixedThreshold = false;
    double threshold = 0;

    long emitted = 0;

    Impl(const Animator::Impl& animator, const Mesh& t, const LiveOptions& o)
        : a(animator), model(*animator.model.ptr()), templ(t), options(o) {}

    long framesFor(long sampleCount) const { return long(std::lround(double(sampleCount) / kRate * fps)); }
    long melFramesFor(long sampleCount) const { return 1 + sampleCount / kHop; }
    // Samples frame j needs heard before it is made (time rule).
    long samplesNeeded(long j) const {
        return long(std::ceil(double(j) * kRate / fps + options.lookaheadSeconds * kRate - 1e-9));
    }

    // Clip sample i of a clip `S` samples long, with reflect padding at both ends (as torch pads).
    float sample(long i, long S) const {
        if (i < 0) i = -i;
        if (i >= S) i = 2 * (S - 1) - i;
        return samples[std::size_t(i - sampleBase)];
    }

    // Log-mel frames [f0, f1) of a clip S samples long: (bins, f1 - f0).
    torch::Tensor melFrames(long f0, long f1, long S) const {
        const long first = f0 * kHop - kHalfWindow, span = (f1 - 1 - f0) * kHop + 2 * kHalfWindow;
        std::vector<float> buffer(static_cast<std::size_t>(span));
        for (long k = 0; k < span; ++k) buffer[std::size_t(k)] = sample(first + k, S);
        auto x = torch::from_blob(buffer.data(), {1, span}, torch::kFloat32);
        return enc->spectrogram().ofWindows(x.unfold(1, MelSpectrogram::kWindow, kHop))[0].to(a.device);
    }

    // Brings every stage up to the clip cut at S samples (its end if `finishing`) and emits up to
    // frame `target` (exclusive), or every final frame if target < 0.
    void step(long S, bool finishing, long target, const FrameSink& sink);
    // Frames [emitted, n): decoder, vertices, silence gate.
    void emit(long S, const torch::Tensor& all50, long F, long framesNow, long n, const FrameSink& sink);
    void trim();  // drops what no later step reads
};

void LiveAnimator::Impl::step(long S, bool finishing, long target, const FrameSink& sink) {
    const long framesNow = framesFor(S);
    if (framesNow < 1 || S <= kHalfWindow) return;  // nothing to frame yet (or ever: too short a clip)
    const long F = melFramesFor(S);
    const auto bins = int64_t(enc->spectrogram().bins());

    // 1. Log-mel frames: final once their whole window has been heard.
    const long melFinal = finishing ? F : std::min(F, (S - kHalfWindow) / kHop + 1);
    if (melFinal > melDone) {
        mel = appendColumns(mel, melFrames(melDone, melFinal, S));
        melDone = melFinal;
    }
    const torch::Tensor melTail = melFinal < F ? melFrames(melFinal, F, S) : torch::empty({bins, 0}, mel.options());

    // 2. Encoder + projection over the frames from E before the first non-final one.
    const long encFinal = finishing ? F : std::max(encDone, melDone - E);
    const long w0 = std::max(0L, encDone - E);
    const auto input = torch::cat({columnsFrom(mel, melBase, w0), melTail}, 1);
    const auto y = model.projectEncoderFrames(enc->forward(input.unsqueeze(0)))[0];  // (C, F - w0)
    z50 = appendColumns(z50, y.narrow(1, encDone - w0, encFinal - encDone));
    encDone = encFinal;
    const auto all50 = torch::cat({z50, y.narrow(1, encFinal - w0, F - encFinal)}, 1).unsqueeze(0);  // [z50Base, F)

    // 3. Mesh-rate features; the final ones join the running statistics.
    long zFinal = zCounted;
    if (finishing) zFinal = framesNow;
    else
        while (zFinal < framesNow && frameTap(zFinal, ratio, F).first + 1 < encFinal) ++zFinal;
    if (zFinal > zCounted) {
        running->add(resampleFrames(all50, zCounted, zFinal - zCounted, ratio, z50Base, F));
        zCounted = zFinal;
    }

    // 4. Frame levels for the silence gate: final once their window has been heard.
    if (!mouth.empty()) {
        long done = levelDone;
        while (done < framesNow && (finishing || levelWindow(done, fps).end() <= S)) ++done;
        if (done > levelDone) {
            const auto more = frameLevels(samples.data(), std::size_t(S - sampleBase), fps, std::size_t(levelDone),
                                          std::size_t(done - levelDone), sampleBase);
            for (double level : more) speech.add(level);
            levels.insert(levels.end(), more.begin(), more.end());
            levelDone = done;
        }
    }

    long n = target;
    if (finishing) n = framesNow;
    else if (target < 0) {
        n = zFinal - D;
        if (!mouth.empty()) n = std::min(n, levelDone - hold - ramp);
    }
    n = std::min(n, framesNow);
    if (n > emitted) emit(S, all50, F, framesNow, n, sink);
    trim();
}

void LiveAnimator::Impl::emit(long S, const torch::Tensor& all50, long F, long framesNow, long n,
                              const FrameSink& sink) {
    // The decoder over its receptive field before the first new frame, up to the end heard.
    const long d0 = std::max(0L, emitted - D);
    const auto zWindow = resampleFrames(all50, d0, framesNow - d0, ratio, z50Base, F);
    TimeStats stats = fixedStats;
    if (!stats.mean.defined()) {
        stats = running->current(a.meta.config.adainEps);
        stats = {stats.mean.to(a.device), stats.invStd.to(a.device)};
    }
    const auto fused = applyModulation(zWindow, stats, sigma, mu, a.meta.config.modulation) + templEmbedding;
    auto zPred = model.decode(fused).narrow(2, emitted - d0, n - emitted);
    if (gain.defined()) zPred = zPred * gain;
    const torch::Tensor vertices = toVertices->frames(zPred);
    float* out = vertices.data_ptr<float>();

    if (!mouth.empty()) {
        // Presence reads levels hold + ramp frames either side: from there to the end heard.
        const long lo = std::max(0L, emitted - hold - ramp), finalEnd = std::min(levelDone, framesNow);
        std::vector<double> window;
        if (lo < finalEnd) window.assign(levels.begin() + (lo - levelBase), levels.begin() + (finalEnd - levelBase));
        const long tailFrom = std::max(lo, finalEnd);
        const auto tail = frameLevels(samples.data(), std::size_t(S - sampleBase), fps, std::size_t(tailFrom),
                                      std::size_t(framesNow - tailFrom), sampleBase);
        window.insert(window.end(), tail.begin(), tail.end());
        const auto presence =
            presenceFromLevels(window, fixedThreshold ? threshold : speech.threshold(gate), fps, gate);
        const std::vector<float> mine(presence.begin() + (emitted - lo), presence.begin() + (n - lo));
        restInSilence(out, 0, std::size_t(n - emitted), templ, mine, mouth);
    }
    sink(out, std::size_t(emitted), std::size_t(n - emitted));
    emitted = n;
}

void LiveAnimator::Impl::trim() {
    // Samples: the next final log-mel frame's window, the next final level's window, and the end
    // a later step reflects.
    long keep = std::min(melDone * kHop - kHalfWindow, levelWindow(levelDone, fps).begin());
    keep = std::max(0L, std::min(keep, total - 2 * kHalfWindow - 2));
    if (keep - sampleBase >= kRate) {
        samples.erase(samples.begin(), samples.begin() + (keep - sampleBase));
        sampleBase = keep;
    }
    trimColumns(mel, melBase, encDone - E);
    const long firstMeshFrame = std::min(zCounted, std::max(0L, emitted - D));
    trimColumns(z50, z50Base, frameTap(firstMeshFrame, ratio, 1L << 40).first);
    const long firstLevel = std::max(0L, emitted - hold - ramp);
    if (firstLevel > levelBase && levelDone > levelBase) {
        const long drop = std::min(firstLevel, levelDone) - levelBase;
        levels.erase(levels.begin(), levels.begin() + drop);
        levelBase += drop;
    }
}

LiveAnimator::LiveAnimator(const Animator& animator, const Mesh& templ, const StyleStats& style,
                           const LiveOptions& options)
    : impl_(std::make_unique<Impl>(*animator.impl_, templ, options)) {
    auto& m = *impl_;
    const auto& meta = m.a.meta;
    m.enc = dynamic_cast<MelAudioEncoderImpl*>(&m.model.audioEncoder());
    if (!m.enc)
        throw Error(m.a.path, "live mode needs a model with the mel audio encoder: HuBERT attends over the whole clip");
    if (m.enc->normalisesUtterances())
        throw Error(m.a.path,
                    "live mode cannot run a model with per-utterance mel normalisation (it needs the whole clip)");
    animator.checkTopology(templ);
    // Bounded too: a look-ahead of a minute is no longer live, and sample counts are longs.
    if (!(options.lookaheadSeconds >= 0 && options.lookaheadSeconds <= 60) ||
        !(options.statisticsSeconds > 0 && options.statisticsSeconds <= 3600))
        throw Error("live: the look-ahead must be 0 to 60 s and the statistics time 0 to 3600 s");
    m.fps = meta.fps;
    m.options.lookaheadSeconds = std::max(options.lookaheadSeconds, 1.0 / m.fps);
    m.ratio = m.model.encoderFramesPerMeshFrame();
    m.E = m.enc->receptiveFrames();
    m.D = 2 * long(meta.config.decoderBlocks);
    m.hold = presenceHoldFrames(m.fps, m.gate);
    m.ramp = presenceRampFrames(m.fps, m.gate);
    if (m.options.exact) m.options.lookaheadSeconds = fullLookaheadSeconds(animator);

    torch::NoGradGuard guard;
    m.templN = meta.normalisation.fromData(templ.positions.data(), {1, int64_t(templ.positions.size())}).to(m.a.device);
    m.templEmbedding = torch::matmul(m.templN, m.model.embedding().t()).unsqueeze(2);
    m.toVertices = std::make_unique<VertexMap>(m.model, meta.normalisation, m.templN);
    if (options.restInSilence) m.mouth = mouthRegionWeights(templ);
    // The prior of the running statistics: what the projection's BatchNorm was trained to give,
    // its bias as the mean and its scale as the spread of every channel.
    const auto& bn = m.model.projectionNorm();
    const auto beta = bn->bias.to(torch::kCPU, torch::kFloat64).contiguous();
    const auto gamma = bn->weight.to(torch::kCPU, torch::kFloat64).contiguous();
    std::vector<double> mean(beta.data_ptr<double>(), beta.data_ptr<double>() + beta.numel()), var;
    for (int64_t c = 0; c < gamma.numel(); ++c)
        var.push_back(gamma.data_ptr<double>()[c] * gamma.data_ptr<double>()[c]);
    m.running =
        std::make_unique<RunningTimeStats>(mean, var, m.fps, std::exp(-1.0 / (options.statisticsSeconds * m.fps)));
    m.mel = torch::empty({int64_t(m.enc->spectrogram().bins()), 0}, torch::TensorOptions().device(m.a.device));
    m.z50 = torch::empty({int64_t(meta.config.channels), 0}, torch::TensorOptions().device(m.a.device));
    setStyle(style);
}

LiveAnimator::~LiveAnimator() = default;

void LiveAnimator::setStyle(const StyleStats& style) {
    auto& m = *impl_;
    const auto C = std::size_t(m.a.meta.config.channels);
    if (style.sigma.size() != C || style.mu.size() != C)
        throw Error(m.a.path,
                    "style has " + std::to_string(style.sigma.size()) + " channels, the model " + std::to_string(C));
    if (m.a.meta.config.composite) {
        m.sigma = rowTensor(style.sigma).to(m.a.device);
        m.mu = rowTensor(style.mu).to(m.a.device);
    } else {
        std::tie(m.sigma, m.mu) = m.model.identityStyle(1);
    }
}

void LiveAnimator::setGains(const ElementGains& gains) {
    auto& m = *impl_;
    const auto C = std::size_t(m.a.meta.config.channels);
    if (!gains.empty() && gains.size() != C)
        throw Error(m.a.path, "element gains have " + std::to_string(gains.size()) + " entries, the model has " +
                                  std::to_string(C) + " elements");
    m.gain = gains.empty() ? torch::Tensor() : rowTensor(gains).unsqueeze(2).to(m.a.device);
}

void LiveAnimator::useClipStatistics(const AudioClip& audio, const AudioFeatures& features) {
    auto& m = *impl_;
    if (!features.impl) throw Error(audio.path, "live: empty audio features");
    m.fixedStats = timeStats(features.impl->z, m.a.meta.config.adainEps);
    const auto frames = std::size_t(features.frames());
    m.threshold = speechThreshold(frameLevels(audio.mono16k.data(), audio.mono16k.size(), m.fps, 0, frames, 0), m.gate);
    m.fixedThreshold = true;
}

void LiveAnimator::push(const float* data, std::size_t count, const FrameSink& sink) {
    auto& m = *impl_;
    if (m.finished) throw Error("live: audio pushed after the end of the stream");
    if (const std::size_t bad = firstNonFinite(data, count); bad < count)
        throw Error("live: audio sample " + std::to_string(m.total + long(bad)) + " is not a finite number");
    m.samples.insert(m.samples.end(), data, data + count);
    m.total += long(count);
    torch::NoGradGuard guard;
    if (m.options.exact) {
        m.step(m.total, false, -1, sink);
        return;
    }
    // One step per frame, each with exactly the audio its time allows: chunking cannot matter.
    while (m.samplesNeeded(m.emitted) <= m.total) {
        const long before = m.emitted;
        m.step(m.samplesNeeded(m.emitted), false, m.emitted + 1, sink);
        if (m.emitted == before) break;
    }
}

void LiveAnimator::finish(const FrameSink& sink) {
    auto& m = *impl_;
    if (m.finished) return;
    m.finished = true;
    torch::NoGradGuard guard;
    m.step(m.total, true, -1, sink);
}

std::size_t LiveAnimator::framesOut() const { return std::size_t(impl_->emitted); }
std::size_t LiveAnimator::samplesIn() const { return std::size_t(impl_->total); }
double LiveAnimator::fps() const { return impl_->fps; }
double LiveAnimator::lookaheadSeconds() const { return impl_->options.lookaheadSeconds; }

double LiveAnimator::fullLookaheadSeconds(const Animator& animator) {
    const auto& a = *animator.impl_;
    const auto* enc = dynamic_cast<const MelAudioEncoderImpl*>(&a.model.ptr()->audioEncoder());
    if (!enc) return 0.0;
    const double fps = a.meta.fps, ratio = a.model->encoderFramesPerMeshFrame();
    const long E = enc->receptiveFrames(), D = 2 * long(a.meta.config.decoderBlocks);
    const SilenceGateOptions gate;
    const long context = presenceHoldFrames(fps, gate) + presenceRampFrames(fps, gate);
    double worst = 0;
    for (long j = 0; j < 4 * long(fps); ++j) {
        // Frame j is final once mesh frame j + D is: its second tap's encoder frame, E more
        // log-mel frames, and the last of those frames' window heard; and once the gate's level
        // window of frame j + hold + ramp is heard.
        const long tap = frameTap(j + D, ratio, 1L << 40).first + 1;
        const long network = (tap + E) * kHop + kHalfWindow;
        const long level = levelWindow(j + context, fps).end();
        worst = std::max(worst, double(std::max(network, level)) / kRate - double(j) / fps);
    }
    return worst;
}

}  // namespace parley::model
