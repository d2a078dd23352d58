#pragma once
// The Character panel: bring your own head. Load a mesh (OBJ/PLY/OFF/STL, FBX/glTF/GLB/DAE), place
// the documented landmarks by clicking on it beside the model's template (the selected landmark
// highlighted on both), let Parley guess the rest from five, fit on a worker thread (progress,
// cancel), look at the residual heat map and per-region table, then use the character: the main
// viewport and export then show and write the character's own topology.
//
// The document holds what a project must restore (mesh and binding paths, landmarks, in use);
// every landmark edit is one undo step. The panel holds what is too big for it: the loaded mesh,
// the template's rig and the binding (a fit not yet saved lives here until the project or
// "Save Binding…" writes it). A failure (bad mesh, a fit that diverges, a landmark off the mesh)
// is a dialog naming the file and the problem, and changes nothing: the previous binding stays.
#include <QHash>
#include <QSet>
#include <QWidget>
#include <array>
#include <memory>

#include "document/ProjectDocument.h"
#include "parley/base/Mesh.h"
#include "parley/character/CharacterBinding.h"
#include "parley/character/SourceRig.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QModelIndex;
class QProgressBar;
class QPushButton;
class QTableView;

namespace parley::widgets {

class CharacterLandmarkModel;
class CoreJob;
class FitReportView;
class LandmarkViewport;

class CharacterPanel : public QWidget {
    Q_OBJECT
public:
    using Binding = parley::character::CharacterBinding;

    explicit CharacterPanel(ProjectDocument* document, QWidget* parent = nullptr);
    ~CharacterPanel() override;  // cancels a running fit (a guess runs to its end)

    // The model's template (the animation engine's): the landmarks are matched to its rig.
    void setTemplate(std::shared_ptr<const parley::Mesh> templ);

    // The panel's actions, public for the main window and the tests. Each returns false and leaves
    // the document and the binding as they were on failure (after showing the dialog).
    bool loadCharacterMesh(const QString& path);
    bool loadBinding(const QString& path);
    bool saveBinding(const QString& path);
    void selectLandmark(const QString& name);
    QString selectedLandmark() const { return selected_; }
    void placeLandmark(const QString& name, const std::array<double, 3>& position);
    void clearLandmark(const QString& name);
    bool guessRemaining();  // on the job runner, like the fit: one undo step when it is done
    bool startFit();
    void cancelFit();
    void setUseCharacter(bool on);
    // Before the project is saved at `projectPath`: a fitted binding without a file of its own is
    // written beside it (<project>.parleychar) and the document points at it. Throws parley::Error.
    void saveBindingWithProject(const QString& projectPath);

    std::shared_ptr<const parley::Mesh> characterMesh() const { return mesh_; }
    std::shared_ptr<const Binding> binding() const { return binding_; }
    // The binding the viewport and export use; null while the template is shown.
    std::shared_ptr<const Binding> activeBinding() const { return active_; }
    std::shared_ptr<const parley::character::SourceRig> rig() const { return rig_; }
    bool canGuess() const;
    bool canFit() const;
    bool isBusy() const;  // guessing or fitting

    CoreJob* job() const { return jobRunner_; }
    LandmarkViewport* characterView() const { return characterView_; }
    LandmarkViewport* templateView() const { return templateView_; }
    CharacterLandmarkModel* landmarkModel() const { return model_; }
    FitReportView* reportView() const { return report_; }
    QString statusText() const;
    QString lastError() const { return lastError_; }

signals:
    void activeBindingChanged(std::shared_ptr<const parley::character::CharacterBinding> binding);
    void failed(const QString& message);  // also shown in a dialog

private:
    void buildUi();
    void onDocumentChanged(const DocumentChange& change);
    void sync();  // the document's character -> mesh, binding, views
    void updateMarkers();
    void updateHeatMap();
    void updateOrientation(bool force);
    void updateUi();
    void setStatus(const QString& text, bool guidance = false);
    void showError(const QString& title, const QString& message);
    void onFitDone(std::shared_ptr<const Binding> result);
    void applyGuess(const parley::character::LandmarkSet& placed, const parley::character::LandmarkSet& guessed);
    std::shared_ptr<const parley::Mesh> meshFor(const QString& path, QString* error);
    std::shared_ptr<const Binding> bindingFor(const QString& path, QString* error);
    QString characterName() const;

    ProjectDocument* doc_;
    std::shared_ptr<const parley::Mesh> templ_;
    std::shared_ptr<const parley::character::SourceRig> rig_;
    QString rigError_;
    std::shared_ptr<const parley::Mesh> mesh_;
    std::shared_ptr<const Binding> binding_, unsavedFit_, active_, shownBinding_;
    QHash<QString, std::shared_ptr<const parley::Mesh>> meshes_;  // by path: undo, redo, reopen
    QHash<QString, std::shared_ptr<const Binding>> bindings_;     // by path
    QSet<QString> reported_;                                      // load errors already shown
    QString selected_, lastError_;
    bool guidance_ = false;
    int project_ =
        0;  // bumped when another project is opened   // the status line says what to do next, not what happened

    CharacterLandmarkModel* model_;
    CoreJob* jobRunner_;
    enum class Job { Guess, Fit } job_ = Job::Fit;  // what jobRunner_ runs or ran last
    QTableView* table_ = nullptr;
    LandmarkViewport *characterView_ = nullptr, *templateView_ = nullptr;
    FitReportView* report_ = nullptr;
    QLabel *meshInfo_ = nullptr, *hint_ = nullptr, *status_ = nullptr;
    QPushButton *load_ = nullptr, *loadBinding_ = nullptr, *saveBinding_ = nullptr, *clear_ = nullptr,
                *guess_ = nullptr, *fit_ = nullptr, *cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QCheckBox *heat_ = nullptr, *use_ = nullptr;
    QComboBox* up_ = nullptr;
    // What the character view's display rotation came from: recomputed from landmarks once (so a
    // click does not reframe the view every time), replaced by the fit's when there is one.
    enum class Oriented { No, FromLandmarks, FromBinding } oriented_ = Oriented::No;
};

}  // namespace parley::widgets
