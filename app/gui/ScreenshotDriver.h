#pragma once
// --screenshot: waits until the engine has nothing left to compute and the viewport has drawn
// the mesh after that, then saves the window (or one panel) and quits. Polls rather than
// chaining signals so that any late result (a thumbnail, an animation) is waited for too.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "CommandLine.h"

namespace parley::gui {

class MainWindow;

class ScreenshotDriver : public QObject {
    Q_OBJECT
public:
    ScreenshotDriver(MainWindow* window, CommandLine options);
    void start();

private:
    void poll();
    void capture();
    MainWindow* window_;
    CommandLine options_;
    QTimer timer_;
    QElapsedTimer clock_;
    int quietTicks_ = 0;
    bool capturing_ = false;
};

}  // namespace parley::gui
