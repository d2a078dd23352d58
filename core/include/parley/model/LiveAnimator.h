#pragma once
// The live stream: 16 kHz mono audio arrives in chunks of any size (a microphone's 10-20 ms),
// and frames come out at the animation rate a fixed look-ahead behind it.
//
// Frame j is computed from the audio up to exactly j / fps + look-ahead, whatever the chunking,
// as the offline pass (Animator::animate) would compute it if the clip ended there: the
// convolutions' zero padding at a clip's end stands in for the audio not yet heard. With the
// network's full look-ahead (LiveOptions::exact) no frame sees that padding and the frames equal
// animate()'s for the same audio, given the same per-clip statistics (useClipStatistics). A live
// stream cannot know those: by default the modulation's time statistics and the silence gate's
// speech level are running estimates, started from the statistics the network was trained with.
//
// Not thread-safe: one thread pushes and receives frames; style and gains change between pushes.
#include <cstddef>
#include <memory>

#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/model/Animator.h"

namespace parley::model {

struct LiveOptions {
    double lookaheadSeconds = 0.1;  // at least one frame; more is closer to the offline result
    bool exact = false;             // wait for the network's whole look-ahead instead
    bool restInSilence = true;      // the mouth rests where the audio is silent (SilenceGate.h)
    double statisticsSeconds = 20;  // time constant of the running statistics
};

class LiveAnimator {
public:
    using FrameSink = Animator::FrameSink;  // (frames of 3N floats, first frame index, count)

    // Throws parley::Error naming the checkpoint for models that cannot stream (the HuBERT
    // encoder attends over the whole clip; utterance-normalised mel needs the whole clip too)
    // and for a template of another topology.
    LiveAnimator(const Animator& animator, const Mesh& templ, const StyleStats& style, const LiveOptions& options = {});
    ~LiveAnimator();
    LiveAnimator(const LiveAnimator&) = delete;
    LiveAnimator& operator=(const LiveAnimator&) = delete;

    void setStyle(const StyleStats& style);    // from the next frame on
    void setGains(const ElementGains& gains);  // empty = all ones
    // Use one recording's own statistics (features encoded from `audio` by the same animator)
    // instead of running estimates: what a file played live needs to match its offline result.
    void useClipStatistics(const AudioClip& audio, const AudioFeatures& features);

    // Appends samples; every frame that becomes ready goes to `sink`, in order.
    void push(const float* samples, std::size_t count, const FrameSink& sink);
    // The audio has ended: the remaining frames, as the offline pass ends a clip. Further pushes
    // are refused.
    void finish(const FrameSink& sink);

    std::size_t framesOut() const;
    std::size_t samplesIn() const;
    double fps() const;
    // The look-ahead in use: the option's, or the full one in exact mode.
    double lookaheadSeconds() const;
    // How far past a frame the network (and the silence gate) reads: the look-ahead at which
    // live frames equal offline ones.
    static double fullLookaheadSeconds(const Animator& animator);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace parley::model
