#pragma once
// A microphone through Qt Multimedia's QAudioSource: the device's own rate and format, mixed to
// mono and resampled to 16 kHz as it arrives. Losing the device (unplugged, taken by another
// program, an audio server restart) ends the input with failed(), never a hang.
#include <QAudioDevice>
#include <QMediaDevices>
#include <memory>

#include "live/LiveAudioInput.h"

class QAudioSource;
class QIODevice;

namespace parley {
class StreamResampler;
}

namespace parley::widgets {

class MicrophoneInput : public LiveAudioInput {
    Q_OBJECT
public:
    MicrophoneInput(const QAudioDevice& device, QObject* parent = nullptr);
    ~MicrophoneInput() override;
    void start() override;
    void stop() override;
    QString description() const override;

private:
    void read();
    void fail(const QString& why);
    QAudioDevice device_;
    QMediaDevices devices_;
    std::unique_ptr<QAudioSource> source_;
    std::unique_ptr<parley::StreamResampler> resampler_;
    QIODevice* io_ = nullptr;
    int channels_ = 1;
};

}  // namespace parley::widgets
