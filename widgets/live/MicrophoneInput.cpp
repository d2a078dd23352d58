#include "live/MicrophoneInput.h"

#include <QAudioSource>
#include <QIODevice>

#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/StreamResampler.h"

namespace parley::widgets {

MicrophoneInput::MicrophoneInput(const QAudioDevice& device, QObject* parent)
    : LiveAudioInput(parent), device_(device) {
    devices_.setParent(this);  // moves with the input to its thread
    connect(&devices_, &QMediaDevices::audioInputsChanged, this, [this] {
        if (!source_) return;
        for (const QAudioDevice& d : QMediaDevices::audioInputs())
            if (d.id() == device_.id()) return;
        fail(tr("the input device \"%1\" was removed").arg(device_.description()));
    });
}

MicrophoneInput::~MicrophoneInput() { stop(); }

QString MicrophoneInput::description() const { return device_.description(); }

void MicrophoneInput::start() {
    if (device_.isNull()) return fail(tr("there is no audio input device"));
    // Float mono at the device's own rate where it offers it; whatever it prefers otherwise.
    QAudioFormat format = device_.preferredFormat();
    QAudioFormat wanted = format;
    wanted.setChannelCount(1);
    wanted.setSampleFormat(QAudioFormat::Float);
    if (device_.isFormatSupported(wanted)) format = wanted;
    if (format.sampleFormat() != QAudioFormat::Float && format.sampleFormat() != QAudioFormat::Int16) {
        format.setSampleFormat(QAudioFormat::Int16);
        if (!device_.isFormatSupported(format)) return fail(tr("the device offers no sample format Parley reads"));
    }
    channels_ = std::max(1, format.channelCount());
    try {
        resampler_ = std::make_unique<parley::StreamResampler>(format.sampleRate(), parley::kModelSampleRate);
    } catch (const parley::Error& e) {
        return fail(QString::fromStdString(e.what()));
    }
    source_ = std::make_unique<QAudioSource>(device_, format);
    source_->setBufferSize(format.bytesForDuration(100000));  // 100 ms of slack for the GUI thread
    connect(source_.get(), &QAudioSource::stateChanged, this, [this](QAudio::State state) {
        if (state == QAudio::StoppedState && source_ && source_->error() != QAudio::NoError)
            fail(source_->error() == QAudio::OpenError ? tr("the input device could not be opened")
                                                       : tr("the input device stopped delivering audio"));
    });
    io_ = source_->start();
    if (!io_) return fail(tr("the input device could not be opened"));
    connect(io_, &QIODevice::readyRead, this, &MicrophoneInput::read);
}

void MicrophoneInput::stop() {
    if (source_) {
        source_->disconnect(this);
        source_->stop();
    }
    source_.reset();
    io_ = nullptr;
}

void MicrophoneInput::read() {
    if (!io_ || !source_) return;
    const QByteArray bytes = io_->readAll();
    const QAudioFormat format = source_->format();
    const int frameBytes = format.bytesPerFrame();
    if (frameBytes <= 0) return;
    const qsizetype frames = bytes.size() / frameBytes;
    std::vector<float> mono(std::size_t(frames), 0.f);
    for (qsizetype f = 0; f < frames; ++f) {
        float sum = 0;
        for (int c = 0; c < channels_; ++c)
            sum += format.normalizedSampleValue(bytes.constData() + f * frameBytes + c * format.bytesPerSample());
        mono[std::size_t(f)] = sum / float(channels_);
    }
    std::vector<float> out;
    resampler_->process(mono.data(), mono.size(), out);
    if (!out.empty()) emit samples(out);
}

void MicrophoneInput::fail(const QString& why) {
    stop();
    emit failed(tr("Live input from %1 ended: %2.").arg(description(), why));
}

}  // namespace parley::widgets
