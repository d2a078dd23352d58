#pragma once
// Playback through Qt Multimedia, and the clock the animation follows: position() is the time
// of the sample being heard (what the sink consumed minus what it still buffers). Without an
// output device, or when the device refuses the clip's format, it keeps time with a monotonic
// timer instead — silent playback — and says so once through notice().
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

#include "parley/base/Audio.h"

class QAudioSink;

namespace parley::widgets {

class PcmSource;

class AudioPlayer : public QObject {
    Q_OBJECT
public:
    explicit AudioPlayer(QObject* parent = nullptr);
    ~AudioPlayer() override;

    void setAudio(std::shared_ptr<const parley::AudioClip> clip);
    double duration() const;
    double position() const;
    bool isPlaying() const { return playing_; }
    bool isLooping() const { return loop_; }
    bool isSilent() const { return silent_; }
    void setForceSilent(bool silent) { forceSilent_ = silent; }  // tests, --screenshot

public slots:
    void play();
    void pause();
    void togglePlay() { playing_ ? pause() : play(); }
    void seek(double seconds);
    void setLoop(bool loop);

signals:
    void positionChanged(double seconds);
    void playingChanged(bool playing);
    void notice(const QString& message);

private:
    void tick();
    bool startSink(double from);
    void stopSink();

    std::shared_ptr<const parley::AudioClip> clip_;
    std::unique_ptr<QAudioSink> sink_;
    std::unique_ptr<PcmSource> source_;
    QTimer ticker_;
    QElapsedTimer silentClock_;
    double silentStart_ = 0;
    double pausedAt_ = 0;
    bool playing_ = false, loop_ = false, silent_ = false, forceSilent_ = false, warned_ = false;
};

}  // namespace parley::widgets
