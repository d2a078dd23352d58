#include "timeline/AudioPlayer.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSink>
#include <QMediaDevices>
#include <cmath>

#include "timeline/PcmSource.h"

namespace parley::widgets {

AudioPlayer::AudioPlayer(QObject* parent) : QObject(parent) {
    ticker_.setInterval(8);  // finer than a 60 Hz display frame
    ticker_.setTimerType(Qt::PreciseTimer);
    connect(&ticker_, &QTimer::timeout, this, &AudioPlayer::tick);
}

AudioPlayer::~AudioPlayer() { stopSink(); }

void AudioPlayer::setAudio(std::shared_ptr<const parley::AudioClip> clip) {
    const bool wasPlaying = playing_;
    pause();
    clip_ = std::move(clip);
    pausedAt_ = 0;
    emit positionChanged(0);
    if (wasPlaying) play();
}

double AudioPlayer::duration() const { return clip_ ? clip_->duration() : 0.0; }

double AudioPlayer::position() const {
    if (!playing_) return pausedAt_;
    const double d = duration();
    double t;
    if (silent_) {
        t = silentStart_ + silentClock_.nsecsElapsed() / 1e9;
    } else {
        // What the device consumed, minus what it holds in its buffer, is what is being heard.
        const long long bytesPerFrame = 2LL * clip_->channels;
        const long long buffered = (sink_->bufferSize() - sink_->bytesFree()) / bytesPerFrame;
        const long long heard = std::max(0LL, source_->framesDelivered() - buffered);
        t = double(source_->startFrame() + heard) / clip_->originalRate;
    }
    if (loop_ && d > 0) return std::fmod(t, d);
    return std::min(t, d);
}

bool AudioPlayer::startSink(double from) {
    if (forceSilent_) return false;
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    if (device.isNull()) return false;
    QAudioFormat format;
    format.setSampleRate(clip_->originalRate);
    format.setChannelCount(clip_->channels);
    format.setSampleFormat(QAudioFormat::Int16);
    if (!device.isFormatSupported(format)) return false;
    source_ = std::make_unique<PcmSource>(clip_, (long long)std::llround(from * clip_->originalRate), loop_);
    sink_ = std::make_unique<QAudioSink>(device, format);
    sink_->setBufferSize(clip_->originalRate * clip_->channels * 2 / 10);  // 100 ms: low latency, no underruns
    sink_->start(source_.get());
    if (sink_->error() != QAudio::NoError || sink_->state() == QAudio::StoppedState) {
        stopSink();
        return false;
    }
    return true;
}

void AudioPlayer::stopSink() {
    if (sink_) sink_->stop();
    sink_.reset();
    source_.reset();
}

void AudioPlayer::play() {
    if (playing_ || !clip_ || duration() <= 0) return;
    if (pausedAt_ >= duration() - 1e-3) pausedAt_ = 0;
    silent_ = !startSink(pausedAt_);
    if (silent_) {
        silentStart_ = pausedAt_;
        silentClock_.start();
        if (!warned_) {
            warned_ = true;
            emit notice(forceSilent_
                            ? tr("Playing silently.")
                            : tr("No audio output device: playing silently, the animation still follows the clock."));
        }
    }
    playing_ = true;
    ticker_.start();
    emit playingChanged(true);
}

void AudioPlayer::pause() {
    if (!playing_) return;
    pausedAt_ = position();
    stopSink();
    playing_ = false;
    ticker_.stop();
    emit playingChanged(false);
    emit positionChanged(pausedAt_);
}

void AudioPlayer::seek(double seconds) {
    seconds = std::clamp(seconds, 0.0, duration());
    if (playing_) {
        stopSink();
        playing_ = false;
        pausedAt_ = seconds;
        play();
    } else {
        pausedAt_ = seconds;
    }
    emit positionChanged(seconds);
}

void AudioPlayer::setLoop(bool loop) {
    if (loop == loop_) return;
    const double t = position();
    loop_ = loop;
    if (playing_) seek(t);  // restart the stream with the new end behaviour
}

void AudioPlayer::tick() {
    const double t = position();
    emit positionChanged(t);
    if (!loop_ && t >= duration() - 1e-4) {
        pause();
        pausedAt_ = duration();
    }
}

}  // namespace parley::widgets
