#pragma once
// The style library panel: clips of a dataset folder or imported mesh sequences, each with its
// name, subject, duration and motion sparkline. Loading runs off the GUI thread with progress
// and cancel. Drag clips onto the mixer; double-click previews one beside the prediction.
#include <QWidget>
#include <atomic>
#include <memory>

#include "library/StyleLibraryModel.h"

class QLabel;
class QLineEdit;
class QListView;
class QProgressBar;
class QSortFilterProxyModel;
class QToolButton;

namespace parley::widgets {

class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPanel(QWidget* parent = nullptr);
    ~LibraryPanel() override;
    StyleLibraryModel* model() const { return model_; }
    QListView* view() const { return view_; }

public slots:
    void openDataset(const QString& folder);
    void importSequences(const QStringList& files, double fps = 30.0);
    void chooseDataset();
    void chooseSequences();

signals:
    void previewRequested(const parley::widgets::LibraryClip& clip);
    void addToMixRequested(const QVector<parley::widgets::StyleEntry>& entries);
    void datasetOpened(const QString& folder);
    void failed(const QString& message);

private:
    void setBusy(bool busy, const QString& message = {});
    StyleLibraryModel* model_;
    QSortFilterProxyModel* proxy_;
    QListView* view_;
    QLineEdit* filter_;
    QLabel* status_;
    QProgressBar* progress_;
    QToolButton* cancel_;
    std::shared_ptr<std::atomic<bool>> cancelFlag_;
};

}  // namespace parley::widgets
