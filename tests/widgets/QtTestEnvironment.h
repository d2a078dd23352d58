#pragma once
// One QApplication for the whole widget test binary (offscreen platform, set by CTest), made
// before the first test and kept to the end, with settings isolated from the user's.
#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <gtest/gtest.h>

namespace parley::widgets::testing {

class QtTestEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("ParleyTests"));
        QCoreApplication::setApplicationName(QStringLiteral("parley_tests_widgets"));
        static int argc = 1;
        static char name[] = "parley_tests_widgets";
        static char* argv[] = {name, nullptr};
        app_ = new QApplication(argc, argv);
    }
    void TearDown() override {
        delete app_;
        app_ = nullptr;
    }

private:
    QApplication* app_ = nullptr;
};

// Runs queued calls until `done` or the timeout; returns done().
template <typename Pred>
bool processUntil(Pred done, int timeoutMs = 20000) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

}  // namespace parley::widgets::testing
