// Inference from a checkpoint: audio features once per clip, then any number of decodes with
// different styles or gains. Long clips run in overlapping windows (Windowing.h).
#include "parley/model/Animator.h"
#include "parley/model/SilenceGate.h"

#include <cmath>
#include <filesystem>
#include <functional>

#include "hubert/AutocastScope.h"
#include "hubert/Int8Scope.h"
#include "model/AnimatorImpl.h"
#include "model/FeatureStream.h"
#include "model/SpeechPresence.h"
#include "model/VertexMap.h"
#include "model/Windowing.h"
#include "parley/base/Error.h"
#include "parley/base/ModelAudioReader.h"
#include "parley/model/Device.h"

namespace parley::model {

AudioFeatures::AudioFeatures() = default;
AudioFeatures::~AudioFeatures() = default;
AudioFeatures::AudioFeatures(AudioFeatures&&) noexcept = default;
AudioFeatures& AudioFeatures::operator=(AudioFeatures&&) noexcept = default;
std::size_t AudioFeatures::frames() const { return impl ? std::size_t(impl->z.size(2)) : 0; }
double AudioFeatures::fps() const { return impl ? impl->fps : 0.0; }

namespace {

torch::Tensor vectorTensor(const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {1, int64_t(v.size())}, torch::kFloat32).clone();
}

}  // namespace

Animator::Animator(const std::string& checkpointPath, const std::string& hubertWeights, const std::string& device)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = checkpointPath;
    impl_->device = torch::Device(resolveDevice(device));
    impl_->model = loadModel(checkpointPath, &impl_->meta, hubertWeights);
    impl_->model->to(impl_->device);
    const auto& m = impl_->meta;
    auto& i = impl_->info;
    i.path = checkpointPath;
    i.preset = m.config.preset;
    i.audioEncoder = m.config.encoder;
    i.vertexCount = std::size_t(m.vertexCount);
    i.channels = std::size_t(m.config.channels);
    i.fps = m.fps;
    i.topologyFingerprint = m.topology;
    i.composite = m.config.composite;
    i.beta = m.config.beta;
    i.epochs = long(m.epoch);
    i.steps = long(m.step);
    i.datasetDir = m.dataset;
}

Animator::~Animator() = default;

const CheckpointInfo& Animator::info() const { return impl_->info; }
const Mesh& Animator::defaultTemplate() const { return impl_->meta.templ; }

void Animator::checkTopology(const Mesh& mesh) const {
    if (mesh.vertexCount() != std::size_t(impl_->meta.vertexCount))
        throw Error(impl_->path, "the model was trained for meshes with " + std::to_string(impl_->meta.vertexCount) +
                                     " vertices, but the template has " + std::to_string(mesh.vertexCount()));
}

AudioFeatures Animator::encodeAudio(const AudioClip& audio, const Progress& progress) const {
    if (FeatureStream::streamable(*impl_->model)) {
        FeatureStream stream(*impl_->model, impl_->device, impl_->precision, impl_->meta.fps, progress,
                             audio.mono16k.size());
        stream.push(audio.mono16k.data(), audio.mono16k.size());
        return stream.finish(audio.path);
    }
    // The whole clip at once: HuBERT and the utterance-normalised mel read clip-wide statistics.
    torch::NoGradGuard guard;
    auto& enc = impl_->model->audioEncoder();
    const double seconds = double(audio.mono16k.size()) / kModelSampleRate;
    const auto frames = int64_t(std::lround(seconds * impl_->meta.fps));
    if (frames < 1) throw Error(audio.path, "audio too short to animate (under one frame)");
    auto samples =
        torch::from_blob(const_cast<float*>(audio.mono16k.data()), {int64_t(audio.mono16k.size())}, torch::kFloat32);
    const torch::Tensor input = enc.prepare(samples);  // (D, F)
    const int per = enc.inputPerOutput(), extra = enc.inputExtra();
    const int64_t total50 = std::max<int64_t>(1, (input.size(1) - extra) / per);
    // 50 Hz windows of 30 s with the encoder's receptive field as margin.
    WindowPlan plan(total50, 1500, enc.contextFrames(), 8);
    torch::Tensor out, weightSum = torch::zeros({total50});
    for (std::size_t w = 0; w < plan.windows().size(); ++w) {
        progress.checkCancelled();
        const Window win = plan.windows()[w];
        const int64_t b = win.begin * per, n = std::min(input.size(1) - b, (win.end - win.begin) * per + extra);
        torch::Tensor y;
        {
            hubert::AutocastScope reduced(impl_->precision == hubert::Precision::BFloat16);
            hubert::Int8Scope int8(impl_->precision == hubert::Precision::Int8);
            y = enc.forward(input.narrow(1, b, n).unsqueeze(0).to(impl_->device))[0];
        }
        y = y.to(torch::kCPU, torch::kFloat32);  // (Cf, ~len)
        const int64_t len = std::min<int64_t>(y.size(1), win.end - win.begin);
        if (!out.defined()) out = torch::zeros({y.size(0), total50});
        std::vector<float> weightValues(static_cast<std::size_t>(len));
        for (int64_t i = 0; i < len; ++i) weightValues[std::size_t(i)] = plan.weight(w, i);
        const auto weights = torch::from_blob(weightValues.data(), {len}, torch::kFloat32);
        out.narrow(1, win.begin, len).add_(y.narrow(1, 0, len) * weights);
        weightSum.narrow(0, win.begin, len).add_(weights);
        progress.report(double(w + 1) / plan.windows().size(), "audio features");
    }
    out = out / weightSum.clamp_min(1e-6);
    AudioFeatures f;
    f.impl = std::make_unique<AudioFeatures::Impl>();
    f.impl->z = impl_->model->project(out.unsqueeze(0).to(impl_->device), frames);
    f.impl->fps = impl_->meta.fps;
    f.impl->levels =
        frameLevels(audio.mono16k.data(), audio.mono16k.size(), impl_->meta.fps, 0, std::size_t(frames), 0);
    return f;
}

AudioFeatures Animator::encodeAudio(ModelAudioReader& reader, const Progress& progress) const {
    std::vector<float> piece;
    if (!FeatureStream::streamable(*impl_->model)) {
        AudioClip clip;
        clip.path = reader.path();
        clip.originalRate = reader.originalRate();
        clip.channels = reader.channels();
        while (reader.read(clip.mono16k)) progress.checkCancelled();
        return encodeAudio(clip, progress);
    }
    FeatureStream stream(*impl_->model, impl_->device, impl_->precision, impl_->meta.fps, progress,
                         reader.expectedSamples());
    while (reader.read(piece)) {
        progress.checkCancelled();
        stream.push(piece.data(), piece.size());
        piece.clear();
    }
    return stream.finish(reader.path());
}

StyleStats Animator::styleOf(const VertexSequence& clip) const { return styleOf(clip, impl_->meta.templ); }

StyleStats Animator::styleOf(const VertexSequence& clip, const Mesh& templ) const {
    torch::NoGradGuard guard;
    const auto& m = impl_->meta;
    if (clip.vertices != std::size_t(m.vertexCount))
        throw Error(impl_->path, "the style clip has " + std::to_string(clip.vertices) +
                                     " vertices, but the model was trained for " + std::to_string(m.vertexCount));
    checkTopology(templ);
    if (clip.frames < std::size_t(StyleEncoderImpl::kMinFrames))
        throw Error("style reference clip too short: " + std::to_string(clip.frames) + " frames, need at least " +
                    std::to_string(StyleEncoderImpl::kMinFrames));
    StyleStats s;
    if (!m.config.composite) {
        s.sigma.assign(std::size_t(m.config.channels), 1.f);
        s.mu.assign(std::size_t(m.config.channels), 0.f);
        return s;
    }
    auto frames = m.normalisation.fromData(clip.data.data(), {1, int64_t(clip.frames), int64_t(clip.vertices * 3)});
    auto t = m.normalisation.fromData(templ.positions.data(), {1, int64_t(templ.positions.size())});
    auto [sigma, mu] = impl_->model->style(frames.to(impl_->device), t.to(impl_->device));
    sigma = sigma.to(torch::kCPU).contiguous();
    mu = mu.to(torch::kCPU).contiguous();
    s.sigma.assign(sigma.data_ptr<float>(), sigma.data_ptr<float>() + sigma.numel());
    s.mu.assign(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
    return s;
}

StyleStats Animator::neutralStyle() const { return {impl_->meta.neutralSigma, impl_->meta.neutralMu}; }

StyleStats Animator::mix(const std::vector<WeightedStyle>& styles) {
    if (styles.empty()) throw Error("style mix: no styles given");
    double total = 0;
    for (const auto& s : styles) {
        if (s.weight < 0) throw Error("style mix: negative weight");
        if (s.style.sigma.size() != styles[0].style.sigma.size() || s.style.mu.size() != styles[0].style.sigma.size())
            throw Error("style mix: styles of different sizes");
        total += s.weight;
    }
    if (total <= 0) throw Error("style mix: the weights sum to zero");
    // The style statistics map to (sigma, mu) through one linear layer, so mixing the
    // modulation parameters with weights summing to 1 equals mixing the statistics, then mapping.
    StyleStats out;
    out.sigma.assign(styles[0].style.sigma.size(), 0.f);
    out.mu.assign(styles[0].style.mu.size(), 0.f);
    for (const auto& s : styles) {
        const float w = float(s.weight / total);
        for (std::size_t c = 0; c < out.sigma.size(); ++c) {
            out.sigma[c] += w * s.style.sigma[c];
            out.mu[c] += w * s.style.mu[c];
        }
    }
    return out;
}

Animator::Impl::Modulated Animator::Impl::modulate(const AudioFeatures& features, const StyleStats& style,
                                                   const Mesh& templ, const ElementGains& gains, const char* what) {
    if (!features.impl) throw Error(std::string(what) + ": empty audio features");
    const auto C = std::size_t(meta.config.channels);
    if (style.sigma.size() != C || style.mu.size() != C)
        throw Error(path,
                    "style has " + std::to_string(style.sigma.size()) + " channels, the model " + std::to_string(C));
    if (!gains.empty() && gains.size() != C)
        throw Error(path, "element gains have " + std::to_string(gains.size()) + " entries, the model has " +
                              std::to_string(C) + " elements");
    Modulated out;
    out.z = features.impl->z;
    out.frames = out.z.size(2);
    out.templ = meta.normalisation.fromData(templ.positions.data(), {1, int64_t(templ.positions.size())}).to(device);
    if (meta.config.composite) {
        out.sigma = vectorTensor(style.sigma).to(device);
        out.mu = vectorTensor(style.mu).to(device);
    } else {
        std::tie(out.sigma, out.mu) = model->identityStyle(1);
    }
    out.stats = timeStats(out.z, meta.config.adainEps);
    if (!gains.empty()) out.gain = vectorTensor(gains).unsqueeze(2).to(device);
    return out;
}

void Animator::Impl::crossfade(const Modulated& m, const FrameSink& emit, const Progress& progress) {
    const int64_t width = int64_t(meta.config.channels);
    WindowPlan plan(m.frames, windowFrames, model->decoderContext(), 8);
    const auto& windows = plan.windows();
    int64_t base = 0;                    // the first frame held in `held`
    std::vector<float> held, weightSum;  // frames [base, ...) still open to later windows
    for (std::size_t w = 0; w < windows.size(); ++w) {
        progress.checkCancelled();
        const Window win = windows[w];
        // Modulated in fp32 whatever the precision: only the decoder's convolutions run reduced.
        const auto fused = model->fuse(m.z.narrow(2, win.begin, win.end - win.begin), m.stats, m.sigma, m.mu, m.templ);
        torch::Tensor zPred;
        {
            hubert::AutocastScope reduced(precision == hubert::Precision::BFloat16);
            zPred = model->decode(fused);
        }
        zPred = zPred.to(torch::kFloat32);
        if (m.gain.defined()) zPred = zPred * m.gain;
        const torch::Tensor values = zPred[0].t().to(torch::kCPU).contiguous();  // (len, C)
        const float* src = values.data_ptr<float>();
        const auto open = std::size_t(win.end - base);
        if (weightSum.size() < open) {
            held.resize(open * std::size_t(width), 0.f);
            weightSum.resize(open, 0.f);
        }
        for (int64_t i = 0; i < win.end - win.begin; ++i) {
            const float wgt = plan.weight(w, i);
            if (wgt <= 0.f) continue;
            const auto at = std::size_t(win.begin + i - base);
            float* dst = held.data() + at * std::size_t(width);
            const float* row = src + i * width;
            for (int64_t k = 0; k < width; ++k) dst[k] += wgt * row[k];
            weightSum[at] += wgt;
        }
        // Frames before the next window's start are final: normalise and hand them on.
        const int64_t done = w + 1 < windows.size() ? windows[w + 1].begin : m.frames;
        if (done > base) {
            const auto n = std::size_t(done - base);
            for (std::size_t f = 0; f < n; ++f) {
                const float inv = 1.f / std::max(weightSum[f], 1e-6f);
                if (inv == 1.f) continue;
                float* dst = held.data() + f * std::size_t(width);
                for (int64_t k = 0; k < width; ++k) dst[k] *= inv;
            }
            emit(held.data(), std::size_t(base), n);
            held.erase(held.begin(), held.begin() + std::ptrdiff_t(n * std::size_t(width)));
            weightSum.erase(weightSum.begin(), weightSum.begin() + std::ptrdiff_t(n));
            base = done;
        }
        progress.report(double(w + 1) / double(windows.size()), "decoding");
    }
}

VertexSequence Animator::decode(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                const ElementGains& gains, const Progress& progress) const {
    checkTopology(templ);
    VertexSequence out(features.frames(), templ.vertexCount(), impl_->meta.fps);
    const std::size_t width = templ.positions.size();
    const std::size_t frames = decodeStreaming(
        features, style, templ, gains,
        [&](const float* rows, std::size_t first, std::size_t count) {
            std::copy(rows, rows + count * width, out.frame(first));
        },
        progress);
    if (frames != out.frames)
        throw Error(impl_->path, "decoded " + std::to_string(frames) + " frames for " + std::to_string(out.frames));
    return out;
}

std::size_t Animator::Impl::decodeRows(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                       const ElementGains& gains, const MutableFrameSink& sink,
                                       const Progress& progress) {
    torch::NoGradGuard guard;
    const Modulated mod = modulate(features, style, templ, gains, "decode");
    const int64_t C = meta.config.channels;
    const VertexMap toVertices(*model, meta.normalisation, mod.templ);
    // Finished Z_pred rows become vertices a few dozen frames at a time: a window of 900 frames
    // of vertices would be 58 MB per intermediate on the procedural head.
    constexpr int64_t kVertexChunk = 64;
    crossfade(
        mod,
        [&](const float* z, std::size_t first, std::size_t count) {
            for (int64_t at = 0; at < int64_t(count); at += kVertexChunk) {
                const int64_t n = std::min(kVertexChunk, int64_t(count) - at);
                const auto zChunk =
                    torch::from_blob(const_cast<float*>(z) + at * C, {n, C}, torch::kFloat32).to(device);
                torch::Tensor v = toVertices.rows(zChunk);  // (n, 3N)
                sink(v.data_ptr<float>(), first + std::size_t(at), std::size_t(n));
            }
        },
        progress);
    return std::size_t(mod.frames);
}

std::size_t Animator::decodeStreaming(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                      const ElementGains& gains, const FrameSink& sink,
                                      const Progress& progress) const {
    checkTopology(templ);
    return impl_->decodeRows(
        features, style, templ, gains,
        [&](float* rows, std::size_t first, std::size_t count) { sink(rows, first, count); }, progress);
}

VertexSequence Animator::animate(const AudioClip& audio, const StyleStats& style, const Mesh& templ,
                                 const ElementGains& gains, const Progress& progress) const {
    checkTopology(templ);
    const auto features = encodeAudio(audio, progress.sub(0.0, 0.3));
    VertexSequence out(features.frames(), templ.vertexCount(), impl_->meta.fps);
    const std::size_t width = templ.positions.size();
    animateStreaming(
        features, style, templ, gains,
        [&](const float* rows, std::size_t first, std::size_t count) {
            std::copy(rows, rows + count * width, out.frame(first));
        },
        progress.sub(0.3, 1.0));
    return out;
}

std::size_t Animator::animateStreaming(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                       const ElementGains& gains, const FrameSink& sink,
                                       const Progress& progress) const {
    checkTopology(templ);
    const std::vector<float> mouth = impl_->restInSilence ? mouthRegionWeights(templ) : std::vector<float>{};
    if (mouth.empty()) return decodeStreaming(features, style, templ, gains, sink, progress);
    if (!features.impl) throw Error("animate: empty audio features");
    // The gate's presence from the levels measured while the audio was encoded: speechPresence()
    // of the same clip, without the clip.
    const std::vector<float> presence = presenceOfClip(features.impl->levels, impl_->meta.fps, {});
    return impl_->decodeRows(
        features, style, templ, gains,
        [&](float* rows, std::size_t first, std::size_t count) {
            restInSilence(rows, first, count, templ, presence, mouth);
            sink(rows, first, count);
        },
        progress);
}

void Animator::setRestInSilence(bool enabled) { impl_->restInSilence = enabled; }
void Animator::setPrecision(hubert::Precision precision) {
    if (precision == hubert::Precision::Int8) {
        if (impl_->info.audioEncoder != "hubert")
            throw Error(impl_->path, "has the " + impl_->info.audioEncoder +
                                         " audio encoder; int8 quantises HuBERT's linear layers, which it has none of "
                                         "(use fp32 or bf16)");
        if (!impl_->device.is_cpu()) throw Error("int8 runs on the CPU; on " + impl_->device.str() + " use fp32");
    }
    impl_->precision = precision;
}
hubert::Precision Animator::precision() const { return impl_->precision; }
bool Animator::restsInSilence() const { return impl_->restInSilence; }

std::vector<float> Animator::elementMagnitudes() const {
    torch::NoGradGuard guard;
    const auto& W = impl_->model->embedding();
    auto mag = W.view({W.size(0), -1, 3}).pow(2).sum(2).sqrt().to(torch::kCPU).contiguous();
    return std::vector<float>(mag.data_ptr<float>(), mag.data_ptr<float>() + mag.numel());
}

std::vector<float> Animator::morphTargets() const {
    torch::NoGradGuard guard;
    // invert(t + alpha W^T z) = invert(t) + std * alpha * W^T z: the mean cancels, std scales.
    const float scale = float(impl_->model->config().alpha) * impl_->meta.normalisation.std;
    auto targets = (impl_->model->embedding() * scale).to(torch::kCPU).contiguous();
    return std::vector<float>(targets.data_ptr<float>(), targets.data_ptr<float>() + targets.numel());
}

std::vector<float> Animator::decodeWeights(const AudioFeatures& features, const StyleStats& style, const Mesh& templ,
                                           const ElementGains& gains, const Progress& progress) const {
    torch::NoGradGuard guard;
    checkTopology(templ);
    const auto C = std::size_t(impl_->meta.config.channels);
    const Impl::Modulated mod = impl_->modulate(features, style, templ, gains, "decodeWeights");
    std::vector<float> out(std::size_t(mod.frames) * C, 0.f);
    impl_->crossfade(
        mod,
        [&](const float* rows, std::size_t first, std::size_t count) {
            std::copy(rows, rows + count * C, out.begin() + std::ptrdiff_t(first * C));
        },
        progress);
    return out;
}

void Animator::setWindowFrames(std::size_t frames) {
    impl_->windowFrames = std::max<int64_t>(int64_t(frames), 2 * impl_->model->decoderContext() + 9);
}
std::size_t Animator::windowFrames() const { return std::size_t(impl_->windowFrames); }

std::string findDefaultModel(const std::vector<std::string>& searchDirs) {
    std::string searched;
    for (const auto& dir : searchDirs) {
        if (dir.empty()) continue;
        const auto p = std::filesystem::path(dir) / "models" / "default.parleymodel";
        if (std::filesystem::exists(p)) return p.string();
        searched += (searched.empty() ? "" : ", ") + p.string();
    }
    throw Error("no default model found (searched " + (searched.empty() ? std::string("nowhere") : searched) +
                "); pass --model CKPT");
}

}  // namespace parley::model
