#include "model/TrainingSet.h"

#include <cmath>

#include "model/LipContact.h"
#include "parley/base/Audio.h"
#include "parley/base/AudioEffects.h"
#include "parley/base/Error.h"
#include "parley/base/VertexSequence.h"

namespace parley::model {

torch::Tensor prepareAudio(const AudioEncoderImpl& encoder, const std::vector<float>& mono16k, std::size_t count) {
    auto samples = torch::zeros({int64_t(count)});
    const std::size_t n = std::min(count, mono16k.size());
    if (n > 0) std::copy(mono16k.begin(), mono16k.begin() + long(n), samples.data_ptr<float>());
    return encoder.prepare(samples);
}

torch::Tensor cropInput(const AudioEncoderImpl& encoder, const torch::Tensor& input, double t0, double seconds) {
    const double rate = encoder.inputRate();
    const int per = encoder.inputPerOutput();
    // Start on an output-frame boundary so 50 Hz frames line up with the whole-clip pass.
    const int64_t start = int64_t(std::lround(t0 * 50.0)) * per;
    const int64_t count = int64_t(std::lround(seconds * rate)) + encoder.inputExtra();
    const int64_t available = input.size(1);
    const int64_t take = std::max<int64_t>(0, std::min(count, available - start));
    auto out = torch::zeros({input.size(0), count}, input.options());
    if (take > 0) out.narrow(1, 0, take).copy_(input.narrow(1, start, take));
    return out;
}

Normalisation TrainingSet::statistics(const Dataset& data, Split split, const Progress& progress) {
    Normalisation::Accumulator acc;
    const auto& clips = data.splits().get(split);
    if (clips.empty()) throw Error(data.root(), "the training split is empty");
    for (std::size_t i = 0; i < clips.size(); ++i) {
        progress.checkCancelled();
        auto seq = data.loadVertices(clips[i]);
        acc.add(seq.data.data(), seq.data.size());
        progress.report(double(i + 1) / clips.size(), "normalisation statistics");
    }
    return acc.finish();
}

TrainingSet::TrainingSet(const Dataset& data, Split split, const AudioEncoderImpl& encoder, const Normalisation& norm,
                         const Progress& progress, std::size_t limit, const AugmentationSettings& augment) {
    const auto& refs = data.splits().get(split);
    const std::size_t n = limit > 0 ? std::min(limit, refs.size()) : refs.size();
    // With augmentation the clean audio of every clip is kept until the copies are made: babble
    // noise mixes other clips of the split.
    const Progress loading = augment.enabled() ? progress.sub(0.0, 0.3) : progress;
    std::vector<std::vector<float>> kept;
    std::vector<std::size_t> splitIndex;
    for (std::size_t i = 0; i < n; ++i) {
        progress.checkCancelled();
        const ClipRef& ref = refs[i];
        auto seq = data.loadVertices(ref);
        if (seq.frames < 2) continue;
        PreparedClip clip;
        clip.ref = ref;
        clip.frames = int64_t(seq.frames);
        clip.vertices = norm.fromData(seq.data.data(), {clip.frames, int64_t(seq.vertices * 3)});
        const AudioClip audio = loadAudio(ref.audioPath);
        const auto samples = std::size_t(std::lround(seq.frames / data.fps() * kModelSampleRate));
        clip.input = prepareAudio(encoder, audio.mono16k, samples);
        if (augment.enabled()) {
            kept.emplace_back(audio.mono16k.begin(),
                              audio.mono16k.begin() + long(std::min(samples, audio.mono16k.size())));
            kept.back().resize(samples, 0.f);
            splitIndex.push_back(i);
        }
        if (!templates_.count(ref.subject)) {
            const Mesh& m = data.templateOf(ref.subject);
            templates_[ref.subject] = norm.fromData(m.positions.data(), {int64_t(m.positions.size())});
        }
        bySubject_[ref.subject].push_back(clips_.size());
        clips_.push_back(std::move(clip));
        loading.report(double(i + 1) / n, "loading clips");
    }
    if (augment.enabled()) addVariants(encoder, augment, data.fps(), splitIndex, kept, progress.sub(0.3, 1.0));
}

void TrainingSet::addVariants(const AudioEncoderImpl& encoder, const AugmentationSettings& augment, double fps,
                              const std::vector<std::size_t>& splitIndex, const std::vector<std::vector<float>>& audio,
                              const Progress& progress) {
    for (std::size_t c = 0; c < clips_.size(); ++c) {
        PreparedClip& clip = clips_[c];
        std::vector<const std::vector<float>*> others;
        for (std::size_t o = 0; o < audio.size(); ++o)
            if (o != c) others.push_back(&audio[o]);
        for (int k = 0; k < augment.copies; ++k) {
            progress.checkCancelled();
            const AugmentationRecipe recipe =
                drawRecipe(augment, augmentationSeed(augment.seed, splitIndex[c], std::uint64_t(k)));
            ClipVariant v;
            v.recipe = recipe.describe();
            const std::vector<float> sound = applyRecipe(audio[c], recipe, others);
            v.speed = quantisedSpeed(recipe.speed);
            v.frames = int64_t(speedPerturbedFrames(std::size_t(clip.frames), v.speed));
            if (v.frames < 2) continue;  // a crop and a style need two frames; keep the clean clip only
            const auto samples = std::size_t(std::lround(double(v.frames) / fps * kModelSampleRate));
            auto tensor = torch::zeros({int64_t(samples)});
            std::copy(sound.begin(), sound.begin() + long(std::min(samples, sound.size())), tensor.data_ptr<float>());
            v.input = encoder.prepareWarped(tensor, recipe.vtlp);
            clip.variants.push_back(std::move(v));
            progress.report(double(c * augment.copies + k + 1) / double(clips_.size() * augment.copies),
                            "augmenting clips");
        }
    }
}

torch::Tensor ClipVariant::motion(const torch::Tensor& clean, int64_t start, int64_t length) const {
    if (speed == 1.0) return clean.narrow(0, start, length);
    // Resampled in normalised units: the normalisation is affine, so this is the same as
    // resampling in data units and normalising after.
    const int64_t last = clean.size(0) - 1;
    auto at = (torch::arange(start, start + length, torch::kFloat64) * speed).clamp_max(double(last));
    auto a = at.floor();
    auto w = (at - a).to(torch::kFloat32).unsqueeze(1);
    auto ia = a.to(torch::kLong), ib = (ia + 1).clamp_max(last);
    auto fa = clean.index_select(0, ia), fb = clean.index_select(0, ib);
    return fa + w * (fb - fa);
}

torch::Tensor ClipVariant::contact(const torch::Tensor& clean, int64_t start, int64_t length) const {
    if (speed == 1.0) return clean.narrow(0, start, length);
    const int64_t last = clean.size(0) - 1;
    const auto at = (torch::arange(start, start + length, torch::kFloat64) * speed).round().clamp_max(double(last));
    return clean.index_select(0, at.to(torch::kLong));
}

void TrainingSet::markContactFrames(
    const std::function<std::vector<std::pair<double, double>>(const ClipRef&)>& spansOf, double fps) {
    for (PreparedClip& clip : clips_) clip.contact = contactFrames(spansOf(clip.ref), clip.frames, fps);
}

const torch::Tensor& TrainingSet::templateOf(const std::string& subject) const {
    auto it = templates_.find(subject);
    if (it == templates_.end()) throw Error("no template for subject '" + subject + "'");
    return it->second;
}

const std::vector<std::size_t>& TrainingSet::clipsOf(const std::string& subject) const {
    static const std::vector<std::size_t> none;
    auto it = bySubject_.find(subject);
    return it == bySubject_.end() ? none : it->second;
}

torch::Tensor TrainingSet::meanTemplate() const {
    if (templates_.empty()) throw Error("the training set has no templates");
    torch::Tensor sum;
    for (const auto& [subject, t] : templates_) sum = sum.defined() ? sum + t : t.clone();
    return sum / double(templates_.size());
}

}  // namespace parley::model
