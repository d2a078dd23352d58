// Audio features streamed from audio in pieces (issue 15, memory flat in the length): the
// windowed, piecewise encoder equals the network run on the whole clip at once, pieces of any
// size give the same numbers, the samples held stay bounded however long the clip, the levels
// the silence gate reads are the whole clip's, and a file read a piece at a time encodes as the
// same file read whole.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "model/Checkpoint.h"
#include "model/FeatureStream.h"
#include "model/SpeechPresence.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/ModelAudioReader.h"

namespace parley::model {
namespace {

const std::string kModel = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";

// Deterministic speech-like audio at 16 kHz: voiced bursts of a few harmonics with pauses
// between them and a faint noise floor, `seconds` long.
std::vector<float> bursts(double seconds) {
    const auto n = std::size_t(seconds * kModelSampleRate);
    std::vector<float> out(n);
    std::uint32_t state = 12345;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) / kModelSampleRate;
        const double cycle = std::fmod(t, 1.3);
        const double envelope = cycle < 0.9 ? std::sin(M_PI * cycle / 0.9) : 0.0;
        const double f0 = 110 + 30 * std::sin(2 * M_PI * 0.7 * t);
        double voiced = 0;
        for (int h = 1; h <= 6; ++h) voiced += std::sin(2 * M_PI * f0 * h * t) / h;
        state = state * 1664525u + 1013904223u;
        const double noise = (double(state >> 8) / double(1 << 24) - 0.5) * 2e-3;
        out[i] = float(0.3 * envelope * voiced + noise);
    }
    return out;
}

struct Loaded {
    FaceModel model{nullptr};
    CheckpointMeta meta;
};

Loaded load() {
    Loaded l;
    l.model = loadModel(kModel, &l.meta);
    l.model->eval();
    return l;
}

AudioFeatures streamed(Loaded& l, const std::vector<float>& audio, std::size_t piece, int64_t window,
                       std::size_t* peak = nullptr) {
    FeatureStream stream(*l.model, torch::kCPU, hubert::Precision::Float32, l.meta.fps, {}, 0, window);
    for (std::size_t at = 0; at < audio.size(); at += piece)
        stream.push(audio.data() + at, std::min(piece, audio.size() - at));
    if (peak) *peak = stream.heldSamplesPeak();
    return stream.finish("clip.wav");
}

// The whole clip through the network at once: one spectrogram, one encoder pass, no windows.
torch::Tensor wholeClip(Loaded& l, const std::vector<float>& audio) {
    torch::NoGradGuard guard;
    const auto samples = torch::from_blob(const_cast<float*>(audio.data()), {int64_t(audio.size())}, torch::kFloat32);
    const auto input = l.model->audioEncoder().prepare(samples).unsqueeze(0);
    const auto frames = int64_t(std::lround(double(audio.size()) / kModelSampleRate * l.meta.fps));
    return l.model->encodeAudio(input, frames);
}

double largestDifference(const torch::Tensor& a, const torch::Tensor& b) { return (a - b).abs().max().item<double>(); }

TEST(FeatureStream, WindowsAndPiecesEqualTheWholeClipAtOnce) {
    Loaded l = load();
    const auto audio = bursts(13.0);  // 651 encoder frames: windows of 120 make several
    const torch::Tensor reference = wholeClip(l, audio);
    const double scale = reference.abs().max().item<double>();
    const AudioFeatures f = streamed(l, audio, audio.size(), 120);
    ASSERT_EQ(int64_t(f.frames()), reference.size(2));
    EXPECT_LT(largestDifference(f.impl->z, reference), 1e-5 * scale);
    // The default window (30 s) holds the clip whole: one window, the same numbers.
    EXPECT_LT(largestDifference(streamed(l, audio, audio.size(), 1500).impl->z, reference), 1e-5 * scale);
    for (std::size_t piece : {std::size_t(1), std::size_t(317), std::size_t(16000)}) {
        const AudioFeatures g = streamed(l, audio, piece, 120);
        EXPECT_LT(largestDifference(g.impl->z, f.impl->z), 1e-6 * scale) << piece;
        EXPECT_EQ(g.impl->levels, f.impl->levels) << piece;
    }
}

TEST(FeatureStream, TheSamplesHeldStayBoundedHoweverLongTheClip) {
    Loaded l = load();
    std::size_t shortPeak = 0, longPeak = 0;
    streamed(l, bursts(20.0), 4000, 120, &shortPeak);
    streamed(l, bursts(80.0), 4000, 120, &longPeak);
    EXPECT_LE(longPeak, shortPeak + 4000);           // four times the audio, not four times the samples
    EXPECT_LT(longPeak, 80 * kModelSampleRate / 4);  // a window and a trimming margin, not the clip
}

TEST(FeatureStream, TheGateReadsTheWholeClipsLevels) {
    Loaded l = load();
    const auto audio = bursts(7.0);
    const AudioFeatures f = streamed(l, audio, 999, 120);
    const auto whole = frameLevels(audio.data(), audio.size(), l.meta.fps, 0, f.frames(), 0);
    EXPECT_EQ(f.impl->levels, whole);
}

TEST(FeatureStream, AudioUnderOneFrameNamesTheFile) {
    Loaded l = load();
    FeatureStream stream(*l.model, torch::kCPU, hubert::Precision::Float32, l.meta.fps);
    const std::vector<float> blip(100, 0.1f);
    stream.push(blip.data(), blip.size());
    try {
        stream.finish("blip.wav");
        FAIL() << "a 6 ms clip was encoded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("blip.wav"), std::string::npos) << e.what();
    }
}

TEST(FeatureStream, AFileReadInPiecesEncodesAsTheFileReadWhole) {
    const auto dir = std::filesystem::temp_directory_path() / ("parley-feature-stream-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    // 44.1 kHz: the reader resamples piece by piece; 36 s: two of the encoder's 30 s windows.
    const std::string path = (dir / "speech.wav").string();
    writeWav(path, resample(bursts(36.0), kModelSampleRate, 44100), 44100);
    Animator animator(kModel);
    const AudioFeatures whole = animator.encodeAudio(loadAudio(path));
    ModelAudioReader reader(path);
    const AudioFeatures pieces = animator.encodeAudio(reader);
    ASSERT_EQ(pieces.frames(), whole.frames());
    const double scale = whole.impl->z.abs().max().item<double>();
    EXPECT_LT(largestDifference(pieces.impl->z, whole.impl->z), 1e-5 * scale);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace parley::model
