#include "timeline/PcmSource.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace parley::widgets {

PcmSource::PcmSource(std::shared_ptr<const parley::AudioClip> clip, long long startFrame, bool loop, QObject* parent)
    : QIODevice(parent), clip_(std::move(clip)), start_(startFrame), cursor_(startFrame), loop_(loop) {
    open(QIODevice::ReadOnly);
}

long long PcmSource::totalFrames() const {
    return clip_ && clip_->channels > 0 ? (long long)(clip_->original.size() / std::size_t(clip_->channels)) : 0;
}

bool PcmSource::atEnd() const { return !loop_ && cursor_ >= totalFrames(); }

qint64 PcmSource::bytesAvailable() const {
    const long long frames = loop_ ? totalFrames() : std::max(0LL, totalFrames() - cursor_);
    return frames * clip_->channels * 2 + QIODevice::bytesAvailable();
}

qint64 PcmSource::readData(char* data, qint64 maxSize) {
    const int channels = clip_ ? clip_->channels : 0;
    const long long total = totalFrames();
    if (channels <= 0 || total == 0) return 0;
    const long long bytesPerFrame = 2LL * channels;
    long long want = maxSize / bytesPerFrame;
    auto* out = reinterpret_cast<std::int16_t*>(data);
    long long written = 0;
    while (want > 0) {
        if (cursor_ >= total) {
            if (!loop_) break;
            cursor_ = 0;
        }
        const long long n = std::min(want, total - cursor_);
        const float* in = clip_->original.data() + cursor_ * channels;
        for (long long i = 0; i < n * channels; ++i)
            out[written * channels + i] = std::int16_t(std::lround(std::clamp(in[i], -1.f, 1.f) * 32767.f));
        cursor_ += n;
        written += n;
        want -= n;
    }
    delivered_ += written;
    return written * bytesPerFrame;
}

}  // namespace parley::widgets
