#pragma once
// --bench-mixer N: once the first animation is ready, moves the first mix clip's weight N times
// as a slider would (one document edit each), waits for each new animation and prints the
// request-to-animation latency (median, min, max), then exits. Measures what a user feels.
#include <QObject>
#include <vector>

namespace parley::gui {

class MainWindow;

class MixerBenchmark : public QObject {
    Q_OBJECT
public:
    MixerBenchmark(MainWindow* window, int steps);
    void start();

private:
    void next();
    MainWindow* window_;
    int steps_;
    int done_ = -1;
    bool waiting_ = false;
    int idlePolls_ = 0;  // polls with the engine idle and the mix still empty
    std::vector<double> latencies_;
};

}  // namespace parley::gui
