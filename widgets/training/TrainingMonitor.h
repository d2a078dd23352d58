#pragma once
// The training monitor window: choose a dataset folder and preset, start, pause, resume or
// cancel; live charts of the total, reconstruction and L1 losses and of the validation metrics;
// progress with ETA; load the latest checkpoint into the viewport while training goes on.
// Closing while training asks, then stops cleanly (core saves a checkpoint on cancel).
// "Generate…" beside the dataset folder makes a synthetic corpus (CorpusGeneratorDialog) and
// fills the folder in. HuBERT weights come from Preferences (HubertWeightsSetting); the paper
// preset without them shows the download instructions instead of failing minutes later.
// "Processes" above 1 trains as a local data-parallel job of that many parley-cli ranks; the
// per-rank table shows each process's throughput (for one process too).
#include <QWidget>

#include "training/TrainingSession.h"

class QChart;
class QChartView;
class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QLineSeries;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QValueAxis;
class QLogValueAxis;

namespace parley::widgets {

class CorpusGeneratorDialog;
class RankThroughputTable;

class TrainingMonitor : public QWidget {
    Q_OBJECT
public:
    explicit TrainingMonitor(QWidget* parent = nullptr);
    // `folder` if it is new or empty, else the next free one (run1 -> run2, voca -> voca-2).
    static QString freshRunFolder(const QString& folder);
    TrainingSession* session() const { return session_; }
    void setDatasetFolder(const QString& folder);
    void setRunFolder(const QString& folder);  // where the next run goes (or the next free one beside it)
    QString datasetFolder() const;
    CorpusGeneratorDialog* openCorpusGenerator();  // shows the dialog (non-modal) and returns it
    QString statusText() const;
    void setPreset(const QString& preset);
    void setEpochs(int epochs);        // -1: the preset's
    void setProcesses(int processes);  // 1 .. the hardware's threads
    RankThroughputTable* rankTable() const { return ranks_; }
    void startTraining();
    bool isStopping() const { return closeWhenStopped_; }  // closed while training, stopping now
    parley::model::TrainOptions options() const;

signals:
    void loadCheckpointRequested(const QString& path);
    void preferencesRequested();                  // the instructions box's "Preferences…" button
    void corpusGenerated(const QString& folder);  // its corpus generator finished a corpus
    // Closing while training asked to stop; the run has now stopped and the window closed.
    void closedAfterStopping();

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void onState(TrainingSession::State s);
    void addLoss(const QVector<parley::model::LossPoint>& points);
    void addValidation(const parley::model::ValidationPoint& p);
    void resetCharts();
    bool presetNeedsHubert() const;
    void showHubertInstructions(const QString& problem);

    TrainingSession* session_;
    bool closeWhenStopped_ = false;  // the window was closed while training: close once stopped
    bool resumeWhenPaused_ = false;  // "No, continue": resume once the pause for the question is done
    QLineEdit *dataDir_, *runDir_;
    QComboBox* preset_;
    QSpinBox *epochs_, *processes_;
    RankThroughputTable* ranks_;
    QCheckBox *noComposite_, *noRegional_;
    QPushButton *start_, *pause_, *cancel_, *load_, *generate_;
    CorpusGeneratorDialog* generator_ = nullptr;
    QProgressBar* progress_;
    QLabel *eta_, *status_;
    QLineSeries *total_, *rec_, *l1_;
    QLineSeries *lipMax_, *lipMean_, *upper_, *face_;
    QValueAxis *lossX_, *valX_, *valY_;
    QLogValueAxis* lossY_;
    double lossMin_ = 1e30, lossMax_ = 0, valMax_ = 0;
};

}  // namespace parley::widgets
