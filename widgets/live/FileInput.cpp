#include "live/FileInput.h"

#include <QFileInfo>

namespace parley::widgets {

FileInput::FileInput(std::shared_ptr<const parley::AudioClip> clip, QObject* parent)
    : LiveAudioInput(parent), clip_(std::move(clip)) {
    timer_.setParent(this);  // moves with the input to its thread
    timer_.setInterval(10);  // a 10 ms device period; the clock, not the timer, decides how much
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &FileInput::tick);
}

void FileInput::start() {
    sent_ = 0;
    clock_.start();
    timer_.start();
}

void FileInput::stop() { timer_.stop(); }

QString FileInput::description() const {
    return tr("file %1").arg(QFileInfo(QString::fromStdString(clip_->path)).fileName());
}

void FileInput::tick() {
    const auto& audio = clip_->mono16k;
    const auto due =
        std::min(audio.size(), std::size_t(double(clock_.nsecsElapsed()) * 1e-9 * parley::kModelSampleRate));
    if (due > sent_) {
        emit samples(std::vector<float>(audio.begin() + std::ptrdiff_t(sent_), audio.begin() + std::ptrdiff_t(due)));
        sent_ = due;
    }
    if (sent_ >= audio.size()) {
        timer_.stop();
        emit ended();
    }
}

}  // namespace parley::widgets
