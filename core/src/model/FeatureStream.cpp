#include "model/FeatureStream.h"

#include <cmath>
#include <limits>

#include "hubert/AutocastScope.h"
#include "model/FrameResampling.h"
#include "model/SpeechPresence.h"
#include "parley/base/Error.h"

namespace parley::model {
namespace {

constexpr int64_t kHop = MelSpectrogram::kHop;
constexpr int64_t kHalfWindow = MelSpectrogram::kWindow / 2;
constexpr int64_t kUnknown = -1;

MelAudioEncoderImpl& melEncoder(FaceModelImpl& model) {
    if (!FeatureStream::streamable(model))
        throw std::logic_error("feature stream: this audio encoder needs the whole clip at once");
    return dynamic_cast<MelAudioEncoderImpl&>(model.audioEncoder());
}

}  // namespace

bool FeatureStream::streamable(const FaceModelImpl& model) {
    const auto* mel = dynamic_cast<const MelAudioEncoderImpl*>(&model.audioEncoder());
    return mel && !mel->normalisesUtterances();
}

FeatureStream::FeatureStream(FaceModelImpl& model, torch::Device device, hubert::Precision precision, double fps,
                             const Progress& progress, std::size_t expectedSamples, int64_t windowFrames50)
    : model_(model), encoder_(melEncoder(model)), device_(device), precision_(precision), fps_(fps),
      progress_(progress), expected_(expectedSamples) {
    margin_ = encoder_.contextFrames();
    length_ = WindowPlan::effectiveLength(windowFrames50, margin_, kFade);
    step_ = WindowPlan::step(windowFrames50, margin_, kFade);
}

void FeatureStream::push(const float* samples, std::size_t count) {
    samples_.insert(samples_.end(), samples, samples + count);
    total_ += int64_t(count);
    peak_ = std::max(peak_, samples_.size());
    // A window whose end the clip has passed is not the last one, and every sample its frames
    // read is in (frame f reads up to f * hop + 200).
    for (;;) {
        const Window win{int64_t(nextWindow_) * step_, int64_t(nextWindow_) * step_ + length_};
        if (total_ < win.end * kHop) break;
        progress_.checkCancelled();
        runWindow(win, kUnknown, kUnknown);
        ++nextWindow_;
        finalise(int64_t(nextWindow_) * step_);
        if (expected_ > 0)
            progress_.report(std::min(0.99, double(win.end * kHop) / double(expected_)), "audio features");
    }
    measureLevels(kUnknown);
    trim();
}

void FeatureStream::runWindow(Window win, int64_t total50, int64_t clipSamples) {
    torch::NoGradGuard guard;
    const int64_t n = total50 == kUnknown ? win.end - win.begin : std::min(total50 - win.begin, win.end - win.begin);
    const int64_t clip = clipSamples == kUnknown ? std::numeric_limits<int64_t>::max() / 4 : clipSamples;
    const auto piece = torch::from_blob(samples_.data(), {1, int64_t(samples_.size())}, torch::kFloat32);
    const torch::Tensor input = encoder_.spectrogram().frames(piece, base_, win.begin, n, clip)[0];  // (bins, n)
    torch::Tensor y;
    {
        hubert::AutocastScope reduced(precision_ == hubert::Precision::BFloat16);
        y = encoder_.forward(input.unsqueeze(0).to(device_))[0];
    }
    y = y.to(torch::kCPU, torch::kFloat32).contiguous();  // (Cf, ~len)
    channels_ = y.size(0);
    const int64_t len = std::min<int64_t>(y.size(1), win.end - win.begin);
    const int64_t total = total50 == kUnknown ? std::numeric_limits<int64_t>::max() : total50;
    const auto open = std::size_t(win.begin + len - heldBase_);
    if (weightSum_.size() < open) {
        held_.resize(open * std::size_t(channels_), 0.f);
        weightSum_.resize(open, 0.f);
    }
    const auto values = y.accessor<float, 2>();
    for (int64_t i = 0; i < len; ++i) {
        const float w = WindowPlan::weightIn(win, i, total, margin_, kFade);
        if (w <= 0.f) continue;
        const auto at = std::size_t(win.begin + i - heldBase_);
        for (int64_t c = 0; c < channels_; ++c) held_[at * std::size_t(channels_) + std::size_t(c)] += w * values[c][i];
        weightSum_[at] += w;
    }
}

void FeatureStream::finalise(int64_t end) {
    torch::NoGradGuard guard;
    const int64_t n = std::min<int64_t>(end - heldBase_, int64_t(weightSum_.size()));
    if (n <= 0) return;
    auto frames = torch::from_blob(held_.data(), {n, channels_}, torch::kFloat32);
    auto weights = torch::from_blob(weightSum_.data(), {n, 1}, torch::kFloat32);
    const torch::Tensor features50 = (frames / weights.clamp_min(1e-6)).t().unsqueeze(0).contiguous();  // (1, Cf, n)
    const torch::Tensor projected = model_.projectEncoderFrames(features50.to(device_));
    tail50_ = tail50_.defined() ? torch::cat({tail50_, projected}, 2) : projected;
    held_.erase(held_.begin(), held_.begin() + std::ptrdiff_t(n * channels_));
    weightSum_.erase(weightSum_.begin(), weightSum_.begin() + std::ptrdiff_t(n));
    heldBase_ += n;
    resampleMeshFrames(kUnknown, kUnknown);
}

void FeatureStream::resampleMeshFrames(int64_t frames, int64_t total50) {
    const double ratio = model_.encoderFramesPerMeshFrame();
    const int64_t endless = std::numeric_limits<int64_t>::max() / 4;
    const int64_t available = tailBase_ + tail50_.size(2);
    int64_t count = 0;
    if (frames == kUnknown) {
        // Away from the clip's end a mesh frame's taps do not depend on its length.
        while (frameTap(nextMesh_ + count, ratio, endless).second < available) ++count;
    } else {
        count = std::max<int64_t>(0, frames - nextMesh_);
    }
    if (count == 0) return;
    meshPieces_.push_back(
        resampleFrames(tail50_, nextMesh_, count, ratio, tailBase_, total50 == kUnknown ? endless : total50));
    nextMesh_ += count;
    // Encoder frames before the next mesh frame's first tap are read no more.
    const int64_t drop = std::min(frameTap(nextMesh_, ratio, endless).first, available) - tailBase_;
    if (drop > 0) {
        tail50_ = tail50_.narrow(2, drop, tail50_.size(2) - drop);
        tailBase_ += drop;
    }
}

void FeatureStream::measureLevels(int64_t frames) {
    int64_t count = 0;
    if (frames == kUnknown) {
        // Only frames whose level window has been heard whole: the clip may go on past it.
        while (levelWindow(long(levels_.size()) + long(count), fps_).end() <= total_) ++count;
    } else {
        count = std::max<int64_t>(0, frames - int64_t(levels_.size()));
    }
    if (count == 0) return;
    const auto more =
        frameLevels(samples_.data(), samples_.size(), fps_, levels_.size(), std::size_t(count), long(base_));
    levels_.insert(levels_.end(), more.begin(), more.end());
}

void FeatureStream::trim() {
    const int64_t window = int64_t(nextWindow_) * step_ * kHop - kHalfWindow;
    const int64_t level = levelWindow(long(levels_.size()), fps_).begin();
    const int64_t keep = std::max<int64_t>(0, std::min(window, level));
    // Erasing the front copies what stays: only once a good stretch of it is dead.
    if (keep - base_ < (int64_t(1) << 17)) return;
    samples_.erase(samples_.begin(), samples_.begin() + std::ptrdiff_t(keep - base_));
    base_ = keep;
}

AudioFeatures FeatureStream::finish(const std::string& path) {
    torch::NoGradGuard guard;
    const auto frames = int64_t(std::lround(double(total_) / kModelSampleRate * fps_));
    if (frames < 1) throw Error(path, "audio too short to animate (under one frame)");
    // Mel frames of the whole clip, one encoder frame each (inputPerOutput 1, no extra input).
    const int64_t total50 = 1 + total_ / kHop;
    const WindowPlan plan(total50, length_, margin_, kFade);
    for (std::size_t w = nextWindow_; w < plan.windows().size(); ++w) {
        progress_.checkCancelled();
        const Window win = plan.windows()[w];
        if (win.begin != int64_t(w) * step_)
            throw std::logic_error("feature stream: window " + std::to_string(w) + " is not where the plan puts it");
        runWindow(win, total50, total_);
    }
    // Frames no window reached (an encoder output shorter than its window) stay zero, as before.
    held_.resize(std::size_t(total50 - heldBase_) * std::size_t(channels_), 0.f);
    weightSum_.resize(std::size_t(total50 - heldBase_), 0.f);
    finalise(total50);
    resampleMeshFrames(frames, total50);
    measureLevels(frames);
    levels_.resize(std::size_t(frames));

    AudioFeatures f;
    f.impl = std::make_unique<AudioFeatures::Impl>();
    f.impl->z = torch::cat(meshPieces_, 2).narrow(2, 0, frames).contiguous();
    meshPieces_.clear();
    f.impl->fps = fps_;
    f.impl->levels = std::move(levels_);
    progress_.report(1.0, "audio features");
    return f;
}

}  // namespace parley::model
