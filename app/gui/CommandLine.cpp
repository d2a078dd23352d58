#include "CommandLine.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace parley::gui {

CommandLine parseCommandLine(const QStringList& arguments) {
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate(
        "main",
        "Parley: speech-driven 3D face animation with composite and regional facial movements.\n"
        "Opens PROJECT (.parley), or the default project driven by AUDIO (WAV, FLAC, MP3, ...).\n"
        "Without arguments it opens the embedded default: the procedural head, the default model and a sample line."));
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument(QStringLiteral("input"),
                            QCoreApplication::translate("main", "A .parley project or an audio file."),
                            QStringLiteral("[PROJECT|AUDIO]"));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("main",
                                    "Wait until the animation is computed and drawn, save the window as PNG, exit."),
        QStringLiteral("PNG"));
    const QCommandLineOption panel(
        QStringLiteral("panel"),
        QCoreApplication::translate("main",
                                    "With --screenshot: save only this panel (library, mixer, inspector, character, "
                                    "timeline, viewport, training, export, preferences, corpus-generator)."),
        QStringLiteral("NAME"));
    const QCommandLineOption time(QStringLiteral("time"),
                                  QCoreApplication::translate("main", "Put the playhead here (seconds)."),
                                  QStringLiteral("SECONDS"));
    const QCommandLineOption dataset(
        QStringLiteral("dataset"),
        QCoreApplication::translate("main", "List this dataset folder in the style library."),
        QStringLiteral("FOLDER"));
    const QCommandLineOption mix(
        QStringLiteral("mix"),
        QCoreApplication::translate("main",
                                    "Add the library clip whose name contains TEXT to the style mix (repeatable)."),
        QStringLiteral("TEXT"));
    const QCommandLineOption reference(
        QStringLiteral("reference"),
        QCoreApplication::translate("main", "Show the library clip whose name contains TEXT beside the prediction."),
        QStringLiteral("TEXT"));
    const QCommandLineOption view(
        QStringLiteral("view"),
        QCoreApplication::translate("main", "Viewport mode: shaded, motion, wireframe or side-by-side."),
        QStringLiteral("MODE"));
    const QCommandLineOption noRecovery(QStringLiteral("no-recovery"),
                                        QCoreApplication::translate("main", "Do not offer to recover autosaved work."));
    const QCommandLineOption timeout(
        QStringLiteral("screenshot-timeout"),
        QCoreApplication::translate("main",
                                    "Give up waiting for the first frame after this many seconds (default 300)."),
        QStringLiteral("SECONDS"), QStringLiteral("300"));
    const QCommandLineOption benchMixer(
        QStringLiteral("bench-mixer"),
        QCoreApplication::translate("main",
                                    "Time N style-weight changes (request to new animation), print the figures, exit."),
        QStringLiteral("N"));
    const QCommandLineOption benchViewport(
        QStringLiteral("bench-viewport"),
        QCoreApplication::translate("main",
                                    "Time N frames of playback rendering (5k to 100k vertices, with and without MSAA, "
                                    "and the level of detail of the big ones), print fps, exit."),
        QStringLiteral("N"));
    const QCommandLineOption train(
        QStringLiteral("train"),
        QCoreApplication::translate("main", "Open the training monitor and start training on FOLDER."),
        QStringLiteral("FOLDER"));
    const QCommandLineOption preset(
        QStringLiteral("preset"),
        QCoreApplication::translate("main", "Training preset for --train (tiny, default, paper, paper-hubert)."),
        QStringLiteral("NAME"), QStringLiteral("tiny"));
    const QCommandLineOption epochs(QStringLiteral("epochs"),
                                    QCoreApplication::translate("main", "Epochs for --train (default: the preset's)."),
                                    QStringLiteral("N"), QStringLiteral("-1"));
    const QCommandLineOption processes(
        QStringLiteral("processes"),
        QCoreApplication::translate("main",
                                    "Processes for --train (1: in the application; more: a local data-parallel run)."),
        QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption delay(
        QStringLiteral("screenshot-delay"),
        QCoreApplication::translate("main", "Wait this many more seconds before the screenshot."),
        QStringLiteral("SECONDS"), QStringLiteral("0"));
    const QCommandLineOption liveFile(
        QStringLiteral("live-file"),
        QCoreApplication::translate(
            "main",
            "Go live from this audio file (played at real time through the live path) once the model is loaded."),
        QStringLiteral("AUDIO"));
    p.addOptions({screenshot, panel, time, dataset, mix, reference, view, noRecovery, timeout, benchMixer,
                  benchViewport, train, preset, epochs, processes, delay, liveFile});
    p.process(arguments);

    CommandLine c;
    const QStringList pos = p.positionalArguments();
    if (pos.size() > 1) p.showHelp(2);
    if (!pos.isEmpty()) c.input = pos.front();
    c.screenshot = p.value(screenshot);
    c.panel = p.value(panel).toLower();
    c.time = p.isSet(time) ? p.value(time).toDouble() : -1.0;
    c.dataset = p.value(dataset);
    c.mix = p.values(mix);
    c.reference = p.value(reference);
    c.viewMode = p.value(view).toLower();
    c.noRecovery = p.isSet(noRecovery) || !c.screenshot.isEmpty();
    c.screenshotTimeout = p.value(timeout).toInt();
    c.benchMixer = p.value(benchMixer).toInt();
    c.benchViewport = p.value(benchViewport).toInt();
    c.train = p.value(train);
    c.trainPreset = p.value(preset);
    c.trainEpochs = p.value(epochs).toInt();
    c.trainProcesses = p.value(processes).toInt();
    c.screenshotDelay = p.value(delay).toInt();
    c.liveFile = p.value(liveFile);
    if (c.benchMixer > 0) c.noRecovery = true;
    return c;
}

}  // namespace parley::gui
