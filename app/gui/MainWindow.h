#pragma once
// The main window: wires the document, the animation engine and the panels together. It owns
// no logic of its own beyond routing: edits go to the document, the document drives the engine,
// the engine's results go to the views, and audio playback is the clock they all follow.
#include <QMainWindow>
#include <memory>

#include "document/ProjectDocument.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;

namespace parley::widgets {
class AnimationEngine;
class AudioPlayer;
class Autosave;
class CharacterPanel;
class InputGate;
class InspectorPanel;
class LibraryPanel;
class LivePanel;
class MixerPanel;
class PreferencesDialog;
class RecentFiles;
class TimelineWidget;
class TrainingMonitor;
class Viewport;
}  // namespace parley::widgets

namespace parley::gui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow();
    ~MainWindow() override;

    widgets::ProjectDocument* document() { return &doc_; }
    widgets::AnimationEngine* engine() const { return engine_; }
    widgets::Viewport* viewport() const { return viewport_; }
    widgets::AudioPlayer* player() const { return player_; }
    widgets::LibraryPanel* library() const { return library_; }
    widgets::LivePanel* live() const { return live_; }
    widgets::InspectorPanel* inspector() const { return inspector_; }
    widgets::CharacterPanel* character() const { return character_; }
    widgets::TrainingMonitor* trainingMonitor();
    QWidget* panel(const QString& name);

    void newDefaultProject(const QString& audio = {});
    bool openProject(const QString& path);
    void offerRecovery();
    void setViewMode(const QString& mode);
    void showExportDialog();
    widgets::PreferencesDialog* showPreferences();  // non-modal; applies the settings on OK
    void previewClip(const QString& path, const QString& name, double fps, int stride);

protected:
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void buildActions();
    void buildDocks();
    void onDocumentChanged(const widgets::DocumentChange& change);
    void onTemplateChanged();
    void updateTitle();
    void updateRecentMenu();
    bool maybeSave();
    bool save();
    bool saveAs();
    void openDialog();
    void importAudioDialog();
    void setTemplateDialog();
    void setModelDialog();
    void showError(const QString& message);
    void showManual();
    void showShortcuts();
    void showHubertInstructions(const QString& checkpoint, const QString& instructions);
    // The viewport shows the model's template, or the character in use (its own topology, the
    // engine's frames carried onto it).
    void showTemplateOrCharacter();
    void updateFrameLabel();  // the status bar's time and frame

    widgets::ProjectDocument doc_;
    widgets::AnimationEngine* engine_;
    widgets::AudioPlayer* player_;
    widgets::Viewport* viewport_;
    widgets::TimelineWidget* timeline_;
    widgets::LibraryPanel* library_;
    widgets::MixerPanel* mixer_;
    widgets::InspectorPanel* inspector_;
    widgets::CharacterPanel* character_;
    widgets::LivePanel* live_;
    widgets::TrainingMonitor* training_ = nullptr;
    widgets::InputGate* inputs_;
    widgets::RecentFiles* recent_;
    widgets::Autosave* autosave_;
    QDockWidget *libraryDock_, *mixerDock_, *inspectorDock_, *characterDock_, *liveDock_, *timelineDock_;
    bool showingCharacter_ = false;
    QMenu* recentMenu_;
    QAction* liveAction_ = nullptr;
    QAction *playAction_, *loopAction_, *wireAction_, *sideAction_, *fixedScaleAction_;
    QActionGroup* modeGroup_;
    QAction *shadedAction_, *motionAction_;
    QLabel *fpsLabel_, *latencyLabel_, *frameLabel_;
    QProgressBar* busy_;
    QString lastProgress_;
    QMetaObject::Connection closeAfterTraining_;
    QString lastDataset_;  // the library's dataset folder, for the training monitor
};

}  // namespace parley::gui
