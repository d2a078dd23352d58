// Audio in: every container libsndfile writes here (WAV 16/24/32/float, FLAC, Ogg Vorbis, Opus,
// MP3), mixed to mono and resampled to 16 kHz; checked by length and by where the energy of a
// 440 Hz tone ends up. Broken files must fail with the file's name in the message.
#include "parley/base/Audio.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sndfile.h>

#include <cmath>
#include <filesystem>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/base/ModelAudioReader.h"

using namespace parley;
using parley::test::ScratchDir;
using ::testing::HasSubstr;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<float> sine(double hz, int rate, double seconds, int channels, float amplitude = 0.5f) {
    const std::size_t frames = static_cast<std::size_t>(std::llround(rate * seconds));
    std::vector<float> out(frames * channels);
    for (std::size_t i = 0; i < frames; ++i)
        for (int c = 0; c < channels; ++c) out[i * channels + c] = amplitude * float(std::sin(2 * kPi * hz * i / rate));
    return out;
}

// Writes interleaved samples with libsndfile; false when this libsndfile cannot write the format.
bool writeWithSndfile(const std::string& path, int format, const std::vector<float>& samples, int rate, int channels) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = channels;
    info.format = format;
    if (!sf_format_check(&info)) return false;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    if (!f) return false;
    sf_writef_float(f, samples.data(), static_cast<sf_count_t>(samples.size() / channels));
    sf_close(f);
    return true;
}

// Power of one frequency (Goertzel), normalised by the signal length.
double goertzel(const std::vector<float>& x, double hz, int rate, std::size_t skip = 0) {
    const double w = 2 * kPi * hz / rate, coeff = 2 * std::cos(w);
    double s1 = 0, s2 = 0;
    for (std::size_t i = skip; i + skip < x.size(); ++i) {
        const double s = x[i] + coeff * s1 - s2;
        s2 = s1;
        s1 = s;
    }
    const double n = double(x.size() - 2 * skip);
    return (s1 * s1 + s2 * s2 - coeff * s1 * s2) / (n * n);
}

std::size_t zeroCrossings(const std::vector<float>& x, std::size_t skip) {
    std::size_t n = 0;
    for (std::size_t i = skip + 1; i + skip < x.size(); ++i)
        if ((x[i - 1] < 0) != (x[i] < 0)) ++n;
    return n;
}

// The resampled tone must still be a 440 Hz tone: its energy at 440 Hz dominates 1 kHz and 220 Hz.
void expectTone440(const std::vector<float>& mono16k, double seconds) {
    const std::size_t skip = 800;  // codec/resampler edges
    const double at440 = goertzel(mono16k, 440, kModelSampleRate, skip);
    EXPECT_GT(at440, 100 * goertzel(mono16k, 1000, kModelSampleRate, skip));
    EXPECT_GT(at440, 100 * goertzel(mono16k, 220, kModelSampleRate, skip));
    const double expected = 2 * 440 * (seconds - 2.0 * skip / kModelSampleRate);
    EXPECT_NEAR(double(zeroCrossings(mono16k, skip)), expected, 0.02 * expected);
}

}  // namespace

TEST(Audio, WavStereo24BitAt44100IsMixedAndResampledTo16k) {
    ScratchDir dir("audio");
    const std::string path = dir.file("tone.wav");
    ASSERT_TRUE(writeWithSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_24, sine(440, 44100, 1.0, 2), 44100, 2));
    const AudioClip clip = loadAudio(path);
    EXPECT_EQ(clip.originalRate, 44100);
    EXPECT_EQ(clip.channels, 2);
    EXPECT_EQ(clip.original.size(), 44100u * 2);
    EXPECT_DOUBLE_EQ(clip.duration(), 1.0);
    EXPECT_EQ(clip.mono16k.size(), 16000u);
    expectTone440(clip.mono16k, 1.0);
    // 24-bit keeps the amplitude: the resampled peak is 0.5 within a few per cent.
    float peak = 0;
    for (std::size_t i = 800; i + 800 < clip.mono16k.size(); ++i) peak = std::max(peak, std::abs(clip.mono16k[i]));
    EXPECT_NEAR(peak, 0.5f, 0.02f);
}

TEST(Audio, ModelInputOnlyGivesTheSameSamplesWithoutTheOriginal) {
    ScratchDir dir("audio");
    // Longer than one read chunk (65536 frames) so the streamed resampling crosses chunk seams.
    const std::string path = dir.file("long.wav");
    ASSERT_TRUE(writeWithSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_24, sine(440, 48000, 3.5, 2), 48000, 2));
    const AudioClip full = loadAudio(path);
    const AudioClip lean = loadAudio(path, 0.1, AudioKeep::ModelInputOnly);
    EXPECT_TRUE(lean.original.empty());
    EXPECT_EQ(lean.originalRate, 48000);
    EXPECT_EQ(lean.channels, 2);
    ASSERT_EQ(lean.mono16k.size(), full.mono16k.size());
    double largest = 0;
    for (std::size_t i = 0; i < full.mono16k.size(); ++i)
        largest = std::max(largest, double(std::abs(lean.mono16k[i] - full.mono16k[i])));
    EXPECT_LT(largest, 1e-6);
    EXPECT_DOUBLE_EQ(lean.duration(), 3.5);
    // The same checks as the full read: too short, and not finite.
    EXPECT_THROW(loadAudio(path, 10.0, AudioKeep::ModelInputOnly), Error);
    const std::string bad = dir.file("nan.wav");
    auto samples = sine(440, 16000, 6.0, 1);
    samples[70000] = std::nanf("");
    ASSERT_TRUE(writeWithSndfile(bad, SF_FORMAT_WAV | SF_FORMAT_FLOAT, samples, 16000, 1));
    try {
        loadAudio(bad, 0.1, AudioKeep::ModelInputOnly);
        FAIL() << "NaN accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("sample 70000"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
}

TEST(Audio, ModelAudioReaderHandsOutBoundedPiecesThatMakeTheWholeRead) {
    ScratchDir dir("audio");
    const std::string path = dir.file("long.wav");
    ASSERT_TRUE(writeWithSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_16, sine(440, 48000, 5.0, 2), 48000, 2));
    const AudioClip full = loadAudio(path);
    ModelAudioReader reader(path);
    EXPECT_EQ(reader.expectedSamples(), 80000u);
    std::vector<float> all, piece;
    std::size_t pieces = 0, largest = 0;
    while (reader.read(piece)) {
        ++pieces;
        largest = std::max(largest, piece.size());
        all.insert(all.end(), piece.begin(), piece.end());
        piece.clear();
    }
    EXPECT_FALSE(reader.read(piece));  // and stays at the end
    EXPECT_GT(pieces, 3u);
    EXPECT_LE(largest, 65536u);  // one decoded chunk's worth at most, never the clip
    ASSERT_EQ(all.size(), full.mono16k.size());
    EXPECT_EQ(reader.samplesRead(), all.size());
    double err = 0;
    for (std::size_t i = 0; i < all.size(); ++i) err = std::max(err, double(std::abs(all[i] - full.mono16k[i])));
    EXPECT_LT(err, 1e-6);
}

TEST(Audio, ModelAudioReaderRefusesATruncatedWavBeforeReadingIt) {
    ScratchDir dir("audio");
    const std::string path = dir.file("cut.wav");
    writeWav(path, sine(440, 16000, 2.0, 1), 16000);
    std::filesystem::resize_file(path, 44 + 16000);  // half the data chunk's promise
    try {
        ModelAudioReader reader(path);
        FAIL() << "a truncated WAV was opened";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr(path));
        EXPECT_THAT(e.what(), HasSubstr("truncated"));
    }
}

TEST(Audio, EveryWavWidthReadsTheSameTone) {
    ScratchDir dir("audio");
    const auto tone = sine(440, 22050, 0.5, 1);
    for (int subtype :
         {SF_FORMAT_PCM_U8, SF_FORMAT_PCM_16, SF_FORMAT_PCM_24, SF_FORMAT_PCM_32, SF_FORMAT_FLOAT, SF_FORMAT_DOUBLE}) {
        const std::string path = dir.file("tone" + std::to_string(subtype) + ".wav");
        ASSERT_TRUE(writeWithSndfile(path, SF_FORMAT_WAV | subtype, tone, 22050, 1));
        const AudioClip clip = loadAudio(path);
        ASSERT_EQ(clip.original.size(), tone.size()) << path;
        const float tolerance = subtype == SF_FORMAT_PCM_U8 ? 1.f / 64 : 1e-4f;
        for (std::size_t i = 0; i < tone.size(); i += 97) ASSERT_NEAR(clip.original[i], tone[i], tolerance) << path;
        EXPECT_EQ(clip.mono16k.size(), 8000u);
    }
}

TEST(Audio, FlacOggOpusAndMp3Load) {
    ScratchDir dir("audio");
    struct Case {
        const char* name;
        int format;
        int rate;
        const char* formatName;
        double lengthTolerance;  // lossy codecs pad or trim a little
    };
    const Case cases[] = {
        {"tone.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 48000, "FLAC 16-bit", 0.0},
        {"tone.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS, 22050, "Ogg Vorbis", 0.05},
        {"tone.opus", SF_FORMAT_OGG | SF_FORMAT_OPUS, 48000, "Ogg Opus", 0.05},
        {"tone.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 44100, "MP3", 0.1},
    };
    for (const Case& c : cases) {
        const std::string path = dir.file(c.name);
        ASSERT_TRUE(writeWithSndfile(path, c.format, sine(440, c.rate, 1.0, 1), c.rate, 1))
            << "this libsndfile cannot write " << c.name;
        const AudioInfo info = probeAudio(path);
        EXPECT_EQ(info.format, c.formatName);
        EXPECT_EQ(info.sampleRate, c.rate);
        EXPECT_EQ(info.channels, 1);
        const AudioClip clip = loadAudio(path);
        EXPECT_EQ(clip.originalRate, c.rate) << c.name;
        EXPECT_NEAR(double(clip.mono16k.size()), 16000.0, 16000.0 * c.lengthTolerance) << c.name;
        expectTone440(clip.mono16k, double(clip.mono16k.size()) / kModelSampleRate);
    }
}

TEST(Audio, ProbeReportsHeaderFacts) {
    ScratchDir dir("audio");
    const std::string path = dir.file("stereo.wav");
    ASSERT_TRUE(writeWithSndfile(path, SF_FORMAT_WAV | SF_FORMAT_PCM_24, sine(440, 44100, 0.25, 2), 44100, 2));
    const AudioInfo info = probeAudio(path);
    EXPECT_EQ(info.sampleRate, 44100);
    EXPECT_EQ(info.channels, 2);
    EXPECT_EQ(info.frames, 11025);
    EXPECT_EQ(info.format, "WAV PCM 24-bit");
    EXPECT_DOUBLE_EQ(info.duration(), 0.25);
}

TEST(Audio, ToMonoAveragesChannels) {
    const std::vector<float> stereo = {0.5f, 0.25f, -1.f, 1.f, 0.2f, 0.f};
    EXPECT_THAT(toMono(stereo, 2), ::testing::ElementsAre(0.375f, 0.f, 0.1f));
    const std::vector<float> three = {0.3f, 0.6f, 0.9f};
    ASSERT_EQ(toMono(three, 3).size(), 1u);
    EXPECT_NEAR(toMono(three, 3)[0], 0.6f, 1e-6f);
    EXPECT_THROW(toMono(stereo, 0), Error);
}

// A long input crosses the converter's chunk boundaries: the output must still be one smooth
// sine (compared sample by sample with the ideal 16 kHz signal), and exactly round(n * ratio) long.
TEST(Audio, ChunkedResamplingIsSeamless) {
    const auto input = sine(440, 44100, 3.0, 1);
    const auto out = resample(input, 44100, 16000);
    ASSERT_EQ(out.size(), 48000u);
    const auto ideal = sine(440, 16000, 3.0, 1);
    double worst = 0;
    for (std::size_t i = 200; i + 200 < out.size(); ++i) worst = std::max(worst, double(std::abs(out[i] - ideal[i])));
    EXPECT_LT(worst, 2e-3);
    EXPECT_EQ(resample(input, 44100, 44100), input);
    EXPECT_EQ(resample({0.1f, 0.2f, 0.3f, 0.4f}, 8000, 16000).size(), 8u);
    EXPECT_THROW(resample(input, 0, 16000), Error);
}

TEST(Audio, WriteWavRoundTripsAt16Bit) {
    ScratchDir dir("audio");
    const std::string path = dir.file("out.wav");
    auto samples = sine(440, 16000, 0.5, 1, 0.9f);
    samples[10] = 1.5f;  // clipped, not wrapped
    samples[11] = -2.0f;
    writeWav(path, samples, 16000);
    SF_INFO info{};
    SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(info.format, SF_FORMAT_WAV | SF_FORMAT_PCM_16);
    sf_close(f);
    EXPECT_EQ(std::filesystem::file_size(path), 44u + samples.size() * 2);
    const AudioClip clip = loadAudio(path);
    ASSERT_EQ(clip.original.size(), samples.size());
    EXPECT_EQ(clip.mono16k.size(), samples.size());  // already 16 kHz: untouched
    EXPECT_NEAR(clip.original[10], 1.f, 1e-4f);
    EXPECT_NEAR(clip.original[11], -1.f, 1e-4f);
    for (std::size_t i = 20; i < samples.size(); i += 13) ASSERT_NEAR(clip.original[i], samples[i], 2.0f / 32767);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"out.wav"});  // no temporary left behind
}

TEST(Audio, WriteWavFailureLeavesNothing) {
    ScratchDir dir("audio");
    const std::string path = dir.file("missing-folder/out.wav");
    EXPECT_THROW(writeWav(path, {0.f, 0.1f}, 16000), Error);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_THROW(writeWav(dir.file("bad.wav"), {0.f}, 0), Error);
    EXPECT_TRUE(dir.names().empty());
}

TEST(Audio, BrokenInputsNameTheFile) {
    ScratchDir dir("audio");
    auto expectError = [](const std::string& path, const std::string& problem) {
        try {
            loadAudio(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const Error& e) {
            EXPECT_THAT(e.what(), HasSubstr(path));
            EXPECT_THAT(e.what(), HasSubstr(problem));
        }
    };
    expectError(dir.file("nothing.wav"), "no such file");
    parley::test::writeBytes(dir.file("text.wav"), "this is not audio at all, just some words in a file");
    expectError(dir.file("text.wav"), "not a readable audio file");
    const std::string full = [&] {
        const std::string p = dir.file("full.wav");
        writeWav(p, sine(440, 16000, 0.5, 1), 16000);
        return parley::test::readBytes(p);
    }();
    parley::test::writeBytes(dir.file("header-only.wav"), full.substr(0, 20));
    expectError(dir.file("header-only.wav"), "not a readable audio file");
    ASSERT_TRUE(writeWithSndfile(dir.file("empty.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, {}, 16000, 1));
    expectError(dir.file("empty.wav"), "empty");
    ASSERT_TRUE(
        writeWithSndfile(dir.file("short.wav"), SF_FORMAT_WAV | SF_FORMAT_PCM_16, sine(440, 16000, 0.05, 1), 16000, 1));
    expectError(dir.file("short.wav"), "too short (0.050 s");
    EXPECT_NO_THROW(loadAudio(dir.file("short.wav"), 0.01));
    expectError(dir.path().string(), "is a folder");
    EXPECT_THROW(probeAudio(dir.file("text.wav")), Error);
}
