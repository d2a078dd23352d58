#include "parley/synth/Festival.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <thread>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/synth/ArpabetPhones.h"

extern char** environ;

namespace parley::synth {

namespace fs = std::filesystem;

namespace {

// Preferred first: ked and slt are speakers flite does not have (flite's slt is a clustergen
// voice; this one is HTS), kal is the speaker of flite's kal16.
constexpr const char* kPreferredVoices[] = {"ked_diphone", "cmu_us_slt_arctic_hts", "kal_diphone"};
constexpr const char* kVoiceRoots[] = {"/usr/share/festival/voices/english", "/usr/share/festival/voices/us"};
constexpr double kTimeoutSeconds = 120;

bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
    return false;
}

std::string schemeString(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return out + "\"";
}

std::string tail(const fs::path& file, std::size_t bytes) {
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.size() > bytes) text = "..." + text.substr(text.size() - bytes);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
}

// A private folder for one synthesis, removed when it goes out of scope.
struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::string pattern = (fs::temp_directory_path() / "parley-festival-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw Error("festival: cannot create a temporary folder in " + fs::temp_directory_path().string());
        path = pattern;
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

// Runs `festival --batch script` with its output in `log`; returns its exit status, or throws
// if it cannot start or outlives the timeout (then it is killed).
int runFestival(const fs::path& script, const fs::path& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    std::string program = "festival", batch = "--batch", scriptArg = script.string();
    char* argv[] = {program.data(), batch.data(), scriptArg.data(), nullptr};
    pid_t pid = 0;
    const int rc = ::posix_spawnp(&pid, "festival", &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw Error("festival: cannot start it (" + std::string(std::strerror(rc)) + "); " +
                    FestivalEngine::missingReason());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kTimeoutSeconds);
    for (;;) {
        int status = 0;
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (done < 0 && errno != EINTR)
            throw Error("festival: lost its process (" + std::string(std::strerror(errno)) + ")");
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
            throw Error("festival: no answer after " + std::to_string(int(kTimeoutSeconds)) + " s; stopped it");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

}  // namespace

const std::vector<std::string>& FestivalEngine::voiceNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> found;
        if (!onPath("festival")) return found;
        for (const char* voice : kPreferredVoices)
            for (const char* root : kVoiceRoots)
                if (fs::is_directory(fs::path(root) / voice)) {
                    found.emplace_back(voice);
                    break;
                }
        return found;
    }();
    return names;
}

std::string FestivalEngine::missingReason() {
    if (!onPath("festival")) return "festival is not installed (Debian: apt install festival festvox-kdlpc16k)";
    return "festival has none of its English voices ked_diphone, cmu_us_slt_arctic_hts, kal_diphone "
           "(Debian: apt install festvox-kdlpc16k festvox-us-slt-hts)";
}

std::vector<PhonemeEvent> parseFestivalSegments(const std::string& text, int sampleRate, long totalSamples,
                                                const std::string& source) {
    std::istringstream in(text);
    std::string line;
    bool body = false;
    int lineNo = 0;
    double previousEnd = 0;
    std::vector<PhonemeEvent> phonemes;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!body) {
            body = line.rfind('#', 0) == 0;
            continue;
        }
        std::istringstream fields(line);
        double end = 0;
        std::string colour, phone;
        if (!(fields >> end)) {
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            throw Error(source, "line " + std::to_string(lineNo) + " is not a segment: \"" + line + "\"");
        }
        if (!(fields >> colour >> phone) || !std::isfinite(end) || end < 0)
            throw Error(source, "line " + std::to_string(lineNo) + " is not a segment: \"" + line + "\"");
        if (end + 1e-9 < previousEnd)
            throw Error(source, "line " + std::to_string(lineNo) + ": segment times go backwards");
        PhonemeEvent e;
        e.phoneme = arpabetToIpa(phone);
        e.start = std::min(totalSamples, long(std::lround(previousEnd * sampleRate)));
        e.end = std::min(totalSamples, long(std::lround(end * sampleRate)));
        previousEnd = end;
        if (e.end > e.start) phonemes.push_back(std::move(e));
    }
    if (!body) throw Error(source, "no segment list (the \"#\" line is missing)");
    return phonemes;
}

Utterance FestivalEngine::speak(const std::string& text, const std::string& voice, double durationStretch,
                                int sampleRate) {
    const auto& voices = voiceNames();
    if (std::find(voices.begin(), voices.end(), voice) == voices.end())
        throw Error("festival: no voice '" + voice + "' on this machine" +
                    (voices.empty() ? "; " + missingReason() : std::string()));
    if (!(durationStretch > 0.2 && durationStretch < 5)) throw Error("festival: duration stretch out of range");

    ScratchDir scratch;
    const fs::path script = scratch.path / "speak.scm", wav = scratch.path / "speech.wav",
                   segs = scratch.path / "speech.segs", log = scratch.path / "festival.log";
    {
        std::ofstream out(script);
        out.imbue(std::locale::classic());  // Scheme reads "1.25", whatever the user's locale
        out << "(voice_" << voice << ")\n"
            << "(Parameter.set 'Duration_Stretch " << durationStretch << ")\n";
        // HTS voices take their own durations from the model; the engine's speed (-r) scales them.
        if (voice.size() > 4 && voice.compare(voice.size() - 4, 4, "_hts") == 0)
            out << "(set! hts_engine_params (append hts_engine_params (list (list \"-r\" " << 1.0 / durationStretch
                << "))))\n";
        out << "(set! utt (utt.synth (Utterance Text " << schemeString(text) << ")))\n"
            << "(utt.save.wave utt " << schemeString(wav.string()) << " 'riff)\n"
            << "(utt.save.segs utt " << schemeString(segs.string()) << ")\n";
        if (!out) throw Error(script.string(), "cannot write festival's script");
    }
    const int status = runFestival(script, log);
    if (status != 0 || !fs::exists(wav) || !fs::exists(segs))
        throw Error("festival: " + voice + " failed on \"" + text + "\" (exit " + std::to_string(status) +
                    "): " + tail(log, 400));

    const AudioClip clip = loadAudio(wav.string(), 0.0);
    Utterance out;
    out.sampleRate = sampleRate;
    out.samples = resample(toMono(clip.original, clip.channels), clip.originalRate, sampleRate);
    std::ifstream segIn(segs);
    const std::string segText((std::istreambuf_iterator<char>(segIn)), std::istreambuf_iterator<char>());
    out.phonemes = parseFestivalSegments(segText, sampleRate, long(out.samples.size()), segs.string());
    if (out.phonemes.empty()) throw Error("festival: " + voice + " gave no segments for \"" + text + "\"");
    return out;
}

}  // namespace parley::synth
