#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QStyle>
#include <QTextBrowser>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QVBoxLayout>

#include "character/CharacterFrameMapper.h"
#include "character/CharacterOrientation.h"
#include "character/CharacterPanel.h"
#include "common/AudioFileFilter.h"
#include "common/Resources.h"
#include "document/Autosave.h"
#include "document/InputGate.h"
#include "document/RecentFiles.h"
#include "document/UndoToolbarActions.h"
#include "engine/AnimationEngine.h"
#include "engine/StyleMixing.h"
#include "export/ExportDialog.h"
#include "inspector/HeadRegionPresets.h"
#include "inspector/InspectorPanel.h"
#include "library/LibraryPanel.h"
#include "live/LivePanel.h"
#include "live/LiveSession.h"
#include "mixer/MixerPanel.h"
#include "parley/model/Animator.h"
#include "parley/synth/HeadAppearance.h"
#include "parley/synth/ProceduralHead.h"
#include "settings/HubertWeightsSetting.h"
#include "settings/PreferencesDialog.h"
#include "timeline/AudioPlayer.h"
#include "timeline/TimelineWidget.h"
#include "training/TrainingMonitor.h"
#include "viewport/FrameLabel.h"
#include "viewport/MotionUnits.h"
#include "viewport/Viewport.h"

namespace parley::gui {
using namespace parley::widgets;

namespace {

// The procedural head, built once: the template when there is no model, and the source of the
// per-vertex colours (skin, lips, brows, eyes) for any mesh of its topology.
const parley::synth::HeadModel& proceduralHead() {
    static const parley::synth::HeadModel head = parley::synth::buildHead();
    return head;
}
const HeadRegionPresets& headRegionPresets() {
    static const HeadRegionPresets presets(proceduralHead());
    return presets;
}
}  // namespace

MainWindow::MainWindow()
    : engine_(new AnimationEngine(this)), player_(new AudioPlayer(this)), recent_(new RecentFiles(this)),
      autosave_(new Autosave(&doc_, Autosave::defaultRecoveryDir(), this)) {
    setAcceptDrops(true);
    resize(1600, 1000);
    engine_->setFallbackTemplate([] { return proceduralHead().mesh; });
    engine_->setHubertWeights(HubertWeightsSetting::path());
    inputs_ = new InputGate(&doc_, this);
    inputs_->setVertexCounts(
        [this] {
            auto a = engine_->animator();
            return a ? a->info().vertexCount : std::size_t(0);
        },
        proceduralHead().mesh.vertexCount());

    viewport_ = new Viewport;
    setCentralWidget(viewport_);
    buildDocks();
    buildActions();

    fpsLabel_ = new QLabel;
    latencyLabel_ = new QLabel;
    frameLabel_ = new QLabel;
    busy_ = new QProgressBar;
    busy_->setRange(0, 1000);
    busy_->setMaximumWidth(180);
    busy_->setMaximumHeight(14);
    busy_->setTextVisible(false);
    busy_->hide();
    statusBar()->addPermanentWidget(busy_);
    statusBar()->addPermanentWidget(latencyLabel_);
    statusBar()->addPermanentWidget(frameLabel_);
    statusBar()->addPermanentWidget(fpsLabel_);

    connect(&doc_, &ProjectDocument::changed, this, &MainWindow::onDocumentChanged);
    connect(&doc_, &ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(&doc_, &ProjectDocument::filePathChanged, this, &MainWindow::updateTitle);

    connect(engine_, &AnimationEngine::templateChanged, this, &MainWindow::onTemplateChanged);
    connect(engine_, &AnimationEngine::modelChanged, this, [this] {
        auto a = engine_->animator();
        inspector_->setModel(engine_->elementMagnitudes(), a ? a->info().channels : 0, engine_->templateMesh());
        if (!a)
            statusBar()->showMessage(tr("No model loaded: showing the template; audio plays without animation."), 8000);
        if (a)
            library_->showTrainingSet(QFileInfo(QString::fromStdString(a->info().path)).completeBaseName(),
                                      QString::fromStdString(a->info().datasetDir));
        else library_->showTrainingSet({}, {});
    });
    connect(engine_, &AnimationEngine::hubertWeightsMissing, this, &MainWindow::showHubertInstructions);
    connect(engine_, &AnimationEngine::audioChanged, this, [this] {
        player_->setAudio(engine_->audio());
        timeline_->setAudio(engine_->audio());
    });
    connect(engine_, &AnimationEngine::animationChanged, this, [this](double ms) {
        auto anim = engine_->animation();
        viewport_->setAnimation(anim);
        if (anim) {
            timeline_->setFps(anim->fps);
            timeline_->setDuration(std::max(anim->duration(), player_->duration()));
            latencyLabel_->setText(tr("decode %1 ms").arg(ms, 0, 'f', 0));
            mixer_->setLatency(ms);
            qInfo("parley: new animation (%zu frames) %.1f ms after the request", anim->frames, ms);
        }
        viewport_->setTime(player_->position());
        updateFrameLabel();  // "frame i / n" of the new animation, not the last one's count
    });
    connect(engine_, &AnimationEngine::busyChanged, this, [this](bool b) {
        busy_->setVisible(b);
        if (!b) {
            busy_->setValue(0);
            if (statusBar()->currentMessage() == lastProgress_)
                statusBar()->clearMessage();  // progress is done; errors stay
        }
    });
    connect(engine_, &AnimationEngine::progressChanged, this, [this](double f, const QString& m) {
        busy_->setValue(int(f * 1000));
        if (!m.isEmpty()) statusBar()->showMessage(lastProgress_ = m, 3000);
    });
    connect(engine_, &AnimationEngine::failed, this, &MainWindow::showError);

    connect(player_, &AudioPlayer::positionChanged, this, [this](double t) {
        timeline_->setPosition(t);
        viewport_->setTime(t);
        updateFrameLabel();
    });
    connect(player_, &AudioPlayer::playingChanged, this, [this](bool on) {
        playAction_->setChecked(on);
        playAction_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        playAction_->setIconText(on ? tr("Pause") : tr("Play"));  // the button says what a click does
    });
    connect(player_, &AudioPlayer::notice, this, [this](const QString& m) { statusBar()->showMessage(m, 10000); });
    connect(timeline_, &TimelineWidget::scrubbed, player_, &AudioPlayer::seek);
    // The display rate means something only while frames are requested continuously.
    connect(viewport_, &Viewport::displayFpsChanged, this, [this](double fps) {
        fpsLabel_->setText(player_->isPlaying() ? tr("viewport %1 fps").arg(fps, 0, 'f', 0) : QString());
    });

    // Remembered so a training monitor opened later starts on the dataset the library shows.
    connect(library_, &LibraryPanel::datasetOpened, this, [this](const QString& folder) { lastDataset_ = folder; });
    connect(library_, &LibraryPanel::addToMixRequested, this,
            [this](const QVector<StyleEntry>& e) { doc_.addStyleClips(e); });
    connect(library_, &LibraryPanel::previewRequested, this,
            [this](const LibraryClip& c) { previewClip(c.path, c.name, c.fps, c.stride); });
    connect(library_, &LibraryPanel::failed, this, &MainWindow::showError);
    connect(library_, &LibraryPanel::generateCorpusRequested, this,
            [this] { trainingMonitor()->openCorpusGenerator(); });
    connect(inspector_, &InspectorPanel::failed, this, &MainWindow::showError);
    connect(character_, &CharacterPanel::failed, this, &MainWindow::showError);  // it shows its own dialog too
    connect(character_, &CharacterPanel::activeBindingChanged, this, &MainWindow::showTemplateOrCharacter);
    // Live: its frames take the viewport over while it runs; the project's animation comes back
    // after, and a recorded take becomes the project's audio (one undo step, animated offline).
    connect(live_, &LivePanel::frame, this, [this](std::shared_ptr<const parley::VertexSequence> f) {
        viewport_->setAnimation(std::move(f));
        viewport_->setFrame(0);
    });
    connect(live_, &LivePanel::liveChanged, this, [this](bool on) {
        liveAction_->setChecked(on);
        if (on) {
            player_->pause();
            viewport_->setPrimaryLabel(tr("Live"));
            viewport_->setFrameText(tr("live"));
            return;
        }
        viewport_->setPrimaryLabel({});
        viewport_->setFrameText({});
        viewport_->setAnimation(engine_->animation());
        viewport_->setTime(player_->position());
    });
    connect(live_, &LivePanel::latencyChanged, this,
            [this](double ms) { viewport_->setFrameText(tr("live, %1 ms behind the voice").arg(ms, 0, 'f', 0)); });
    connect(live_, &LivePanel::takeRecorded, this, [this](const QString& path) {
        doc_.setAudioPath(path);
        statusBar()->showMessage(tr("Take recorded: %1").arg(QDir::toNativeSeparators(path)), 10000);
    });
    connect(recent_, &RecentFiles::changed, this, &MainWindow::updateRecentMenu);
    updateRecentMenu();
    updateTitle();
}

MainWindow::~MainWindow() = default;

// The template reaches the character panel, the viewport and the inspector (with the preset
// regions that fit it).
void MainWindow::onTemplateChanged() {
    const auto t = engine_->templateMesh();
    character_->setTemplate(t);
    showTemplateOrCharacter();
    const auto a = engine_->animator();
    inspector_->setModel(engine_->elementMagnitudes(), a ? a->info().channels : 0, t);
    inspector_->setRegionPresets(headRegionPresets().forTemplate(t.get()));
}

void MainWindow::updateFrameLabel() {
    const double t = player_->position();
    const auto anim = engine_->animation();
    frameLabel_->setText(anim ? tr("%1 s · %2").arg(t, 0, 'f', 2).arg(frameLabel(viewport_->frame(), int(anim->frames)))
                              : tr("%1 s").arg(t, 0, 'f', 2));
}

void MainWindow::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                       QDockWidget::DockWidgetClosable);
        addDockWidget(area, d);
        return d;
    };
    library_ = new LibraryPanel;
    mixer_ = new MixerPanel(&doc_);
    inspector_ = new InspectorPanel(&doc_);
    character_ = new CharacterPanel(&doc_);
    timeline_ = new TimelineWidget;
    libraryDock_ = dock(tr("Style Library"), QStringLiteral("library"), library_, Qt::LeftDockWidgetArea);
    mixerDock_ = dock(tr("Style Mixer"), QStringLiteral("mixer"), mixer_, Qt::RightDockWidgetArea);
    inspectorDock_ = dock(tr("W Inspector"), QStringLiteral("inspector"), inspector_, Qt::RightDockWidgetArea);
    characterDock_ = dock(tr("Character"), QStringLiteral("character"), character_, Qt::RightDockWidgetArea);
    timelineDock_ = dock(tr("Timeline"), QStringLiteral("timeline"), timeline_, Qt::BottomDockWidgetArea);
    live_ = new LivePanel(engine_);
    liveDock_ = dock(tr("Live"), QStringLiteral("live"), live_, Qt::RightDockWidgetArea);
    tabifyDockWidget(mixerDock_, inspectorDock_);
    tabifyDockWidget(inspectorDock_, characterDock_);
    tabifyDockWidget(characterDock_, liveDock_);
    mixerDock_->raise();
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    resizeDocks({libraryDock_, mixerDock_}, {300, 480}, Qt::Horizontal);
    resizeDocks({timelineDock_}, {170}, Qt::Vertical);
}

void MainWindow::buildActions() {
    QStyle* s = style();
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New Project"), QKeySequence::New, this, [this] {
        if (maybeSave()) newDefaultProject();
    });
    QAction* openAct = file->addAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), QKeySequence::Open,
                                       this, &MainWindow::openDialog);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    QAction* saveAct = file->addAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), QKeySequence::Save,
                                       this, &MainWindow::save);
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    QAction* audioAct = file->addAction(s->standardIcon(QStyle::SP_MediaVolume), tr("Import &Audio…"),
                                        QKeySequence(tr("Ctrl+I")), this, &MainWindow::importAudioDialog);
    audioAct->setIconText(tr("Audio"));
    file->addAction(tr("Set &Template Mesh…"), this, &MainWindow::setTemplateDialog);
    file->addAction(tr("Set &Model…"), this, &MainWindow::setModelDialog);
    file->addAction(tr("Use Default &Model"), this, [this] { doc_.setCheckpointPath(defaultCheckpointPath()); });
    file->addAction(tr("Load &Character…"), this, [this] {
        characterDock_->show();
        characterDock_->raise();
        const QString f = QFileDialog::getOpenFileName(
            this, tr("Load Character Mesh"), {},
            tr("Meshes (*.obj *.ply *.off *.stl *.fbx *.gltf *.glb *.dae);;All files (*)"));
        if (!f.isEmpty()) character_->loadCharacterMesh(f);
    });
    file->addSeparator();
    QAction* exportAct = file->addAction(s->standardIcon(QStyle::SP_ArrowRight), tr("&Export Animation…"),
                                         QKeySequence(tr("Ctrl+E")), this, &MainWindow::showExportDialog);
    exportAct->setIconText(tr("Export"));
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    undo->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(QKeySequence::Redo);
    redo->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* prefs = edit->addAction(tr("&Preferences…"), this, [this] { showPreferences(); });
    prefs->setShortcuts(QKeySequence::Preferences);
    prefs->setMenuRole(QAction::PreferencesRole);
    edit->addSeparator();
    edit->addAction(tr("Undo &History"), this, [this] {
        auto* v = new QUndoView(doc_.undoStack());
        v->setAttribute(Qt::WA_DeleteOnClose);
        v->setWindowTitle(tr("Undo History"));
        v->resize(320, 420);
        v->show();
    });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    modeGroup_ = new QActionGroup(this);
    shadedAction_ = view->addAction(tr("&Shaded"));
    motionAction_ = view->addAction(tr("&Motion Magnitude"));
    motionAction_->setIconText(tr("Motion"));
    for (QAction* a : {shadedAction_, motionAction_}) {
        a->setCheckable(true);
        modeGroup_->addAction(a);
    }
    shadedAction_->setChecked(true);
    shadedAction_->setShortcut(QKeySequence(tr("Ctrl+1")));
    motionAction_->setShortcut(QKeySequence(tr("Ctrl+2")));
    motionAction_->setToolTip(tr("Heat map of each vertex's motion (std over time)"));
    connect(shadedAction_, &QAction::triggered, this,
            [this] { viewport_->setDisplayMode(Viewport::DisplayMode::Shaded); });
    connect(motionAction_, &QAction::triggered, this,
            [this] { viewport_->setDisplayMode(Viewport::DisplayMode::MotionHeat); });
    wireAction_ = view->addAction(tr("&Wireframe"));
    wireAction_->setCheckable(true);
    wireAction_->setShortcut(QKeySequence(tr("W")));
    connect(wireAction_, &QAction::toggled, viewport_, &Viewport::setWireframe);
    sideAction_ = view->addAction(tr("Side by Side with &Reference"));
    sideAction_->setIconText(tr("Side by Side"));
    sideAction_->setCheckable(true);
    sideAction_->setToolTip(tr("Show the reference clip (double-click one in the library) beside the prediction"));
    connect(sideAction_, &QAction::toggled, this, [this](bool on) {
        if (on && !viewport_->hasReference()) {
            // Nothing to show beside the prediction: say how to get a reference instead of silently doing nothing.
            const QSignalBlocker block(sideAction_);
            sideAction_->setChecked(false);
            libraryDock_->show();
            statusBar()->showMessage(
                tr("Side by Side needs a reference clip: double-click a clip in the Style Library."), 10000);
            return;
        }
        viewport_->setSideBySide(on);
    });
    fixedScaleAction_ = view->addAction(tr("Fi&xed Motion Scale"));
    fixedScaleAction_->setCheckable(true);
    fixedScaleAction_->setToolTip(
        tr("Keep the motion heat map's top where it is now, so other styles are compared on the same scale"));
    connect(fixedScaleAction_, &QAction::toggled, this, [this](bool on) {
        viewport_->setFixedMotionScale(on ? viewport_->currentMotionScale() : 0.f);
        if (on && viewport_->fixedMotionScale() <= 0) {
            const QSignalBlocker block(fixedScaleAction_);
            fixedScaleAction_->setChecked(false);
            statusBar()->showMessage(tr("There is no motion to take a scale from yet."), 6000);
        } else if (on) {
            statusBar()->showMessage(
                tr("Motion heat map fixed at %1")
                    .arg(motionInMillimetres(viewport_->fixedMotionScale(), viewport_->metresPerUnit())),
                6000);
        }
    });
    view->addSeparator();
    view->addAction(tr("&Frame All"), QKeySequence(tr("F")), viewport_, &Viewport::frameAll);
    view->addAction(tr("F&ront View"), QKeySequence(tr("1")), this,
                    [this] { viewport_->setView(Camera::View::Front); });
    view->addAction(tr("Si&de View"), QKeySequence(tr("3")), this, [this] { viewport_->setView(Camera::View::Right); });
    view->addSeparator();
    for (QDockWidget* d : {libraryDock_, mixerDock_, inspectorDock_, characterDock_, liveDock_, timelineDock_})
        view->addAction(d->toggleViewAction());

    QMenu* play = menuBar()->addMenu(tr("&Playback"));
    playAction_ = play->addAction(s->standardIcon(QStyle::SP_MediaPlay), tr("&Play / Pause"));
    playAction_->setIconText(tr("Play"));
    playAction_->setCheckable(true);
    playAction_->setShortcut(QKeySequence(Qt::Key_Space));
    connect(playAction_, &QAction::triggered, player_, &AudioPlayer::togglePlay);
    loopAction_ = play->addAction(tr("&Loop"));
    loopAction_->setCheckable(true);
    loopAction_->setShortcut(QKeySequence(tr("L")));
    connect(loopAction_, &QAction::toggled, player_, &AudioPlayer::setLoop);
    QAction* toStart = play->addAction(s->standardIcon(QStyle::SP_MediaSkipBackward), tr("To &Start"),
                                       QKeySequence(Qt::Key_Home), this, [this] { player_->seek(0); });
    play->addAction(tr("&Next Frame"), QKeySequence(Qt::Key_Right), this, [this] {
        const double fps = engine_->animation() ? engine_->animation()->fps : 30.0;
        player_->seek(player_->position() + 1.0 / fps);
    });
    play->addAction(tr("P&revious Frame"), QKeySequence(Qt::Key_Left), this, [this] {
        const double fps = engine_->animation() ? engine_->animation()->fps : 30.0;
        player_->seek(player_->position() - 1.0 / fps);
    });
    play->addSeparator();
    liveAction_ = play->addAction(s->standardIcon(QStyle::SP_MediaSeekForward), tr("&Live"));
    liveAction_->setIconText(tr("Live"));
    liveAction_->setToolTip(tr("Animate the face from a microphone (or a file played live) as it arrives"));
    liveAction_->setCheckable(true);
    liveAction_->setShortcut(QKeySequence(tr("Ctrl+L")));
    connect(liveAction_, &QAction::triggered, this, [this](bool on) {
        if (on) {
            panel(QStringLiteral("live"))->show();
            live_->goLive();
        } else {
            live_->stopLive();
        }
        liveAction_->setChecked(live_->isLive());
    });
    QAction* recordAct = play->addAction(tr("&Record Take"), QKeySequence(tr("Ctrl+R")), this, [this] {
        if (live_->isLive()) live_->setRecording(!live_->session()->isRecording());
    });
    recordAct->setToolTip(tr("While live: keep the audio as a new take"));

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* trainAct = tools->addAction(tr("&Training Monitor…"), this, [this] {
        trainingMonitor()->show();
        trainingMonitor()->raise();
    });
    tools->addAction(tr("Open &Dataset in Library…"), library_, &LibraryPanel::chooseDataset);
    tools->addAction(tr("&Generate Synthetic Corpus…"), this, [this] { trainingMonitor()->openCorpusGenerator(); });
    tools->addAction(tr("&Compare Checkpoint in Inspector…"), this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Compare with Checkpoint"), {},
                                                       tr("Parley models (*.parleymodel);;All files (*)"));
        if (!f.isEmpty()) {
            inspector_->compareWith(f);
            inspectorDock_->raise();
        }
    });
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("Parley &Manual"), QKeySequence::HelpContents, this, &MainWindow::showManual);
    help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::showShortcuts);
    help->addSeparator();
    help->addAction(tr("&About Parley"), this, [this] {
        QMessageBox::about(
            this, tr("About Parley"),
            tr("<h3>Parley %1</h3><p>Speech-driven 3D face animation with composite and regional facial movements "
               "(after Wu et al., ACM MM 2023).</p><p>Drop an audio file on the window to animate it; drag reference "
               "clips into the mixer to steer the style; scale regions in the W inspector.</p>")
                .arg(QStringLiteral(PARLEY_VERSION)));
    });

    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName(QStringLiteral("mainToolbar"));
    tb->setMovable(false);
    tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tb->addAction(openAct);
    tb->addAction(saveAct);
    tb->addAction(audioAct);
    tb->addAction(exportAct);
    tb->addSeparator();
    // Fixed-width Undo/Redo on the toolbar (the text of the step is in the tooltip); the menu's
    // actions keep the descriptive text.
    auto* toolbarUndo = new UndoToolbarActions(doc_.undoStack(), this);
    toolbarUndo->undo()->setIcon(undo->icon());
    toolbarUndo->redo()->setIcon(redo->icon());
    tb->addAction(toolbarUndo->undo());
    tb->addAction(toolbarUndo->redo());
    tb->addSeparator();
    tb->addAction(toStart);
    tb->addAction(playAction_);
    tb->addAction(loopAction_);
    tb->addSeparator();
    tb->addAction(shadedAction_);
    tb->addAction(motionAction_);
    tb->addAction(wireAction_);
    tb->addAction(sideAction_);
    tb->addSeparator();
    trainAct->setIconText(tr("Training"));
    tb->addAction(trainAct);
    tb->addAction(liveAction_);
}

QWidget* MainWindow::panel(const QString& name) {
    if (name == QLatin1String("library")) return libraryDock_;
    if (name == QLatin1String("mixer")) {
        mixerDock_->raise();
        return mixerDock_;
    }
    if (name == QLatin1String("inspector")) {
        inspectorDock_->raise();
        return inspectorDock_;
    }
    if (name == QLatin1String("character")) {
        characterDock_->raise();
        return characterDock_;
    }
    if (name == QLatin1String("timeline")) return timelineDock_;
    if (name == QLatin1String("live")) {
        liveDock_->raise();
        return liveDock_;
    }
    if (name == QLatin1String("viewport")) return viewport_;
    if (name == QLatin1String("training")) return trainingMonitor();
    return nullptr;
}

TrainingMonitor* MainWindow::trainingMonitor() {
    if (!training_) {
        training_ = new TrainingMonitor(this);
        connect(training_, &TrainingMonitor::loadCheckpointRequested, this, [this](const QString& p) {
            doc_.setCheckpointPath(p);
            statusBar()->showMessage(tr("Loaded checkpoint %1").arg(p), 5000);
        });
        connect(library_, &LibraryPanel::datasetOpened, training_, &TrainingMonitor::setDatasetFolder);
        if (!lastDataset_.isEmpty()) training_->setDatasetFolder(lastDataset_);
        // A generated corpus is listed at once, so its clips can be mixed without another step.
        connect(training_, &TrainingMonitor::corpusGenerated, library_, &LibraryPanel::openDataset);
        connect(training_, &TrainingMonitor::preferencesRequested, this, [this] { showPreferences(); });
    }
    return training_;
}

void MainWindow::onDocumentChanged(const DocumentChange& c) {
    const ProjectState& s = doc_.state();
    switch (c.kind) {
        case DocumentChange::Checkpoint: engine_->setCheckpoint(s.checkpointPath); break;
        case DocumentChange::Template: engine_->setTemplate(s.templatePath); break;
        case DocumentChange::Audio: engine_->setAudio(s.audioPath); break;
        case DocumentChange::StyleMix:
        case DocumentChange::StyleWeight: engine_->setStyleMix(s.styleMix); break;
        case DocumentChange::Regions:
        case DocumentChange::RegionGain: engine_->setRegions(s.regions); break;
        case DocumentChange::ExportSettings:
        case DocumentChange::Character:  // the character panel follows the document itself
        case DocumentChange::CharacterLandmarks: break;
        case DocumentChange::Everything:
            engine_->setInputs({s.checkpointPath, s.templatePath, s.audioPath, s.styleMix, s.regions});
            break;
    }
}

void MainWindow::newDefaultProject(const QString& audio) {
    ProjectState s;
    s.checkpointPath = defaultCheckpointPath();
    s.audioPath = audio.isEmpty() ? defaultSampleAudioPath() : QFileInfo(audio).absoluteFilePath();
    doc_.reset(s);
}

bool MainWindow::openProject(const QString& path) {
    try {
        doc_.load(path);
        recent_->add(path);
        return true;
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        recent_->remove(path);
        return false;
    }
}

void MainWindow::offerRecovery() {
    const QList<RecoveryCandidate> found = autosave_->candidates();
    if (found.isEmpty()) return;
    const RecoveryCandidate& c = found.front();
    const QString what = c.originalPath.isEmpty() ? tr("an untitled project") : QFileInfo(c.originalPath).fileName();
    const auto answer = QMessageBox::question(
        this, tr("Recover Unsaved Work?"),
        tr("Parley did not close normally. Autosaved changes to %1 from %2 were found. Recover them?")
            .arg(what, c.savedAt),
        QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
    if (answer == QMessageBox::Yes) {
        try {
            autosave_->recover(c);
        } catch (const std::exception& e) {
            showError(QString::fromUtf8(e.what()));
        }
    } else {
        for (const RecoveryCandidate& r : found) {
            QFile::remove(r.recoveryFile);
            QFile::remove(r.recoveryFile + QStringLiteral(".json"));
        }
    }
}

void MainWindow::setViewMode(const QString& mode) {
    if (mode == QLatin1String("motion")) motionAction_->trigger();
    else if (mode == QLatin1String("wireframe")) wireAction_->setChecked(true);
    else if (mode == QLatin1String("side-by-side")) sideAction_->setChecked(true);
    else shadedAction_->trigger();
}

void MainWindow::updateTitle() {
    // Qt shows "[*]" as "*" while the window is modified (and tells the platform).
    setWindowTitle(tr("%1[*] — Parley").arg(doc_.displayName()));
    setWindowModified(doc_.isModified());
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    for (const QString& f : recent_->files())
        recentMenu_
            ->addAction(QFileInfo(f).fileName(), this,
                        [this, f] {
                            if (maybeSave()) openProject(f);
                        })
            ->setToolTip(f);
    if (!recent_->files().isEmpty()) {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("Clear List"), recent_, &RecentFiles::clear);
    }
    recentMenu_->setEnabled(!recent_->files().isEmpty());
}

bool MainWindow::maybeSave() {
    if (!doc_.isModified()) return true;
    const auto answer =
        QMessageBox::warning(this, tr("Unsaved Changes"), tr("Save the changes to %1?").arg(doc_.displayName()),
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    if (answer == QMessageBox::Discard) {
        autosave_->discard();
        return true;
    }
    return false;
}

bool MainWindow::save() {
    if (doc_.filePath().isEmpty()) return saveAs();
    try {
        character_->saveBindingWithProject(doc_.filePath());  // a fit not yet in a file goes beside the project
        doc_.save(doc_.filePath());
        recent_->add(doc_.filePath());
        statusBar()->showMessage(tr("Saved %1").arg(doc_.filePath()), 4000);
        return true;
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        return false;
    }
}

bool MainWindow::saveAs() {
    QString path =
        QFileDialog::getSaveFileName(this, tr("Save Project"), doc_.filePath(), tr("Parley projects (*.parley)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".parley");
    try {
        character_->saveBindingWithProject(path);
        doc_.save(path);
        recent_->add(path);
        return true;
    } catch (const std::exception& e) {
        showError(QString::fromUtf8(e.what()));
        return false;
    }
}

void MainWindow::openDialog() {
    if (!maybeSave()) return;
    const QString f =
        QFileDialog::getOpenFileName(this, tr("Open Project"), {}, tr("Parley projects (*.parley);;All files (*)"));
    if (!f.isEmpty()) openProject(f);
}

void MainWindow::importAudioDialog() {
    const QString f = QFileDialog::getOpenFileName(this, tr("Import Audio"), {}, audioFileDialogFilter());
    if (!f.isEmpty()) inputs_->setAudio(f);  // a file that is not audio is refused, the audio stays
}

void MainWindow::setTemplateDialog() {
    const QString f = QFileDialog::getOpenFileName(
        this, tr("Template Mesh"), {}, tr("Meshes (*.obj *.ply *.off *.stl *.fbx *.gltf *.glb *.dae);;All files (*)"));
    if (!f.isEmpty()) inputs_->setTemplate(f);
}

void MainWindow::setModelDialog() {
    const QString f = QFileDialog::getOpenFileName(this, tr("Model Checkpoint"), {},
                                                   tr("Parley models (*.parleymodel);;All files (*)"));
    if (!f.isEmpty()) doc_.setCheckpointPath(f);
}

void MainWindow::showExportDialog() {
    auto* dialog = new ExportDialog(&doc_, engine_->animation(), engine_->templateMesh(), this);
    if (showingCharacter_) dialog->setCharacter(character_->activeBinding());
    dialog->setDecodeInputs(engine_->decodeInputs());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &ExportDialog::exported, this,
            [this](const QString& p) { statusBar()->showMessage(tr("Exported %1").arg(p), 6000); });
    dialog->open();
}

PreferencesDialog* MainWindow::showPreferences() {
    auto* dialog = findChild<PreferencesDialog*>(QString(), Qt::FindDirectChildrenOnly);
    if (!dialog) {
        dialog = new PreferencesDialog(this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &PreferencesDialog::hubertWeightsChanged, this, [this](const QString& path) {
            engine_->setHubertWeights(path);
            statusBar()->showMessage(
                path.isEmpty() ? tr("HuBERT weights: the default place") : tr("HuBERT weights: %1").arg(path), 5000);
        });
    }
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
    return dialog;
}

void MainWindow::showHubertInstructions(const QString& checkpoint, const QString& instructions) {
    auto* box = new QMessageBox(QMessageBox::Information, tr("HuBERT Weights Needed"),
                                tr("%1 uses the HuBERT audio encoder, and no usable HuBERT weights were found.")
                                    .arg(QFileInfo(checkpoint).fileName()),
                                QMessageBox::Close, this);
    box->setInformativeText(instructions);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPushButton* open = box->addButton(tr("Preferences…"), QMessageBox::ActionRole);
    connect(open, &QPushButton::clicked, this, [this] { showPreferences(); });
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void MainWindow::previewClip(const QString& path, const QString& name, double fps, int stride) {
    try {
        StyleEntry e;
        e.path = path;
        e.fps = fps;
        e.stride = stride;
        auto seq = std::make_shared<parley::VertexSequence>(loadStyleClip(e));
        viewport_->setReference(seq, name);
        sideAction_->setChecked(true);
    } catch (const std::exception& ex) {
        showError(QString::fromUtf8(ex.what()));
    }
}

void MainWindow::showTemplateOrCharacter() {
    const auto templ = engine_->templateMesh();
    auto binding = character_->activeBinding();
    if (binding && templ && binding->sourceVertexCount() != templ->vertexCount()) {
        showError(
            tr("The character was bound to a template of %1 vertices; the model's has %2. Fit it again for this model.")
                .arg(binding->sourceVertexCount())
                .arg(templ->vertexCount()));
        binding.reset();
    }
    // The mapper first: setMesh then finds the animation in a topology it can show. A character
    // in any orientation is shown upright and facing the camera, as the template is.
    viewport_->setFrameMapper(frameMapperFor(binding));
    viewport_->setModelRotation(binding ? uprightRotation(binding->sourceToTarget) : glm::mat3(1.f));
    // The template is in metres; the fit scales it into the character's units.
    viewport_->setMetresPerUnit(binding && binding->sourceToTarget.scale > 0 ? 1.0 / binding->sourceToTarget.scale
                                                                             : 1.0);
    if (binding) {
        viewport_->setMesh(std::shared_ptr<const parley::Mesh>(binding, &binding->target));
        viewport_->setVertexColors({});
        viewport_->setPrimaryLabel(tr("Character"));
    } else {
        viewport_->setMesh(templ);
        const auto& head = proceduralHead();
        viewport_->setVertexColors(templ && templ->vertexCount() == head.mesh.vertexCount()
                                       ? parley::synth::headColors(head)
                                       : std::vector<float>{});
        viewport_->setPrimaryLabel({});
    }
    if (showingCharacter_ != bool(binding)) {  // another object, maybe in other units
        viewport_->setView(Camera::View::Front);
        viewport_->frameAll();
    }
    showingCharacter_ = bool(binding);
}

// The manual is docs/gui.md, shown as rendered Markdown from the installed docs or the source tree.
void MainWindow::showManual() {
    const QString root = resourceDir();
    QString found;
    for (const QString& c : {root + QStringLiteral("/docs/gui.md"), root + QStringLiteral("/../docs/gui.md"),
                             root + QStringLiteral("/../doc/parley/gui.md")})
        if (QFileInfo::exists(c)) {
            found = QFileInfo(c).absoluteFilePath();
            break;
        }
    if (found.isEmpty()) {
        showError(tr("The manual (docs/gui.md) was not found beside %1.").arg(root));
        return;
    }
    QFile f(found);
    f.open(QIODevice::ReadOnly);
    auto* dialog = new QDialog(this);
    dialog->setWindowTitle(tr("Parley Manual"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser;
    text->setSearchPaths({QFileInfo(found).absolutePath()});  // the screenshots are relative to it
    text->setMarkdown(QString::fromUtf8(f.readAll()));
    layout->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog->resize(900, 800);
    dialog->show();
}

// Every menu action with a shortcut, read from the menus so the list cannot go stale.
void MainWindow::showShortcuts() {
    QString rows;
    for (QAction* menuAction : menuBar()->actions()) {
        if (!menuAction->menu()) continue;
        for (QAction* a : menuAction->menu()->actions()) {
            if (a->shortcut().isEmpty()) continue;
            QString name = a->text();
            name.remove(QLatin1Char('&'));
            rows += QStringLiteral("<tr><td>%1</td><td><b>%2</b></td></tr>")
                        .arg(name.toHtmlEscaped(), a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped());
        }
    }
    rows += tr(
        "<tr><td>Viewport: orbit / pan / zoom</td><td><b>left drag / middle or shift+left drag / wheel</b></td></tr>");
    rows += tr("<tr><td>Timeline: zoom / scroll</td><td><b>wheel / shift+wheel</b></td></tr>");
    auto* box = new QMessageBox(QMessageBox::NoIcon, tr("Keyboard Shortcuts"),
                                QStringLiteral("<table cellpadding=3>%1</table>").arg(rows), QMessageBox::Close, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

void MainWindow::showError(const QString& message) {
    qWarning("parley: %s", qPrintable(message));
    statusBar()->showMessage(message, 12000);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    // A take being recorded is saved and becomes the project's audio before the save question.
    if (live_->isLive()) live_->stopLive();
    if (training_ && training_->session()->isActive()) {
        // The monitor asks, pauses the run and closes once its checkpoint is written; the main
        // window follows then, without blocking on the worker meanwhile.
        if (!training_->isVisible()) training_->show();
        disconnect(closeAfterTraining_);
        // Queued: the monitor may stop at once, inside this closeEvent.
        closeAfterTraining_ = connect(
            training_, &TrainingMonitor::closedAfterStopping, this,
            [this] {
                disconnect(closeAfterTraining_);
                close();
            },
            Qt::QueuedConnection);
        training_->close();
        // "No, continue training": the main window stays, and a later close of the monitor alone
        // must not take it along.
        if (training_->isVisible() && !training_->isStopping()) disconnect(closeAfterTraining_);
        e->ignore();
        return;
    }
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    autosave_->discard();
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile() &&
            (isAudioFileName(u.toLocalFile()) || QFileInfo(u.toLocalFile()).suffix() == QLatin1String("parley"))) {
            e->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* e) {
    for (const QUrl& u : e->mimeData()->urls()) {
        const QString f = u.toLocalFile();
        const QString suffix = QFileInfo(f).suffix().toLower();
        if (suffix == QLatin1String("parley")) {
            if (maybeSave()) openProject(f);
        } else if (isAudioFileName(f)) {
            // Undoable; the engine re-encodes in the background. A bad file is refused with a dialog.
            if (inputs_->setAudio(f)) statusBar()->showMessage(tr("Animating %1…").arg(QFileInfo(f).fileName()));
        } else {
            continue;
        }
        e->acceptProposedAction();
        return;
    }
}

}  // namespace parley::gui
