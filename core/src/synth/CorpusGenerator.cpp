#include "parley/synth/CorpusGenerator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "parley/base/AtomicFile.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/synth/FaceAnimator.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/Festival.h"
#include "parley/synth/Flite.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/Random.h"
#include "parley/synth/SentenceBank.h"
#include "parley/synth/SentenceComposer.h"

namespace parley::synth {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct ClipJob {
    std::size_t index = 0;  // position in the corpus order (speaker-major)
    int speaker = 0, sentence = 0;
    Utterance utterance;
};

struct ClipRecord {
    std::string subject, sentence, text, language, engine, voice;
    std::size_t frames = 0, samples = 0;
    std::vector<PhonemeEvent> phonemes;
    int sampleRate = 0;
};

std::string sentenceName(int i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "sentence%02d", i + 1);
    return buf;
}

void validate(const CorpusOptions& o) {
    if (o.outDir.empty()) throw Error("synth: no output folder given");
    if (o.speakers < 1 || o.speakers > 999)
        throw Error("synth: --speakers must be 1..999, got " + std::to_string(o.speakers));
    if (o.sentences < 1) throw Error("synth: --sentences must be at least 1");
    if (!(o.fps >= 1 && o.fps <= 240)) throw Error("synth: --fps must be in 1..240");
    if (!(o.silencePad[0] >= 0 && o.silencePad[0] <= o.silencePad[1] && o.silencePad[1] <= 10))
        throw Error("synth: --silence-pad must be LO,HI seconds with 0 <= LO <= HI <= 10");
    if (o.languages.empty()) throw Error("synth: no languages given");
    if (o.engines.empty()) throw Error("synth: no speech engines given");
    for (const std::string& engine : o.engines)
        if (engine != "espeak-ng" && engine != "espeak" && engine != "flite" && engine != "festival")
            throw Error("synth: unknown speech engine '" + engine + "' (expected espeak, flite or festival)");
        else if (engine == "festival" && FestivalEngine::voiceNames().empty())
            throw Error("synth: --engines festival: " + FestivalEngine::missingReason());
    for (const std::string& language : o.languages) {
        const auto& list = sentencesFor(language);  // throws for unknown languages
        if (o.text == CorpusOptions::Text::Composed && language != "en")
            throw Error("synth: composed sentences are English only (got language '" + language + "')");
        if (o.text == CorpusOptions::Text::Bank && int(list.size()) < o.sentences)
            throw Error("synth: language '" + language + "' has " + std::to_string(list.size()) + " sentences, " +
                        std::to_string(o.sentences) + " requested");
        if (!EspeakEngine::instance().hasVoice(language))
            throw Error("synth: espeak-ng has no voice for language '" + language + "'");
    }
}

// The speaker's template: the face at rest with the expression it keeps while talking (resting
// smile, brow height), as a scanned neutral face would show it. Motion relative to it is then
// speech and talking-style dynamics, which a style reference clip (with its own mean removed,
// the paper's Eq. 1) can convey; a constant offset from a neutral face it could not.
Mesh restFace(const HeadModel& head, const FaceRig& rig, const TalkingStyle& style) {
    RigControls rest;
    rest.smile = style.restingSmile;
    rest.browRaise = style.restingBrow;
    rest.mouthAsymmetry = style.asymmetry;
    Mesh mesh = head.mesh;
    mesh.positions = rig.evaluate(rest);
    return mesh;
}

// The sentence of every clip, in clip order (speaker-major).
std::vector<std::string> clipTexts(const CorpusOptions& o, const std::vector<SyntheticSpeaker>& speakers) {
    std::vector<std::string> texts;
    std::set<std::string> used;
    for (int s = 0; s < o.speakers; ++s)
        for (int i = 0; i < o.sentences; ++i) {
            if (o.text == CorpusOptions::Text::Bank) {
                texts.push_back(sentencesFor(speakers[s].voice.language)[i]);
                continue;
            }
            std::string text;
            for (std::uint64_t attempt = 0; text.empty() || used.count(text); ++attempt)
                text = composeSentence(mixSeed(o.seed, hashTag("text"), std::uint64_t(s) * 1000 + i, attempt));
            used.insert(text);
            texts.push_back(text);
        }
    return texts;
}

// Adds `lead` and `trail` samples of silence around the speech, as pauses ("_"); a pause the
// engine already put at either end is lengthened instead.
Utterance withSilence(Utterance u, long lead, long trail) {
    if (lead > 0) {
        u.samples.insert(u.samples.begin(), std::size_t(lead), 0.0f);
        for (PhonemeEvent& e : u.phonemes) {
            e.start += lead;
            e.end += lead;
        }
        if (!u.phonemes.empty() && u.phonemes.front().phoneme == "_") u.phonemes.front().start = 0;
        else u.phonemes.insert(u.phonemes.begin(), PhonemeEvent{"_", 0, lead});
    }
    if (trail > 0) {
        const long end = long(u.samples.size());
        u.samples.resize(u.samples.size() + std::size_t(trail), 0.0f);
        if (!u.phonemes.empty() && u.phonemes.back().phoneme == "_") u.phonemes.back().end = end + trail;
        else u.phonemes.push_back(PhonemeEvent{"_", end, end + trail});
    }
    return u;
}

// Animates one clip and writes its audio and vertices.
ClipRecord renderClip(const ClipJob& job, const SyntheticSpeaker& speaker, const FaceRig& rig, const CorpusOptions& o,
                      const std::string& text) {
    ClipRecord r;
    r.subject = speaker.name;
    r.sentence = sentenceName(job.sentence);
    r.text = text;
    r.language = speaker.voice.language;
    r.engine = speaker.engine;
    r.voice = speaker.engine == "espeak-ng" ? speaker.voice.espeakName() : speaker.engineVoice;
    // Its own stream, so padding leaves every other draw of the clip as it was.
    Rng padRng(mixSeed(o.seed, hashTag("silence-pad"), std::uint64_t(job.speaker), std::uint64_t(job.sentence)));
    auto padSamples = [&] {
        return std::lround(padRng.uniform(o.silencePad[0], o.silencePad[1]) * job.utterance.sampleRate);
    };
    const long lead = padSamples(), trail = padSamples();  // 0 without --silence-pad
    const Utterance utterance = withSilence(job.utterance, lead, trail);
    r.sampleRate = utterance.sampleRate;
    r.phonemes = utterance.phonemes;
    const std::size_t frames = framesFor(utterance.samples.size(), utterance.sampleRate, o.fps);
    // Pad the audio with silence to exactly the motion's duration.
    std::vector<float> audio = utterance.samples;
    audio.resize(std::size_t(std::llround(frames * double(utterance.sampleRate) / o.fps)), 0.0f);
    r.frames = frames;
    r.samples = audio.size();

    Rng rng(mixSeed(o.seed, hashTag("clip"), std::uint64_t(job.speaker), std::uint64_t(job.sentence)));
    const auto controls = animateUtterance(utterance, speaker.style, o.fps, frames, rng);
    VertexSequence seq(frames, rig.head().rest.size(), o.fps);
    for (std::size_t f = 0; f < frames; ++f) rig.evaluate(controls[f], seq.frame(f));

    const std::string stem = r.subject + "_" + r.sentence;
    writeWav((fs::path(o.outDir) / "wav" / (stem + ".wav")).string(), audio, utterance.sampleRate);
    writeSequenceNpy((fs::path(o.outDir) / "vertices_npy" / (stem + ".npy")).string(), seq);
    return r;
}

// Speakers take the engines in turn; a flite or festival speaker takes that engine's voices in
// turn. Both speak English only, so a speaker of another language whose turn is theirs stays
// with espeak-ng.
void assignEngine(SyntheticSpeaker& speaker, const std::string& engine, std::map<std::string, int>& turns) {
    if ((engine != "flite" && engine != "festival") || speaker.voice.language != "en") return;
    const auto& voices = engine == "flite" ? FliteEngine::voiceNames() : FestivalEngine::voiceNames();
    speaker.engine = engine;
    speaker.engineVoice = voices[std::size_t(turns[engine]++) % voices.size()];
}

Json fieldsJson(const std::vector<std::pair<std::string, double>>& fields) {
    Json j = Json::object();
    for (const auto& [name, value] : fields) j[name] = value;
    return j;
}

}  // namespace

CorpusSummary generateCorpus(const CorpusOptions& o, const Progress& progress) {
    validate(o);
    const fs::path root(o.outDir);
    std::error_code ec;
    for (const char* sub : {"wav", "vertices_npy", "templates", "masks"}) {
        fs::create_directories(root / sub, ec);
        if (ec) throw Error((root / sub).string(), "cannot create folder (" + ec.message() + ")");
    }

    // Speakers, their heads and rigs.
    std::vector<SyntheticSpeaker> speakers;
    std::vector<std::unique_ptr<HeadModel>> heads;
    std::vector<std::unique_ptr<FaceRig>> rigs;
    std::map<std::string, int> engineTurns;
    for (int s = 0; s < o.speakers; ++s) {
        progress.checkCancelled();
        speakers.push_back(makeSpeaker(o.seed, s, o.languages[s % o.languages.size()]));
        assignEngine(speakers.back(), o.engines[s % o.engines.size()], engineTurns);
        heads.push_back(std::make_unique<HeadModel>(buildHead(speakers.back().identity)));
        rigs.push_back(std::make_unique<FaceRig>(*heads.back()));
        writeMesh((root / "templates" / (speakers.back().name + ".obj")).string(),
                  restFace(*heads.back(), *rigs.back(), speakers.back().style));
    }
    progress.report(0.02, "built " + std::to_string(o.speakers) + " heads");

    // Masks address vertices by index, the same for every speaker: made on the average head.
    const HeadModel average = buildHead(HeadIdentity{});
    const auto masks = headRegionMasks(average);
    for (const auto& [name, indices] : masks) writeIndexList((root / "masks" / (name + ".txt")).string(), indices);

    const std::size_t total = std::size_t(o.speakers) * o.sentences;
    std::vector<ClipRecord> records(total);
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr failure;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<ClipJob> queue;
    bool finished = false;
    const std::size_t maxQueued = 4;

    const auto texts = clipTexts(o, speakers);
    auto process = [&](const ClipJob& job) {
        records[job.index] = renderClip(job, speakers[job.speaker], *rigs[job.speaker], o, texts[job.index]);
        ++done;
    };
    auto worker = [&] {
        for (;;) {
            ClipJob job;
            {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return !queue.empty() || finished; });
                if (queue.empty()) return;
                job = std::move(queue.front());
                queue.pop_front();
            }
            changed.notify_all();
            try {
                if (!failed) process(job);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!failure) failure = std::current_exception();
                failed = true;
            }
        }
    };
    const int threads = std::max(0, o.workers - 1);
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    auto stopPool = [&] {
        {
            std::lock_guard<std::mutex> lock(mutex);
            finished = true;
        }
        changed.notify_all();
        for (auto& t : pool) t.join();
        pool.clear();
    };

    try {
        EspeakEngine& espeak = EspeakEngine::instance();
        for (std::size_t i = 0; i < total && !failed; ++i) {
            progress.checkCancelled();
            ClipJob job;
            job.index = i;
            job.speaker = int(i / o.sentences);
            job.sentence = int(i % o.sentences);
            const SyntheticSpeaker& sp = speakers[job.speaker];
            if (sp.engine == "flite")
                job.utterance =
                    FliteEngine::instance().speak(texts[i], sp.engineVoice, sp.durationStretch(), espeak.sampleRate());
            else if (sp.engine == "festival")
                job.utterance =
                    FestivalEngine::speak(texts[i], sp.engineVoice, sp.durationStretch(), espeak.sampleRate());
            else job.utterance = espeak.speak(texts[i], sp.voice);
            if (threads == 0) {
                process(job);
            } else {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return queue.size() < maxQueued || failed; });
                queue.push_back(std::move(job));
                lock.unlock();
                changed.notify_all();
            }
            progress.report(0.02 + 0.96 * double(done) / total,
                            "clip " + std::to_string(done.load()) + " of " + std::to_string(total));
        }
    } catch (...) {
        failed = true;
        stopPool();
        throw;
    }
    stopPool();
    if (failure) std::rethrow_exception(failure);

    // The description.
    const int heldOut = o.sentences >= 5 ? std::max(1, o.sentences / 5) : 0;
    const int trainSentences = o.sentences - heldOut;
    int nVal = 0, nTest = 0;
    if (o.speakers >= 3) nVal = nTest = std::max(1, int(std::lround(o.speakers / 6.0)));
    else if (o.speakers == 2) nTest = 1;
    Json trainSubjects = Json::array(), valSubjects = Json::array(), testSubjects = Json::array();
    for (int s = 0; s < o.speakers; ++s) {
        if (s < o.speakers - nVal - nTest) trainSubjects.push_back(speakers[s].name);
        else if (s < o.speakers - nTest) valSubjects.push_back(speakers[s].name);
        else testSubjects.push_back(speakers[s].name);
    }
    const Json trainRange = Json::array({1, trainSentences});
    const Json heldRange = heldOut > 0 ? Json::array({trainSentences + 1, o.sentences}) : Json::array({1, o.sentences});

    Json doc = Json::object();
    doc["generator"] = kSynthGeneratorVersion;
    doc["fps"] = o.fps;
    doc["sampleRate"] = EspeakEngine::instance().sampleRate();
    doc["seed"] = o.seed;
    doc["vertexCount"] = average.rest.size();
    doc["languages"] = o.languages;
    Json engines = Json::array();
    for (const std::string& e : o.engines) engines.push_back(e == "espeak" ? "espeak-ng" : e);
    doc["engines"] = engines;
    if (o.silencePad[1] > 0) doc["silencePad"] = Json::array({o.silencePad[0], o.silencePad[1]});
    doc["sentencesPerSpeaker"] = o.sentences;
    doc["text"] = o.text == CorpusOptions::Text::Composed ? "composed" : "bank";
    doc["splits"] = {{"train", {{"subjects", trainSubjects}, {"sentences", trainRange}}},
                     {"val", {{"subjects", valSubjects}, {"sentences", heldRange}}},
                     {"test", {{"subjects", testSubjects}, {"sentences", heldRange}}}};
    Json held = Json::array();
    for (int i = trainSentences; i < o.sentences && heldOut > 0; ++i) held.push_back(sentenceName(i));
    doc["heldOutSentences"] = held;
    Json maskFiles = Json::object();
    for (const auto& [name, indices] : masks) maskFiles[name] = "masks/" + name + ".txt";
    doc["masks"] = maskFiles;
    Json speakerList = Json::array();
    for (const SyntheticSpeaker& s : speakers)
        speakerList.push_back(
            {{"name", s.name},
             {"language", s.voice.language},
             {"engine", s.engine},
             {"voice", s.engine != "espeak-ng" ? Json{{"name", s.engineVoice}, {"durationStretch", s.durationStretch()}}
                                               : Json{{"name", s.voice.espeakName()},
                                                      {"variant", s.voice.variant},
                                                      {"pitch", s.voice.pitch},
                                                      {"range", s.voice.range},
                                                      {"rate", s.voice.rate}}},
             {"identity", fieldsJson(s.identity.fields())},
             {"style", fieldsJson(s.style.fields())}});
    doc["speakers"] = speakerList;
    Json clips = Json::array();
    CorpusSummary summary;
    for (const ClipRecord& r : records) {
        Json phonemes = Json::array();
        for (const PhonemeEvent& e : r.phonemes)
            phonemes.push_back({{"phoneme", e.phoneme},
                                {"startSample", e.start},
                                {"endSample", e.end},
                                {"startTime", double(e.start) / r.sampleRate}});
        clips.push_back({{"subject", r.subject},
                         {"sentence", r.sentence},
                         {"text", r.text},
                         {"language", r.language},
                         {"engine", r.engine},
                         {"voice", r.voice},
                         {"frames", r.frames},
                         {"samples", r.samples},
                         {"phonemes", phonemes}});
        summary.frames += r.frames;
        summary.audioSeconds += double(r.samples) / r.sampleRate;
    }
    doc["clips"] = clips;
    writeFileAtomically((root / "parley-corpus.json").string(), doc.dump(1) + "\n");
    summary.clips = records.size();
    summary.vertexCount = average.rest.size();
    progress.report(1.0, "wrote " + std::to_string(summary.clips) + " clips");
    return summary;
}

}  // namespace parley::synth
