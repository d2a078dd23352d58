#include "settings/PreferencesDialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "parley/hubert/WeightsLocation.h"

namespace parley::widgets {

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Preferences"));
    auto* layout = new QVBoxLayout(this);

    auto* group = new QGroupBox(tr("HuBERT weights"));
    auto* g = new QVBoxLayout(group);
    auto* about =
        new QLabel(tr("Models with the HuBERT audio encoder (a model config with \"encoder\": \"hubert\") load these "
                      "weights to train and to animate. A folder with model.safetensors and config.json (from %1 on "
                      "Hugging Face), or a "
                      ".pt / .pth state dict. Empty: look in %2.")
                       .arg(QString::fromLatin1(parley::hubert::kDefaultHubertRepo),
                            QString::fromStdString(parley::hubert::defaultWeightsRoot())));
    about->setWordWrap(true);
    about->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    g->addWidget(about);
    auto* row = new QHBoxLayout;
    hubert_ = new QLineEdit;
    hubert_->setPlaceholderText(QString::fromStdString(parley::hubert::defaultWeightsDir()));
    hubert_->setClearButtonEnabled(true);
    auto* folder = new QPushButton(tr("Folder…"));
    auto* file = new QPushButton(tr("File…"));
    auto* check = new QPushButton(tr("Check"));
    check->setToolTip(tr("Look for the weights the encoder would load"));
    row->addWidget(hubert_, 1);
    row->addWidget(folder);
    row->addWidget(file);
    row->addWidget(check);
    g->addLayout(row);
    result_ = new QLabel;
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);  // the instructions hold a URL and a path to copy
    result_->setMinimumHeight(60);
    result_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    g->addWidget(result_);
    layout->addWidget(group);
    layout->addStretch(1);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);

    connect(folder, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("HuBERT Weights Folder"), hubert_->text());
        if (!d.isEmpty()) {
            hubert_->setText(d);
            checkHubertWeights();
        }
    });
    connect(file, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("HuBERT Weights File"), hubert_->text(),
                                                       tr("Weights (*.safetensors *.pt *.pth *.bin);;All files (*)"));
        if (!f.isEmpty()) {
            hubert_->setText(f);
            checkHubertWeights();
        }
    });
    connect(check, &QPushButton::clicked, this, [this] { checkHubertWeights(); });
    connect(hubert_, &QLineEdit::textEdited, this, [this] { result_->clear(); });
    connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &PreferencesDialog::reject);

    setHubertWeights(HubertWeightsSetting::path());
    checkHubertWeights();
    resize(640, sizeHint().height());
}

QString PreferencesDialog::hubertWeights() const { return hubert_->text().trimmed(); }

void PreferencesDialog::setHubertWeights(const QString& path) {
    hubert_->setText(path);
    result_->clear();
}

HubertWeightsCheck PreferencesDialog::checkHubertWeights() {
    const HubertWeightsCheck c = HubertWeightsSetting::check(hubertWeights());
    result_->setStyleSheet(c.found ? QStringLiteral("color: #8fd19e;") : QStringLiteral("color: #f0b070;"));
    result_->setText(c.message);
    return c;
}

QString PreferencesDialog::checkResultText() const { return result_->text(); }

void PreferencesDialog::accept() {
    const QString before = HubertWeightsSetting::path();
    HubertWeightsSetting::setPath(hubertWeights());
    if (HubertWeightsSetting::path() != before) emit hubertWeightsChanged(HubertWeightsSetting::path());
    QDialog::accept();
}

}  // namespace parley::widgets
