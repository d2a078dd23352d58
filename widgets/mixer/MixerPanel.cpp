#include "mixer/MixerPanel.h"

#include <QDragEnterEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include "library/StyleLibraryModel.h"
#include "mixer/StyleMixModel.h"

namespace parley::widgets {
namespace {
constexpr int kSliderScale = 100;  // slider units per weight 1.0
constexpr int kSliderMax = 200;    // weights 0..2
}  // namespace

MixerPanel::MixerPanel(ProjectDocument* document, QWidget* parent)
    : QWidget(parent), doc_(document), model_(new StyleMixModel(document, this)) {
    setAcceptDrops(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    rowsHost_ = new QWidget;
    rows_ = new QVBoxLayout(rowsHost_);
    rows_->setContentsMargins(0, 0, 0, 0);
    rows_->setSpacing(4);
    rows_->addStretch(1);
    scroll->setWidget(rowsHost_);
    hint_ = new QLabel(
        tr("Drag reference clips here from the Style Library.\nWith no clips the model's neutral style is used."));
    hint_->setAlignment(Qt::AlignCenter);
    hint_->setWordWrap(true);
    hint_->setObjectName(QStringLiteral("hint"));
    hint_->setStyleSheet(QStringLiteral(
        "QLabel#hint { color: #8a8f99; border: 1px dashed #4a4e57; border-radius: 6px; padding: 14px; }"));
    auto* bottom = new QHBoxLayout;
    auto* reset = new QPushButton(tr("Reset Weights"));
    reset->setToolTip(tr("Set every clip's weight back to 1"));
    connect(reset, &QPushButton::clicked, doc_, &ProjectDocument::resetStyleWeights);
    latency_ = new QLabel;
    latency_->setObjectName(QStringLiteral("latency"));
    latency_->setStyleSheet(QStringLiteral("color: #8a8f99;"));
    bottom->addWidget(latency_, 1);
    bottom->addWidget(reset);
    layout->addWidget(hint_);
    layout->addWidget(scroll, 1);
    layout->addLayout(bottom);
    connect(doc_, &ProjectDocument::changed, this, [this](const DocumentChange& c) {
        if (c.kind == DocumentChange::StyleMix || c.kind == DocumentChange::Everything) rebuild();
        else if (c.kind == DocumentChange::StyleWeight) refreshValues();
    });
    rebuild();
}

void MixerPanel::setLatency(double ms) { latency_->setText(tr("Last update: %1 ms").arg(ms, 0, 'f', 0)); }

void MixerPanel::rebuild() {
    while (rows_->count() > 1) {
        QLayoutItem* item = rows_->takeAt(0);
        delete item->widget();
        delete item;
    }
    const auto& mix = doc_->state().styleMix;
    hint_->setVisible(mix.isEmpty());
    for (int row = 0; row < mix.size(); ++row) {
        auto* w = new QWidget;
        w->setObjectName(QStringLiteral("mixRow"));
        w->setStyleSheet(QStringLiteral("QWidget#mixRow { background: #2b2d33; border-radius: 5px; }"));
        auto* grid = new QVBoxLayout(w);
        grid->setContentsMargins(8, 5, 6, 5);
        grid->setSpacing(2);
        auto* top = new QHBoxLayout;
        auto* name = new QLabel(mix[row].name);
        name->setToolTip(mix[row].path);
        auto* share = new QLabel;
        share->setObjectName(QStringLiteral("share"));
        share->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
        auto* solo = new QToolButton;
        solo->setText(QStringLiteral("S"));
        solo->setToolTip(tr("Solo: use only this clip"));
        auto* remove = new QToolButton;
        remove->setText(QStringLiteral("✕"));
        remove->setToolTip(tr("Remove from the mix"));
        top->addWidget(name, 1);
        top->addWidget(share);
        top->addWidget(solo);
        top->addWidget(remove);
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setObjectName(QStringLiteral("weight"));
        slider->setRange(0, kSliderMax);
        slider->setToolTip(tr("Weight (0 to 2)"));
        grid->addLayout(top);
        grid->addWidget(slider);
        connect(slider, &QSlider::valueChanged, this, [this, row](int v) {
            if (!updating_) doc_->setStyleWeight(row, double(v) / kSliderScale);
        });
        connect(solo, &QToolButton::clicked, this, [this, row] { doc_->soloStyleClip(row); });
        connect(remove, &QToolButton::clicked, this, [this, row] { doc_->removeStyleClip(row); });
        rows_->insertWidget(row, w);
    }
    refreshValues();
}

void MixerPanel::refreshValues() {
    updating_ = true;
    const auto& mix = doc_->state().styleMix;
    double total = 0;
    for (const StyleEntry& e : mix) total += e.weight;
    for (int row = 0; row < mix.size() && row < rows_->count() - 1; ++row) {
        QWidget* w = rows_->itemAt(row)->widget();
        if (auto* s = w->findChild<QSlider*>(QStringLiteral("weight")))
            s->setValue(int(std::lround(mix[row].weight * kSliderScale)));
        if (auto* l = w->findChild<QLabel*>(QStringLiteral("share")))
            l->setText(tr("%1 · %2%")
                           .arg(mix[row].weight, 0, 'f', 2)
                           .arg(total > 0 ? 100.0 * mix[row].weight / total : 0.0, 0, 'f', 0));
    }
    updating_ = false;
}

void MixerPanel::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasFormat(QString::fromLatin1(kStyleClipsMimeType))) e->acceptProposedAction();
}

void MixerPanel::dragMoveEvent(QDragMoveEvent* e) {
    if (e->mimeData()->hasFormat(QString::fromLatin1(kStyleClipsMimeType))) e->acceptProposedAction();
}

void MixerPanel::dropEvent(QDropEvent* e) {
    if (model_->dropMimeData(e->mimeData(), Qt::CopyAction, -1, 0, {})) e->acceptProposedAction();
}

}  // namespace parley::widgets
