#pragma once
// Audio in: anything libsndfile reads (WAV of every width, FLAC, Ogg Vorbis/Opus, MP3), any
// rate and channel count. The model sees mono float at 16 kHz, resampled with libsamplerate;
// the original interleaved samples are kept for playback.
#include <string>
#include <vector>

namespace parley {

constexpr int kModelSampleRate = 16000;

struct AudioClip {
    std::string path;
    std::vector<float> mono16k;   // model input, [-1, 1]
    std::vector<float> original;  // interleaved, original rate and channels, for playback
    int originalRate = 0;
    int channels = 0;
    double duration() const {
        if (original.empty()) return double(mono16k.size()) / kModelSampleRate;  // loaded for the model only
        return originalRate > 0 && channels > 0 ? double(original.size()) / channels / originalRate : 0.0;
    }
};

struct AudioInfo {
    int sampleRate = 0;
    int channels = 0;
    long long frames = 0;
    std::string format;  // e.g. "WAV PCM 16-bit", "FLAC", "MP3"
    double duration() const { return sampleRate > 0 ? double(frames) / sampleRate : 0.0; }
};

// What loadAudio keeps: the original samples too (for playback), or only the 16 kHz mono model
// input, mixed and resampled while the file is decoded, so an hour of 48 kHz stereo needs the
// 230 MB of its model input and not 1.4 GB more for the original and its mono copy.
enum class AudioKeep { Original, ModelInputOnly };

// Reads and converts. Throws parley::Error naming the file for unreadable, empty, or shorter
// than minSeconds files.
AudioClip loadAudio(const std::string& path, double minSeconds = 0.1, AudioKeep keep = AudioKeep::Original);
AudioInfo probeAudio(const std::string& path);

// Mixes interleaved audio to mono and resamples it (libsamplerate, best sinc quality).
std::vector<float> toMono(const std::vector<float>& interleaved, int channels);
std::vector<float> resample(const std::vector<float>& mono, int fromRate, int toRate);

// Writes mono float samples as 16-bit PCM WAV (the synthetic corpus' format). Atomic.
void writeWav(const std::string& path, const std::vector<float>& mono, int sampleRate);

}  // namespace parley
