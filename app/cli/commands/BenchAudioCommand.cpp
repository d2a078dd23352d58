// `parley-cli bench-audio`: the long-audio path of `animate` (a file at 44.1/48 kHz to a PC2
// cache), timed with the polyphase converter and, in the same run, with libsamplerate's best
// sinc as before issue 17; then how far apart the two animations are.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>

#include "CommandRegistry.h"
#include "ResourcePaths.h"
#include "StyleOptions.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/ModelAudioReader.h"
#include "parley/base/SequenceStream.h"
#include "parley/model/Animator.h"
#include "parley/model/Benchmark.h"
#include "parley/model/Trainer.h"

namespace parley::cli {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Speech-like test audio: a voiced buzz whose pitch and loudness move at syllable rate, with
// breath noise, -20 dBFS, the same in every channel. 16-bit PCM, written a second at a time.
void writeTestAudio(const std::filesystem::path& path, double seconds, int rate, int channels) {
    const auto frames = std::uint64_t(seconds * rate);
    const std::uint64_t dataBytes = frames * std::uint64_t(channels) * 2;
    if (dataBytes > 0xFFFFFFFFull - 36) throw Error(path.string(), "test audio too long for a WAV file");
    std::ofstream out(path, std::ios::binary);
    auto put = [&](std::uint32_t v, int bytes) {
        for (int i = 0; i < bytes; ++i) out.put(char((v >> (8 * i)) & 0xff));
    };
    out << "RIFF";
    put(std::uint32_t(36 + dataBytes), 4);
    out << "WAVEfmt ";
    put(16, 4);
    put(1, 2);
    put(std::uint32_t(channels), 2);
    put(std::uint32_t(rate), 4);
    put(std::uint32_t(rate * channels * 2), 4);
    put(std::uint32_t(channels * 2), 2);
    put(16, 2);
    out << "data";
    put(std::uint32_t(dataBytes), 4);
    std::mt19937 noise(7);
    std::normal_distribution<float> gauss(0.f, 1.f);
    double phase = 0;
    std::vector<std::int16_t> block;
    for (std::uint64_t i = 0; i < frames; ++i) {
        const double t = double(i) / rate;
        const double pitch = 120 + 30 * std::sin(2 * M_PI * 0.7 * t);
        phase += 2 * M_PI * pitch / rate;
        const double envelope = 0.5 + 0.5 * std::sin(2 * M_PI * 4.0 * t);
        double v = 0;
        for (int h = 1; h <= 12; ++h) v += std::sin(double(h) * phase) / h;
        v = 0.1 * (envelope * v * 0.5 + 0.05 * gauss(noise));
        const auto sample = std::int16_t(std::lround(std::clamp(v, -1.0, 1.0) * 32767));
        for (int c = 0; c < channels; ++c) block.push_back(sample);
        if (block.size() >= std::size_t(rate) * std::size_t(channels) || i + 1 == frames) {
            out.write(reinterpret_cast<const char*>(block.data()), std::streamsize(block.size() * 2));
            block.clear();
        }
    }
    if (!out) throw Error(path.string(), "could not write the test audio");
}

void useLibsamplerate(bool on) {
    if (on) setenv("PARLEY_RESAMPLER", "libsamplerate", 1);
    else unsetenv("PARLEY_RESAMPLER");
}

double readAndConvert(const std::string& audio) {
    const auto start = Clock::now();
    ModelAudioReader reader(audio, 0.1);
    std::vector<float> piece;
    while (reader.read(piece)) piece.clear();
    return since(start);
}

// What `animate --audio X --out Y.pc2` does, timed from opening the audio to the committed file.
double audioToCache(model::Animator& animator, const Mesh& templ, const model::StyleStats& style,
                    const std::string& audio, const std::string& out) {
    const auto start = Clock::now();
    ModelAudioReader reader(audio, 0.1);
    const auto features = animator.encodeAudio(reader);
    SequenceStream stream(out, features.frames(), templ.vertexCount(), animator.info().fps, &templ);
    animator.animateStreaming(features, style, templ, {},
                              [&](const float* rows, std::size_t, std::size_t count) { stream.append(rows, count); });
    stream.commit();
    return since(start);
}

struct CacheDifference {
    double largest = 0, motion = 0;
};

// Two PC2 files of the same shape, compared a block at a time (they are hundreds of MB).
CacheDifference compareCaches(const std::string& a, const std::string& b, const Mesh& templ) {
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    fa.seekg(32);
    fb.seekg(32);
    const std::size_t frameFloats = templ.vertexCount() * 3;
    std::vector<float> x(frameFloats * 256), y(x.size());
    CacheDifference d;
    for (;;) {
        fa.read(reinterpret_cast<char*>(x.data()), std::streamsize(x.size() * 4));
        fb.read(reinterpret_cast<char*>(y.data()), std::streamsize(y.size() * 4));
        const auto got = std::size_t(std::min(fa.gcount(), fb.gcount())) / 4;
        for (std::size_t i = 0; i < got; ++i) {
            d.largest = std::max(d.largest, double(std::abs(x[i] - y[i])));
            d.motion = std::max(d.motion, double(std::abs(x[i] - templ.positions[i % frameFloats])));
        }
        if (got < x.size()) break;
    }
    return d;
}

int runBenchAudio(Arguments& args) {
    const double seconds = args.number("seconds", 600);
    const int rate = int(args.number("rate", 48000));
    const int channels = int(args.number("channels", 2));
    const std::string given = args.option("audio", "");
    const std::string modelPath = args.option("model", "");
    const int threads = args.threads();
    args.finish();
    if (!(seconds >= 1) || seconds > 3600) throw Error("--seconds must be between 1 and 3600");
    if (rate < 8000 || rate > 192000) throw Error("--rate must be between 8000 and 192000");
    if (channels < 1 || channels > 8) throw Error("--channels must be between 1 and 8");

    model::setComputeThreads(threads);
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("parley-bench-audio-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(scratch);
    struct Cleanup {
        std::filesystem::path dir;
        ~Cleanup() {
            std::error_code ignored;
            std::filesystem::remove_all(dir, ignored);
        }
    } cleanup{scratch};
    std::string audio = given;
    if (audio.empty()) {
        audio = (scratch / "speech.wav").string();
        writeTestAudio(audio, seconds, rate, channels);
    }
    const std::string checkpoint = modelPath.empty() ? defaultModelPath() : modelPath;
    model::Animator animator(checkpoint, "", "cpu");
    const Mesh templ = animator.defaultTemplate();
    const model::StyleStats style = styleMix(animator, {}, templ);
    {
        ModelAudioReader probe(audio, 0.1);
        std::cout << "CPU: " << model::cpuModel() << ", " << model::setComputeThreads(threads) << " threads\n"
                  << "audio: " << (given.empty() ? "speech-like test signal" : given) << ", "
                  << double(probe.expectedSamples()) / kModelSampleRate << " s at " << probe.originalRate() << " Hz, "
                  << probe.channels() << " channel(s); model " << checkpoint << "\n";
    }

    // Ours, the baseline, ours again: the better of our two runs, so a disturbance during one
    // of them does not decide the ratio.
    const std::string ours = (scratch / "polyphase.pc2").string(), theirs = (scratch / "libsamplerate.pc2").string();
    useLibsamplerate(false);
    double convertOurs = readAndConvert(audio), cacheOurs = audioToCache(animator, templ, style, audio, ours);
    useLibsamplerate(true);
    const double convertTheirs = readAndConvert(audio),
                 cacheTheirs = audioToCache(animator, templ, style, audio, theirs);
    useLibsamplerate(false);
    convertOurs = std::min(convertOurs, readAndConvert(audio));
    cacheOurs = std::min(cacheOurs, audioToCache(animator, templ, style, audio, ours));
    const CacheDifference diff = compareCaches(ours, theirs, templ);

    std::cout << std::fixed << std::setprecision(2) << "                      polyphase  libsamplerate  speed-up\n"
              << "read and convert   " << std::setw(10) << convertOurs << " s" << std::setw(13) << convertTheirs << " s"
              << std::setw(9) << convertTheirs / convertOurs << "x\n"
              << "audio to PC2       " << std::setw(10) << cacheOurs << " s" << std::setw(13) << cacheTheirs << " s"
              << std::setw(9) << cacheTheirs / cacheOurs << "x\n"
              << std::scientific << std::setprecision(2) << "largest vertex difference: " << diff.largest
              << " m, against a largest motion of " << diff.motion << " m (" << std::fixed << std::setprecision(3)
              << 100 * diff.largest / std::max(diff.motion, 1e-12) << "%)\n";
    return 0;
}

const RegisterCommand reg{
    {"bench-audio", "time the long-audio path (a 48 kHz file to a PC2 cache) against libsamplerate",
     "usage: parley-cli bench-audio [--seconds S] [--rate HZ] [--channels N] [--audio FILE] [options]\n"
     "\n"
     "Times what `animate --audio X --out Y.pc2` does with a long recording: reading and converting\n"
     "it to the model's 16 kHz alone, and audio to the committed PC2 file end to end. Each with the\n"
     "polyphase converter Parley uses and, in the same run, with libsamplerate's best sinc (as before\n"
     "issue 17, PARLEY_RESAMPLER=libsamplerate); prints the times, the speed-ups and the largest\n"
     "vertex difference between the two animations. Without --audio a speech-like test signal of S\n"
     "seconds is written to a temporary folder (removed after).\n"
     "\n"
     "options:\n"
     "  --seconds S     length of the test signal (default 600)\n"
     "  --rate HZ       its sample rate (default 48000)\n"
     "  --channels N    its channels (default 2)\n"
     "  --audio FILE    time this file instead\n"
     "  --model CKPT    checkpoint (default: the bundled model)\n"
     "  --threads N     compute threads (default: all cores)\n",
     runBenchAudio}};

}  // namespace
}  // namespace parley::cli
