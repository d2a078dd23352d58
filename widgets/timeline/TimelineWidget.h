#pragma once
// The timeline: a time ruler with frame ticks at the animation's rate, the waveform of the
// driving audio, and the playhead. Click or drag anywhere to scrub; the wheel zooms around the
// cursor, shift+wheel (or the scrollbar) scrolls; while playing, the view follows the playhead.
#include <QWidget>
#include <memory>

#include "parley/base/Audio.h"
#include "timeline/WaveformSummary.h"

class QScrollBar;

namespace parley::widgets {

class TimelineWidget : public QWidget {
    Q_OBJECT
public:
    explicit TimelineWidget(QWidget* parent = nullptr);

    void setAudio(std::shared_ptr<const parley::AudioClip> clip);
    void setDuration(double seconds);  // the longer of audio and animation
    void setFps(double fps);
    void setFollowPlayhead(bool follow) { follow_ = follow; }
    double position() const { return position_; }
    double viewStart() const { return viewStart_; }
    double viewSpan() const { return viewSpan_; }
    void setView(double start, double span);
    void zoomAt(double seconds, double factor);
    double timeAt(int x) const;
    int xAt(double seconds) const;
    QSize sizeHint() const override { return {800, 150}; }

public slots:
    void setPosition(double seconds);

signals:
    void scrubbed(double seconds);  // the user moved the playhead
    void scrubStarted();
    void scrubFinished();

protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;

private:
    void updateScrollBar();
    void paintRuler(class QPainter& p, const QRect& r);
    void paintWaveform(class QPainter& p, const QRect& r);

    WaveformSummary summary_;
    QScrollBar* scroll_;
    double duration_ = 0, fps_ = 30.0, position_ = 0;
    double viewStart_ = 0, viewSpan_ = 5.0;
    bool scrubbing_ = false, follow_ = true, syncingScroll_ = false;
};

}  // namespace parley::widgets
