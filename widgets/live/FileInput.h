#pragma once
// "Live from file": a recording fed to the live path at real time, chunk by chunk as a
// microphone would deliver it, for machines without an input device and for repeatable takes.
#include <QElapsedTimer>
#include <QTimer>
#include <memory>

#include "live/LiveAudioInput.h"
#include "parley/base/Audio.h"

namespace parley::widgets {

class FileInput : public LiveAudioInput {
    Q_OBJECT
public:
    FileInput(std::shared_ptr<const parley::AudioClip> clip, QObject* parent = nullptr);
    void start() override;
    void stop() override;
    QString description() const override;

private:
    void tick();
    std::shared_ptr<const parley::AudioClip> clip_;
    QTimer timer_;
    QElapsedTimer clock_;
    std::size_t sent_ = 0;
};

}  // namespace parley::widgets
