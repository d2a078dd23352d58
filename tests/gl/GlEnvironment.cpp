// GL tests need a display with OpenGL 3.3 core (run them under xvfb-run, Mesa llvmpipe); the
// application is created once, with the same default surface format as the app.
#include <QApplication>
#include <QSurfaceFormat>
#include <gtest/gtest.h>

namespace {
class GlEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        QSurfaceFormat f;
        f.setVersion(3, 3);
        f.setProfile(QSurfaceFormat::CoreProfile);
        f.setDepthBufferSize(24);
        f.setSamples(4);  // as the app asks
        QSurfaceFormat::setDefaultFormat(f);
        if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) return;
        static int argc = 1;
        static char name[] = "parley_tests_gl";
        static char* argv[] = {name, nullptr};
        app_ = new QApplication(argc, argv);
    }
    void TearDown() override { delete app_; }

private:
    QApplication* app_ = nullptr;
};
const ::testing::Environment* const kEnv = ::testing::AddGlobalTestEnvironment(new GlEnvironment);
}  // namespace
