#include "parley/base/ModelAudioReader.h"

#include <algorithm>
#include <cmath>

#include "base/SndfileOpen.h"
#include "base/WavTruncation.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/StreamResampler.h"

namespace parley {
namespace {

constexpr sf_count_t kChunkFrames = 1 << 16;
// The converter's flush may end a sample or two off round(n * ratio); the length is fixed to that
// at the end, so this many converted samples are held back until then (its overshoot is far less).
constexpr std::size_t kHoldBack = 256;

}  // namespace

struct ModelAudioReader::State {
    SF_INFO info{};
    SndfilePtr file;
    std::unique_ptr<StreamResampler> converter;
    std::vector<float> chunk, pending;  // decoded interleaved; converted but not handed out
    std::size_t framesDecoded = 0;
    double minSeconds = 0;
    bool finished = false;
};

ModelAudioReader::ModelAudioReader(const std::string& path, double minSeconds)
    : state_(std::make_unique<State>()), path_(path) {
    State& s = *state_;
    s.file = openForReading(path, s.info);
    s.minSeconds = minSeconds;
    // libsndfile shortens a cut-off WAV without a word; say so rather than animate half of it.
    if ((s.info.format & SF_FORMAT_TYPEMASK) == SF_FORMAT_WAV)
        if (auto problem = wavTruncation(path)) throw Error(path, *problem);
    if (s.info.samplerate != kModelSampleRate) {
        try {
            s.converter =
                std::make_unique<StreamResampler>(s.info.samplerate, kModelSampleRate, StreamResampler::Quality::Best);
        } catch (const Error& e) {
            throw Error(path, e.what());
        }
    }
    s.chunk.resize(static_cast<std::size_t>(kChunkFrames) * static_cast<std::size_t>(s.info.channels));
}

ModelAudioReader::~ModelAudioReader() = default;

int ModelAudioReader::originalRate() const { return state_->info.samplerate; }
int ModelAudioReader::channels() const { return state_->info.channels; }

std::size_t ModelAudioReader::expectedSamples() const {
    const auto& info = state_->info;
    if (info.frames <= 0) return 0;
    return static_cast<std::size_t>(std::llround(double(info.frames) * kModelSampleRate / info.samplerate));
}

bool ModelAudioReader::read(std::vector<float>& out) {
    State& s = *state_;
    const auto channels = static_cast<std::size_t>(s.info.channels);
    while (!s.finished) {
        const sf_count_t got = sf_readf_float(s.file.get(), s.chunk.data(), kChunkFrames);
        if (got <= 0) {
            s.finished = true;
            break;
        }
        const std::size_t n = static_cast<std::size_t>(got) * channels;
        requireFiniteAudio(path_, s.chunk.data(), n, s.framesDecoded, s.info.channels, s.info.samplerate);
        s.framesDecoded += static_cast<std::size_t>(got);
        std::vector<float> mono(s.chunk.begin(), s.chunk.begin() + std::ptrdiff_t(n));
        mono = toMono(mono, s.info.channels);
        for (float& v : mono) v = std::clamp(v, -1.f, 1.f);
        if (!s.converter) {
            out.insert(out.end(), mono.begin(), mono.end());
            handedOut_ += mono.size();
            return true;
        }
        s.converter->process(mono.data(), mono.size(), s.pending);
        if (s.pending.size() > kHoldBack) {
            const auto ready = std::ptrdiff_t(s.pending.size() - kHoldBack);
            out.insert(out.end(), s.pending.begin(), s.pending.begin() + ready);
            s.pending.erase(s.pending.begin(), s.pending.begin() + ready);
            handedOut_ += std::size_t(ready);
            return true;
        }
    }
    if (!s.file) return false;  // the end was reached and checked on an earlier call
    // A decoder error after some audio (a damaged MP3 tail) keeps what was decoded; with no audio
    // at all the file is unusable and the decoder's reason is the most useful message.
    if (s.framesDecoded == 0) {
        if (sf_error(s.file.get()) != SF_ERR_NO_ERROR)
            throw Error(path_, std::string("audio data is corrupt (") + sf_strerror(s.file.get()) + ")");
        throw Error(path_, "audio file is empty (no samples)");
    }
    const double seconds = double(s.framesDecoded) / s.info.samplerate;
    if (seconds < s.minSeconds) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "audio is too short (%.3f s; at least %.3f s needed)", seconds, s.minSeconds);
        throw Error(path_, buf);
    }
    s.file.reset();
    if (!s.converter) return false;
    s.converter->flush(s.pending);
    const auto total = static_cast<std::size_t>(std::llround(double(s.framesDecoded) * s.converter->ratio()));
    s.pending.resize(total > handedOut_ ? total - handedOut_ : 0, 0.f);
    if (s.pending.empty()) return false;
    out.insert(out.end(), s.pending.begin(), s.pending.end());
    handedOut_ += s.pending.size();
    s.pending.clear();
    return true;
}

}  // namespace parley
