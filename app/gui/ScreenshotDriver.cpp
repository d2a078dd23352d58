#include "ScreenshotDriver.h"

#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QImage>
#include <QMap>
#include <QOpenGLWidget>
#include <QPainter>
#include <QPixmap>
#include <cstdio>

#include "MainWindow.h"
#include "engine/AnimationEngine.h"
#include "settings/PreferencesDialog.h"
#include "timeline/AudioPlayer.h"
#include "training/CorpusGeneratorDialog.h"
#include "training/TrainingMonitor.h"
#include "viewport/Viewport.h"

namespace parley::gui {

namespace {
constexpr int kQuietTicksNeeded = 6;  // 6 x 250 ms with nothing computing
}

ScreenshotDriver::ScreenshotDriver(MainWindow* window, CommandLine options)
    : QObject(window), window_(window), options_(std::move(options)) {
    timer_.setInterval(250);
    connect(&timer_, &QTimer::timeout, this, &ScreenshotDriver::poll);
}

void ScreenshotDriver::start() {
    window_->player()->setForceSilent(true);
    clock_.start();
    timer_.start();
}

void ScreenshotDriver::poll() {
    if (capturing_) return;
    if (clock_.elapsed() > options_.screenshotTimeout * 1000LL) {
        std::fprintf(stderr, "parley: gave up waiting for the first frame after %d s; saving what is shown\n",
                     options_.screenshotTimeout);
        capture();
        return;
    }
    const bool quiet = !window_->engine()->isBusy() && window_->viewport()->hasDrawnMesh();
    quietTicks_ = quiet ? quietTicks_ + 1 : 0;
    if (quietTicks_ == 2 && options_.time >= 0) window_->player()->seek(options_.time);
    if (quietTicks_ >= kQuietTicksNeeded) capture();
}

void ScreenshotDriver::capture() {
    capturing_ = true;
    timer_.stop();
    QWidget* target = window_;
    QWidget* overlay = nullptr;  // a dialog drawn over the target, as a window manager would show it
    if (options_.panel == QLatin1String("export")) {
        window_->showExportDialog();
        for (QWidget* w : QApplication::topLevelWidgets())
            if (qobject_cast<QDialog*>(w) && w->isVisible()) target = w;
    } else if (options_.panel == QLatin1String("preferences")) {
        target = window_->showPreferences();
    } else if (options_.panel == QLatin1String("corpus-generator")) {
        widgets::TrainingMonitor* monitor = window_->trainingMonitor();
        monitor->show();
        target = monitor;
        overlay = monitor->openCorpusGenerator();
    } else if (!options_.panel.isEmpty()) {
        if (QWidget* p = window_->panel(options_.panel)) {
            target = p;
            if (p->isWindow()) p->show();
            // A docked panel is shot floating at a size that shows it fully.
            if (auto* dock = qobject_cast<QDockWidget*>(p)) {
                const QMap<QString, QSize> sizes = {{QStringLiteral("inspector"), {1280, 780}},
                                                    {QStringLiteral("character"), {1400, 860}},
                                                    {QStringLiteral("library"), {380, 720}},
                                                    {QStringLiteral("mixer"), {440, 560}},
                                                    {QStringLiteral("timeline"), {1400, 210}}};
                dock->setFloating(true);
                dock->resize(sizes.value(options_.panel, {800, 600}));
                dock->show();
                dock->raise();
            }
        } else {
            std::fprintf(stderr, "parley: unknown panel '%s'\n", qPrintable(options_.panel));
        }
    }
    // Let layouts settle and the viewport draw once more before grabbing.
    QTimer::singleShot(600 + options_.screenshotDelay * 1000, this, [this, target, overlay] {
        QApplication::processEvents();
        QPixmap shot = target->grab();
        if (overlay) {
            QPainter p(&shot);
            const QPixmap top = overlay->grab();
            const int bar = 26;  // a title bar, as a window manager would draw it
            const QPoint at((shot.width() - top.width()) / 2, (shot.height() - top.height() - bar) / 3 + bar);
            const QRect frame(at - QPoint(1, bar), top.size() + QSize(2, bar + 1));
            p.fillRect(frame.translated(6, 6), QColor(0, 0, 0, 110));  // a hint of a shadow
            p.fillRect(frame, QColor(52, 55, 62));
            p.setPen(QColor(225, 228, 235));
            p.drawText(QRect(frame.left(), frame.top(), frame.width(), bar), Qt::AlignCenter, overlay->windowTitle());
            p.drawPixmap(at, top);
            p.setPen(QColor(80, 84, 94));
            p.drawRect(frame.adjusted(0, 0, -1, -1));
        }
        // QWidget::grab redirects painting, which swallows what a QOpenGLWidget paints with
        // QPainter over its GL content (the viewport's labels); grabFramebuffer renders both.
        QPainter painter(&shot);
        for (QOpenGLWidget* gl : target->findChildren<QOpenGLWidget*>())
            if (gl->isVisible() && gl->window() == target->window())
                painter.drawImage(QRect(gl->mapTo(target, QPoint(0, 0)), gl->size()), gl->grabFramebuffer());
        if (auto* gl = qobject_cast<QOpenGLWidget*>(target))
            painter.drawImage(QRect(QPoint(0, 0), gl->size()), gl->grabFramebuffer());
        painter.end();
        QDir().mkpath(QFileInfo(options_.screenshot).absolutePath());
        const bool ok = shot.save(options_.screenshot, "PNG");
        if (ok) std::printf("parley: saved %s (%dx%d)\n", qPrintable(options_.screenshot), shot.width(), shot.height());
        else std::fprintf(stderr, "parley: cannot write %s\n", qPrintable(options_.screenshot));
        std::fflush(stdout);
        QApplication::exit(ok ? 0 : 1);
    });
}

}  // namespace parley::gui
