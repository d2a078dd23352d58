#pragma once
// Phone timings of speech by PocketSphinx (its C API, Debian's 5prealpha):
//  * align(): forced alignment of a transcript. The transcript becomes a finite-state grammar
//    whose arcs are single phones: word after word in order, every dictionary pronunciation of a
//    word as a parallel path, optional silence between words. Viterbi decoding through it gives
//    phone boundaries directly, with PocketSphinx's cross-word triphone models; this version's
//    own phone-level aligner (ps_alignment, state_align_search) is not in its public headers.
//  * decode(): free phone decoding (PocketSphinx's allphone search with the model's phonetic
//    language model) when there is no transcript. Less accurate: it can confuse phones, but its
//    silences and phone classes are still usable.
// Audio is mono float at 16 kHz (parley::AudioClip::mono16k). PocketSphinx's log is captured in
// memory (its stderr chatter would bury the CLI's output); its errors are quoted in ours.
// Not thread-safe: one aligner per thread (PocketSphinx's log hook is process-wide and is
// serialised inside).
#include <memory>
#include <string>
#include <vector>

#include "parley/speech/PhoneTiming.h"
#include "parley/speech/SpeechError.h"

namespace parley::speech {

// A transcript whose forced alignment scores below this (mean nats per speech frame, relative to
// the best senone) is rejected as not matching the audio. Measured on the ten LibriVox and cards
// recordings of pocketsphinx-testdata: the right transcript scores -1.0 to -2.0 (-2.5 with
// white noise at 10 dB SNR); one or two wrong words in eight -1.9 to -2.6 (accepted: the rest
// still aligns); an unrelated sentence -4.2 to -6.4, or no alignment at all.
inline constexpr double kMinAlignmentScore = -2.8;
// Audio whose loudest 25 ms stays below this (dBFS) holds no speech to align.
inline constexpr double kSilenceDbfs = -50.0;

class PhoneAligner {
public:
    // Loads the acoustic model for `language` ("en", or a model name such as "en-us"). Throws
    // SpeechError (UnsupportedLanguage) when none is installed, (DecoderFailure) when it fails
    // to load.
    explicit PhoneAligner(const std::string& language = "en");
    ~PhoneAligner();
    PhoneAligner(const PhoneAligner&) = delete;
    PhoneAligner& operator=(const PhoneAligner&) = delete;

    const std::string& modelName() const;
    // The score below which align() reports TranscriptMismatch (default kMinAlignmentScore).
    // Synthetic voices score lower than human ones with the right transcript (espeak-ng's
    // -3.3 to -4.6 on the corpus), so measuring a corpus whose texts are known lowers it.
    void setMinimumScore(double score);

    // Forced alignment. `source` names the audio in error messages. Throws SpeechError:
    // NoSpeech (silence), UnknownWords (naming them), TranscriptMismatch (no path through the
    // grammar even with a wider search beam, or a score below the minimum; the message gives
    // the score).
    PhoneAlignment align(const std::vector<float>& mono16k, const std::string& transcript,
                         const std::string& source = {});
    // Free phone decoding. Throws SpeechError NoSpeech for silence or when only silence/noise
    // is decoded.
    PhoneAlignment decode(const std::vector<float>& mono16k, const std::string& source = {});

    // The transcript's words as looked up: lower case, punctuation removed (apostrophes kept),
    // Sphinx markup dropped ("<s>", "</s>", "<sil>", a trailing "(utterance-id)").
    static std::vector<std::string> transcriptWords(const std::string& transcript);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace parley::speech
