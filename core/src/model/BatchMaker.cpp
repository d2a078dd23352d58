#include "model/BatchMaker.h"

#include <algorithm>

#include "model/SpectralAugmentation.h"

namespace parley::model {

// The generator is drawn from in the order the single-process trainer always has (copies, style
// references, then each sample's crop and style starts), so runs keep their crops across versions.
BatchMaker::Plan BatchMaker::plan(const std::vector<std::size_t>& batch, std::mt19937_64& rng) const {
    const auto& clips = set_.clips();
    Plan p;
    // A clip as a step sees it: the clip itself or, with augmentation, one of its copies (the
    // clean clip is one of the copies + 1 choices). The generator is only drawn from when there
    // are copies, so a run without augmentation draws exactly what it drew before they existed.
    for (auto i : batch) {
        const PreparedClip& c = clips[i];
        Sample s{i, i, &c.input, nullptr, c.frames};
        if (!c.variants.empty()) {
            const auto k = std::uniform_int_distribution<std::size_t>(0, c.variants.size())(rng);
            if (k > 0) s = {i, i, &c.variants[k - 1].input, &c.variants[k - 1], c.variants[k - 1].frames};
        }
        p.samples.push_back(s);
    }
    p.length = p.samples[0].frames;
    for (const auto& s : p.samples) p.length = std::min(p.length, s.frames);
    if (maxCropFrames_ > 0) p.length = std::min<int64_t>(p.length, maxCropFrames_);
    if (sameSpeakerStyle_) {
        for (auto& s : p.samples) {
            const auto& same = set_.clipsOf(clips[s.clip].ref.subject);
            std::vector<std::size_t> others;
            for (auto j : same)
                if (j != s.clip) others.push_back(j);
            if (!others.empty())
                s.styleClip = others[std::uniform_int_distribution<std::size_t>(0, others.size() - 1)(rng)];
        }
    }
    p.styleLength = p.length;
    for (const auto& s : p.samples) p.styleLength = std::min(p.styleLength, clips[s.styleClip].frames);
    for (auto& s : p.samples) {
        s.start = std::uniform_int_distribution<int64_t>(0, s.frames - p.length)(rng);
        if (s.styleClip != s.clip)
            s.styleStart = std::uniform_int_distribution<int64_t>(0, clips[s.styleClip].frames - p.styleLength)(rng);
    }
    // Drawn last and only when on, so runs without them keep every crop they had.
    if (augment_.spectralEffects())
        for (auto& s : p.samples) s.spectralSeed = rng();
    return p;
}

Batch BatchMaker::build(const Plan& p, std::size_t begin, std::size_t end) const {
    const auto& clips = set_.clips();
    std::vector<torch::Tensor> inputs, targets, styles, templates, contacts;
    for (std::size_t b = begin; b < end; ++b) {
        const Sample& s = p.samples[b];
        const PreparedClip& c = clips[s.clip];
        targets.push_back(s.variant ? s.variant->motion(c.vertices, s.start, p.length)
                                    : c.vertices.narrow(0, s.start, p.length));
        auto input = cropInput(encoder_, *s.input, double(s.start) / fps_, double(p.length) / fps_);
        if (augment_.spectralEffects())
            input = applySpectralRecipe(input, drawSpectralRecipe(augment_, s.spectralSeed, int(input.size(0))));
        inputs.push_back(input);
        if (c.contact.defined())
            contacts.push_back(s.variant ? s.variant->contact(c.contact, s.start, p.length)
                                         : c.contact.narrow(0, s.start, p.length));
        templates.push_back(set_.templateOf(c.ref.subject));
        // The clip's own crop is its style reference unless another clip was drawn; every
        // reference is cut to styleLength so the stack lines up.
        const auto style =
            s.styleClip == s.clip ? targets.back() : clips[s.styleClip].vertices.narrow(0, s.styleStart, p.styleLength);
        styles.push_back(style.narrow(0, 0, std::min<int64_t>(style.size(0), p.styleLength)));
    }
    return {torch::stack(inputs),
            torch::stack(targets),
            torch::stack(styles),
            torch::stack(templates),
            p.length,
            contacts.size() == inputs.size() ? torch::stack(contacts) : torch::Tensor()};
}

}  // namespace parley::model
