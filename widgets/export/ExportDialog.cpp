#include "export/ExportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <filesystem>

#include "common/CoreJob.h"
#include "parley/base/Error.h"
#include "parley/base/SequenceIO.h"
#include "parley/base/SequenceResampling.h"
#include "parley/blendshape/ModelBlendShapes.h"
#include "parley/blendshape/SilentWeights.h"
#include "parley/character/MorphTransfer.h"
#include "parley/character/Retargeter.h"

namespace parley::widgets {
namespace {
struct FormatInfo {
    const char* key;
    const char* label;
    const char* suffix;
};
// Labels are translated where they are shown (ExportDialog's tr()); marked here for lupdate.
#define PARLEY_EXPORT_LABEL(text) QT_TRANSLATE_NOOP("parley::widgets::ExportDialog", text)
constexpr FormatInfo kFormats[] = {
    {"obj", PARLEY_EXPORT_LABEL("OBJ sequence (folder of name_0001.obj …)"), ""},
    {"pc2", PARLEY_EXPORT_LABEL("PC2 point cache (Blender Mesh Cache, 3ds Max, Houdini)"), ".pc2"},
    {"mdd", PARLEY_EXPORT_LABEL("MDD point cache (LightWave, Blender)"), ".mdd"},
    {"npy", PARLEY_EXPORT_LABEL("NumPy .npy (T, 3N) float32"), ".npy"},
    {"glb", PARLEY_EXPORT_LABEL("glTF 2.0 .glb blend shapes: a shape key per element, weights animated"), ".glb"},
    {"gltf", PARLEY_EXPORT_LABEL("glTF 2.0 .gltf blend shapes, text with the buffer embedded"), ".gltf"},
    {"csv", PARLEY_EXPORT_LABEL("Blend-shape weights table .csv: time, a column per element"), ".csv"},
    {"json", PARLEY_EXPORT_LABEL("Blend-shape weights table .json"), ".json"}};
#undef PARLEY_EXPORT_LABEL

bool isBlendShapeFormat(const QString& key) {
    return key == QLatin1String("glb") || key == QLatin1String("gltf") || key == QLatin1String("csv") ||
           key == QLatin1String("json");
}

// The blend shapes of the decode inputs, in the exported range and frame rate, carried onto the
// character when there is one; written by core's blend-shape writer.
void writeBlendShapes(const parley::widgets::DecodeInputs& in, const parley::character::CharacterBinding* character,
                      const std::string& path, std::size_t first, std::size_t last, double fps,
                      const parley::Progress& progress) {
    auto shapes = parley::blendshape::modelBlendShapes(*in.animator, *in.templ);
    auto weights = parley::blendshape::decodedWeights(*in.animator, *in.features, in.style, *in.templ, in.gains,
                                                      shapes.names, progress.sub(0.0, 0.7));
    if (in.audio) parley::blendshape::restWeightsInSilence(weights, shapes, *in.templ, *in.audio);
    weights = parley::framesOf(weights, first, std::min(last, weights.frames));
    if (fps > 0 && fps != weights.fps) weights = parley::resampleInTime(weights, fps);
    progress.report(0.8, "carrying the shapes over");
    if (character) shapes = parley::character::transferBlendShapes(*character, shapes);
    parley::GltfExportOptions options;
    if (in.audio) options.audioName = std::filesystem::path(in.audio->path).filename().string();
    parley::blendshape::writeBlendShapeAnimation(path, character ? character->target : *in.templ, shapes, weights,
                                                 options);
    progress.report(1.0, "written");
}
// Frames [first, last) at `fps` (0: as animated) through core's streamed writer; an OBJ
// sequence goes into a folder (a bare name without '#' or '%' is that folder).
void writeVertices(const parley::VertexSequence& animation, const parley::Mesh* topology,
                   const parley::character::CharacterBinding* character, const std::string& path, std::size_t first,
                   std::size_t last, double fps, const parley::Progress& progress) {
    // Another rate resamples in time (the same duration, more or fewer frames), never just
    // relabels the frames; a character gets each frame carried over as it is written.
    if (!character) return parley::writeFrames(path, animation, first, last, fps, topology, {}, 0, progress);
    parley::character::Retargeter retargeter(*character);
    parley::writeFrames(
        path, animation, first, last, fps, &character->target,
        [&](const float* source, float* target) { retargeter.apply(source, target); }, character->target.vertexCount(),
        progress);
}
}  // namespace

ExportDialog::ExportDialog(ProjectDocument* document, std::shared_ptr<const parley::VertexSequence> animation,
                           std::shared_ptr<const parley::Mesh> topology, QWidget* parent)
    : QDialog(parent), doc_(document), animation_(std::move(animation)), topology_(std::move(topology)),
      job_(new CoreJob(this)) {
    setWindowTitle(tr("Export Animation"));
    setMinimumWidth(560);
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    format_ = new QComboBox;
    for (const FormatInfo& f : kFormats) format_->addItem(tr(f.label), QString::fromLatin1(f.key));
    auto* pathRow = new QHBoxLayout;
    path_ = new QLineEdit;
    auto* browse = new QPushButton(tr("Browse…"));
    pathRow->addWidget(path_, 1);
    pathRow->addWidget(browse);
    const int frames = animation_ ? int(animation_->frames) : 0;
    first_ = new QSpinBox;
    first_->setKeyboardTracking(false);  // typed values count once complete
    first_->setRange(1, std::max(1, frames));
    last_ = new QSpinBox;
    last_->setKeyboardTracking(false);  // typed values count once complete
    last_->setRange(1, std::max(1, frames));
    last_->setValue(std::max(1, frames));
    auto* range = new QHBoxLayout;
    range->addWidget(first_);
    range->addWidget(new QLabel(tr("to")));
    range->addWidget(last_);
    range->addWidget(new QLabel(tr("of %1").arg(frames)));
    range->addStretch(1);
    fps_ = new QDoubleSpinBox;
    fps_->setKeyboardTracking(false);  // typed values count once complete
    fps_->setRange(0, 240);
    fps_->setDecimals(3);
    fps_->setSpecialValueText(tr("as animated (%1)").arg(animation_ ? animation_->fps : 30.0));
    form->addRow(tr("Format"), format_);
    form->addRow(tr("File"), pathRow);
    form->addRow(tr("Frames"), range);
    form->addRow(tr("Frame rate"), fps_);
    topologyLabel_ = new QLabel;
    form->addRow(tr("Topology"), topologyLabel_);
    outputLabel_ = new QLabel;
    outputLabel_->setToolTip(
        tr("Another frame rate resamples the motion in time: the duration stays, the frame count changes"));
    form->addRow(tr("Output"), outputLabel_);
    layout->addLayout(form);
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    status_ = new QLabel;
    status_->setWordWrap(true);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    auto* buttons = new QDialogButtonBox;
    export_ = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
    cancel_ = buttons->addButton(QDialogButtonBox::Close);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(export_, &QPushButton::clicked, this, &ExportDialog::startExport);
    connect(cancel_, &QPushButton::clicked, this, &ExportDialog::reject);
    connect(format_, &QComboBox::currentIndexChanged, this, [this] {
        // Keep the file name, swap the extension to the format's.
        const QString suffix = QString::fromLatin1(kFormats[format_->currentIndex()].suffix);
        QFileInfo fi(path_->text());
        if (!path_->text().isEmpty()) path_->setText(fi.dir().filePath(fi.completeBaseName() + suffix));
        updateUi();
    });
    connect(path_, &QLineEdit::textChanged, this, &ExportDialog::updateUi);
    for (QSpinBox* box : {first_, last_}) connect(box, &QSpinBox::valueChanged, this, &ExportDialog::updateUi);
    connect(fps_, &QDoubleSpinBox::valueChanged, this, &ExportDialog::updateUi);
    connectJob();
    setSettings(doc_->state().exportSettings);
    if (path_->text().isEmpty()) {
        const QString base = doc_->filePath().isEmpty()
                                 ? QDir::homePath() + QStringLiteral("/parley_animation")
                                 : QFileInfo(doc_->filePath()).absolutePath() + QLatin1Char('/') +
                                       QFileInfo(doc_->filePath()).completeBaseName();
        path_->setText(base + QString::fromLatin1(kFormats[format_->currentIndex()].suffix));
    }
    updateUi();
}

bool ExportDialog::isExporting() const { return job_->isRunning(); }

// Success is the work's delivery; here progress and the other outcomes.
void ExportDialog::connectJob() {
    connect(job_, &CoreJob::progressChanged, this, [this](double f) { progress_->setValue(int(f * 1000)); });
    connect(job_, &CoreJob::cancelled, this, [this] {
        status_->setText(tr("Export cancelled; nothing was written."));
        progress_->setValue(0);
    });
    connect(job_, &CoreJob::failed, this, [this](const QString& error) {
        status_->setText(tr("Export failed: %1").arg(error));
        emit failed(error);
    });
    connect(job_, &CoreJob::runningChanged, this, &ExportDialog::updateUi);
}

ExportSettings ExportDialog::settings() const {
    ExportSettings s;
    s.format = format_->currentData().toString();
    s.path = path_->text();
    s.firstFrame = first_->value() - 1;
    s.lastFrame = last_->value() == last_->maximum() ? 0 : last_->value();
    s.fps = fps_->value();
    return s;
}

void ExportDialog::setSettings(const ExportSettings& s) {
    const int i = format_->findData(s.format);
    if (i >= 0) format_->setCurrentIndex(i);
    path_->setText(s.path);
    first_->setValue(s.firstFrame + 1);
    last_->setValue(s.lastFrame > 0 ? s.lastFrame : last_->maximum());
    fps_->setValue(s.fps);
}

void ExportDialog::setCharacter(std::shared_ptr<const parley::character::CharacterBinding> binding) {
    character_ = std::move(binding);
    updateUi();
}

void ExportDialog::setDecodeInputs(std::shared_ptr<const DecodeInputs> inputs) {
    decodeInputs_ = std::move(inputs);
    updateUi();
}

void ExportDialog::browse() {
    QString p;
    if (format_->currentData().toString() == QLatin1String("obj"))
        p = QFileDialog::getExistingDirectory(this, tr("Export OBJ Sequence Into"),
                                              QFileInfo(path_->text()).absolutePath());
    else
        p = QFileDialog::getSaveFileName(this, tr("Export Animation"), path_->text(),
                                         format_->currentText() + QStringLiteral(" (*") +
                                             QString::fromLatin1(kFormats[format_->currentIndex()].suffix) +
                                             QLatin1Char(')'));
    if (!p.isEmpty()) path_->setText(p);
}

void ExportDialog::updateUi() {
    const QString key = format_->currentData().toString();
    const bool blendShapes = isBlendShapeFormat(key);
    const bool haveInputs = decodeInputs_ && decodeInputs_->animator && decodeInputs_->features && decodeInputs_->templ;
    const bool running = job_->isRunning();
    const bool can = !running && animation_ && animation_->frames > 0 && !path_->text().isEmpty() &&
                     (key != QLatin1String("obj") || topology_ || character_) && (!blendShapes || haveInputs);
    if (character_) topologyLabel_->setText(tr("the character (%L1 vertices)").arg(character_->targetVertexCount()));
    else
        topologyLabel_->setText(
            tr("the model's (%L1 vertices)").arg(animation_ ? qulonglong(animation_->vertices) : 0ull));
    if (animation_) {
        const int first = first_->value() - 1, last = last_->value();
        const std::size_t range = std::size_t(std::max(0, last - first));
        const double fps = fps_->value() > 0 ? fps_->value() : animation_->fps;
        const std::size_t frames = parley::resampledFrameCount(range, animation_->fps, fps);
        QString text = tr("%1 frames at %2 fps (%3 s)").arg(frames).arg(fps, 0, 'g', 6).arg(frames / fps, 0, 'f', 2);
        if (fps != animation_->fps)
            text += tr(", resampled from %1 frames at %2 fps").arg(range).arg(animation_->fps, 0, 'g', 6);
        outputLabel_->setText(text);
    } else {
        outputLabel_->setText(tr("nothing to export"));
    }
    export_->setEnabled(can);
    cancel_->setText(running ? tr("Cancel") : tr("Close"));
    for (QWidget* w : std::initializer_list<QWidget*>{format_, path_, first_, last_, fps_}) w->setEnabled(!running);
    if (!animation_) {
        status_->setText(tr("There is no animation to export yet."));
    } else if (!running && blendShapes) {
        const std::size_t elements = haveInputs ? decodeInputs_->animator->info().channels : 0;
        status_->setText(
            haveInputs ? tr("%1 blend shapes (one per element of W); the style mix, gains and rest in silence are "
                            "baked into their weights.")
                             .arg(elements)
                       : tr("Blend shapes need the model the animation was made with; none is loaded."));
    }
}

void ExportDialog::startExport() {
    if (job_->isRunning() || !animation_) return;
    const ExportSettings s = settings();
    if (s.firstFrame >= (s.lastFrame > 0 ? s.lastFrame : int(animation_->frames))) {
        status_->setText(tr("The first frame must come before the last."));
        return;
    }
    doc_->setExportSettings(s, quintptr(this));  // every export of this dialog is one undo step
    progress_->setValue(0);
    status_->setText(tr("Exporting…"));
    job_->start([s, animation = animation_, topology = topology_, character = character_, inputs = decodeInputs_,
                 this](const parley::Progress& progress) -> CoreJob::Delivery {
        const std::size_t first = std::size_t(s.firstFrame);
        const std::size_t last = s.lastFrame > 0 ? std::size_t(s.lastFrame) : animation->frames;
        const std::string path = s.path.toStdString();
        if (isBlendShapeFormat(s.format)) {
            if (!inputs) throw parley::Error(path, "blend shapes need the model the animation was made with");
            writeBlendShapes(*inputs, character.get(), path, first, last, s.fps, progress);
        } else {
            writeVertices(*animation, topology.get(), character.get(), path, first, last, s.fps, progress);
        }
        return [this, path = s.path] {
            progress_->setValue(1000);
            status_->setText(tr("Exported to %1").arg(path));
            emit exported(path);
        };
    });
}

void ExportDialog::reject() {
    if (job_->isRunning()) {
        job_->cancel();
        status_->setText(tr("Cancelling…"));
        return;
    }
    QDialog::reject();
}

}  // namespace parley::widgets
