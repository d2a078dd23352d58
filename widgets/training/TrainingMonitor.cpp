#include "training/TrainingMonitor.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStandardPaths>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "parley/base/Error.h"
#include "settings/HubertWeightsSetting.h"
#include "training/CorpusGeneratorDialog.h"
#include "training/CorpusJob.h"
#include "training/RankThroughputTable.h"

namespace parley::widgets {
namespace {

QLineSeries* series(QChart* chart, const QString& name, const QColor& color) {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(color);
    pen.setWidthF(1.6);
    s->setPen(pen);
    chart->addSeries(s);
    return s;
}

QChart* darkChart(const QString& title) {
    auto* c = new QChart;
    c->setTheme(QChart::ChartThemeDark);
    c->setBackgroundBrush(QColor(30, 31, 35));
    c->setPlotAreaBackgroundBrush(QColor(24, 25, 29));
    c->setPlotAreaBackgroundVisible(true);
    c->setTitle(title);
    c->legend()->setAlignment(Qt::AlignBottom);
    c->setMargins(QMargins(4, 4, 4, 4));
    return c;
}

QString formatEta(double s) {
    if (s < 0 || !std::isfinite(s)) return QObject::tr("ETA —");
    const int t = int(std::lround(s));
    if (t >= 3600) return QObject::tr("ETA %1 h %2 min").arg(t / 3600).arg((t % 3600) / 60);
    if (t >= 60) return QObject::tr("ETA %1 min %2 s").arg(t / 60).arg(t % 60);
    return QObject::tr("ETA %1 s").arg(t);
}

}  // namespace

TrainingMonitor::TrainingMonitor(QWidget* parent) : QWidget(parent, Qt::Window), session_(new TrainingSession(this)) {
    setWindowTitle(tr("Parley — Training Monitor"));
    resize(1100, 720);
    auto* layout = new QVBoxLayout(this);

    auto* form = new QFormLayout;
    auto folderRow = [this](QLineEdit*& edit, const QString& placeholder) {
        auto* row = new QHBoxLayout;
        edit = new QLineEdit;
        edit->setPlaceholderText(placeholder);
        auto* browse = new QPushButton(tr("Browse…"));
        QLineEdit* target = edit;
        connect(browse, &QPushButton::clicked, this, [this, target] {
            const QString d = QFileDialog::getExistingDirectory(this, tr("Choose Folder"), target->text());
            if (!d.isEmpty()) target->setText(d);
        });
        row->addWidget(edit, 1);
        row->addWidget(browse);
        return row;
    };
    QHBoxLayout* dataRow = folderRow(dataDir_, tr("FaceFormer layout, VOCASET, BIWI or a synthetic corpus"));
    generate_ = new QPushButton(tr("Generate…"));
    generate_->setToolTip(tr("Make a synthetic corpus (procedural heads, espeak-ng voices) to train on"));
    dataRow->addWidget(generate_);
    form->addRow(tr("Dataset folder"), dataRow);
    form->addRow(tr("Run folder"), folderRow(runDir_, tr("where checkpoints and logs go")));
    runDir_->setText(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
                     QStringLiteral("/runs/run1"));
    auto* opts = new QHBoxLayout;
    preset_ = new QComboBox;
    preset_->addItem(tr("tiny — minutes on a laptop"), QStringLiteral("tiny"));
    preset_->addItem(tr("default"), QStringLiteral("default"));
    // Built-in presets use the mel encoder except paper-hubert; a JSON config may choose either.
    preset_->addItem(tr("paper — the paper's sizes, mel encoder, 120 epochs"), QStringLiteral("paper"));
    preset_->addItem(tr("paper + HuBERT — the paper's method (needs HuBERT weights)"), QStringLiteral("paper-hubert"));
    preset_->addItem(tr("config file…"), QString());
    preset_->setToolTip(
        tr("A JSON config (see docs) may set \"encoder\": \"hubert\"; its weights are set in Preferences"));
    epochs_ = new QSpinBox;
    epochs_->setKeyboardTracking(false);  // typed values count once complete
    epochs_->setRange(-1, 10000);
    epochs_->setValue(-1);
    epochs_->setSpecialValueText(tr("preset's"));
    noComposite_ = new QCheckBox(tr("w/o Composite"));
    noComposite_->setToolTip(tr("Ablation: no style modulation"));
    noRegional_ = new QCheckBox(tr("w/o Regional"));
    noRegional_->setToolTip(tr("Ablation: no L1 sparsity on W (beta = 0)"));
    opts->addWidget(preset_);
    opts->addWidget(new QLabel(tr("Epochs")));
    opts->addWidget(epochs_);
    opts->addWidget(noComposite_);
    opts->addWidget(noRegional_);
    processes_ = new QSpinBox;
    processes_->setObjectName(QStringLiteral("processes"));
    processes_->setKeyboardTracking(false);
    processes_->setRange(1, std::max(1, QThread::idealThreadCount()));
    processes_->setToolTip(
        tr("1: train in this process. More: a data-parallel run of that many parley-cli processes on "
           "this machine, each with its share of the cores and of the batch"));
    opts->addWidget(new QLabel(tr("Processes")));
    opts->addWidget(processes_);
    opts->addStretch(1);
    form->addRow(tr("Preset"), opts);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    start_ = new QPushButton(tr("Start"));
    pause_ = new QPushButton(tr("Pause"));
    cancel_ = new QPushButton(tr("Cancel"));
    load_ = new QPushButton(tr("Load Latest Checkpoint"));
    load_->setToolTip(tr("Show the newest checkpoint in the main window; training goes on"));
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    eta_ = new QLabel(formatEta(-1));
    buttons->addWidget(start_);
    buttons->addWidget(pause_);
    buttons->addWidget(cancel_);
    buttons->addWidget(progress_, 1);
    buttons->addWidget(eta_);
    buttons->addWidget(load_);
    layout->addLayout(buttons);
    status_ = new QLabel(tr("Idle."));
    status_->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    // Messages can be long (HuBERT download instructions, paths): wrap them rather than widen the window.
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(status_);

    QChart* lossChart = darkChart(tr("Training loss"));
    rec_ = series(lossChart, tr("reconstruction"), QColor(100, 170, 240));
    l1_ = series(lossChart, tr("L1 (β·|W|)"), QColor(120, 210, 140));
    total_ =
        series(lossChart, tr("total"), QColor(240, 160, 70));  // last: drawn on top of the nearly equal reconstruction
    {
        QPen pen = total_->pen();
        pen.setStyle(Qt::DashLine);
        pen.setWidthF(2.0);
        total_->setPen(pen);
    }
    lossX_ = new QValueAxis;
    lossX_->setTitleText(tr("step"));
    lossX_->setLabelFormat(QStringLiteral("%d"));
    lossY_ = new QLogValueAxis;
    lossY_->setBase(10);
    lossY_->setLabelFormat(QStringLiteral("%.2g"));
    lossChart->addAxis(lossX_, Qt::AlignBottom);
    lossChart->addAxis(lossY_, Qt::AlignLeft);
    for (QLineSeries* s : {total_, rec_, l1_}) {
        s->attachAxis(lossX_);
        s->attachAxis(lossY_);
    }
    QChart* valChart = darkChart(tr("Validation (data units)"));
    lipMax_ = series(valChart, tr("lip max"), QColor(240, 110, 110));
    lipMean_ = series(valChart, tr("lip mean"), QColor(240, 190, 90));
    upper_ = series(valChart, tr("upper face mean"), QColor(150, 130, 240));
    face_ = series(valChart, tr("face mean"), QColor(90, 200, 210));
    // Validation may run only at the end: one point is no line, so every point is drawn as a dot.
    for (QLineSeries* v : {lipMax_, lipMean_, upper_, face_}) v->setPointsVisible(true);
    valX_ = new QValueAxis;
    valX_->setTitleText(tr("epoch"));
    valY_ = new QValueAxis;
    valY_->setLabelFormat(QStringLiteral("%.2g"));
    valChart->addAxis(valX_, Qt::AlignBottom);
    valChart->addAxis(valY_, Qt::AlignLeft);
    for (QLineSeries* s : {lipMax_, lipMean_, upper_, face_}) {
        s->attachAxis(valX_);
        s->attachAxis(valY_);
    }
    auto* charts = new QHBoxLayout;
    for (QChart* c : {lossChart, valChart}) {
        auto* v = new QChartView(c);
        v->setRenderHint(QPainter::Antialiasing);
        charts->addWidget(v);
    }
    ranks_ = new RankThroughputTable;
    ranks_->setObjectName(QStringLiteral("rankThroughput"));
    ranks_->setFixedWidth(340);
    charts->addWidget(ranks_);
    layout->addLayout(charts, 1);
    resetCharts();

    connect(generate_, &QPushButton::clicked, this, &TrainingMonitor::openCorpusGenerator);
    connect(preset_, &QComboBox::activated, this, [this](int index) {
        if (!preset_->itemData(index).toString().isEmpty()) return;
        const QString f =
            QFileDialog::getOpenFileName(this, tr("Model Config"), {}, tr("Model configs (*.json);;All files (*)"));
        if (f.isEmpty()) preset_->setCurrentIndex(0);
        else setPreset(f);
    });
    connect(preset_, &QComboBox::currentIndexChanged, this, [this] {
        if (!presetNeedsHubert() || session_->isActive()) return;
        const HubertWeightsCheck c = HubertWeightsSetting::check();
        status_->setText(c.found ? c.message
                                 : tr("This config uses the HuBERT encoder and needs its weights: %1").arg(c.message));
    });
    connect(start_, &QPushButton::clicked, this, &TrainingMonitor::startTraining);
    connect(pause_, &QPushButton::clicked, this, [this] {
        if (session_->state() == TrainingSession::State::Paused) session_->resume();
        else session_->pause();
    });
    connect(cancel_, &QPushButton::clicked, session_, &TrainingSession::cancel);
    connect(load_, &QPushButton::clicked, this, [this] {
        if (!session_->latestCheckpoint().isEmpty()) emit loadCheckpointRequested(session_->latestCheckpoint());
    });
    connect(session_, &TrainingSession::stateChanged, this, &TrainingMonitor::onState);
    connect(session_, &TrainingSession::lossPoints, this, &TrainingMonitor::addLoss);
    connect(session_, &TrainingSession::validationPoint, this, &TrainingMonitor::addValidation);
    connect(session_, &TrainingSession::checkpointWritten, this, [this](const QString& p) {
        load_->setEnabled(true);
        status_->setText(tr("Checkpoint written: %1").arg(p));
    });
    connect(session_, &TrainingSession::progressChanged, this, [this](double f, const QString& m, double eta) {
        progress_->setValue(int(f * 1000));
        eta_->setText(formatEta(eta));
        // One ETA on screen: the label's, from the whole run's pace (loading and validation
        // included). Core's progress line carries its own, from the step rate alone.
        if (!m.isEmpty())
            status_->setText(QString(m).remove(QRegularExpression(QStringLiteral("\\s+ETA\\s+\\S+\\s*$"))));
    });
    connect(session_, &TrainingSession::failed, this,
            [this](const QString& m) { status_->setText(tr("Failed: %1").arg(m)); });
    connect(session_, &TrainingSession::rankStarted, ranks_, &RankThroughputTable::setRankStarted);
    connect(session_, &TrainingSession::rankThroughput, ranks_, &RankThroughputTable::setThroughput);
    connect(session_, &TrainingSession::hubertWeightsMissing, this, &TrainingMonitor::showHubertInstructions);
    onState(TrainingSession::State::Idle);
}

void TrainingMonitor::setDatasetFolder(const QString& folder) { dataDir_->setText(folder); }

void TrainingMonitor::setRunFolder(const QString& folder) { runDir_->setText(folder); }

QString TrainingMonitor::datasetFolder() const { return dataDir_->text(); }

QString TrainingMonitor::statusText() const { return status_->text(); }

CorpusGeneratorDialog* TrainingMonitor::openCorpusGenerator() {
    if (!generator_) {
        generator_ = new CorpusGeneratorDialog(this);
        connect(generator_, &CorpusGeneratorDialog::corpusGenerated, this, [this](const QString& folder) {
            setDatasetFolder(folder);
            status_->setText(tr("Generated a synthetic corpus in %1; press Start to train on it.").arg(folder));
            emit corpusGenerated(folder);
        });
        // No training while the corpus is written, and no new corpus while training reads one.
        connect(generator_->job(), &CorpusJob::runningChanged, this, [this](bool running) {
            start_->setEnabled(!running && !session_->isActive() &&
                               session_->state() != TrainingSession::State::Paused);
        });
    }
    generator_->show();
    generator_->raise();
    generator_->activateWindow();
    return generator_;
}

bool TrainingMonitor::presetNeedsHubert() const {
    try {
        return parley::model::configUsesHubert(preset_->currentData().toString().toStdString());
    } catch (const parley::Error&) {
        return false;  // training names the unreadable or invalid file when it starts
    }
}

void TrainingMonitor::showHubertInstructions(const QString& problem) {
    status_->setText(tr("HuBERT weights needed: %1").arg(problem));
    auto* box =
        new QMessageBox(QMessageBox::Information, tr("HuBERT Weights Needed"),
                        tr("This model config trains with the HuBERT audio encoder, and no usable weights were found."),
                        QMessageBox::Close, this);
    box->setInformativeText(problem);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QPushButton* prefs = box->addButton(tr("Preferences…"), QMessageBox::ActionRole);
    connect(prefs, &QPushButton::clicked, this, &TrainingMonitor::preferencesRequested);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("hubertInstructions"));
    box->open();
}

void TrainingMonitor::setPreset(const QString& preset) {
    int i = preset_->findData(preset);
    if (i < 0 && preset.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)) {
        i = preset_->count() - 1;  // before "config file…"
        preset_->insertItem(i, QFileInfo(preset).fileName(), QFileInfo(preset).absoluteFilePath());
        preset_->setItemData(i, QFileInfo(preset).absoluteFilePath(), Qt::ToolTipRole);
    }
    if (i >= 0) preset_->setCurrentIndex(i);
}

void TrainingMonitor::setEpochs(int epochs) { epochs_->setValue(epochs); }

void TrainingMonitor::setProcesses(int processes) { processes_->setValue(processes); }

void TrainingMonitor::startTraining() {
    if (session_->isActive()) return;
    if (dataDir_->text().isEmpty()) {
        status_->setText(tr("Choose a dataset folder first."));
        return;
    }
    if (generator_ && generator_->job()->isRunning()) {
        status_->setText(tr("Wait for the corpus generation to finish first."));
        return;
    }
    if (presetNeedsHubert()) {
        const HubertWeightsCheck c = HubertWeightsSetting::check();
        if (!c.found) {
            showHubertInstructions(c.message);
            return;
        }
    }
    // A run folder that holds an earlier run is not reused silently (its checkpoints would be
    // overwritten): the new run goes to the next free folder, and the status line says so.
    const QString asked = runDir_->text();
    const QString fresh = freshRunFolder(asked);
    if (fresh != asked) runDir_->setText(fresh);
    QDir().mkpath(runDir_->text());
    resetCharts();
    ranks_->clearRanks();
    session_->setProcesses(processes_->value());
    session_->start(options());
    if (fresh != asked)
        status_->setText(tr("%1 holds an earlier run; this run goes to %2.")
                             .arg(QDir::toNativeSeparators(asked), QDir::toNativeSeparators(fresh)));
}

QString TrainingMonitor::freshRunFolder(const QString& folder) {
    auto used = [](const QString& f) {
        return !QDir(f).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
    };
    if (!QFileInfo(folder).exists() || !used(folder)) return folder;
    // run1 -> run2, runs/voca -> runs/voca-2
    QString stem = QDir::cleanPath(folder);
    int n = 2;
    static const QRegularExpression trailing(QStringLiteral("^(.*?)(\\d+)$"));
    const auto m = trailing.match(stem);
    QString pattern = stem + QStringLiteral("-%1");
    if (m.hasMatch()) {
        pattern = m.captured(1) + QStringLiteral("%1");
        n = m.captured(2).toInt() + 1;
    }
    while (QFileInfo(pattern.arg(n)).exists() && used(pattern.arg(n))) ++n;
    return pattern.arg(n);
}

parley::model::TrainOptions TrainingMonitor::options() const {
    parley::model::TrainOptions o;
    o.dataDir = dataDir_->text().toStdString();
    o.runDir = runDir_->text().toStdString();
    o.config = preset_->currentData().toString().toStdString();
    o.epochs = epochs_->value();
    o.noComposite = noComposite_->isChecked();
    o.noRegional = noRegional_->isChecked();
    o.hubertWeights = HubertWeightsSetting::path().toStdString();  // empty: the default place
    return o;
}

void TrainingMonitor::resetCharts() {
    for (QLineSeries* s : {total_, rec_, l1_, lipMax_, lipMean_, upper_, face_}) s->clear();
    lossMin_ = 1e30;
    lossMax_ = 0;
    valMax_ = 0;
    lossX_->setRange(0, 10);
    lossX_->setTickCount(6);  // whole steps (0, 2, ... 10); five ticks read "0 2 5 7 10" under %d
    lossY_->setRange(1e-3, 1);
    valX_->setRange(0, 1);
    valY_->setRange(0, 1);
}

void TrainingMonitor::addLoss(const QVector<parley::model::LossPoint>& points) {
    for (const auto& p : points) {
        const double x = double(p.step);
        const std::pair<QLineSeries*, double> values[] = {{total_, p.total}, {rec_, p.reconstruction}, {l1_, p.l1}};
        for (const auto& [s, v] : values) {
            if (!(v > 0) || !std::isfinite(v)) continue;  // a log axis shows positive values only
            s->append(x, v);
            lossMin_ = std::min(lossMin_, v);
            lossMax_ = std::max(lossMax_, v);
        }
    }
    if (!points.isEmpty()) {
        lossX_->setRange(0, std::max(10.0, double(points.back().step) * 1.05));
        lossX_->applyNiceNumbers();  // ticks at round steps, not at 1.05 x the last one
        if (lossMax_ > 0)
            lossY_->setRange(std::pow(10.0, std::floor(std::log10(lossMin_))),
                             std::pow(10.0, std::ceil(std::log10(lossMax_))));
    }
}

void TrainingMonitor::addValidation(const parley::model::ValidationPoint& p) {
    lipMax_->append(p.epoch, p.lipMax);
    lipMean_->append(p.epoch, p.lipMean);
    upper_->append(p.epoch, p.upperMean);
    face_->append(p.epoch, p.faceMean);
    valMax_ = std::max({valMax_, p.lipMax, p.lipMean, p.upperMean, p.faceMean});
    valX_->setRange(0, std::max(1.0, p.epoch * 1.05));
    valY_->setRange(0, valMax_ * 1.1);
    valX_->applyNiceNumbers();
    valY_->applyNiceNumbers();
}

void TrainingMonitor::onState(TrainingSession::State s) {
    using S = TrainingSession::State;
    if (resumeWhenPaused_ && s == S::Paused) {
        resumeWhenPaused_ = false;
        session_->resume();
        return;
    }
    if (closeWhenStopped_ && !session_->isActive()) {
        closeWhenStopped_ = false;
        if (s == S::Paused) session_->cancel();  // stopped for good: Idle, the checkpoint kept
        // Later: this may run inside closeEvent, where a nested close() is ignored.
        QTimer::singleShot(0, this, [this] {
            close();
            emit closedAfterStopping();
        });
        return;
    }
    const bool active = s == S::Running || s == S::Pausing || s == S::Cancelling;
    start_->setEnabled(!active && s != S::Paused);
    pause_->setEnabled(s == S::Running || s == S::Paused);
    pause_->setText(s == S::Paused ? tr("Resume") : tr("Pause"));
    cancel_->setEnabled(s == S::Running || s == S::Paused);
    load_->setEnabled(!session_->latestCheckpoint().isEmpty());
    for (QWidget* w : std::initializer_list<QWidget*>{dataDir_, runDir_, preset_, epochs_, noComposite_, noRegional_,
                                                      generate_, processes_})
        w->setEnabled(!active && s != S::Paused);
    // An ETA means something only while training runs; idle, paused or stopping it was stale.
    if (s != S::Running) eta_->setText(formatEta(-1));
    switch (s) {
        case S::Idle: status_->setText(tr("Idle.")); break;
        case S::Running: status_->setText(tr("Training…")); break;
        case S::Pausing:
            status_->setText(closeWhenStopped_
                                 ? tr("Stopping: saving a checkpoint; the window closes when it is written…")
                                 : tr("Pausing: finishing the batch and saving a checkpoint…"));
            break;
        case S::Paused: status_->setText(tr("Paused. Resume continues from the last checkpoint.")); break;
        case S::Cancelling: status_->setText(tr("Stopping: finishing the batch and saving a checkpoint…")); break;
        case S::Finished:
            status_->setText(tr("Finished. Last checkpoint: %1").arg(session_->latestCheckpoint()));
            break;
        case S::Failed: break;
    }
}

void TrainingMonitor::closeEvent(QCloseEvent* e) {
    using S = TrainingSession::State;
    if (!session_->isActive()) {
        e->accept();
        return;
    }
    // Never block the window on the worker: the run pauses (finishing its batch, writing a
    // checkpoint) while the question is open, and the window closes itself once that is done.
    e->ignore();
    if (closeWhenStopped_) return;
    const bool wasRunning = session_->state() == S::Running;
    if (wasRunning) session_->pause();
    const auto answer = QMessageBox::question(this, tr("Stop Training?"),
                                              tr("Training is paused while you decide. Stop it? A checkpoint of the "
                                                 "progress so far is saved; No continues the run."),
                                              QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer != QMessageBox::Yes) {
        if (wasRunning) {
            resumeWhenPaused_ = true;
            onState(session_->state());  // already paused: resume now
        }
        return;
    }
    closeWhenStopped_ = true;
    status_->setText(tr("Stopping: saving a checkpoint; the window closes when it is written…"));
    onState(session_->state());  // already stopped: close now
}

}  // namespace parley::widgets
