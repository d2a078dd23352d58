#pragma once
// `parley-cli synth`: the synthetic talking-face corpus, in the FaceFormer layout.
//
//   DIR/wav/<subject>_<sentence>.wav            16-bit mono at espeak-ng's rate (22050 Hz)
//   DIR/vertices_npy/<subject>_<sentence>.npy   float32 (T, 3N), metres, at `fps`
//   DIR/templates/<subject>.obj                 each speaker's neutral head (same topology)
//   DIR/masks/{lips,upper,eyelids,eyes,face}.txt  comma-separated vertex indices
//   DIR/parley-corpus.json                      the description below
//
// parley-corpus.json (keys in this order; read by the dataset layer for kind = Synthetic):
//   "generator":   "parley-synth <version>"
//   "fps":         motion frame rate (number);  "sampleRate": audio rate (22050)
//   "seed":        the corpus seed;             "vertexCount": N
//   "languages":   ["en", ...];  "sentencesPerSpeaker": M
//   "splits": {"train": {"subjects": [...], "sentences": [1, Mtrain]},
//              "val":   {"subjects": [...], "sentences": [Mtrain+1, M]},
//              "test":  {"subjects": [...], "sentences": [Mtrain+1, M]}}
//       speakers are held out for val/test, and so are the sentences numbered Mtrain+1..M
//       (the last fifth): no train clip says them. Sentence numbers are the digits of
//       "sentenceNN". With fewer than 5 sentences every split uses all of them.
//   "heldOutSentences": [names of the sentences only val/test use]
//   "masks": {"lips": "masks/lips.txt", ...}
//   "engines":     ["espeak-ng", "flite", "festival"]: the speech engines speakers take in turn
//   "speakers": [{"name", "language", "engine",
//                 "voice": {"name", "variant", "pitch", "range", "rate"} (espeak-ng) or
//                          {"name", "durationStretch"} (flite: cmu_us_slt, cmu_us_rms, ...;
//                          festival: ked_diphone, cmu_us_slt_arctic_hts, kal_diphone),
//                 "identity": {...HeadIdentity fields}, "style": {...TalkingStyle fields}}]
//   "clips": [{"subject", "sentence", "text", "language", "engine", "voice", "frames", "samples",
//              "phonemes": [{"phoneme" (IPA), "startSample", "endSample", "startTime" (s)}]}]
// Files are byte-identical for the same options: no timestamps, fixed iteration order, and
// every random stream is seeded from (seed, speaker, sentence).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/Progress.h"
#include "parley/synth/SyntheticSpeaker.h"

namespace parley::synth {

struct CorpusOptions {
    std::string outDir;
    int speakers = 12;
    int sentences = 40;
    std::uint64_t seed = 1;
    std::vector<std::string> languages{"en"};  // speakers take them in turn
    // Speech engines, which speakers also take in turn: "espeak-ng" (or "espeak"), "flite" and
    // "festival" (English only: their turn for a speaker of another language goes to espeak-ng).
    std::vector<std::string> engines{"espeak-ng"};
    // Bank: every speaker says the same sentence list (like VOCASET). Composed (English only):
    // every clip gets its own sentence from SentenceComposer, so held-out sentences are new
    // and a model cannot learn the sentences by heart.
    enum class Text { Bank, Composed } text = Text::Bank;
    double fps = 30.0;
    // Seconds of digital silence (the rest pose, a "_" phoneme) before and after each clip's
    // speech, drawn per clip and side uniformly from [lo, hi]; {0, 0} = none. Real recordings
    // begin and end in silence, and a model that never heard silence opens the mouth for it.
    std::array<double, 2> silencePad{0.0, 0.0};
    // Threads that animate and write clips while espeak-ng (a global, single-threaded library)
    // speaks the next ones on the calling thread. 1 = everything on the calling thread.
    int workers = 1;
};

struct CorpusSummary {
    std::size_t clips = 0;
    std::size_t frames = 0;
    double audioSeconds = 0;
    std::size_t vertexCount = 0;
};

// Throws parley::Error for bad options (naming them) and parley::Cancelled when cancelled.
CorpusSummary generateCorpus(const CorpusOptions& options, const Progress& progress = {});

inline constexpr const char* kSynthGeneratorVersion = "parley-synth 2";

}  // namespace parley::synth
