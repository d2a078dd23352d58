#include "parley/synth/Espeak.h"

#include <espeak-ng/speak_lib.h>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "parley/base/Error.h"

namespace parley::synth {

namespace {

// The synth callback has no user pointer worth trusting across espeak-ng versions, so the
// utterance being collected is a global guarded by the engine's mutex.
struct Collector {
    std::vector<short> pcm;
    std::vector<std::pair<std::string, long>> marks;  // phoneme, start sample
    long end = -1;
};
Collector* g_collector = nullptr;

int onSynth(short* wav, int count, espeak_EVENT* events) {
    if (!g_collector) return 1;
    if (wav && count > 0) g_collector->pcm.insert(g_collector->pcm.end(), wav, wav + count);
    for (espeak_EVENT* e = events; e && e->type != espeakEVENT_LIST_TERMINATED; ++e) {
        if (e->type == espeakEVENT_PHONEME) {
            char name[9] = {0};
            std::memcpy(name, e->id.string, 8);
            g_collector->marks.emplace_back(name, long(e->sample));
        } else if (e->type == espeakEVENT_END || e->type == espeakEVENT_MSG_TERMINATED) {
            g_collector->end = std::max(g_collector->end, long(e->sample));
        }
    }
    return 0;
}

std::string cleanPhoneme(const std::string& raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size();) {
        // Drop stress and length-neutral marks espeak may attach: ˈ (CB 88) ˌ (CB 8C).
        if (i + 1 < raw.size() && (unsigned char)raw[i] == 0xCB &&
            ((unsigned char)raw[i + 1] == 0x88 || (unsigned char)raw[i + 1] == 0x8C)) {
            i += 2;
            continue;
        }
        out.push_back(raw[i++]);
    }
    return out.empty() || out == "_:" ? "_" : out;
}

}  // namespace

EspeakEngine& EspeakEngine::instance() {
    static EspeakEngine engine;
    return engine;
}

EspeakEngine::EspeakEngine() {
    const int rate =
        espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                          espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_PHONEME_IPA | espeakINITIALIZE_DONT_EXIT);
    if (rate <= 0) throw Error("espeak-ng: initialisation failed (is espeak-ng-data installed?)");
    sampleRate_ = rate;
    espeak_SetSynthCallback(onSynth);
}

namespace {

// espeak-ng keeps state from one utterance to the next (its pitch flutter, noise and echo
// buffers), so the same sentence would sound slightly different depending on what was said
// before. Each utterance is therefore synthesised in a forked child of a process that has only
// initialised espeak-ng: every child starts from the same state, and the corpus is
// byte-identical whatever was synthesised earlier in the process.
void writeAll(int fd, const void* data, std::size_t bytes) {
    const char* p = static_cast<const char*>(data);
    while (bytes > 0) {
        const ssize_t n = ::write(fd, p, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) _exit(3);
        p += n, bytes -= std::size_t(n);
    }
}

void childSpeak(int fd, const std::string& text, const VoiceSettings& voice, bool voiceOnly) {
    std::int32_t status = espeak_SetVoiceByName(voice.espeakName().c_str()) == EE_OK ? 0 : 1;
    Collector collector;
    if (status == 0 && !voiceOnly) {
        espeak_SetParameter(espeakRATE, voice.rate, 0);
        espeak_SetParameter(espeakPITCH, voice.pitch, 0);
        espeak_SetParameter(espeakRANGE, voice.range, 0);
        espeak_SetParameter(espeakVOLUME, 100, 0);
        espeak_SetParameter(espeakPUNCTUATION, espeakPUNCT_NONE, 0);
        g_collector = &collector;
        if (espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, nullptr) !=
            EE_OK)
            status = 2;
        espeak_Synchronize();
        g_collector = nullptr;
    }
    writeAll(fd, &status, sizeof status);
    const std::uint64_t samples = collector.pcm.size(), marks = collector.marks.size();
    writeAll(fd, &samples, sizeof samples);
    writeAll(fd, collector.pcm.data(), samples * sizeof(short));
    writeAll(fd, &marks, sizeof marks);
    for (const auto& [name, at] : collector.marks) {
        const std::uint64_t len = name.size();
        const std::int64_t pos = at;
        writeAll(fd, &len, sizeof len);
        writeAll(fd, name.data(), len);
        writeAll(fd, &pos, sizeof pos);
    }
    ::close(fd);
    _exit(0);
}

class PipeReader {
public:
    explicit PipeReader(int fd) : fd_(fd) {}
    bool read(void* data, std::size_t bytes) {
        char* p = static_cast<char*>(data);
        while (bytes > 0) {
            const ssize_t n = ::read(fd_, p, bytes);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return false;
            p += n, bytes -= std::size_t(n);
        }
        return true;
    }

private:
    int fd_;
};

// Runs one synthesis in a child; returns the status (0 ok, 1 unknown voice, 2 synthesis failed).
int isolatedSpeak(const std::string& text, const VoiceSettings& voice, bool voiceOnly, Collector& out) {
    int fds[2];
    if (::pipe(fds) != 0) throw Error("espeak-ng: cannot create a pipe (" + std::string(std::strerror(errno)) + ")");
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]), ::close(fds[1]);
        throw Error("espeak-ng: cannot fork (" + std::string(std::strerror(errno)) + ")");
    }
    if (pid == 0) {
        ::close(fds[0]);
        childSpeak(fds[1], text, voice, voiceOnly);
    }
    ::close(fds[1]);
    PipeReader in(fds[0]);
    std::int32_t status = -1;
    std::uint64_t samples = 0, marks = 0;
    bool ok = in.read(&status, sizeof status) && in.read(&samples, sizeof samples) && samples < (1ull << 31);
    if (ok) {
        out.pcm.resize(samples);
        ok = in.read(out.pcm.data(), samples * sizeof(short)) && in.read(&marks, sizeof marks) && marks < (1u << 20);
    }
    for (std::uint64_t i = 0; ok && i < marks; ++i) {
        std::uint64_t len = 0;
        std::int64_t pos = 0;
        ok = in.read(&len, sizeof len) && len < 64;
        std::string name(ok ? len : 0, '\0');
        ok = ok && in.read(name.data(), len) && in.read(&pos, sizeof pos);
        if (ok) out.marks.emplace_back(name, long(pos));
    }
    ::close(fds[0]);
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {}
    if (!ok || !WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0)
        throw Error("espeak-ng: the synthesis process failed for \"" + text + "\"");
    return status;
}

}  // namespace

bool EspeakEngine::hasVoice(const std::string& language) {
    std::lock_guard<std::mutex> lock(mutex_);
    VoiceSettings v;
    v.language = language;
    Collector unused;
    return isolatedSpeak(std::string(), v, true, unused) == 0;
}

Utterance EspeakEngine::speak(const std::string& text, const VoiceSettings& voice) {
    std::lock_guard<std::mutex> lock(mutex_);
    Collector collector;
    const int status = isolatedSpeak(text, voice, false, collector);
    if (status == 1) throw Error("espeak-ng: unknown voice '" + voice.espeakName() + "'");
    if (status != 0) throw Error("espeak-ng: synthesis failed for \"" + text + "\"");
    if (collector.pcm.empty()) throw Error("espeak-ng: no audio for \"" + text + "\"");

    Utterance u;
    u.sampleRate = sampleRate_;
    u.samples.resize(collector.pcm.size());
    std::transform(collector.pcm.begin(), collector.pcm.end(), u.samples.begin(), [](short s) { return s / 32768.0f; });
    const long total = long(u.samples.size());
    // Events mark phoneme starts; a phoneme lasts until the next one. Positions are clamped to
    // the audio and kept monotonic.
    long previous = 0;
    for (std::size_t i = 0; i < collector.marks.size(); ++i) {
        PhonemeEvent e;
        e.phoneme = cleanPhoneme(collector.marks[i].first);
        e.start = std::clamp(collector.marks[i].second, previous, total);
        e.end = i + 1 < collector.marks.size() ? std::clamp(collector.marks[i + 1].second, e.start, total) : total;
        previous = e.start;
        if (e.end <= e.start) continue;
        if (!u.phonemes.empty() && e.phoneme == "_" && u.phonemes.back().phoneme == "_") {
            u.phonemes.back().end = e.end;
            continue;
        }
        u.phonemes.push_back(e);
    }
    return u;
}

}  // namespace parley::synth
