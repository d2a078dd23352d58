#include "library/LibraryPanel.h"

#include <algorithm>

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QVBoxLayout>

#include "common/CoreJob.h"
#include "parley/base/Error.h"

namespace parley::widgets {
namespace {

// Name and subject on two lines, the duration right-aligned, the sparkline as the thumbnail.
class ClipDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QSize sizeHint(const QStyleOptionViewItem&, const QModelIndex&) const override { return {220, 44}; }
    void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override {
        p->save();
        const QRect r = option.rect.adjusted(2, 2, -2, -2);
        const bool selected = option.state & QStyle::State_Selected;
        p->setRenderHint(QPainter::Antialiasing);
        p->setPen(Qt::NoPen);
        p->setBrush(selected                                   ? QColor(52, 84, 130)
                    : (option.state & QStyle::State_MouseOver) ? QColor(44, 46, 52)
                                                               : QColor(36, 38, 43));
        p->drawRoundedRect(r, 4, 4);
        const QPixmap thumb = index.data(Qt::DecorationRole).value<QPixmap>();
        const QRect thumbRect(r.left() + 4, r.top() + 2, 72, r.height() - 4);
        if (!thumb.isNull()) p->drawPixmap(thumbRect, thumb);
        const QRect text = r.adjusted(84, 3, -6, -3);
        p->setPen(QColor(225, 228, 235));
        // The name gets the whole first line and is cut at its end (the full name is the tooltip):
        // cut in the middle, "Speaker01_Sentence01" became "Speaker01...entence01". The duration
        // goes to the second line.
        p->drawText(text, Qt::AlignTop | Qt::AlignLeft,
                    elidedClipName(option.fontMetrics, index.data(Qt::DisplayRole).toString(), text.width()));
        p->setPen(QColor(140, 145, 155));
        const QString duration =
            QStringLiteral("%1 s").arg(index.data(StyleLibraryModel::DurationRole).toDouble(), 0, 'f', 1);
        p->drawText(text, Qt::AlignBottom | Qt::AlignRight, duration);
        // The group and frame count share the line with the duration: cut at their end so they
        // never run under it ("Training set of default · 79 frames" did, in a narrow library).
        const int room = std::max(0, text.width() - option.fontMetrics.horizontalAdvance(duration) - 8);
        const QString detail = tr("%1 · %2 frames")
                                   .arg(index.data(StyleLibraryModel::GroupRole).toString())
                                   .arg(index.data(StyleLibraryModel::FramesRole).toInt());
        p->drawText(text, Qt::AlignBottom | Qt::AlignLeft, option.fontMetrics.elidedText(detail, Qt::ElideRight, room));
        p->restore();
    }
};

}  // namespace

LibraryPanel::LibraryPanel(QWidget* parent)
    : QWidget(parent), model_(new StyleLibraryModel(this)), proxy_(new QSortFilterProxyModel(this)),
      datasetJob_(new CoreJob(this)), trainingJob_(new CoreJob(this)) {
    proxy_->setSourceModel(model_);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* buttons = new QHBoxLayout;
    auto* openData = new QPushButton(tr("Dataset…"));
    openData->setToolTip(tr("List the clips of a dataset folder (FaceFormer layout, VOCASET, BIWI or synthetic)"));
    auto* import = new QPushButton(tr("Import…"));
    import->setToolTip(tr("Import mesh sequences (NPY, PC2, MDD, OBJ folder) of the model's topology"));
    auto* generate = new QPushButton(tr("Generate…"));
    generate->setToolTip(tr("Generate a synthetic speech-and-motion corpus (espeak-ng) and list its clips"));
    buttons->addWidget(openData);
    buttons->addWidget(import);
    buttons->addWidget(generate);
    buttons->addStretch(1);
    filter_ = new QLineEdit;
    filter_->setPlaceholderText(tr("Filter clips"));
    filter_->setClearButtonEnabled(true);
    view_ = new QListView;
    view_->setModel(proxy_);
    view_->setItemDelegate(new ClipDelegate(view_));
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setDragEnabled(true);
    view_->setDragDropMode(QAbstractItemView::DragOnly);
    view_->setMouseTracking(true);
    view_->setUniformItemSizes(true);
    auto* progressRow = new QHBoxLayout;
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);
    progress_->setMaximumHeight(8);
    cancel_ = new QToolButton;
    cancel_->setText(QStringLiteral("✕"));
    cancel_->setToolTip(tr("Stop loading"));
    progressRow->addWidget(progress_, 1);
    progressRow->addWidget(cancel_);
    status_ = new QLabel(tr("No clips yet. Open a dataset folder or import sequences."));
    status_->setWordWrap(true);
    status_->setStyleSheet(QStringLiteral("color: #8a8f99;"));
    auto* add = new QPushButton(tr("Add to Mix"));
    add->setToolTip(tr("Add the selected clips to the style mixer (or drag them there)"));
    layout->addLayout(buttons);
    layout->addWidget(filter_);
    layout->addWidget(view_, 1);
    layout->addLayout(progressRow);
    layout->addWidget(status_);
    layout->addWidget(add);
    setBusy(false);

    connect(openData, &QPushButton::clicked, this, &LibraryPanel::chooseDataset);
    connect(import, &QPushButton::clicked, this, &LibraryPanel::chooseSequences);
    connect(generate, &QPushButton::clicked, this, &LibraryPanel::generateCorpusRequested);
    connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
    connect(cancel_, &QToolButton::clicked, this, [this] {
        datasetJob_->cancel();
        trainingJob_->cancel();
    });
    connectJobs();
    connect(view_, &QListView::doubleClicked, this,
            [this](const QModelIndex& i) { emit previewRequested(model_->clip(proxy_->mapToSource(i).row())); });
    connect(add, &QPushButton::clicked, this, [this] {
        QVector<StyleEntry> entries;
        for (const QModelIndex& i : view_->selectionModel()->selectedIndexes())
            entries.append(model_->clip(proxy_->mapToSource(i).row()).toStyleEntry());
        if (!entries.isEmpty()) emit addToMixRequested(entries);
    });
}

// Both scans share the progress bar; it goes when neither runs. Successes are the works'
// deliveries; here the other outcomes.
void LibraryPanel::connectJobs() {
    for (CoreJob* job : {datasetJob_, trainingJob_}) {
        connect(job, &CoreJob::progressChanged, this, [this](double f) { progress_->setValue(int(f * 1000)); });
        connect(job, &CoreJob::runningChanged, this, [this](bool running) {
            if (!running && !datasetJob_->isRunning() && !trainingJob_->isRunning()) setBusy(false);
        });
    }
    connect(datasetJob_, &CoreJob::cancelled, this, [this] { status_->setText(tr("Loading cancelled.")); });
    connect(datasetJob_, &CoreJob::failed, this, [this](const QString& error) {
        status_->setText(error);
        emit failed(error);
    });
    connect(trainingJob_, &CoreJob::cancelled, this, [this] {
        const QString error = tr("Stopped reading the training set of %1.").arg(trainingModel_);
        status_->setText(error);
        status_->setToolTip(error);
    });
    connect(trainingJob_, &CoreJob::failed, this, [this](const QString& message) {
        const QString error = tr("Could not read the training set of %1: %2").arg(trainingModel_, message);
        status_->setText(error);
        status_->setToolTip(error);
    });
}

QString elidedClipName(const QFontMetrics& metrics, const QString& name, int width) {
    return metrics.elidedText(name, Qt::ElideRight, width);
}

QString LibraryPanel::statusText() const { return status_->text(); }
QString LibraryPanel::statusToolTip() const { return status_->toolTip(); }

void LibraryPanel::setBusy(bool busy, const QString& message) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
    progress_->setValue(0);
    if (!message.isEmpty()) status_->setText(message);
}

void LibraryPanel::chooseDataset() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Dataset Folder"));
    if (!dir.isEmpty()) openDataset(dir);
}

void LibraryPanel::chooseSequences() {
    const QStringList files = QFileDialog::getOpenFileNames(this, tr("Import Mesh Sequences"), {},
                                                            tr("Mesh sequences (*.npy *.pc2 *.mdd);;All files (*)"));
    if (!files.isEmpty()) importSequences(files);
}

void LibraryPanel::openDataset(const QString& folder) {
    setBusy(true, tr("Reading %1…").arg(folder));
    datasetJob_->supersede([this, folder](const parley::Progress& progress) -> CoreJob::Delivery {
        const QVector<LibraryClip> clips = scanDataset(folder, progress);
        return [this, folder, clips] {
            model_->setClips(clips);
            model_->addClips(trainingClips_);
            status_->setText(tr("%1 clips from %2").arg(clips.size()).arg(folder));
            emit datasetOpened(folder);
        };
    });
}

void LibraryPanel::showTrainingSet(const QString& modelName, const QString& datasetDir) {
    const QString source = modelName + QLatin1Char('\n') + datasetDir;
    if (source == trainingSource_ && (trainingJob_->isRunning() || !trainingGroup_.isEmpty()))
        return;  // listed or being read
    trainingSource_ = source;
    trainingJob_->abandon();  // another model's: nobody wants it any more
    if (!trainingGroup_.isEmpty()) model_->removeGroup(trainingGroup_);
    trainingGroup_.clear();
    trainingClips_.clear();
    trainingModel_ = modelName;
    status_->setToolTip({});
    if (!datasetJob_->isRunning()) setBusy(false);
    if (modelName.isEmpty() || datasetDir.isEmpty()) return;
    if (!QFileInfo(datasetDir).isDir()) {
        // Usual for a model trained elsewhere (the bundled one): list nothing, and say what the
        // user can do here. The folder is on the machine the model was trained on and means
        // nothing on this one, so it is only in the tooltip.
        status_->setText(
            tr("No clips yet: %1's training data is not on this machine. Open a dataset folder (Dataset…), "
               "import sequences, or make a synthetic corpus with Generate… (the bundled model's, with the "
               "dialog's defaults).")
                .arg(modelName));
        status_->setToolTip(
            tr("The training data of %1 was looked for at %2 and not found.").arg(modelName, datasetDir));
        emit trainingSetMissing(datasetDir);
        return;
    }
    const QString group = tr("Training set of %1").arg(modelName);
    setBusy(true, tr("Reading the training set of %1 from %2…").arg(modelName, datasetDir));
    trainingJob_->start([this, group, modelName, datasetDir](const parley::Progress& progress) -> CoreJob::Delivery {
        const QVector<LibraryClip> clips = scanTrainingSplit(datasetDir, group, progress);
        return [this, group, modelName, datasetDir, clips] {
            trainingGroup_ = group;
            trainingClips_ = clips;
            model_->addClips(clips);
            status_->setText(tr("%1 training clips of %2 from %3").arg(clips.size()).arg(modelName, datasetDir));
            emit trainingSetShown(group, clips.size());
        };
    });
}

void LibraryPanel::importSequences(const QStringList& files, double fps) {
    QVector<LibraryClip> clips;
    QStringList errors;
    for (const QString& f : files) {
        try {
            clips.append(importSequence(f, fps));
        } catch (const std::exception& e) {
            errors << QString::fromUtf8(e.what());
        }
    }
    model_->addClips(clips);
    status_->setText(tr("Imported %1 sequence(s). %2").arg(clips.size()).arg(errors.join(QLatin1Char(' '))));
    if (!errors.isEmpty()) emit failed(errors.join(QLatin1Char('\n')));
}

}  // namespace parley::widgets
