#pragma once
// Audio features of a clip that arrives a piece at a time (`animate` reading a long file): the
// log-mel frames, the encoder's 30 s windows and their crossfade, the 1x1 projection and the
// silence gate's frame levels are each computed as soon as the samples they read are in, and
// the samples no later step reads are dropped. So about one window of audio (2 MB) is held
// however long the clip, and what is kept grows by the features at the mesh rate only (C floats
// per frame: 7.5 kB per second at C = 64 and 30 fps). The windows, weights and frames are the whole-clip pass's: a
// window's log-mel frames are the frames the clip's spectrogram has there (MelSpectrogram::frames), and only the last
// window, which the stream cannot place before the clip ends, waits for finish(). For the mel encoder without
// per-utterance normalisation (that needs the whole clip's mean); streamable() says whether a model qualifies.
#include <cstdint>
#include <string>
#include <vector>

#include "model/AnimatorImpl.h"
#include "model/FaceModel.h"
#include "model/MelAudioEncoder.h"
#include "model/Windowing.h"

namespace parley::model {

class FeatureStream {
public:
    static bool streamable(const FaceModelImpl& model);
    // The network runs on `device` at `precision`; `fps` is the mesh rate. `expectedSamples`
    // (0 if unknown) only scales the progress reports. Throws for a model that is not streamable.
    FeatureStream(FaceModelImpl& model, torch::Device device, hubert::Precision precision, double fps,
                  const Progress& progress = {}, std::size_t expectedSamples = 0, int64_t windowFrames50 = 1500);

    // 16 kHz mono samples, the clip's next ones; runs every window they complete.
    void push(const float* samples, std::size_t count);
    // The clip has ended: its last windows, then the features at the mesh rate. Throws
    // parley::Error naming `path` for audio under one frame long.
    AudioFeatures finish(const std::string& path);
    // The most samples held at once, to show the memory stays flat.
    std::size_t heldSamplesPeak() const { return peak_; }

private:
    // Encodes one window of the plan into held_; `total50`/`clipSamples` are -1 while the
    // clip's end is unknown.
    void runWindow(Window win, int64_t total50, int64_t clipSamples);
    // Encoder frames before `end` are final: normalise, project, and resample what they complete.
    void finalise(int64_t end);
    // Mesh frames from nextMesh_ on, as far as the final encoder frames reach (frames < 0) or up
    // to `frames` at the end of a clip of `total50` encoder frames.
    void resampleMeshFrames(int64_t frames, int64_t total50);
    void measureLevels(int64_t frames);  // frame levels up to `frames` (or as far as heard, if < 0)
    void trim();

    FaceModelImpl& model_;
    MelAudioEncoderImpl& encoder_;
    torch::Device device_;
    hubert::Precision precision_;
    double fps_;
    Progress progress_;
    std::size_t expected_;
    int64_t length_, margin_, step_;
    static constexpr int64_t kFade = 8;

    std::vector<float> samples_;  // clip samples [base_, total_)
    int64_t base_ = 0, total_ = 0;
    std::size_t nextWindow_ = 0;
    std::vector<float> held_, weightSum_;  // encoder frames [heldBase_, ...), channels each
    int64_t heldBase_ = 0, channels_ = 0;
    torch::Tensor tail50_;  // projected encoder frames [tailBase_, ...) still read
    int64_t tailBase_ = 0, nextMesh_ = 0;
    std::vector<torch::Tensor> meshPieces_;  // (1, C, n) pieces of the features at the mesh rate
    std::vector<double> levels_;             // silence gate levels of mesh frames [0, size)
    std::size_t peak_ = 0;
};

}  // namespace parley::model
