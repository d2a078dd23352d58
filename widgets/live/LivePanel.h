#pragma once
// The Live panel: choose an input (a microphone, or an audio file played at real time through the
// same path), go live, watch the level and the latency, record a take. Frames go out through
// frame(); the main window shows them in the viewport. A recorded take is saved as a WAV file
// and handed on (takeRecorded) to become the project's audio, animated offline like any other.
#include <QThread>
#include <QTimer>
#include <QWidget>
#include <memory>

#include "parley/base/VertexSequence.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace parley::widgets {

class AnimationEngine;
class LiveAudioInput;
class LiveSession;

class LivePanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePanel(AnimationEngine* engine, QWidget* parent = nullptr);
    ~LivePanel() override;

    bool isLive() const { return session_ != nullptr; }
    // Go live from the source chosen in the panel; from a file (the "live from file" mode).
    void goLive();
    void goLiveFromFile(const QString& path);
    void goLive(std::unique_ptr<LiveAudioInput> input);  // any source (tests use a fake device)
    void stopLive();
    void setRecording(bool on);
    LiveSession* session() const { return session_.get(); }
    QString statusText() const;
    QString takesFolder() const;

signals:
    void frame(std::shared_ptr<const parley::VertexSequence> frame);
    void liveChanged(bool live);
    void latencyChanged(double milliseconds);  // while live, ~10 times a second
    void takeRecorded(const QString& wavPath);

private:
    void refreshSources();
    void poll();
    void showProblem(const QString& message);
    void saveTake();

    AnimationEngine* engine_;
    QComboBox* source_;
    QPushButton *liveButton_, *recordButton_;
    QProgressBar* meter_;
    QLabel *latency_, *status_;
    QTimer poll_;
    QThread audioThread_;  // the input lives here while live
    int polls_ = 0;
    std::unique_ptr<LiveAudioInput> input_;
    std::unique_ptr<LiveSession> session_;
};

}  // namespace parley::widgets
