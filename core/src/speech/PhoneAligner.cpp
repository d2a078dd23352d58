#include "parley/speech/PhoneAligner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>

#include <pocketsphinx.h>

#include "SphinxGrammar.h"
#include "SphinxLog.h"
#include "parley/base/Audio.h"
#include "parley/speech/AcousticModels.h"
#include "parley/speech/LoudnessEnvelope.h"

namespace parley::speech {

namespace {

constexpr double kFrameSeconds = 0.01;  // PocketSphinx's -frate 100
constexpr const char* kAlignSearch = "parley-align";
constexpr const char* kPhoneSearch = "parley-phones";
constexpr double kPhoneBeam = 1e-20;
// When the aligner's default beams (1e-48) prune away every path to the grammar's end (a long
// pause, a word spoken unlike its dictionary entry), one retry searches this much wider.
constexpr double kWideBeam = 1e-80;
// PocketSphinx's acoustic scores are logmath units (log base -logbase) shifted down by
// SENSCR_SHIFT = 10 bits, so one score unit is 2^10 ln(base) nats.
constexpr double kScoreShift = 1024.0;

using Reason = SpeechError::Reason;

std::string sphinxProblem(const std::string& what) {
    const std::string errors = detail::takeSphinxErrors();
    return errors.empty() ? what : what + " (PocketSphinx: " + errors + ")";
}

struct Segment {
    std::string word;         // the decoder's word: a phone word, a filler ("<sil>", "[NOISE]"), a phone
    int first = 0, last = 0;  // frames, inclusive
    int ascr = 0;             // acoustic score
};

bool isFiller(const std::string& word) {
    return word.empty() || word[0] == '<' || word[0] == '[' || word[0] == '+' || word == "SIL" || word == "sil";
}

// Appends a span, merging it into the previous one when both are silence.
void pushPhone(std::vector<PhoneSpan>& phones, const std::string& phone, double start, double end) {
    if (end <= start) return;
    if (phone == "sil" && !phones.empty() && phones.back().phone == "sil" && phones.back().end >= start - 1e-9) {
        phones.back().end = end;
        return;
    }
    phones.push_back({phone, start, end});
}

// Searches read their beams from the decoder's configuration when they are made; this sets
// them for the next search made and puts the previous values back when it goes out of scope.
class ScopedBeams {
public:
    ScopedBeams(ps_decoder_t* ps, double beam) : config_(ps_get_config(ps)) {
        for (std::size_t i = 0; i < 3; ++i) {
            saved_[i] = cmd_ln_float_r(config_, kNames[i]);
            cmd_ln_set_float_r(config_, kNames[i], beam);
        }
    }
    ~ScopedBeams() {
        for (std::size_t i = 0; i < 3; ++i) cmd_ln_set_float_r(config_, kNames[i], saved_[i]);
    }
    ScopedBeams(const ScopedBeams&) = delete;
    ScopedBeams& operator=(const ScopedBeams&) = delete;

private:
    static constexpr const char* kNames[3] = {"-beam", "-pbeam", "-wbeam"};
    cmd_ln_t* config_;
    double saved_[3];
};

}  // namespace

struct PhoneAligner::Impl {
    AcousticModel model;
    cmd_ln_t* config = nullptr;
    ps_decoder_t* ps = nullptr;
    bool hasPhoneSearch = false;
    double minimumScore = kMinAlignmentScore;

    ~Impl() {
        if (ps) ps_free(ps);
        if (config) cmd_ln_free_r(config);
    }

    // Decodes with the active search; returns its segments (empty when no path was found).
    std::vector<Segment> run(const std::vector<float>& mono16k, const std::string& source) {
        std::vector<int16> pcm(mono16k.size());
        for (std::size_t i = 0; i < pcm.size(); ++i)
            pcm[i] = int16(std::lround(std::clamp(mono16k[i], -1.f, 1.f) * 32767.f));
        detail::takeSphinxErrors();
        // full_utt = TRUE: the whole clip at once, so cepstral mean normalisation uses all of it.
        if (ps_start_utt(ps) < 0 || ps_process_raw(ps, pcm.data(), pcm.size(), FALSE, TRUE) < 0 || ps_end_utt(ps) < 0)
            throw SpeechError(Reason::DecoderFailure, source, sphinxProblem("decoding failed"));
        int32 score = 0;
        const char* hyp = ps_get_hyp(ps, &score);
        std::vector<Segment> segments;
        if (!hyp) return segments;
        for (ps_seg_t* seg = ps_seg_iter(ps); seg; seg = ps_seg_next(seg)) {
            Segment s;
            s.word = ps_seg_word(seg);
            ps_seg_frames(seg, &s.first, &s.last);
            int32 ascr = 0, lscr = 0, lback = 0;
            ps_seg_prob(seg, &ascr, &lscr, &lback);
            s.ascr = ascr;
            segments.push_back(s);
        }
        return segments;
    }

    void checkSpeech(const std::vector<float>& mono16k, const std::string& source) const {
        const double peak = peakLevelDbfs(mono16k, kModelSampleRate);
        if (!(peak > kSilenceDbfs)) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "no speech found: the loudest 25 ms is %.1f dBFS (speech needs more than %.0f dBFS)", peak,
                          kSilenceDbfs);
            throw SpeechError(Reason::NoSpeech, source,
                              std::isfinite(peak) ? text : "no speech found: the audio is digital silence");
        }
    }
};

PhoneAligner::PhoneAligner(const std::string& language) : impl_(std::make_unique<Impl>()) {
    impl_->model = acousticModelFor(language);
    detail::installSphinxLog();
    // -bestpath no: keep the Viterbi segmentation of the grammar, not a lattice rescoring of it.
    // -remove_silence no: this PocketSphinx drops the frames its voice-activity detector calls
    // silence before decoding (on by default), which shifts every later phone earlier by the
    // silence removed: in a recording with 1 s of silence before the speech, the words came out
    // 0.7 s early and the last phone ended 1.7 s before the audio did.
    impl_->config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", impl_->model.acousticDir.c_str(), "-dict",
                                impl_->model.dictionary.c_str(), "-bestpath", "no", "-fsgusefiller", "no",
                                "-remove_silence", "no", nullptr);
    if (impl_->config) impl_->ps = ps_init(impl_->config);
    if (!impl_->ps)
        throw SpeechError(Reason::DecoderFailure, impl_->model.acousticDir,
                          sphinxProblem("cannot load the PocketSphinx acoustic model"));
    if (!impl_->model.phoneLm.empty()) {
        // The phone decoder gets a narrower beam than the aligner: with the default 1e-48 the
        // triphone phone loop ran at 8x real time on the test recording, at 1e-20 near real
        // time with one phone of 30 different (context-independent phones are faster still but
        // confuse m with b and drop vowels).
        const ScopedBeams beams(impl_->ps, kPhoneBeam);
        impl_->hasPhoneSearch = ps_set_allphone_file(impl_->ps, kPhoneSearch, impl_->model.phoneLm.c_str()) == 0;
    }
    detail::takeSphinxErrors();
}

PhoneAligner::~PhoneAligner() = default;

const std::string& PhoneAligner::modelName() const { return impl_->model.name; }

void PhoneAligner::setMinimumScore(double score) { impl_->minimumScore = score; }

std::vector<std::string> PhoneAligner::transcriptWords(const std::string& transcript) {
    std::string text = transcript;
    // A Sphinx transcription line ends with "(utterance-id)".
    const auto open = text.rfind('(');
    if (open != std::string::npos && text.find(')', open) != std::string::npos &&
        text.find_first_not_of(" \t\r\n", text.find(')', open) + 1) == std::string::npos)
        text.erase(open);
    std::vector<std::string> words;
    std::string word;
    auto flush = [&] {
        while (!word.empty() && word.front() == '\'') word.erase(word.begin());
        while (!word.empty() && word.back() == '\'') word.pop_back();
        if (!word.empty()) words.push_back(word);
        word.clear();
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        // Sphinx markup: <s>, </s>, <sil> are sentence marks and pauses, not words.
        if (c == '<') {
            const auto close = text.find('>', i);
            if (close != std::string::npos) {
                flush();
                i = close;
                continue;
            }
        }
        // Non-ASCII bytes stay inside the word, so "café" is reported as unknown, not split.
        if (std::isalnum(c) || c == '\'' || c >= 0x80) word += char(std::tolower(c));
        else flush();
    }
    flush();
    return words;
}

PhoneAlignment PhoneAligner::align(const std::vector<float>& mono16k, const std::string& transcript,
                                   const std::string& source) {
    Impl& d = *impl_;
    const auto words = transcriptWords(transcript);
    if (words.empty()) throw SpeechError(Reason::TranscriptMismatch, source, "the transcript has no words");
    d.checkSpeech(mono16k, source);
    std::vector<std::string> missing;
    const auto prons = detail::lookUpPronunciations(d.ps, words, missing);
    if (!missing.empty()) {
        std::string list;
        for (const auto& w : missing) list += (list.empty() ? "" : ", ") + w;
        throw SpeechError(Reason::UnknownWords, source,
                          "words not in the " + d.model.name + " pronouncing dictionary: " + list +
                              " (spell numbers and abbreviations out)");
    }
    std::vector<Segment> segments;
    std::vector<int> owner;
    for (const bool wide : {false, true}) {
        std::unique_ptr<ScopedBeams> beams;
        if (wide) beams = std::make_unique<ScopedBeams>(d.ps, kWideBeam);
        fsg_model_t* fsg = detail::buildAlignmentGrammar(d.ps, prons);
        const bool set = ps_set_fsg(d.ps, kAlignSearch, fsg) == 0 && ps_set_search(d.ps, kAlignSearch) == 0;
        fsg_model_free(fsg);  // the search holds its own reference
        if (!set)
            throw SpeechError(Reason::DecoderFailure, source, sphinxProblem("cannot build the alignment grammar"));
        segments = d.run(mono16k, source);
        std::vector<std::string> decoded;
        for (const auto& s : segments)
            if (detail::isPhoneWord(s.word)) decoded.push_back(detail::phoneOfWord(s.word));
        owner = detail::assignPhonesToWords(decoded, prons);
        if (!segments.empty() && !owner.empty()) break;
    }
    if (segments.empty() || owner.empty())
        throw SpeechError(Reason::TranscriptMismatch, source,
                          "the transcript does not match the audio: no alignment of its " +
                              std::to_string(words.size()) +
                              " words fits (is it the right transcript, and is all of it spoken?)");

    PhoneAlignment out;
    out.forced = true;
    out.duration = double(mono16k.size()) / kModelSampleRate;
    long speechScore = 0, speechFrames = 0;
    std::size_t k = 0;
    for (const auto& s : segments) {
        const double start = s.first * kFrameSeconds;
        const double end = std::min((s.last + 1) * kFrameSeconds, out.duration);
        if (!detail::isPhoneWord(s.word)) {
            pushPhone(out.phones, "sil", start, end);
            continue;
        }
        const int w = owner[k++];
        pushPhone(out.phones, detail::phoneOfWord(s.word), start, end);
        if (out.words.size() <= std::size_t(w)) out.words.push_back({words[std::size_t(w)], start, end});
        out.words[std::size_t(w)].end = end;
        speechScore += s.ascr;
        speechFrames += s.last - s.first + 1;
    }
    const double natsPerUnit = kScoreShift * std::log(logmath_get_base(ps_get_logmath(d.ps)));
    out.scorePerSpeechFrame = speechFrames ? natsPerUnit * double(speechScore) / double(speechFrames) : -INFINITY;
    if (!(out.scorePerSpeechFrame >= d.minimumScore)) {
        char text[240];
        std::snprintf(text, sizeof text,
                      "the transcript does not match the audio: its alignment scores %.2f nats per speech frame, "
                      "below the %.1f a matching transcript reaches",
                      out.scorePerSpeechFrame, d.minimumScore);
        throw SpeechError(Reason::TranscriptMismatch, source, text);
    }
    return out;
}

PhoneAlignment PhoneAligner::decode(const std::vector<float>& mono16k, const std::string& source) {
    Impl& d = *impl_;
    if (!d.hasPhoneSearch)
        throw SpeechError(Reason::DecoderFailure, source,
                          "model " + d.model.name + " has no phonetic language model (" + d.model.name +
                              "-phone.lm.bin): give a transcript to align instead");
    d.checkSpeech(mono16k, source);
    if (ps_set_search(d.ps, kPhoneSearch) < 0)
        throw SpeechError(Reason::DecoderFailure, source, sphinxProblem("cannot start phone decoding"));
    const auto segments = d.run(mono16k, source);
    PhoneAlignment out;
    out.duration = double(mono16k.size()) / kModelSampleRate;
    bool speech = false;
    for (const auto& s : segments) {
        const double start = s.first * kFrameSeconds;
        const double end = std::min((s.last + 1) * kFrameSeconds, out.duration);
        std::string phone = s.word;
        for (char& c : phone) c = char(std::tolower(static_cast<unsigned char>(c)));
        const bool filler = isFiller(s.word);
        speech = speech || !filler;
        pushPhone(out.phones, filler ? "sil" : phone, start, end);
    }
    if (!speech)
        throw SpeechError(Reason::NoSpeech, source, "no speech found: the phone decoder heard only silence and noise");
    return out;
}

}  // namespace parley::speech
