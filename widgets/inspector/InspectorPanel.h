#pragma once
// The W inspector: the elements of W as heat-map thumbnails sorted by locality, each with its
// sparsity figure; click one to see it large; load a second checkpoint to compare (e.g. trained
// with and without the L1 regulariser). Below, regional intensity: scale the selected elements,
// or paint a region on the large view, by a gain — document edits, undoable and exported.
#include <QMap>
#include <QWidget>
#include <memory>

#include "document/ProjectDocument.h"
#include "inspector/ElementStats.h"
#include "parley/base/Mesh.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QSplitter;
class QTableWidget;
class QTimer;

namespace parley::widgets {

class CoreJob;
class ElementGridModel;
class OffscreenRenderer;
class Viewport;

class InspectorPanel : public QWidget {
    Q_OBJECT
public:
    explicit InspectorPanel(ProjectDocument* document, QWidget* parent = nullptr);
    ~InspectorPanel() override;

    // The current checkpoint's magnitudes (C x N) and the template they are shown on.
    void setModel(std::shared_ptr<const std::vector<float>> magnitudes, std::size_t channels,
                  std::shared_ptr<const parley::Mesh> templ);
    // Loads a second checkpoint on the job runner and shows its elements beside the current ones.
    void compareWith(const QString& checkpointPath);
    void showElement(int element, bool compared = false);
    // Named vertex regions of the template (lips, upper face, ...) offered as one-click adjustments.
    void setRegionPresets(const QMap<QString, QVector<int>>& presets);
    ElementGridModel* gridModel() const { return gridA_; }
    ElementGridModel* comparedGridModel() const { return gridB_; }  // empty until a comparison
    CoreJob* compareJob() const { return compareJob_; }
    Viewport* largeView() const { return large_; }

signals:
    void failed(const QString& message);

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    void showComparison(const QString& path, std::shared_ptr<const std::vector<float>> magnitudes,
                        std::size_t channels);
    void rebuildRegions();
    void bakeSomeThumbnails();
    void updateSummary();
    QVector<int> selectedElements() const;

    ProjectDocument* doc_;
    std::shared_ptr<const std::vector<float>> magA_, magB_;
    std::size_t channels_ = 0, channelsB_ = 0;
    std::shared_ptr<const parley::Mesh> templ_;
    QString nameB_;
    ElementGridModel *gridA_, *gridB_;
    QListView *viewA_, *viewB_;
    QComboBox* order_;
    QLabel *summary_, *largeLabel_;
    Viewport* large_;
    QDoubleSpinBox* gain_;
    QLineEdit* regionName_;
    QPushButton *paint_, *addPainted_;
    QTableWidget* regions_;
    QComboBox* presets_;
    QMap<QString, QVector<int>> presetRegions_;
    QTimer* baker_;
    QSplitter* split_;
    std::unique_ptr<OffscreenRenderer> offscreen_;
    bool offscreenTried_ = false;
    int bakeCursorA_ = 0, bakeCursorB_ = 0;
    CoreJob* compareJob_;
};

}  // namespace parley::widgets
