#include "timeline/TimelineWidget.h"

#include "viewport/FrameLabel.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScrollBar>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace parley::widgets {
namespace {
constexpr int kRulerHeight = 24;
constexpr int kScrollHeight = 12;
constexpr int kMargin = 8;
const QColor kWave(110, 170, 230);
const QColor kPlayhead(255, 140, 60);

// A "nice" interval (1, 2, 5 x 10^k) at least `minimum` long.
double niceStep(double minimum) {
    const double p = std::pow(10.0, std::floor(std::log10(std::max(minimum, 1e-9))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= minimum) return m * p;
    return 10 * p;
}
}  // namespace

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent), scroll_(new QScrollBar(Qt::Horizontal, this)) {
    setMinimumHeight(110);
    setMouseTracking(false);
    setFocusPolicy(Qt::ClickFocus);
    connect(scroll_, &QScrollBar::valueChanged, this, [this](int v) {
        if (syncingScroll_) return;
        viewStart_ = v / 1000.0;
        update();
    });
}

void TimelineWidget::setAudio(std::shared_ptr<const parley::AudioClip> clip) {
    summary_ = clip ? WaveformSummary(clip->mono16k, parley::kModelSampleRate) : WaveformSummary();
    setDuration(std::max(duration_, summary_.duration()));
    update();
}

void TimelineWidget::setDuration(double seconds) {
    // A view that showed everything keeps showing everything as the duration changes.
    const bool showedAll = duration_ <= 0 || (viewStart_ <= 1e-9 && viewSpan_ >= duration_ - 1e-6);
    duration_ = std::max(0.0, seconds);
    if (showedAll || viewSpan_ > duration_ + 1e-9) setView(0, std::max(0.5, duration_));
    updateScrollBar();
    update();
}

void TimelineWidget::setFps(double fps) {
    fps_ = fps > 0 ? fps : 30.0;
    update();
}

void TimelineWidget::setView(double start, double span) {
    const double maxSpan = std::max(0.5, duration_);
    viewSpan_ = std::clamp(span, 0.05, maxSpan);
    viewStart_ = std::clamp(start, 0.0, std::max(0.0, duration_ - viewSpan_));
    updateScrollBar();
    update();
}

void TimelineWidget::zoomAt(double seconds, double factor) {
    const double span = std::clamp(viewSpan_ / factor, 0.05, std::max(0.5, duration_));
    const double u = viewSpan_ > 0 ? (seconds - viewStart_) / viewSpan_ : 0.5;
    setView(seconds - u * span, span);
}

void TimelineWidget::updateScrollBar() {
    syncingScroll_ = true;
    const int range = int(std::max(0.0, duration_ - viewSpan_) * 1000.0);
    scroll_->setRange(0, range);
    scroll_->setPageStep(int(viewSpan_ * 1000.0));
    scroll_->setSingleStep(std::max(1, int(viewSpan_ * 100.0)));
    scroll_->setValue(int(viewStart_ * 1000.0));
    scroll_->setVisible(range > 0);
    syncingScroll_ = false;
}

double TimelineWidget::timeAt(int x) const {
    const int w = std::max(1, width() - 2 * kMargin);
    return viewStart_ + (x - kMargin) * viewSpan_ / w;
}

int TimelineWidget::xAt(double seconds) const {
    const int w = std::max(1, width() - 2 * kMargin);
    return kMargin + int(std::lround((seconds - viewStart_) / viewSpan_ * w));
}

void TimelineWidget::setPosition(double seconds) {
    position_ = seconds;
    if (follow_ && !scrubbing_ && (seconds > viewStart_ + viewSpan_ || seconds < viewStart_))
        setView(seconds - viewSpan_ * 0.1, viewSpan_);  // page along while playing
    update();
}

void TimelineWidget::resizeEvent(QResizeEvent*) {
    scroll_->setGeometry(0, height() - kScrollHeight, width(), kScrollHeight);
}

void TimelineWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 31, 35));
    const int bottom = height() - (scroll_->isVisible() ? kScrollHeight : 0);
    const QRect ruler(0, 0, width(), kRulerHeight);
    const QRect wave(0, kRulerHeight, width(), bottom - kRulerHeight);
    paintWaveform(p, wave);
    paintRuler(p, ruler);

    // Audio end and playhead.
    if (duration_ > 0) {
        const int xEnd = xAt(duration_);
        if (xEnd < width()) p.fillRect(QRect(xEnd, kRulerHeight, width() - xEnd, wave.height()), QColor(0, 0, 0, 70));
    }
    const int x = xAt(position_);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(kPlayhead, 1.5));
    p.drawLine(QPointF(x + 0.5, kRulerHeight - 6), QPointF(x + 0.5, bottom));
    QPainterPath handle;
    handle.moveTo(x - 6, 2);
    handle.lineTo(x + 7, 2);
    handle.lineTo(x + 7, kRulerHeight - 10);
    handle.lineTo(x + 0.5, kRulerHeight - 3);
    handle.lineTo(x - 6, kRulerHeight - 10);
    handle.closeSubpath();
    p.fillPath(handle, kPlayhead);
    const int frame = int(std::floor(position_ * fps_ + 1e-6));
    // Named as the viewport and the status bar name it (1-based, of the whole).
    const int frames = std::max(1, int(std::ceil(duration_ * fps_ - 1e-6)));
    const QString label = QStringLiteral("%1 s · %2").arg(position_, 0, 'f', 2).arg(frameLabel(frame, frames));
    p.setPen(QColor(255, 210, 180));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.85);
    p.setFont(f);
    const int tw = p.fontMetrics().horizontalAdvance(label);
    const int lx = x + 10 + tw < width() ? x + 10 : x - 10 - tw;
    p.drawText(lx, kRulerHeight + 14, label);
}

void TimelineWidget::paintRuler(QPainter& p, const QRect& r) {
    p.fillRect(r, QColor(40, 42, 47));
    p.setPen(QColor(22, 23, 26));
    p.drawLine(r.bottomLeft(), r.bottomRight());
    const double pxPerSecond = (width() - 2 * kMargin) / viewSpan_;
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.8);
    p.setFont(f);
    // Frame ticks, when they are far enough apart to read; every 5th taller.
    const double pxPerFrame = pxPerSecond / fps_;
    if (pxPerFrame >= 3.0) {
        const long long first = (long long)std::floor(viewStart_ * fps_);
        const long long last = (long long)std::ceil((viewStart_ + viewSpan_) * fps_);
        for (long long fr = std::max(0LL, first); fr <= last; ++fr) {
            const int x = xAt(fr / fps_);
            const bool major = fr % 5 == 0;
            p.setPen(major ? QColor(120, 124, 132) : QColor(80, 83, 90));
            p.drawLine(x, r.bottom() - (major ? 7 : 4), x, r.bottom());
        }
    }
    // Labelled time ticks, at least ~70 px apart.
    const double step = niceStep(70.0 / pxPerSecond);
    for (double t = std::floor(viewStart_ / step) * step; t <= viewStart_ + viewSpan_ + step; t += step) {
        if (t < -1e-9) continue;
        const int x = xAt(t);
        p.setPen(QColor(150, 154, 162));
        p.drawLine(x, r.top() + 4, x, r.bottom());
        const QString text = step >= 1.0 ? QStringLiteral("%1 s").arg(t, 0, 'f', 0)
                                         : QStringLiteral("%1").arg(t, 0, 'f', step >= 0.1 ? 1 : 2);
        p.setPen(QColor(190, 193, 200));
        p.drawText(x + 4, r.top() + 13, text);
    }
    p.setPen(QColor(140, 144, 152));
    const QString rate = tr("%1 fps").arg(fps_, 0, 'g', 4);
    p.drawText(QRect(r.right() - 90, r.top(), 84, r.height() - 8), Qt::AlignRight | Qt::AlignVCenter, rate);
}

void TimelineWidget::paintWaveform(QPainter& p, const QRect& r) {
    const int mid = r.center().y();
    p.setPen(QColor(52, 54, 60));
    p.drawLine(r.left(), mid, r.right(), mid);
    if (summary_.isEmpty()) {
        p.setPen(QColor(130, 134, 142));
        p.drawText(r, Qt::AlignCenter, tr("No audio — drop a WAV, FLAC or MP3 file here"));
        return;
    }
    const int w = std::max(1, width() - 2 * kMargin);
    const std::vector<WaveformSummary::Span> cols = summary_.columns(viewStart_, viewStart_ + viewSpan_, w);
    const float half = r.height() * 0.45f;
    QColor fill = kWave;
    p.setPen(fill);
    for (int c = 0; c < w; ++c) {
        const WaveformSummary::Span s = cols[std::size_t(c)];
        if (s.hi < s.lo) continue;
        const int y0 = mid - int(std::lround(s.hi * half));
        const int y1 = mid - int(std::lround(s.lo * half));
        p.drawLine(kMargin + c, y0, kMargin + c, std::max(y0, y1));
    }
}

void TimelineWidget::mousePressEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return;
    scrubbing_ = true;
    emit scrubStarted();
    position_ = std::clamp(timeAt(int(e->position().x())), 0.0, duration_);
    emit scrubbed(position_);
    update();
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* e) {
    if (!scrubbing_) return;
    position_ = std::clamp(timeAt(int(e->position().x())), 0.0, duration_);
    emit scrubbed(position_);
    update();
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || !scrubbing_) return;
    scrubbing_ = false;
    emit scrubFinished();
}

void TimelineWidget::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    if (e->modifiers() & Qt::ShiftModifier) {
        setView(viewStart_ - steps * viewSpan_ * 0.15, viewSpan_);
    } else {
        zoomAt(timeAt(int(e->position().x())), std::pow(1.25, steps));
    }
    e->accept();
}

}  // namespace parley::widgets
