// parley: the desktop application.
#include <QApplication>
#include <QFileInfo>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>

#include "CommandLine.h"
#include "MainWindow.h"
#include "MixerBenchmark.h"
#include "ScreenshotDriver.h"
#include "ViewportBenchmark.h"
#include "common/AppIcon.h"
#include "common/DarkTheme.h"
#include "engine/AnimationEngine.h"
#include "library/LibraryPanel.h"
#include "library/StyleLibraryModel.h"
#include "live/LivePanel.h"
#include "parley/base/RuntimeTuning.h"
#include "parley/model/Trainer.h"
#include "timeline/AudioPlayer.h"
#include "training/TrainingMonitor.h"
#include "viewport/RendererKind.h"
#include "viewport/Viewport.h"

namespace {
// Multisampling quadruples the fragment work; on a software rasteriser (Mesa llvmpipe) that costs
// the frame rate (measured: 5k vertices 69 fps without, 22 fps with 4x MSAA), so it is dropped
// there. PARLEY_MSAA=N overrides.
void chooseMultisampling() {
    if (qEnvironmentVariableIsSet("PARLEY_MSAA")) {
        parley::widgets::Viewport::setPreferredSamples(qEnvironmentVariableIntValue("PARLEY_MSAA"));
    } else {
        QOpenGLContext probe;
        QOffscreenSurface surface;
        surface.create();
        if (probe.create() && probe.makeCurrent(&surface)) {
            const QString renderer =
                QString::fromLatin1(reinterpret_cast<const char*>(probe.functions()->glGetString(GL_RENDERER)));
            if (parley::widgets::isSoftwareRenderer(renderer)) parley::widgets::Viewport::setPreferredSamples(0);
            probe.doneCurrent();
        }
    }
}

// The viewports draw big meshes with a level of detail while they move on software renderers;
// PARLEY_VIEWPORT_LOD=0 turns that off, =1 on for every renderer.
void chooseLevelOfDetail() {
    using parley::widgets::Viewport;
    if (!qEnvironmentVariableIsSet("PARLEY_VIEWPORT_LOD")) return;
    Viewport::setDetailPolicy(qEnvironmentVariableIntValue("PARLEY_VIEWPORT_LOD") == 0
                                  ? Viewport::DetailPolicy::Off
                                  : Viewport::DetailPolicy::Always);
}
}  // namespace

int main(int argc, char** argv) {
    parley::relaunchWithTunedRuntimes(argv);  // passive OpenMP waits beside the GUI thread, AVX-512 BLAS
    // Core profile 3.3 for every GL context, set before the application creates any.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Parley"));
    QApplication::setOrganizationName(QStringLiteral("Parley"));
    QApplication::setApplicationVersion(QStringLiteral(PARLEY_VERSION));
    parley::widgets::applyDarkTheme(app);
    chooseMultisampling();
    chooseLevelOfDetail();
    // libtorch starts with one thread here; animate and re-decode on every core (and keep its big
    // activation blocks on the heap). Training sets its own count from its options.
    parley::model::setComputeThreads(0);
    QApplication::setWindowIcon(parley::widgets::appIcon());

    const parley::gui::CommandLine cmd = parley::gui::parseCommandLine(app.arguments());
    if (cmd.benchViewport > 0) return parley::gui::runViewportBenchmark(cmd.benchViewport);
    parley::gui::MainWindow window;

    if (!cmd.input.isEmpty() && QFileInfo(cmd.input).suffix().toLower() == QLatin1String("parley")) {
        if (!window.openProject(cmd.input)) return 1;
    } else {
        window.newDefaultProject(cmd.input);  // an audio file, or nothing: the embedded default
    }
    if (!cmd.viewMode.isEmpty()) window.setViewMode(cmd.viewMode);
    if (!cmd.dataset.isEmpty()) {
        auto* library = window.library();
        const QStringList mix = cmd.mix;
        const QString reference = cmd.reference;
        QObject::connect(library, &parley::widgets::LibraryPanel::datasetOpened, &window,
                         [&window, library, mix, reference] {
                             auto find = [library](const QString& text) -> const parley::widgets::LibraryClip* {
                                 for (int r = 0; r < library->model()->rowCount(); ++r) {
                                     const auto& clip = library->model()->clip(r);
                                     if (clip.name.contains(text, Qt::CaseInsensitive) ||
                                         clip.id.contains(text, Qt::CaseInsensitive))
                                         return &clip;
                                 }
                                 return nullptr;
                             };
                             QVector<parley::widgets::StyleEntry> entries;
                             for (const QString& text : mix)
                                 if (const auto* clip = find(text)) entries.append(clip->toStyleEntry());
                             if (!entries.isEmpty()) window.document()->addStyleClips(entries);
                             if (!reference.isEmpty())
                                 if (const auto* clip = find(reference))
                                     window.previewClip(clip->path, clip->name, clip->fps, clip->stride);
                         });
        library->openDataset(cmd.dataset);
    }
    window.show();
    if (!cmd.noRecovery) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });

    if (!cmd.train.isEmpty()) {
        parley::widgets::TrainingMonitor* monitor = window.trainingMonitor();
        monitor->setDatasetFolder(QFileInfo(cmd.train).absoluteFilePath());
        monitor->setPreset(cmd.trainPreset);
        monitor->setEpochs(cmd.trainEpochs);
        monitor->setProcesses(cmd.trainProcesses);
        monitor->show();
        monitor->startTraining();
    }
    if (!cmd.liveFile.isEmpty()) {
        // The model loads on the engine's thread: go live once it is there.
        auto* wait = new QTimer(&window);
        QObject::connect(wait, &QTimer::timeout, &window, [&window, wait, file = cmd.liveFile] {
            if (!window.engine()->animator() || window.engine()->isBusy()) return;
            wait->stop();
            wait->deleteLater();
            window.panel(QStringLiteral("live"))->show();
            window.live()->goLiveFromFile(file);
        });
        wait->start(100);
    }
    if (cmd.benchMixer > 0) {
        window.player()->setForceSilent(true);
        (new parley::gui::MixerBenchmark(&window, cmd.benchMixer))->start();
    } else if (!cmd.screenshot.isEmpty()) {
        auto* driver = new parley::gui::ScreenshotDriver(&window, cmd);
        driver->start();
    } else if (cmd.time >= 0) {
        window.player()->seek(cmd.time);
    }
    return app.exec();
}
