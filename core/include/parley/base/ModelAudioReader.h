#pragma once
// The model's input read from a file a piece at a time: 16 kHz mono in [-1, 1], mixed, clamped
// and resampled while the file is decoded, so a caller that consumes the pieces as they come
// (the streamed encoder of `animate`) holds a few chunks of audio however long the file is.
// The samples are exactly loadAudio(path, minSeconds, AudioKeep::ModelInputOnly)'s.
#include <memory>
#include <string>
#include <vector>

namespace parley {

class ModelAudioReader {
public:
    // Opens and checks the file (a truncated WAV is refused here, before any sample is read).
    // Throws parley::Error naming the file.
    explicit ModelAudioReader(const std::string& path, double minSeconds = 0.1);
    ~ModelAudioReader();
    ModelAudioReader(const ModelAudioReader&) = delete;
    ModelAudioReader& operator=(const ModelAudioReader&) = delete;

    // Appends the next piece (up to about 65k samples) to `out`; returns false, appending
    // nothing, once every sample has been handed out. Throws parley::Error naming the file for a
    // non-finite sample (its index and time), an empty or corrupt file, or audio shorter than
    // minSeconds (found at the end).
    bool read(std::vector<float>& out);

    const std::string& path() const { return path_; }
    int originalRate() const;
    int channels() const;
    // The header's length in model samples; an estimate for formats such as MP3 (0 if unknown).
    std::size_t expectedSamples() const;
    std::size_t samplesRead() const { return handedOut_; }

private:
    struct State;
    std::unique_ptr<State> state_;
    std::string path_;
    std::size_t handedOut_ = 0;
};

}  // namespace parley
