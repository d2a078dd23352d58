#pragma once
// Export the current animation as an OBJ sequence, PC2, MDD or NPY with a frame range and fps
// (another fps resamples in time; the dialog says how many frames at what rate it will write),
// or as blend shapes: glTF 2.0 with one morph target per element of W and the animation of their
// weights, or a weights table (.csv/.json), decoded again from the engine's inputs so the style
// mix, gains and rest in silence the user saw are baked into the weights,
// through core's writers on the GUI's job runner, with progress and cancel. The settings used are
// stored in the document (one undoable edit) so a project re-exports the same way. With a
// character in use, the frames are carried onto it first and written in its topology (its vertex
// count and order, and in OBJ its faces, UVs and groups).
#include <QDialog>
#include <memory>

#include "document/ProjectDocument.h"
#include "engine/DecodeInputs.h"
#include "parley/base/Mesh.h"
#include "parley/base/VertexSequence.h"
#include "parley/character/CharacterBinding.h"

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace parley::widgets {

class CoreJob;

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(ProjectDocument* document, std::shared_ptr<const parley::VertexSequence> animation,
                 std::shared_ptr<const parley::Mesh> topology, QWidget* parent = nullptr);
    ExportSettings settings() const;
    void setSettings(const ExportSettings& s);
    // Null: the model's topology (the template given to the constructor).
    void setCharacter(std::shared_ptr<const parley::character::CharacterBinding> binding);
    // What the animation was decoded from; without it the blend-shape formats are unavailable.
    void setDecodeInputs(std::shared_ptr<const DecodeInputs> inputs);
    bool isExporting() const;

public slots:
    void startExport();

signals:
    void exported(const QString& path);
    void failed(const QString& message);

protected:
    void reject() override;

private:
    void updateUi();
    void connectJob();
    void browse();
    ProjectDocument* doc_;
    std::shared_ptr<const parley::VertexSequence> animation_;
    std::shared_ptr<const parley::Mesh> topology_;
    std::shared_ptr<const parley::character::CharacterBinding> character_;
    std::shared_ptr<const DecodeInputs> decodeInputs_;
    QLabel *topologyLabel_, *outputLabel_;
    QComboBox* format_;
    QLineEdit* path_;
    QSpinBox *first_, *last_;
    QDoubleSpinBox* fps_;
    QProgressBar* progress_;
    QLabel* status_;
    QPushButton *export_, *cancel_;
    CoreJob* job_;
};

}  // namespace parley::widgets
