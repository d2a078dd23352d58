#pragma once
// The style library panel: clips of a dataset folder or imported mesh sequences, each with its
// name, subject, duration and motion sparkline. Loading runs off the GUI thread with progress
// and cancel. Drag clips onto the mixer; double-click previews one beside the prediction.
// The loaded model's training set (the train split of the dataset its checkpoint names) is
// listed as its own group, "Training set of <model>", when that folder still exists.
#include <QFontMetrics>
#include <QWidget>

#include "library/StyleLibraryModel.h"

class QLabel;
class QLineEdit;
class QListView;
class QProgressBar;
class QSortFilterProxyModel;
class QToolButton;

namespace parley::widgets {

class CoreJob;

// How a clip's name is fitted into `width` pixels on the library's first line: whole if it fits,
// else cut at the end ("Speaker01_Sent…"), so the speaker and the start of the clip stay readable.
QString elidedClipName(const QFontMetrics& metrics, const QString& name, int width);

class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPanel(QWidget* parent = nullptr);
    StyleLibraryModel* model() const { return model_; }
    QListView* view() const { return view_; }
    QString statusText() const;
    QString statusToolTip() const;
    QString trainingSetGroup() const { return trainingGroup_; }  // empty: none listed

public slots:
    void openDataset(const QString& folder);
    void importSequences(const QStringList& files, double fps = 30.0);
    void chooseDataset();
    void chooseSequences();
    // Replaces the listed training set with that of `modelName`, trained on `datasetDir`.
    // Empty arguments (no model, or a checkpoint that names no dataset) just remove it.
    void showTrainingSet(const QString& modelName, const QString& datasetDir);

signals:
    void previewRequested(const parley::widgets::LibraryClip& clip);
    void addToMixRequested(const QVector<parley::widgets::StyleEntry>& entries);
    void datasetOpened(const QString& folder);
    void failed(const QString& message);
    void trainingSetShown(const QString& group, int clips);
    void trainingSetMissing(const QString& datasetDir);
    void generateCorpusRequested();  // the Generate… button; the window owns the generator

private:
    void setBusy(bool busy, const QString& message = {});
    void connectJobs();
    StyleLibraryModel* model_;
    QSortFilterProxyModel* proxy_;
    QListView* view_;
    QLineEdit* filter_;
    QLabel* status_;
    QProgressBar* progress_;
    QToolButton* cancel_;
    CoreJob* datasetJob_;   // reads a dataset folder
    CoreJob* trainingJob_;  // reads the loaded model's training split
    QString trainingGroup_;
    QString trainingModel_;               // whose training set is read or listed
    QString trainingSource_;              // model name and folder last asked for
    QVector<LibraryClip> trainingClips_;  // kept across openDataset(), which replaces the rest
};

}  // namespace parley::widgets
