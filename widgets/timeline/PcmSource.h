#pragma once
// A QIODevice that streams an AudioClip's original samples as interleaved 16-bit PCM, looping
// seamlessly when asked. It counts the frames it handed out, which the player turns into a clock.
#include <QIODevice>
#include <atomic>
#include <memory>

#include "parley/base/Audio.h"

namespace parley::widgets {

class PcmSource : public QIODevice {
    Q_OBJECT
public:
    PcmSource(std::shared_ptr<const parley::AudioClip> clip, long long startFrame, bool loop,
              QObject* parent = nullptr);
    void setLoop(bool loop) { loop_ = loop; }
    long long framesDelivered() const { return delivered_; }  // since start, including loops
    long long startFrame() const { return start_; }
    long long totalFrames() const;
    bool atEnd() const override;
    qint64 bytesAvailable() const override;

protected:
    qint64 readData(char* data, qint64 maxSize) override;
    qint64 writeData(const char*, qint64) override { return -1; }

private:
    std::shared_ptr<const parley::AudioClip> clip_;
    long long start_;
    long long cursor_;
    long long delivered_ = 0;
    std::atomic<bool> loop_;
};

}  // namespace parley::widgets
