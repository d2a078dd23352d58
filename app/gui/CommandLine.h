#pragma once
// parley [PROJECT|AUDIO] [--screenshot PNG] [--panel NAME] [--time SECONDS] ...
#include <QString>
#include <QStringList>

namespace parley::gui {

struct CommandLine {
    QString input;            // a .parley project, or an audio file to drive the default project
    QString screenshot;       // save the window (or --panel) here once the first frame is drawn, then exit
    QString panel;            // library | mixer | inspector | character | timeline | training | export | viewport |
                              // preferences | corpus-generator (the monitor with its Generate dialog)
    double time = -1;         // playhead position for the screenshot, seconds
    QString dataset;          // a dataset folder to list in the style library
    QStringList mix;          // library clip names to put in the mix (with --dataset)
    QString reference;        // library clip to show beside the prediction (with --dataset)
    QString viewMode;         // shaded | motion | wireframe | side-by-side
    bool noRecovery = false;  // do not offer autosave recovery
    int screenshotTimeout = 300;
    int benchMixer = 0;     // weight changes to time, then exit
    int benchViewport = 0;  // frames per case to render offscreen and time, then exit
    QString train;          // start a training run on this dataset folder in the monitor
    QString trainPreset = QStringLiteral("tiny");
    int trainEpochs = -1;     // -1: the preset's
    int trainProcesses = 1;   // above 1: a local data-parallel run
    int screenshotDelay = 0;  // extra seconds before capturing (e.g. to let training plot)
    QString liveFile;         // go live from this audio file once the model is loaded
};

// Parses the application's arguments; exits with the usage text on --help / errors.
CommandLine parseCommandLine(const QStringList& arguments);

}  // namespace parley::gui
