// Audio in through libsndfile, resampling through libsamplerate, WAV out by hand (a 44-byte
// header and 16-bit samples are simpler to get exactly right than a virtual-IO sndfile handle).
#include "parley/base/Audio.h"

#include <samplerate.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "base/AudioFormatName.h"
#include "base/SndfileOpen.h"
#include "base/WavTruncation.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"
#include "parley/base/ModelAudioReader.h"
#include "parley/base/StreamResampler.h"

namespace parley {
namespace {

void appendLittleEndian(std::string& out, std::uint32_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

}  // namespace

namespace {

// The converter's flush may differ from round(n * ratio) by a sample; fix the length so
// audio-to-frame alignment downstream is exact and reproducible.
void fixLength(std::vector<float>& out, std::size_t inputSamples, double ratio) {
    out.resize(static_cast<std::size_t>(std::llround(double(inputSamples) * ratio)), 0.f);
}

}  // namespace

AudioClip loadAudio(const std::string& path, double minSeconds, AudioKeep keep) {
    AudioClip clip;
    clip.path = path;
    if (keep == AudioKeep::ModelInputOnly) {
        // Mixed, clamped and resampled as it is decoded (memory: the 16 kHz mono).
        ModelAudioReader reader(path, minSeconds);
        clip.originalRate = reader.originalRate();
        clip.channels = reader.channels();
        while (reader.read(clip.mono16k)) {}
        return clip;
    }
    SF_INFO info;
    SndfilePtr file = openForReading(path, info);
    clip.originalRate = info.samplerate;
    clip.channels = info.channels;
    const auto channels = static_cast<std::size_t>(info.channels);
    // Read in chunks until the decoder runs dry: some formats (MP3, Ogg) report estimated lengths.
    constexpr sf_count_t kChunkFrames = 1 << 16;
    std::vector<float> chunk(static_cast<std::size_t>(kChunkFrames) * channels);
    if (info.frames > 0 && info.frames < (sf_count_t(1) << 31))
        clip.original.reserve(static_cast<std::size_t>(info.frames) * channels);
    std::size_t frames = 0;
    for (;;) {
        const sf_count_t got = sf_readf_float(file.get(), chunk.data(), kChunkFrames);
        if (got <= 0) break;
        const std::size_t n = static_cast<std::size_t>(got) * channels;
        requireFiniteAudio(path, chunk.data(), n, frames, info.channels, info.samplerate);
        frames += static_cast<std::size_t>(got);
        clip.original.insert(clip.original.end(), chunk.begin(), chunk.begin() + std::ptrdiff_t(n));
    }
    // A decoder error after some audio (a damaged MP3 tail) keeps what was decoded; with no audio
    // at all the file is unusable and the decoder's reason is the most useful message.
    if (frames == 0) {
        if (sf_error(file.get()) != SF_ERR_NO_ERROR)
            throw Error(path, std::string("audio data is corrupt (") + sf_strerror(file.get()) + ")");
        throw Error(path, "audio file is empty (no samples)");
    }
    // libsndfile shortens a cut-off WAV without a word; say so rather than animate half of it.
    if ((info.format & SF_FORMAT_TYPEMASK) == SF_FORMAT_WAV)
        if (auto problem = wavTruncation(path)) throw Error(path, *problem);
    const double seconds = double(frames) / clip.originalRate;
    if (seconds < minSeconds) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "audio is too short (%.3f s; at least %.3f s needed)", seconds, minSeconds);
        throw Error(path, buf);
    }
    // Decoders may overshoot [-1, 1] slightly (lossy codecs, float WAVs); the model expects the range.
    std::vector<float> mono = toMono(clip.original, clip.channels);
    for (float& s : mono) s = std::clamp(s, -1.f, 1.f);
    try {
        clip.mono16k = resample(mono, clip.originalRate, kModelSampleRate);
    } catch (const Error& e) {
        throw Error(path, e.what());
    }
    return clip;
}

AudioInfo probeAudio(const std::string& path) {
    SF_INFO info;
    SndfilePtr file = openForReading(path, info);
    AudioInfo result;
    result.sampleRate = info.samplerate;
    result.channels = info.channels;
    result.frames = info.frames;
    result.format = audioFormatName(info.format);
    return result;
}

std::vector<float> toMono(const std::vector<float>& interleaved, int channels) {
    if (channels <= 0) throw Error("toMono: channel count must be positive");
    if (channels == 1) return interleaved;
    const std::size_t frames = interleaved.size() / static_cast<std::size_t>(channels);
    std::vector<float> mono(frames);
    const float scale = 1.f / static_cast<float>(channels);
    for (std::size_t i = 0; i < frames; ++i) {
        const float* frame = interleaved.data() + i * channels;
        float sum = 0.f;
        for (int c = 0; c < channels; ++c) sum += frame[c];
        mono[i] = sum * scale;
    }
    return mono;
}

std::vector<float> resample(const std::vector<float>& mono, int fromRate, int toRate) {
    if (fromRate <= 0 || toRate <= 0) throw Error("resample: sample rates must be positive");
    if (fromRate == toRate || mono.empty()) return mono;
    const double ratio = double(toRate) / double(fromRate);
    if (!src_is_valid_ratio(ratio))
        throw Error("resample: unsupported rate conversion " + std::to_string(fromRate) + " Hz -> " +
                    std::to_string(toRate) + " Hz");
    StreamResampler converter(fromRate, toRate, StreamResampler::Quality::Best);
    std::vector<float> out;
    out.reserve(static_cast<std::size_t>(std::llround(double(mono.size()) * ratio)) + 16);
    converter.process(mono.data(), mono.size(), out);
    converter.flush(out);
    fixLength(out, mono.size(), ratio);
    return out;
}

void writeWav(const std::string& path, const std::vector<float>& mono, int sampleRate) {
    if (sampleRate <= 0) throw Error(path, "cannot write WAV with a non-positive sample rate");
    const std::uint64_t dataBytes = std::uint64_t(mono.size()) * 2;
    if (dataBytes > 0xFFFFFFFFull - 36) throw Error(path, "audio too long for a WAV file (over 4 GiB)");
    std::string bytes;
    bytes.reserve(44 + dataBytes);
    bytes += "RIFF";
    appendLittleEndian(bytes, static_cast<std::uint32_t>(36 + dataBytes), 4);
    bytes += "WAVEfmt ";
    appendLittleEndian(bytes, 16, 4);  // fmt chunk size
    appendLittleEndian(bytes, 1, 2);   // PCM
    appendLittleEndian(bytes, 1, 2);   // mono
    appendLittleEndian(bytes, static_cast<std::uint32_t>(sampleRate), 4);
    appendLittleEndian(bytes, static_cast<std::uint32_t>(sampleRate) * 2, 4);  // byte rate
    appendLittleEndian(bytes, 2, 2);                                           // block align
    appendLittleEndian(bytes, 16, 2);                                          // bits per sample
    bytes += "data";
    appendLittleEndian(bytes, static_cast<std::uint32_t>(dataBytes), 4);
    for (float s : mono) {
        const float clamped = std::isfinite(s) ? std::clamp(s, -1.f, 1.f) : 0.f;
        const auto v = static_cast<std::int16_t>(std::lround(clamped * 32767.f));
        appendLittleEndian(bytes, static_cast<std::uint16_t>(v), 2);
    }
    AtomicFile file(path);
    file.write(bytes);
    file.commit();
}

}  // namespace parley
