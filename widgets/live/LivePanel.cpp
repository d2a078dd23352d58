#include "live/LivePanel.h"

#include <QAudioDevice>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMediaDevices>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

#include "common/AudioFileFilter.h"
#include "engine/AnimationEngine.h"
#include "live/FileInput.h"
#include "live/LiveSession.h"
#include "live/MicrophoneInput.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/model/Animator.h"

namespace parley::widgets {

namespace {
const QString kFileSource = QStringLiteral("file");
}

LivePanel::LivePanel(AnimationEngine* engine, QWidget* parent) : QWidget(parent), engine_(engine) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Input")));
    source_ = new QComboBox;
    layout->addWidget(source_);
    auto* buttons = new QHBoxLayout;
    liveButton_ = new QPushButton(tr("Go Live"));
    liveButton_->setCheckable(true);
    liveButton_->setToolTip(tr("Animate the face from the input as it arrives"));
    recordButton_ = new QPushButton(tr("Record"));
    recordButton_->setCheckable(true);
    recordButton_->setEnabled(false);
    recordButton_->setToolTip(tr("Keep the audio as a new take: it becomes the project's audio when you stop"));
    buttons->addWidget(liveButton_);
    buttons->addWidget(recordButton_);
    layout->addLayout(buttons);
    layout->addWidget(new QLabel(tr("Level")));
    meter_ = new QProgressBar;
    meter_->setRange(-60, 0);
    meter_->setValue(-60);
    meter_->setFormat(tr("silent"));
    layout->addWidget(meter_);
    latency_ = new QLabel(tr("Latency: -"));
    latency_->setToolTip(tr("Look-ahead (audio the network reads past a frame) + one input chunk + compute"));
    layout->addWidget(latency_);
    status_ = new QLabel;
    status_->setWordWrap(true);
    layout->addWidget(status_);
    layout->addStretch();

    refreshSources();
    auto* devices = new QMediaDevices(this);
    connect(devices, &QMediaDevices::audioInputsChanged, this, &LivePanel::refreshSources);
    connect(liveButton_, &QPushButton::clicked, this, [this](bool on) { on ? goLive() : stopLive(); });
    connect(recordButton_, &QPushButton::toggled, this, &LivePanel::setRecording);
    poll_.setInterval(15);
    connect(&poll_, &QTimer::timeout, this, &LivePanel::poll);
    // A style or gain edit re-decodes the project's audio; the live face follows the same inputs.
    connect(engine_, &AnimationEngine::animationChanged, this, [this] {
        if (!session_) return;
        if (auto in = engine_->decodeInputs()) session_->setStyle(in->style, in->gains);
    });
}

LivePanel::~LivePanel() {
    // The window around is going away: stop without telling it (its views may be gone already).
    blockSignals(true);
    stopLive();
}

void LivePanel::refreshSources() {
    const QString current = source_->currentData().toString();
    source_->clear();
    for (const QAudioDevice& d : QMediaDevices::audioInputs())
        source_->addItem(d.description(), QString::fromUtf8(d.id()));
    if (QMediaDevices::audioInputs().isEmpty()) source_->addItem(tr("No input device found"), QString());
    source_->addItem(tr("Audio file… (live from file)"), kFileSource);
    const int again = source_->findData(current);
    source_->setCurrentIndex(again >= 0 ? again : 0);
}

void LivePanel::goLive() {
    if (session_) return;
    if (source_->currentData().toString() == kFileSource) {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Play an Audio File Live"), {}, audioFileDialogFilter());
        if (path.isEmpty()) {
            liveButton_->setChecked(false);
            return;
        }
        return goLiveFromFile(path);
    }
    if (QMediaDevices::audioInputs().isEmpty())
        return showProblem(
            tr("No audio input device was found. Choose \"Audio file…\" to play a recording through the "
               "live path instead."));
    QAudioDevice device = QMediaDevices::defaultAudioInput();
    for (const QAudioDevice& d : QMediaDevices::audioInputs())
        if (QString::fromUtf8(d.id()) == source_->currentData().toString()) device = d;
    goLive(std::make_unique<MicrophoneInput>(device));
}

void LivePanel::goLiveFromFile(const QString& path) {
    if (session_) return;
    std::shared_ptr<const parley::AudioClip> clip;
    try {
        clip = std::make_shared<const parley::AudioClip>(parley::loadAudio(path.toStdString()));
    } catch (const parley::Error& e) {
        return showProblem(QString::fromStdString(e.what()));
    }
    source_->setCurrentIndex(source_->findData(kFileSource));
    auto input = std::make_unique<FileInput>(clip);
    connect(input.get(), &LiveAudioInput::ended, this, [this] {
        // The file is over: the last frames come out, then the session ends.
        if (session_) session_->finish();
        QTimer::singleShot(300, this, [this] {
            stopLive();
            status_->setText(tr("The file has been played."));
        });
    });
    goLive(std::move(input));
}

void LivePanel::goLive(std::unique_ptr<LiveAudioInput> input) {
    const auto animator = engine_->animator();
    const auto templ = engine_->templateMesh();
    if (!animator || !templ) return showProblem(tr("Live mode needs a model: File ▸ Use Default Model or Set Model…"));
    const auto inputs = engine_->decodeInputs();
    try {
        session_ = std::make_unique<LiveSession>(animator, *templ, inputs ? inputs->style : animator->neutralStyle(),
                                                 inputs ? inputs->gains : parley::model::ElementGains{});
    } catch (const parley::Error& e) {
        return showProblem(QString::fromStdString(e.what()));
    }
    connect(session_.get(), &LiveSession::failed, this, [this](const QString& m) {
        stopLive();
        showProblem(m);
    });
    input_ = std::move(input);
    // The input runs on its own thread and hands its chunks straight to the session: a window
    // busy painting cannot delay or enlarge them.
    LiveSession* session = session_.get();
    connect(
        input_.get(), &LiveAudioInput::samples, session, [session](const std::vector<float>& s) { session->push(s); },
        Qt::DirectConnection);
    connect(input_.get(), &LiveAudioInput::failed, this, [this](const QString& m) {
        stopLive();  // a recording so far is kept as a take
        showProblem(m);
    });
    status_->setStyleSheet({});
    status_->setText(tr("Live from %1").arg(input_->description()));
    liveButton_->setChecked(true);
    liveButton_->setText(tr("Stop"));
    recordButton_->setEnabled(true);
    source_->setEnabled(false);
    audioThread_.start();
    input_->moveToThread(&audioThread_);
    QMetaObject::invokeMethod(input_.get(), &LiveAudioInput::start, Qt::QueuedConnection);
    poll_.start();
    emit liveChanged(true);
}

void LivePanel::stopLive() {
    if (!session_) return;
    poll_.stop();
    if (input_) {
        input_->disconnect();
        QMetaObject::invokeMethod(input_.get(), &LiveAudioInput::stop, Qt::BlockingQueuedConnection);
        audioThread_.quit();
        audioThread_.wait();
    }
    if (session_->isRecording()) saveTake();
    input_.reset();
    session_.reset();
    liveButton_->setChecked(false);
    liveButton_->setText(tr("Go Live"));
    recordButton_->blockSignals(true);
    recordButton_->setChecked(false);
    recordButton_->blockSignals(false);
    recordButton_->setEnabled(false);
    source_->setEnabled(true);
    meter_->setValue(-60);
    meter_->setFormat(tr("silent"));
    latency_->setText(tr("Latency: -"));
    status_->setText(tr("Not live."));
    emit liveChanged(false);
}

void LivePanel::setRecording(bool on) {
    if (!session_) return;
    if (recordButton_->isChecked() != on) {
        recordButton_->blockSignals(true);
        recordButton_->setChecked(on);
        recordButton_->blockSignals(false);
    }
    if (!on && session_->isRecording()) saveTake();
    session_->setRecording(on);
    recordButton_->setText(on ? tr("Stop Recording") : tr("Record"));
}

void LivePanel::saveTake() {
    const std::vector<float> audio = session_->recorded();
    session_->setRecording(false);
    recordButton_->setText(tr("Record"));
    if (audio.empty()) return;
    QDir().mkpath(takesFolder());
    const QString path =
        takesFolder() + QStringLiteral("/take-%1.wav")
                            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")));
    try {
        parley::writeWav(path.toStdString(), audio, parley::kModelSampleRate);
    } catch (const parley::Error& e) {
        return showProblem(tr("The take could not be saved: %1").arg(QString::fromStdString(e.what())));
    }
    emit takeRecorded(path);
}

QString LivePanel::takesFolder() const {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/takes");
}

QString LivePanel::statusText() const { return status_->text(); }

void LivePanel::showProblem(const QString& message) {
    liveButton_->setChecked(session_ != nullptr);
    status_->setStyleSheet(QStringLiteral("color: #ff8a80"));
    status_->setText(message);
}

void LivePanel::poll() {
    if (!session_) return;
    if (auto f = session_->takeLatestFrame()) emit frame(std::move(f));
    if (++polls_ % 6) return;  // the numbers at ~10 Hz, readable
    const LiveStatus s = session_->status();
    meter_->setValue(int(std::clamp(s.levelDb, -60.0, 0.0)));
    meter_->setFormat(s.levelDb <= -60 ? tr("silent") : tr("%1 dBFS").arg(s.levelDb, 0, 'f', 0));
    latency_->setText(tr("Latency: %1 ms (look-ahead %2 + chunk %3 + compute %4)")
                          .arg(s.latencyMs(), 0, 'f', 0)
                          .arg(s.lookaheadMs, 0, 'f', 0)
                          .arg(s.chunkMs, 0, 'f', 0)
                          .arg(s.computeMs, 0, 'f', 1));
    emit latencyChanged(s.latencyMs());
    QString text = tr("Live from %1 · %2 frames").arg(input_ ? input_->description() : QString()).arg(s.frames);
    if (s.droppedFrames) text += tr(" · %1 frames not shown").arg(s.droppedFrames);
    if (s.droppedAudioMs) text += tr(" · %1 ms of audio dropped (compute fell behind)").arg(s.droppedAudioMs);
    if (session_->isRecording()) text += tr(" · recording %1 s").arg(session_->recordedSeconds(), 0, 'f', 1);
    status_->setText(text);
}

}  // namespace parley::widgets
