#include "inspector/InspectorPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "common/CoreJob.h"
#include "inspector/ElementGridModel.h"
#include "parley/character/TemplateRegions.h"
#include "parley/model/Animator.h"
#include "parley/model/ElementLocality.h"
#include "viewport/OffscreenRenderer.h"
#include "viewport/Viewport.h"

namespace parley::widgets {
namespace {
constexpr int kThumb = 104;  // at 68 px an element's region was hard to make out
constexpr int kThumbsPerTick = 12;
constexpr float kThumbSaturation = 0.6f;

QListView* makeGrid(ElementGridModel* model) {
    auto* v = new QListView;
    v->setModel(model);
    v->setViewMode(QListView::IconMode);
    v->setIconSize({kThumb, kThumb});
    v->setGridSize({kThumb + 26, kThumb + 22});
    v->setResizeMode(QListView::Adjust);
    v->setMovement(QListView::Static);
    v->setUniformItemSizes(true);
    v->setSelectionMode(QAbstractItemView::ExtendedSelection);
    v->setSpacing(2);
    return v;
}
}  // namespace

InspectorPanel::InspectorPanel(ProjectDocument* document, QWidget* parent)
    : QWidget(parent), doc_(document), gridA_(new ElementGridModel(this)), gridB_(new ElementGridModel(this)),
      compareJob_(new CoreJob(this)) {
    auto* outer = new QHBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    auto* split = new QSplitter(Qt::Horizontal);
    split_ = split;
    outer->addWidget(split);

    // Left: grids.
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    order_ = new QComboBox;
    order_->addItem(tr("Most local first"), int(ElementOrder::Locality));
    order_->addItem(tr("Top of face first"), int(ElementOrder::Position));
    order_->addItem(tr("By index"), int(ElementOrder::Index));
    auto* compare = new QPushButton(tr("Compare…"));
    compare->setToolTip(tr("Load a second checkpoint (e.g. trained without the L1 regulariser) beside this one"));
    bar->addWidget(new QLabel(tr("Sort:")));
    bar->addWidget(order_);
    bar->addStretch(1);
    bar->addWidget(compare);
    summary_ = new QLabel(tr("Load a model to inspect its embedding matrix W."));
    summary_->setWordWrap(true);
    summary_->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    viewA_ = makeGrid(gridA_);
    viewB_ = makeGrid(gridB_);
    viewB_->hide();
    auto* grids = new QHBoxLayout;
    grids->addWidget(viewA_);
    grids->addWidget(viewB_);
    leftLayout->addLayout(bar);
    leftLayout->addWidget(summary_);
    leftLayout->addLayout(grids, 1);
    split->addWidget(left);

    // Right: large view and the regional controls.
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    large_ = new Viewport;
    large_->setMinimumSize(260, 340);  // the one place an element is seen in detail
    large_->setDisplayMode(Viewport::DisplayMode::Scalars);
    large_->setPrimaryLabel(tr("W element"));
    largeLabel_ = new QLabel(tr("Click an element to see it large."));
    largeLabel_->setStyleSheet(QStringLiteral("color: #9aa0aa;"));
    auto* regional = new QGroupBox(tr("Regional intensity"));
    auto* rl = new QVBoxLayout(regional);
    auto* gainRow = new QHBoxLayout;
    gain_ = new QDoubleSpinBox;
    gain_->setRange(0.0, 3.0);
    gain_->setSingleStep(0.05);
    gain_->setValue(1.5);
    gain_->setPrefix(QStringLiteral("× "));
    gain_->setKeyboardTracking(false);
    auto* scaleSel = new QPushButton(tr("Scale Selected Elements"));
    gainRow->addWidget(new QLabel(tr("Gain")));
    gainRow->addWidget(gain_);
    gainRow->addWidget(scaleSel, 1);
    auto* paintRow = new QHBoxLayout;
    paint_ = new QPushButton(tr("Paint Region"));
    paint_->setCheckable(true);
    paint_->setToolTip(tr("Paint vertices on the large view (left drag; ctrl erases; right drag orbits)"));
    regionName_ = new QLineEdit;
    regionName_->setPlaceholderText(tr("Region name, e.g. brows"));
    addPainted_ = new QPushButton(tr("Add Painted Region"));
    addPainted_->setEnabled(false);
    paintRow->addWidget(paint_);
    paintRow->addWidget(regionName_, 1);
    paintRow->addWidget(addPainted_);
    auto* presetRow = new QHBoxLayout;
    presets_ = new QComboBox;
    presets_->setToolTip(tr("A named region of the template; its elements are scaled by their share of it"));
    auto* addPreset = new QPushButton(tr("Add Region Preset"));
    presetRow->addWidget(presets_, 1);
    presetRow->addWidget(addPreset);
    connect(presets_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
        // The customary starting points: livelier brows, calmer lips.
        if (name.contains(QStringLiteral("upper")) || name.contains(QStringLiteral("brow"))) gain_->setValue(1.5);
        else if (name.contains(QStringLiteral("lip"))) gain_->setValue(0.8);
    });
    connect(addPreset, &QPushButton::clicked, this, [this] {
        const QString name = presets_->currentText();
        if (!presetRegions_.contains(name)) return;
        RegionAdjustment r;
        r.name = name;
        r.vertices = presetRegions_.value(name);
        r.gain = gain_->value();
        doc_->addRegion(r);
    });
    regions_ = new QTableWidget(0, 4);
    regions_->setHorizontalHeaderLabels({tr("Region"), tr("Scope"), tr("Gain"), QString()});
    regions_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    regions_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    regions_->verticalHeader()->hide();
    regions_->setSelectionMode(QAbstractItemView::NoSelection);
    regions_->setMinimumHeight(90);
    rl->addLayout(gainRow);
    rl->addLayout(paintRow);
    rl->addLayout(presetRow);
    rl->addWidget(regions_);
    rightLayout->addWidget(large_, 5);
    rightLayout->addWidget(largeLabel_);
    rightLayout->addWidget(regional, 2);
    split->addWidget(right);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);

    baker_ = new QTimer(this);
    baker_->setInterval(0);
    connect(baker_, &QTimer::timeout, this, &InspectorPanel::bakeSomeThumbnails);

    connect(order_, &QComboBox::currentIndexChanged, this, [this] {
        const auto o = ElementOrder(order_->currentData().toInt());
        gridA_->setOrder(o);
        gridB_->setOrder(o);
    });
    connect(viewA_, &QListView::clicked, this,
            [this](const QModelIndex& i) { showElement(gridA_->elementAt(i.row()), false); });
    connect(viewB_, &QListView::clicked, this,
            [this](const QModelIndex& i) { showElement(gridB_->elementAt(i.row()), true); });
    connect(compare, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Compare with Checkpoint"), {},
                                                       tr("Parley models (*.parleymodel);;All files (*)"));
        if (!f.isEmpty()) compareWith(f);
    });
    connect(scaleSel, &QPushButton::clicked, this, [this] {
        const QVector<int> elements = selectedElements();
        if (elements.isEmpty()) return;
        RegionAdjustment r;
        QStringList names;
        for (int i = 0; i < std::min<int>(4, elements.size()); ++i) names << QStringLiteral("#%1").arg(elements[i]);
        r.name = tr("Elements %1%2")
                     .arg(names.join(QStringLiteral(", ")), elements.size() > 4 ? QStringLiteral("…") : QString());
        r.elements = elements;
        r.gain = gain_->value();
        doc_->addRegion(r);
    });
    connect(paint_, &QPushButton::toggled, this, [this](bool on) {
        large_->setPaintMode(on);
        if (on && templ_) largeLabel_->setText(tr("Paint the region on the face; then name it and add it."));
    });
    connect(large_, &Viewport::paintedChanged, this, [this](int count) { addPainted_->setEnabled(count > 0); });
    connect(addPainted_, &QPushButton::clicked, this, [this] {
        RegionAdjustment r;
        r.name = regionName_->text().trimmed().isEmpty() ? tr("Painted region") : regionName_->text().trimmed();
        r.vertices = large_->paintedVertices();
        r.gain = gain_->value();
        doc_->addRegion(r);
        large_->clearPaint();
        paint_->setChecked(false);
        regionName_->clear();
    });
    connect(doc_, &ProjectDocument::changed, this, [this](const DocumentChange& c) {
        if (c.kind == DocumentChange::Regions || c.kind == DocumentChange::Everything) rebuildRegions();
        else if (c.kind == DocumentChange::RegionGain && c.index >= 0 && c.index < regions_->rowCount()) {
            // Update in place: rebuilding would steal focus from the spin box being edited.
            if (auto* spin = qobject_cast<QDoubleSpinBox*>(regions_->cellWidget(c.index, 2))) {
                const QSignalBlocker block(spin);
                spin->setValue(doc_->state().regions[c.index].gain);
            }
        }
    });
    connect(compareJob_, &CoreJob::failed, this, [this](const QString& error) {
        emit failed(error);
        updateSummary();
    });
    rebuildRegions();
}

InspectorPanel::~InspectorPanel() = default;

void InspectorPanel::resizeEvent(QResizeEvent* e) {
    // Docked narrow (beside the viewport) the large view goes below the grid.
    split_->setOrientation(width() < 760 ? Qt::Vertical : Qt::Horizontal);
    QWidget::resizeEvent(e);
}

void InspectorPanel::setModel(std::shared_ptr<const std::vector<float>> magnitudes, std::size_t channels,
                              std::shared_ptr<const parley::Mesh> templ) {
    magA_ = std::move(magnitudes);
    channels_ = channels;
    templ_ = std::move(templ);
    const std::size_t n = templ_ ? templ_->vertexCount() : 0;
    if (magA_ && n > 0 && magA_->size() == channels_ * n)
        gridA_->setStatistics(elementStatistics(*magA_, channels_, n, templ_->positions.data()));
    else gridA_->setStatistics({});
    if (templ_) large_->setMesh(templ_);
    bakeCursorA_ = 0;
    if (gridA_->rowCount() > 0) {
        baker_->start();
        showElement(gridA_->elementAt(0));
    }
    updateSummary();
}

void InspectorPanel::setRegionPresets(const QMap<QString, QVector<int>>& presets) {
    presetRegions_ = presets;
    const QSignalBlocker block(presets_);
    presets_->clear();
    presets_->addItems(presets.keys());
    presets_->setEnabled(!presets.isEmpty());
}

void InspectorPanel::compareWith(const QString& path) {
    summary_->setText(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    // The checkpoint asked for last is the one shown.
    compareJob_->supersede([this, path](const parley::Progress&) -> CoreJob::Delivery {
        const parley::model::Animator other(path.toStdString());
        auto mags = std::make_shared<const std::vector<float>>(other.elementMagnitudes());
        const std::size_t channels = other.info().channels;
        return [this, path, mags, channels] { showComparison(path, mags, channels); };
    });
}

void InspectorPanel::showComparison(const QString& path, std::shared_ptr<const std::vector<float>> mags,
                                    std::size_t channels) {
    const std::size_t n = templ_ ? templ_->vertexCount() : 0;
    if (!mags || n == 0 || mags->size() != channels * n) {
        emit failed(tr("%1: its topology differs from the current template").arg(path));
        updateSummary();
        return;
    }
    magB_ = mags;
    channelsB_ = channels;
    nameB_ = QFileInfo(path).fileName();
    gridB_->setStatistics(elementStatistics(*mags, channels, n, templ_->positions.data()));
    viewB_->show();
    bakeCursorB_ = 0;
    baker_->start();
    updateSummary();
}

void InspectorPanel::updateSummary() {
    if (gridA_->rowCount() == 0) {
        summary_->setText(tr("Load a model to inspect its embedding matrix W."));
        return;
    }
    // The same figures as `parley-cli info MODEL` (parley::elementLocality).
    const auto masks = templ_ ? character::templateRegionMasks(*templ_) : std::map<std::string, VertexIndices>{};
    const auto face = masks.find("face");
    const VertexIndices* inside = face != masks.end() ? &face->second : nullptr;
    const std::size_t n = templ_ ? templ_->vertexCount() : 0;
    auto describe = [&](const std::vector<float>& mags, std::size_t channels) {
        const ElementLocality l = elementLocality(mags, channels, n, inside);
        QString s =
            tr("a median element has 90% of its magnitude on %1% of the vertices").arg(l.median * 100.0, 0, 'f', 1);
        if (l.outsideShare >= 0) s += tr(", %1% of W lies outside the face").arg(l.outsideShare * 100.0, 0, 'f', 1);
        if (l.unused > 0) s += tr(", %n element(s) unused (zero)", nullptr, int(l.unused));
        return s;
    };
    QString text = tr("%1 elements: %2").arg(gridA_->rowCount()).arg(describe(*magA_, channels_));
    if (gridB_->rowCount() > 0 && magB_) text += tr("; %1 (right grid): %2").arg(nameB_, describe(*magB_, channelsB_));
    summary_->setText(text + QLatin1Char('.'));
}

void InspectorPanel::showElement(int element, bool compared) {
    const auto& mags = compared ? magB_ : magA_;
    const std::size_t c = compared ? channelsB_ : channels_;
    if (!mags || !templ_ || element < 0 || std::size_t(element) >= c) return;
    const std::size_t n = templ_->vertexCount();
    std::vector<float> row(mags->begin() + long(std::size_t(element) * n),
                           mags->begin() + long(std::size_t(element + 1) * n));
    const ElementGridModel* grid = compared ? gridB_ : gridA_;
    const float conc = grid->statistics()[std::size_t(element)].concentration;
    const QString label =
        tr("element #%1%2").arg(element).arg(compared ? QStringLiteral(" (") + nameB_ + QLatin1Char(')') : QString());
    large_->setScalars(std::move(row), label);
    largeLabel_->setText(
        tr("Element #%1: %2% of the vertices hold 90% of its magnitude.").arg(element).arg(conc * 100.0, 0, 'f', 1));
}

QVector<int> InspectorPanel::selectedElements() const {
    QVector<int> out;
    for (const QModelIndex& i : viewA_->selectionModel()->selectedIndexes()) out.append(gridA_->elementAt(i.row()));
    std::sort(out.begin(), out.end());
    return out;
}

void InspectorPanel::bakeSomeThumbnails() {
    if (!templ_) {
        baker_->stop();
        return;
    }
    if (!offscreenTried_) {
        offscreenTried_ = true;
        offscreen_ = std::make_unique<OffscreenRenderer>();
        if (!offscreen_->isValid()) offscreen_.reset();
        else offscreen_->setMesh(*templ_);
    }
    if (!offscreen_) {
        baker_->stop();
        return;
    }
    Camera cam;
    const Bounds b = boundsOf(templ_->positions.data(), templ_->vertexCount());
    cam.frame(b.center, b.radius * 0.92f);
    const std::size_t n = templ_->vertexCount();
    int done = 0;
    auto bake = [&](ElementGridModel* grid, const std::shared_ptr<const std::vector<float>>& mags, int& cursor) {
        while (mags && done < kThumbsPerTick && cursor < grid->rowCount()) {
            const int e = grid->elementAt(cursor++);
            std::vector<float> row(mags->begin() + long(std::size_t(e) * n),
                                   mags->begin() + long(std::size_t(e + 1) * n));
            RenderStyle style;
            style.shading = RenderStyle::Shading::Heat;
            // Saturate at 60% of the element's peak: scaled to the peak itself most of a region
            // sat in the dark end of the map and the thumbnails read as black.
            style.scalarMax = std::max(1e-12f, kThumbSaturation * grid->statistics()[std::size_t(e)].peak);
            grid->setThumbnail(e, offscreen_->render(nullptr, row, cam, {kThumb, kThumb}, style));
            ++done;
        }
    };
    bake(gridA_, magA_, bakeCursorA_);
    bake(gridB_, magB_, bakeCursorB_);
    if (done == 0) baker_->stop();
}

void InspectorPanel::rebuildRegions() {
    const auto& regions = doc_->state().regions;
    regions_->setRowCount(regions.size());
    for (int row = 0; row < regions.size(); ++row) {
        const RegionAdjustment& r = regions[row];
        regions_->setItem(row, 0, new QTableWidgetItem(r.name));
        const QString scope =
            r.vertices.isEmpty() ? tr("%1 elements").arg(r.elements.size()) : tr("%1 vertices").arg(r.vertices.size());
        regions_->setItem(row, 1, new QTableWidgetItem(scope));
        auto* spin = new QDoubleSpinBox;
        spin->setRange(0.0, 3.0);
        spin->setSingleStep(0.05);
        spin->setPrefix(QStringLiteral("× "));
        spin->setValue(r.gain);
        // Commit on Enter, focus out or a step, not per keystroke: a keystroke's value ("1" of
        // "1.5") went into the document, which wrote "× 1.00" back and swallowed the rest.
        spin->setKeyboardTracking(false);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, row](double g) { doc_->setRegionGain(row, g); });
        regions_->setCellWidget(row, 2, spin);
        auto* remove = new QToolButton;
        remove->setText(QStringLiteral("✕"));
        remove->setToolTip(tr("Remove this adjustment"));
        connect(remove, &QToolButton::clicked, this, [this, row] { doc_->removeRegion(row); });
        regions_->setCellWidget(row, 3, remove);
    }
}

}  // namespace parley::widgets
