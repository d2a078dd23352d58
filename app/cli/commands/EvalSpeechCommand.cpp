// parley-cli eval-speech: lip metrics of the model's animation against the phones of the audio
// (issue 11's "measure first"). Human recordings get their phones from PocketSphinx (forced
// alignment of a transcript, or phone decoding without one); the synthetic corpus has its exact
// phoneme timings, and its ground-truth motion gives the target figures.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "CommandRegistry.h"
#include "DeviceOption.h"
#include "ResourcePaths.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Audio.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"
#include "parley/speech/CorpusPhones.h"
#include "parley/speech/LipMetricsTable.h"
#include "parley/speech/LoudnessEnvelope.h"
#include "parley/speech/PhoneAligner.h"

namespace {

namespace fs = std::filesystem;
using namespace parley;
using namespace parley::speech;

// TEXT, or a FILE holding it. A Sphinx transcription file (lines "<s> words </s> (id)") gives
// the line whose id is the audio file's stem, so one file serves a whole folder of recordings.
std::string transcriptFor(const std::string& spec, const std::string& audioPath) {
    std::error_code ec;
    if (!fs::is_regular_file(spec, ec)) return spec;
    std::ifstream in(spec);
    if (!in) throw Error(spec, "cannot open transcript");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
    if (lines.size() == 1) return lines[0];
    const std::string id = "(" + fs::path(audioPath).stem().string() + ")";
    for (const auto& line : lines) {
        const auto end = line.find_last_not_of(" \t\r");
        if (end != std::string::npos && end + 1 >= id.size() && line.compare(end + 1 - id.size(), id.size(), id) == 0)
            return line;
    }
    if (lines.empty()) throw Error(spec, "the transcript is empty");
    throw Error(spec, "has " + std::to_string(lines.size()) + " lines and none ends with " + id +
                          " (one transcript per file, or Sphinx transcription lines ending in (utterance-id))");
}

LipGeometry geometryFor(const std::string& lipVertices, std::size_t vertices) {
    if (!lipVertices.empty()) return parseLipGeometry(lipVertices);
    LipGeometry g = proceduralHeadLipGeometry();
    if (vertices != g.vertexCount)
        throw Error("the mesh has " + std::to_string(vertices) + " vertices, not the procedural head's " +
                    std::to_string(g.vertexCount) + ": give its lip vertices with --lip-vertices");
    return g;
}

void progress(std::size_t i, std::size_t n, const std::string& what) {
    std::cerr << "[" << i + 1 << "/" << n << "] " << what << "\n";
}

struct Output {
    std::vector<LipMetricsRow> rows, clips;
    std::vector<std::pair<std::string, std::string>> info;
};

void report(const Output& out, bool markdown, const std::string& jsonPath) {
    std::cout << formatLipMetricsTable(out.rows, markdown);
    if (!jsonPath.empty()) {
        writeLipMetricsJson(jsonPath, out.info, out.rows, out.clips);
        std::cerr << "wrote " << jsonPath << "\n";
    }
}

// The phones as an Audacity label track (start, end, label; seconds, tab-separated), so the
// alignment can be checked by ear against the recording.
void writePhoneLabels(const std::string& dir, const std::string& audioPath, const std::vector<PhoneSpan>& phones) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    std::string labels;
    char line[128];
    for (const PhoneSpan& p : phones) {
        std::snprintf(line, sizeof line, "%.3f\t%.3f\t", p.start, p.end);
        labels += line + p.phone + '\n';
    }
    writeFileAtomically((fs::path(dir) / (fs::path(audioPath).stem().string() + ".phones.txt")).string(), labels);
}

Output evalRecordings(const std::vector<std::string>& audio, const std::vector<std::string>& transcripts,
                      model::Animator& animator, const std::string& language, const std::string& lipVertices,
                      const std::string& phonesDir, bool skipUnaligned) {
    if (!transcripts.empty() && transcripts.size() != 1 && transcripts.size() != audio.size())
        throw Error("give one --transcript per --audio (" + std::to_string(audio.size()) +
                    "), or one transcription file for all");
    PhoneAligner aligner(language);
    const Mesh& templ = animator.defaultTemplate();
    const LipGeometry geometry = geometryFor(lipVertices, templ.vertexCount());
    const auto style = animator.neutralStyle();
    Output out;
    std::vector<LipMetricsReport> all;
    std::vector<std::string> skipped;
    for (std::size_t i = 0; i < audio.size(); ++i) {
        const AudioClip clip = loadAudio(audio[i]);
        PhoneAlignment phones;
        if (transcripts.empty()) {
            phones = aligner.decode(clip.mono16k, audio[i]);
            progress(i, audio.size(),
                     audio[i] + ": " + std::to_string(phones.phones.size()) + " phones decoded (no transcript)");
        } else {
            const std::string text = transcriptFor(transcripts.size() == 1 ? transcripts[0] : transcripts[i], audio[i]);
            try {
                phones = aligner.align(clip.mono16k, text, audio[i]);
            } catch (const SpeechError& e) {
                // A batch of prompts has the odd clip whose text the aligner cannot use (a word
                // not in its dictionary, a transcript that does not match): say so, score the rest.
                if (!skipUnaligned) throw;
                skipped.push_back(e.what());
                std::cerr << "  skipped: " << e.what() << "\n";
                continue;
            }
            char score[32];
            std::snprintf(score, sizeof score, "%.2f", phones.scorePerSpeechFrame);
            progress(i, audio.size(),
                     audio[i] + ": " + std::to_string(phones.words.size()) + " words, " +
                         std::to_string(phones.phones.size()) + " phones aligned (score " + score + ")");
        }
        if (!phonesDir.empty()) writePhoneLabels(phonesDir, audio[i], phones.phones);
        const VertexSequence sequence = animator.animate(clip, style, templ);
        const auto envelope = loudnessEnvelope(clip.mono16k, kModelSampleRate, sequence.fps, sequence.frames);
        all.push_back(computeLipMetrics(sequence, templ.positions, geometry, phones.phones, envelope));
        out.clips.push_back({fs::path(audio[i]).stem().string(), all.back()});
    }
    if (all.empty()) throw Error("no recording could be aligned (" + std::to_string(skipped.size()) + " skipped)");
    out.rows = out.clips;
    if (all.size() > 1) out.rows.push_back({"all (" + std::to_string(all.size()) + " clips)", combineLipMetrics(all)});
    if (!skipped.empty())
        std::cerr << "note: " << skipped.size() << " of " << audio.size()
                  << " recordings skipped (--skip-unaligned), listed above\n";
    out.info = {{"mode", "recordings"},
                {"phones", transcripts.empty() ? "PocketSphinx phone decoding" : "PocketSphinx forced alignment"},
                {"acousticModel", aligner.modelName()},
                {"style", "neutral (the checkpoint's)"}};
    if (!skipped.empty()) out.info.push_back({"skipped (not aligned)", std::to_string(skipped.size())});
    return out;
}

Output evalCorpus(const std::string& dataDir, Split split, const std::string& splitName, model::Animator* animator,
                  bool align, const std::string& language, const std::string& lipVertices) {
    const Dataset data = Dataset::open(dataDir);
    if (data.kind() != DatasetKind::Synthetic)
        throw Error(dataDir, "is a " + data.kindName() +
                                 " dataset; exact phone timings come only with Parley's synthetic corpus "
                                 "(for other data use --audio with --transcript)");
    const auto timings = readCorpusPhones(dataDir);
    const auto& clips = data.splits().get(split);
    if (clips.empty()) throw Error(dataDir, "the " + splitName + " split has no clips");
    const LipGeometry geometry = geometryFor(lipVertices, data.vertexCount());
    std::unique_ptr<PhoneAligner> aligner;
    if (align) {
        aligner = std::make_unique<PhoneAligner>(language);
        // The corpus' texts are what was said: any alignment found is taken, however badly
        // espeak-ng's voice scores against a model of human speech.
        aligner->setMinimumScore(-std::numeric_limits<double>::infinity());
    }
    const auto style = animator ? animator->neutralStyle() : model::StyleStats{};
    std::vector<LipMetricsReport> truthExact, modelExact, truthAligned, modelAligned;
    Output out;
    std::size_t misaligned = 0;
    double scores = 0;
    for (std::size_t i = 0; i < clips.size(); ++i) {
        const ClipRef& c = clips[i];
        const std::string key = fs::path(c.audioPath).stem().string();
        const auto it = timings.find(key);
        if (it == timings.end()) throw Error(dataDir, "clip " + key + " has no phoneme timings in parley-corpus.json");
        progress(i, clips.size(), key);
        const AudioClip audio = loadAudio(c.audioPath);
        const VertexSequence truth = data.loadVertices(c);
        const std::vector<float>& rest = data.templateOf(c.subject).positions;
        const auto envelope = loudnessEnvelope(audio.mono16k, kModelSampleRate, truth.fps, truth.frames);
        truthExact.push_back(computeLipMetrics(truth, rest, geometry, it->second.phones, envelope));
        out.clips.push_back({key + " ground truth", truthExact.back()});
        VertexSequence predicted;
        if (animator) {
            predicted = animator->animate(audio, style, data.templateOf(c.subject));
            modelExact.push_back(computeLipMetrics(predicted, rest, geometry, it->second.phones, envelope));
            out.clips.push_back({key + " model", modelExact.back()});
        }
        if (!aligner) continue;
        try {
            const auto aligned = aligner->align(audio.mono16k, it->second.text, c.audioPath);
            scores += aligned.scorePerSpeechFrame;
            truthAligned.push_back(computeLipMetrics(truth, rest, geometry, aligned.phones, envelope));
            if (animator)
                modelAligned.push_back(computeLipMetrics(predicted, rest, geometry, aligned.phones, envelope));
        } catch (const SpeechError& e) {
            ++misaligned;
            std::cerr << "  not aligned: " << e.what() << "\n";
        }
    }
    const std::string n = " (" + std::to_string(clips.size()) + " clips)";
    out.rows.push_back({"ground truth, exact timings" + n, combineLipMetrics(truthExact)});
    if (animator) out.rows.push_back({"model, exact timings" + n, combineLipMetrics(modelExact)});
    if (aligner) {
        const std::string m = " (" + std::to_string(truthAligned.size()) + " clips)";
        out.rows.push_back({"ground truth, PocketSphinx timings" + m, combineLipMetrics(truthAligned)});
        if (animator) out.rows.push_back({"model, PocketSphinx timings" + m, combineLipMetrics(modelAligned)});
        if (!truthAligned.empty())
            std::cerr << "PocketSphinx alignment score: " << scores / double(truthAligned.size())
                      << " nats per speech frame on average (human speech with its transcript: -1 to -2)\n";
        if (misaligned)
            std::cerr << "note: " << misaligned
                      << " clip(s) could not be aligned and are left out of the aligned rows\n";
    }
    out.info = {{"mode", "corpus"}, {"data", dataDir}, {"split", splitName}, {"style", "neutral (the checkpoint's)"}};
    return out;
}

int runEvalSpeech(cli::Arguments& args) {
    const auto audio = args.repeated("audio");
    const auto transcripts = args.repeated("transcript");
    const std::string dataDir = args.option("data", "");
    const std::string splitName = args.option("split", "test");
    const std::string modelPath = args.option("model", "");
    const std::string language = args.option("language", "en");
    const std::string jsonPath = args.option("json", "");
    const std::string lipVertices = args.option("lip-vertices", "");
    const std::string hubert = args.option("hubert", "");
    const std::string device = parley::cli::deviceOption(args);
    const std::string phonesDir = args.option("phones", "");
    const bool align = args.flag("align");
    const bool noModel = args.flag("no-model");
    const bool markdown = args.flag("markdown");
    const bool keepSilenceMotion = args.flag("keep-silence-motion");
    const bool skipUnaligned = args.flag("skip-unaligned");
    const int threads = args.threads();
    args.finish();
    if (audio.empty() == dataDir.empty()) throw Error("give --audio WAV (repeatable) or --data CORPUS, not both");
    if (!dataDir.empty() && !transcripts.empty())
        throw Error("--transcript goes with --audio; the corpus has its own texts");
    if (!phonesDir.empty() && !dataDir.empty())
        throw Error("--phones goes with --audio (the corpus' phones are in its parley-corpus.json)");
    if (skipUnaligned && transcripts.empty())
        throw Error("--skip-unaligned goes with --audio and --transcript (it skips what cannot be aligned)");
    if (noModel && dataDir.empty())
        throw Error("--no-model goes with --data (recordings have no ground truth to measure)");
    Split split = Split::Test;
    if (splitName == "val") split = Split::Val;
    else if (splitName == "train") split = Split::Train;
    else if (splitName != "test") throw Error("--split must be test, val or train, not '" + splitName + "'");

    model::setComputeThreads(threads);
    std::unique_ptr<model::Animator> animator;
    std::string checkpoint;
    if (!noModel) {
        checkpoint = modelPath.empty() ? cli::defaultModelPath() : modelPath;
        animator = std::make_unique<model::Animator>(checkpoint, hubert, device);
        animator->setRestInSilence(!keepSilenceMotion);
    }
    Output out = dataDir.empty()
                     ? evalRecordings(audio, transcripts, *animator, language, lipVertices, phonesDir, skipUnaligned)
                     : evalCorpus(dataDir, split, splitName, animator.get(), align, language, lipVertices);
    if (animator) out.info.push_back({"model", checkpoint});
    if (animator && keepSilenceMotion) out.info.push_back({"silence gate", "off (--keep-silence-motion)"});
    report(out, markdown, jsonPath);
    return 0;
}

const cli::RegisterCommand reg{
    {"eval-speech", "lip metrics of the animation against the phones of the audio (human speech or the corpus)",
     "usage: parley-cli eval-speech --audio WAV [--audio WAV ...] [--transcript TEXT|FILE ...] [options]\n"
     "       parley-cli eval-speech --data CORPUS [--split test] [--align] [options]\n"
     "\n"
     "Animates speech with a model (neutral style, the checkpoint's template) and measures the lips\n"
     "against the phones: p b m closed, lips as closed at other speech frames (closure's false alarms),\n"
     "f v lower lip at the upper lip, uw w ow mouth narrowed, open vowels opened wider than the speech\n"
     "median, the lip gap's correlation with loudness, and how far\n"
     "lips and jaw stand open in silence as a share of how far speech opens them (definitions:\n"
     "core/include/parley/speech/LipMetrics.h; docs/model-evaluation.md#real-speech).\n"
     "\n"
     "Recordings: phones by PocketSphinx forced alignment of the transcript, or its phone decoder\n"
     "without one (less accurate). A transcript is TEXT or a FILE; a Sphinx transcription file with\n"
     "lines ending in (utterance-id) serves every recording whose file stem is an id.\n"
     "Corpus (Parley's synthetic one): the split's clips with their exact phoneme timings, for the\n"
     "ground-truth motion (the target) and the model; --align adds rows with PocketSphinx's timings of\n"
     "the same clips, to see what the aligner changes.\n"
     "\n"
     "options:\n"
     "  --audio FILE          a recording (repeatable; any format and rate libsndfile reads)\n"
     "  --transcript T        its transcript: text or a file (one, or one per --audio)\n"
     "  --language L          PocketSphinx acoustic model language (default en; what is installed counts)\n"
     "  --data DIR            a corpus made by `parley-cli synth`\n"
     "  --split S             test (default) | val | train\n"
     "  --align               corpus: also measure with PocketSphinx's alignment of the clip texts\n"
     "  --no-model            corpus: the ground truth only\n"
     "  --model CKPT          checkpoint (default: the bundled default model)\n"
     "  --lip-vertices LIST   UPPER,LOWER,LEFT_CORNER,RIGHT_CORNER,CHIN,SKULL_ANCHOR vertex indices for\n"
     "                        topologies other than the procedural head's\n"
     "  --json FILE           also write every row and clip as JSON\n"
     "  --markdown            print the table as Markdown\n"
     "  --phones DIR          recordings: also write each one's phones as DIR/<stem>.phones.txt, an\n"
     "                        Audacity label track (start, end, phone), to check the alignment by ear\n"
     "  --skip-unaligned      recordings: skip (and list) those whose transcript cannot be aligned (a\n"
     "                        word not in the dictionary, a transcript that does not match) instead of\n"
     "                        stopping at the first; the rest are scored\n"
     "  --keep-silence-motion the network's own motion in silence, without the rest-in-silence gate that\n"
     "                        `animate` applies by default (to measure the model itself)\n"
     "  --hubert DIR|FILE     HuBERT weights, for checkpoints with the hubert audio encoder\n"
     "  --threads N           compute threads (default: all cores)\n"
     "  --device D            auto | cpu | cuda | cuda:N (default auto: CUDA when libtorch has it)\n",
     runEvalSpeech}};

}  // namespace
