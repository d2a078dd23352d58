// parley-cli synth: writes the synthetic talking-face corpus (procedural heads driven by
// espeak-ng phoneme timings) in the FaceFormer layout.
#include <chrono>
#include <iostream>
#include <sstream>
#include <thread>

#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/synth/CorpusGenerator.h"
#include "parley/synth/SentenceBank.h"

namespace {

using namespace parley;

const char* kUsage = R"(usage: parley-cli synth --out DIR [--speakers K] [--sentences M] [--seed S]
                        [--languages en,de,...] [--engines espeak,flite,festival] [--text bank|composed]
                        [--fps 30] [--silence-pad LO,HI] [--jobs N]
                        [--quiet]

Generates Parley's synthetic 4D speech corpus: K speakers with their own procedural head
(identity), talking style (mouth amplitude, asymmetry, articulation, brow activity, blink
rate, resting expression) and espeak-ng voice each say M sentences. Mouth motion follows
espeak-ng's phoneme events (coarticulated visemes); brows and blinks run independently of
the jaw. The same options always give byte-identical files.

  --out DIR           output folder (created); existing files of the same names are replaced
  --speakers K        number of speakers (default 12)
  --sentences M       sentences per speaker (default 40; with --text bank at most the
                      language's list)
  --seed S            random seed (default 1)
  --languages LIST    comma-separated espeak-ng languages; speakers take them in turn
                      (default en; available: %LANGS%)
  --engines LIST      comma-separated speech engines, taken by speakers in turn: espeak
                      (espeak-ng, default) and flite (voices built from recordings of real
                      speakers: cmu_us_slt, cmu_us_rms, cmu_us_awb, cmu_us_kal16) and
                      festival (its installed voices of ked_diphone, cmu_us_slt_arctic_hts,
                      kal_diphone; Debian festvox-kdlpc16k, festvox-us-slt-hts). flite and
                      festival speak English only: a non-English speaker's turn stays with
                      espeak-ng
  --text SOURCE       bank: all speakers say the same sentence list (default);
                      composed: every clip its own sentence from an English grammar, so
                      held-out sentences are new (English only; what the default model
                      trains on)
  --fps F             motion frame rate (default 30)
  --silence-pad LO,HI seconds of silence (rest pose) before and after each clip's speech,
                      drawn per clip and side from [LO, HI] (default 0: none; the default
                      model's corpus uses 0.2,0.8, so the model learns to rest in silence)
  --jobs N            threads (default: all cores); espeak-ng speaks on one, the others
                      animate and write clips
  --quiet             no progress output

Writes wav/<subject>_<sentence>.wav (22050 Hz), vertices_npy/<subject>_<sentence>.npy
(T x 3N float32, metres), templates/<subject>.obj, masks/<region>.txt and
parley-corpus.json (splits with held-out speakers and sentences, every speaker's
parameters, every clip's text and phoneme timings).

example:
  parley-cli synth --out corpus --speakers 12 --sentences 40 --seed 1 --languages en,de,fr,es)";

std::string usage() {
    std::string text = kUsage, langs;
    for (const auto& l : synth::sentenceLanguages()) langs += (langs.empty() ? "" : ", ") + l;
    text.replace(text.find("%LANGS%"), 7, langs);
    return text;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items;
    std::istringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) items.push_back(item);
    return items;
}

int run(cli::Arguments& args) {
    synth::CorpusOptions o;
    o.outDir = args.required("out");
    o.speakers = int(args.atLeast("speakers", 12, 1));
    o.sentences = int(args.atLeast("sentences", 40, 1));
    const long seed = args.integer("seed", 1);
    if (seed < 0) throw Error("option --seed must not be negative");
    o.seed = std::uint64_t(seed);
    o.languages = splitList(args.option("languages", "en"));
    o.engines = splitList(args.option("engines", "espeak"));
    const std::string text = args.option("text", "bank");
    if (text != "bank" && text != "composed")
        throw Error("option --text must be 'bank' or 'composed', got '" + text + "'");
    o.text = text == "composed" ? synth::CorpusOptions::Text::Composed : synth::CorpusOptions::Text::Bank;
    o.fps = args.positive("fps", 30.0);
    const std::vector<double> pad = args.numbers("silence-pad", {0.0});
    if (pad.size() > 2) throw Error("option --silence-pad must be SECONDS or LO,HI seconds (e.g. 0.2,0.8)");
    o.silencePad = {pad.front(), pad.back()};  // the range itself is checked with the other options
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    o.workers = args.threads("jobs");  // capped at the hardware, like --threads
    if (o.workers == 0) o.workers = int(cores);
    const bool quiet = args.flag("quiet");
    args.finish();

    const auto start = std::chrono::steady_clock::now();
    int lastPercent = -1;
    Progress progress(
        [&](double fraction, const std::string& message) {
            const int percent = int(fraction * 100);
            if (quiet || percent == lastPercent) return;
            lastPercent = percent;
            std::cerr << "\r[" << percent << "%] " << message << "          " << std::flush;
        },
        nullptr);
    const auto summary = synth::generateCorpus(o, progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!quiet) std::cerr << "\n";
    std::cout << "wrote " << summary.clips << " clips (" << summary.frames << " frames, " << summary.audioSeconds
              << " s of speech, " << summary.vertexCount << " vertices) to " << o.outDir << " in " << seconds << " s\n";
    return 0;
}

const cli::RegisterCommand reg{
    {"synth", "generate the synthetic talking-face corpus (espeak-ng + procedural heads)", usage(), run}};

}  // namespace
