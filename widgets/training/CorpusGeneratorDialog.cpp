#include "training/CorpusGeneratorDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryFile>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <climits>

#include "parley/synth/SentenceBank.h"
#include "training/CorpusJob.h"

namespace parley::widgets {

using parley::synth::CorpusOptions;

namespace {
// Why a folder cannot take a corpus, or empty when it can: generation fails only after the first
// clip otherwise, and the error then names a clip file rather than the folder.
QString unwritableReason(const QString& folder) {
    if (folder.isEmpty()) return QObject::tr("no output folder given");
    const QFileInfo info(folder);
    if (info.exists() && !info.isDir()) return QObject::tr("a file of that name exists");
    if (!QDir().mkpath(folder)) return QObject::tr("the folder cannot be created");
    QTemporaryFile probe(QDir(folder).filePath(QStringLiteral(".parley-write-test-XXXXXX")));
    if (!probe.open()) return QObject::tr("the folder is not writable");
    return {};
}

// The bank's languages, English first (the default, and the composed sentences' language).
std::vector<std::string> languageOrder() {
    std::vector<std::string> out{"en"};
    for (const std::string& l : parley::synth::sentenceLanguages())
        if (l != "en") out.push_back(l);
    return out;
}
}  // namespace

QString CorpusGeneratorDialog::defaultOutputFolder() {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
           QStringLiteral("/corpora/synthetic");
}

CorpusGeneratorDialog::CorpusGeneratorDialog(QWidget* parent) : QDialog(parent), job_(new CorpusJob(this)) {
    setWindowTitle(tr("Generate Synthetic Corpus"));
    auto* layout = new QVBoxLayout(this);
    auto* intro =
        new QLabel(tr("Speakers with their own heads, voices (espeak-ng) and talking styles, in the FaceFormer "
                      "layout the trainer reads. Some speakers and the last fifth of the sentences are held "
                      "out for validation and test."));
    intro->setWordWrap(true);
    intro->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    layout->addWidget(intro);

    auto* form = new QFormLayout;
    auto* folderRow = new QHBoxLayout;
    folder_ = new QLineEdit(defaultOutputFolder());
    browse_ = new QPushButton(tr("Browse…"));
    folderRow->addWidget(folder_, 1);
    folderRow->addWidget(browse_);
    form->addRow(tr("Output folder"), folderRow);
    speakers_ = new QSpinBox;
    speakers_->setKeyboardTracking(false);  // typed values count once complete
    speakers_->setRange(1, 500);
    sentences_ = new QSpinBox;
    sentences_->setKeyboardTracking(false);  // typed values count once complete
    sentences_->setRange(1, 1000);
    seed_ = new QSpinBox;
    seed_->setKeyboardTracking(false);  // typed values count once complete
    seed_->setRange(0, INT_MAX);
    seed_->setToolTip(tr("The same options and seed give byte-identical files"));
    form->addRow(tr("Speakers"), speakers_);
    form->addRow(tr("Sentences per speaker"), sentences_);
    form->addRow(tr("Seed"), seed_);
    text_ = new QComboBox;
    text_->addItem(tr("composed sentences (English)"), int(CorpusOptions::Text::Composed));
    text_->addItem(tr("sentence bank"), int(CorpusOptions::Text::Bank));
    text_->setToolTip(
        tr("Composed: every clip says its own new sentence, so held-out sentences are unseen.\n"
           "Sentence bank: every speaker says the same list (like VOCASET), in the chosen languages."));
    form->addRow(tr("Text"), text_);
    languageRow_ = new QWidget;
    auto* langs = new QHBoxLayout(languageRow_);
    langs->setContentsMargins(0, 0, 0, 0);
    for (const std::string& l : languageOrder()) {
        const QString code = QString::fromStdString(l);
        auto* box = new QCheckBox(code);
        languages_.insert(code, box);
        langs->addWidget(box);
    }
    langs->addStretch(1);
    languageRow_->setToolTip(tr("Speakers take the languages in turn"));
    form->addRow(tr("Languages"), languageRow_);
    layout->addLayout(form);

    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    status_ = new QLabel(tr("Ready."));
    status_->setWordWrap(true);
    status_->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    layout->addWidget(progress_);
    layout->addWidget(status_);

    auto* buttons = new QDialogButtonBox;
    generate_ = buttons->addButton(tr("Generate"), QDialogButtonBox::AcceptRole);
    close_ = buttons->addButton(QDialogButtonBox::Close);
    layout->addWidget(buttons);

    CorpusOptions defaults;
    defaults.speakers = 36;
    defaults.sentences = 20;
    defaults.seed = 1;
    defaults.text = CorpusOptions::Text::Composed;
    defaults.outDir = defaultOutputFolder().toStdString();
    setOptions(defaults);
    resize(560, sizeHint().height());

    connect(browse_, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Corpus Folder"), folder_->text());
        if (!d.isEmpty()) folder_->setText(d);
    });
    connect(text_, &QComboBox::currentIndexChanged, this, &CorpusGeneratorDialog::updateLanguageChoice);
    connect(generate_, &QPushButton::clicked, this, &CorpusGeneratorDialog::startGeneration);
    connect(close_, &QPushButton::clicked, this, &CorpusGeneratorDialog::reject);
    connect(job_, &CorpusJob::runningChanged, this, &CorpusGeneratorDialog::setRunning);
    connect(job_, &CorpusJob::progressChanged, this, [this](double f, const QString& m) {
        progress_->setValue(int(f * 1000));
        if (!m.isEmpty()) status_->setText(tr("Generating: %1").arg(m));
    });
    connect(job_, &CorpusJob::finished, this, [this](const QString& folder, const QString& summary) {
        progress_->setValue(1000);
        status_->setText(tr("Generated %1 in %2").arg(summary, folder));
        emit corpusGenerated(folder);
        accept();
    });
    connect(job_, &CorpusJob::cancelled, this, [this](const QString& folder) {
        progress_->setValue(0);
        status_->setText(tr("Cancelled. %1 holds a partial corpus; generate again to replace it.").arg(folder));
    });
    connect(job_, &CorpusJob::failed, this, &CorpusGeneratorDialog::fail);
}

void CorpusGeneratorDialog::setOptions(const CorpusOptions& o) {
    folder_->setText(QString::fromStdString(o.outDir));
    speakers_->setValue(o.speakers);
    sentences_->setValue(o.sentences);
    seed_->setValue(int(std::min<std::uint64_t>(o.seed, INT_MAX)));
    text_->setCurrentIndex(text_->findData(int(o.text)));
    for (auto it = languages_.begin(); it != languages_.end(); ++it)
        it.value()->setChecked(std::find(o.languages.begin(), o.languages.end(), it.key().toStdString()) !=
                               o.languages.end());
    updateLanguageChoice();
}

CorpusOptions CorpusGeneratorDialog::options() const {
    CorpusOptions o;
    o.outDir = QDir::cleanPath(folder_->text().trimmed()).toStdString();
    if (folder_->text().trimmed().isEmpty()) o.outDir.clear();
    o.speakers = speakers_->value();
    o.sentences = sentences_->value();
    o.seed = std::uint64_t(seed_->value());
    o.text = CorpusOptions::Text(text_->currentData().toInt());
    o.languages.clear();
    if (o.text == CorpusOptions::Text::Composed) {
        o.languages = {"en"};  // the grammar is English
    } else {
        for (const std::string& l : languageOrder())  // speakers take them in this order
            if (languages_.value(QString::fromStdString(l))->isChecked()) o.languages.push_back(l);
    }
    // espeak-ng speaks on the calling thread; the other cores animate and write clips.
    o.workers = std::clamp(QThread::idealThreadCount() - 1, 1, 8);
    return o;
}

QString CorpusGeneratorDialog::statusText() const { return status_->text(); }

void CorpusGeneratorDialog::updateLanguageChoice() {
    const bool bank = CorpusOptions::Text(text_->currentData().toInt()) == CorpusOptions::Text::Bank;
    languageRow_->setEnabled(bank && !job_->isRunning());
    if (!bank) {
        for (QCheckBox* box : languages_) box->setChecked(box->text() == QLatin1String("en"));
    }
}

void CorpusGeneratorDialog::startGeneration() {
    if (job_->isRunning()) return;
    const CorpusOptions o = options();
    const QString folder = QString::fromStdString(o.outDir);
    lastError_.clear();
    if (o.languages.empty()) {
        fail(folder, tr("choose at least one language for the sentence bank"));
        return;
    }
    if (const QString why = unwritableReason(folder); !why.isEmpty()) {
        fail(folder, why);
        return;
    }
    progress_->setValue(0);
    status_->setText(tr("Starting espeak-ng…"));
    job_->start(o);
}

void CorpusGeneratorDialog::cancelGeneration() {
    if (!job_->isRunning()) return;
    job_->cancel();
    status_->setText(tr("Cancelling after the clip in progress…"));
}

void CorpusGeneratorDialog::reject() {
    if (job_->isRunning()) {
        cancelGeneration();
        return;
    }
    QDialog::reject();
}

void CorpusGeneratorDialog::setRunning(bool running) {
    for (QWidget* w : std::initializer_list<QWidget*>{folder_, browse_, speakers_, sentences_, seed_, text_, generate_})
        w->setEnabled(!running);
    updateLanguageChoice();
    close_->setText(running ? tr("Cancel") : tr("Close"));
    close_->setToolTip(running ? tr("Stop after the clip in progress") : QString());
}

void CorpusGeneratorDialog::fail(const QString& folder, const QString& message) {
    lastError_ = folder.isEmpty() ? message : tr("%1: %2").arg(folder, message);
    status_->setText(tr("Failed: %1").arg(lastError_));
    progress_->setValue(0);
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Cannot Generate Corpus"),
                        folder.isEmpty() ? tr("Could not generate the corpus: %1").arg(message)
                                         : tr("Could not generate the corpus in\n%1\n\n%2").arg(folder, message),
                        QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("corpusError"));
    box->open();
}

}  // namespace parley::widgets
