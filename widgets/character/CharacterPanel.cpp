#include "character/CharacterPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QShortcut>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "character/CharacterLandmarkModel.h"
#include "character/CharacterOrientation.h"
#include "character/FitReportView.h"
#include "character/LandmarkViewport.h"
#include "common/CoreJob.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/CharacterFitter.h"
#include "parley/character/Landmarks.h"

namespace parley::widgets {
namespace ch = parley::character;

namespace {
QString meshFilter() { return QObject::tr("Meshes (*.obj *.ply *.off *.stl *.fbx *.gltf *.glb *.dae);;All files (*)"); }
QString bindingFilter() { return QObject::tr("Parley characters (*.parleychar);;All files (*)"); }

ch::LandmarkSet toLandmarkSet(const QVector<CharacterLandmark>& landmarks, bool withGuessed) {
    ch::LandmarkSet set;
    for (const CharacterLandmark& l : landmarks)
        if (withGuessed || !l.guessed) set.set({l.name.toStdString(), l.position, -1});
    return set;
}

QVector<CharacterLandmark> fromLandmarkSet(const ch::LandmarkSet& set) {
    QVector<CharacterLandmark> out;
    for (const ch::Landmark& l : set.landmarks) out.append({QString::fromStdString(l.name), l.position, false});
    return out;
}

bool seedsPresent(const QVector<CharacterLandmark>& landmarks) {
    for (const std::string& seed : ch::guessSeedNames())
        if (std::none_of(landmarks.begin(), landmarks.end(),
                         [&](const CharacterLandmark& l) { return l.name.toStdString() == seed; }))
            return false;
    return true;
}
}  // namespace

CharacterPanel::CharacterPanel(ProjectDocument* document, QWidget* parent)
    : QWidget(parent), doc_(document), model_(new CharacterLandmarkModel(document, this)),
      jobRunner_(new CoreJob(this)) {
    buildUi();
    connect(doc_, &ProjectDocument::changed, this, &CharacterPanel::onDocumentChanged);
    connect(jobRunner_, &CoreJob::progressChanged, this, [this](double f, const QString& m) {
        progress_->setValue(int(f * 1000));
        if (!m.isEmpty() && job_ == Job::Fit) setStatus(tr("Fitting: %1").arg(m));
    });
    connect(jobRunner_, &CoreJob::runningChanged, this, [this] { updateUi(); });
    connect(jobRunner_, &CoreJob::cancelled, this, [this] {
        progress_->setValue(0);
        if (job_ == Job::Fit)
            setStatus(binding_ ? tr("Fit cancelled; the previous binding is kept.") : tr("Fit cancelled."));
        else setStatus(tr("Guess cancelled."));
    });
    connect(jobRunner_, &CoreJob::failed, this, [this](const QString& message) {
        progress_->setValue(0);
        if (job_ == Job::Fit)
            showError(tr("Fitting %1 failed").arg(characterName()),
                      message + (binding_ ? tr("\n\nThe previous binding is kept.") : QString()));
        else showError(tr("Cannot guess the landmarks of %1").arg(characterName()), message);
    });
    sync();
}

CharacterPanel::~CharacterPanel() {
    delete jobRunner_;  // cancels and waits; its pending results die with it
    jobRunner_ = nullptr;
}

void CharacterPanel::buildUi() {
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    load_ = new QPushButton(tr("Load Character…"));
    loadBinding_ = new QPushButton(tr("Load Binding…"));
    saveBinding_ = new QPushButton(tr("Save Binding…"));
    meshInfo_ = new QLabel;
    meshInfo_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    meshInfo_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // a long file name must not widen the dock
    top->addWidget(load_);
    top->addWidget(loadBinding_);
    top->addWidget(saveBinding_);
    up_ = new QComboBox;
    up_->addItem(tr("Upright from landmarks"), int(CharacterUp::FromLandmarks));
    up_->addItem(tr("Y up"), int(CharacterUp::Y));
    up_->addItem(tr("Z up"), int(CharacterUp::Z));
    up_->setToolTip(
        tr("How to show the character: as modelled (Y or Z up) until three landmarks are placed, then turned like the "
           "template"));
    top->addWidget(meshInfo_, 1);
    top->addWidget(new QLabel(tr("View:")));
    top->addWidget(up_);
    layout->addLayout(top);

    // Left: the landmark list. Right: the two views above the fit and its report.
    auto* split = new QSplitter(Qt::Horizontal);
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    table_ = new QTableView;
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(CharacterLandmarkModel::NameColumn, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->resizeColumnsToContents();
    // Wide enough that no name is cut, whatever the splitter would give it.
    table_->setMinimumWidth(table_->horizontalHeader()->length() + table_->verticalScrollBar()->sizeHint().width() +
                            2 * table_->frameWidth() + 4);
    table_->horizontalHeader()->setSectionResizeMode(CharacterLandmarkModel::StatusColumn,
                                                     QHeaderView::ResizeToContents);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    auto* editRow = new QHBoxLayout;
    clear_ = new QPushButton(tr("Clear"));
    clear_->setToolTip(tr("Remove the selected landmark (Delete)"));
    // Delete within the panel only: the main window's other panels have their own.
    auto* del = new QShortcut(QKeySequence::Delete, this, nullptr, nullptr, Qt::WidgetWithChildrenShortcut);
    connect(del, &QShortcut::activated, this, [this] { clearLandmark(selected_); });
    guess_ = new QPushButton(tr("Guess the Rest"));
    guess_->setToolTip(
        tr("From the five starred landmarks, place every other one by the similarity fit (shown as guessed)"));
    editRow->addWidget(clear_);
    editRow->addWidget(guess_, 1);
    leftLayout->addWidget(table_, 1);
    leftLayout->addWidget(hint_);
    leftLayout->addLayout(editRow);

    auto* right = new QSplitter(Qt::Vertical);
    auto* views = new QSplitter(Qt::Horizontal);
    characterView_ = new LandmarkViewport;
    characterView_->setPrimaryLabel(tr("Character · click to place"));
    characterView_->setPickable(true);
    characterView_->setPlaceholderText(tr("Load Character… to start"));
    templateView_ = new LandmarkViewport;
    templateView_->setPrimaryLabel(tr("Model template"));
    views->addWidget(characterView_);
    views->addWidget(templateView_);
    auto* fitBox = new QWidget;
    auto* fitLayout = new QVBoxLayout(fitBox);
    fitLayout->setContentsMargins(0, 0, 0, 0);
    auto* fitRow = new QHBoxLayout;
    fit_ = new QPushButton(tr("Fit"));
    fit_->setToolTip(
        tr("Register the template onto the character (non-rigid ICP) and bind every character vertex to it"));
    cancel_ = new QPushButton(tr("Cancel"));
    progress_ = new QProgressBar;
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    heat_ = new QCheckBox(tr("Residual heat map"));
    heat_->setChecked(true);
    use_ = new QCheckBox(tr("Use Character"));
    use_->setToolTip(tr("Show the talking character in the viewport and export its topology"));
    fitRow->addWidget(fit_);
    fitRow->addWidget(progress_, 1);
    fitRow->addWidget(cancel_);
    fitRow->addWidget(heat_);
    fitRow->addWidget(use_);
    report_ = new FitReportView;
    status_ = new QLabel;
    status_->setWordWrap(true);
    fitLayout->addLayout(fitRow);
    fitLayout->addWidget(report_, 1);
    fitLayout->addWidget(status_);
    right->addWidget(views);
    right->addWidget(fitBox);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 1);
    right->setSizes({520, 200});  // the views get the room
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    layout->addWidget(split, 1);

    connect(load_, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Load Character Mesh"), {}, meshFilter());
        if (!f.isEmpty()) loadCharacterMesh(f);
    });
    connect(loadBinding_, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, tr("Load Character Binding"), {}, bindingFilter());
        if (!f.isEmpty()) loadBinding(f);
    });
    connect(saveBinding_, &QPushButton::clicked, this, [this] {
        QString f = QFileDialog::getSaveFileName(this, tr("Save Character Binding"),
                                                 doc_->state().character.bindingPath, bindingFilter());
        if (f.isEmpty()) return;
        if (QFileInfo(f).suffix().isEmpty()) f += QStringLiteral(".parleychar");
        saveBinding(f);
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) { selectLandmark(model_->nameAt(current.row())); });
    connect(clear_, &QPushButton::clicked, this, [this] { clearLandmark(selected_); });
    connect(guess_, &QPushButton::clicked, this, &CharacterPanel::guessRemaining);
    connect(fit_, &QPushButton::clicked, this, &CharacterPanel::startFit);
    connect(cancel_, &QPushButton::clicked, this, &CharacterPanel::cancelFit);
    connect(heat_, &QCheckBox::toggled, this, &CharacterPanel::updateHeatMap);
    connect(up_, &QComboBox::currentIndexChanged, this, [this] { updateOrientation(true); });
    connect(use_, &QCheckBox::clicked, this, &CharacterPanel::setUseCharacter);
    connect(characterView_, &LandmarkViewport::surfacePicked, this, [this](const QVector3D& p) {
        if (!selected_.isEmpty()) placeLandmark(selected_, {p.x(), p.y(), p.z()});
    });
}

QString CharacterPanel::statusText() const { return status_->text(); }

void CharacterPanel::setStatus(const QString& text, bool guidance) {
    status_->setText(text);
    guidance_ = guidance;
}

QString CharacterPanel::characterName() const {
    const QString& path = doc_->state().character.meshPath;
    if (!path.isEmpty()) return QFileInfo(path).fileName();
    const QString& binding = doc_->state().character.bindingPath;
    return binding.isEmpty() ? tr("the character") : QFileInfo(binding).fileName();
}

void CharacterPanel::showError(const QString& title, const QString& message) {
    lastError_ = title + QStringLiteral(": ") + message;
    qWarning("parley: %s", qPrintable(lastError_));
    setStatus(lastError_);
    emit failed(lastError_);
    auto* box = new QMessageBox(QMessageBox::Warning, title, title, QMessageBox::Ok, this);
    box->setInformativeText(message);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // not exec(): a dialog must not stop the event loop (or a test)
}

void CharacterPanel::setTemplate(std::shared_ptr<const parley::Mesh> templ) {
    if (templ == templ_) return;
    templ_ = std::move(templ);
    rig_.reset();
    rigError_.clear();
    if (templ_) {
        try {
            rig_ = std::make_shared<const ch::SourceRig>(ch::sourceRigFor(*templ_));
        } catch (const std::exception& e) {
            rigError_ = QString::fromUtf8(e.what());
        }
    }
    templateView_->showMesh(rig_ ? std::shared_ptr<const parley::Mesh>(rig_, &rig_->templ) : templ_);
    updateMarkers();
    updateOrientation(false);  // a project's landmarks may have arrived before the template
    updateUi();
}

std::shared_ptr<const parley::Mesh> CharacterPanel::meshFor(const QString& path, QString* error) {
    if (auto it = meshes_.find(path); it != meshes_.end()) return it.value();
    try {
        auto mesh = std::make_shared<const parley::Mesh>(parley::readMesh(path.toStdString()));
        if (mesh->vertexCount() == 0 || mesh->faceCount() == 0)
            throw parley::Error(path.toStdString(),
                                mesh->vertexCount() == 0 ? "the mesh has no vertices" : "the mesh has no faces");
        if (meshes_.size() >= 4) meshes_.clear();  // a few for undo and redo; meshes can be large
        meshes_.insert(path, mesh);
        return mesh;
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return nullptr;
    }
}

std::shared_ptr<const CharacterPanel::Binding> CharacterPanel::bindingFor(const QString& path, QString* error) {
    if (auto it = bindings_.find(path); it != bindings_.end()) return it.value();
    try {
        auto binding = std::make_shared<const Binding>(ch::readCharacter(path.toStdString()));
        if (bindings_.size() >= 4) bindings_.clear();
        bindings_.insert(path, binding);
        return binding;
    } catch (const std::exception& e) {
        *error = QString::fromUtf8(e.what());
        return nullptr;
    }
}

bool CharacterPanel::loadCharacterMesh(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QString error;
    if (!meshFor(absolute, &error)) {
        showError(tr("Cannot load the character %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    // A new mesh starts new landmarks; the binding in use stays until a new fit replaces it.
    CharacterState c = doc_->state().character;
    c.meshPath = absolute;
    c.landmarks.clear();
    doc_->setCharacter(c, tr("Load Character %1").arg(QFileInfo(path).fileName()));
    if (table_->currentIndex().row() < 0) table_->selectRow(0);
    return true;
}

bool CharacterPanel::loadBinding(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QString error;
    const auto binding = bindingFor(absolute, &error);
    if (!binding) {
        showError(tr("Cannot load the character binding %1").arg(QFileInfo(path).fileName()), error);
        return false;
    }
    // The binding carries its mesh and landmarks: they become the character's.
    CharacterState c = doc_->state().character;
    c.meshPath.clear();
    c.bindingPath = absolute;
    c.landmarks = fromLandmarkSet(binding->targetLandmarks);
    doc_->setCharacter(c, tr("Load Character Binding %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool CharacterPanel::saveBinding(const QString& path) {
    if (!binding_) return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    try {
        ch::writeCharacter(absolute.toStdString(), *binding_);
    } catch (const std::exception& e) {
        showError(tr("Cannot save the character binding %1").arg(QFileInfo(path).fileName()),
                  QString::fromUtf8(e.what()));
        return false;
    }
    bindings_.insert(absolute, binding_);  // unsavedFit_ stays: undoing this step brings it back
    CharacterState c = doc_->state().character;
    c.bindingPath = absolute;
    doc_->setCharacter(c, tr("Save Character Binding %1").arg(QFileInfo(path).fileName()));
    setStatus(tr("Saved %1").arg(absolute));
    return true;
}

void CharacterPanel::saveBindingWithProject(const QString& projectPath) {
    if (!binding_ || !doc_->state().character.bindingPath.isEmpty()) return;  // no fit without a file of its own
    const QFileInfo project(projectPath);
    const QString path = project.absoluteDir().filePath(project.completeBaseName() + QStringLiteral(".parleychar"));
    ch::writeCharacter(path.toStdString(), *binding_);  // throws parley::Error naming the file
    bindings_.insert(path, binding_);
    CharacterState c = doc_->state().character;
    c.bindingPath = path;
    doc_->setCharacter(c, tr("Save Character Binding %1").arg(QFileInfo(path).fileName()));
}

void CharacterPanel::selectLandmark(const QString& name) {
    selected_ = name;
    const int row = model_->rowOf(name);
    if (row >= 0 && table_->currentIndex().row() != row) table_->selectRow(row);
    characterView_->setHighlighted(name);
    templateView_->setHighlighted(name);
    hint_->setText(row < 0 ? QString() : tr("<b>%1</b>: %2").arg(name, model_->descriptionAt(row)));
    updateUi();
}

void CharacterPanel::placeLandmark(const QString& name, const std::array<double, 3>& position) {
    if (name.isEmpty() || !mesh_) return;
    QVector<CharacterLandmark> landmarks = doc_->state().character.landmarks;
    auto it =
        std::find_if(landmarks.begin(), landmarks.end(), [&](const CharacterLandmark& l) { return l.name == name; });
    const bool moved = it != landmarks.end();
    if (moved) *it = {name, position, false};
    else landmarks.append({name, position, false});
    doc_->setCharacterLandmarks(landmarks,
                                moved ? tr("Move Landmark %1").arg(name) : tr("Place Landmark %1").arg(name));
    // A new landmark moves the selection on, so placing them all is a run of clicks.
    if (!moved) {
        const int next = model_->nextMissing(model_->rowOf(name));
        if (next >= 0) selectLandmark(model_->nameAt(next));
    }
}

void CharacterPanel::clearLandmark(const QString& name) {
    QVector<CharacterLandmark> landmarks = doc_->state().character.landmarks;
    const auto n = landmarks.size();
    landmarks.erase(
        std::remove_if(landmarks.begin(), landmarks.end(), [&](const CharacterLandmark& l) { return l.name == name; }),
        landmarks.end());
    if (landmarks.size() != n) doc_->setCharacterLandmarks(landmarks, tr("Clear Landmark %1").arg(name));
}

bool CharacterPanel::canGuess() const {
    return mesh_ && rig_ && !isBusy() && seedsPresent(doc_->state().character.landmarks);
}

bool CharacterPanel::canFit() const { return canGuess(); }

bool CharacterPanel::isBusy() const { return jobRunner_ && jobRunner_->isRunning(); }

bool CharacterPanel::guessRemaining() {
    if (!canGuess()) return false;
    // Guess from what the user placed: earlier guesses are redone, so moving a seed updates them.
    const ch::LandmarkSet placed = toLandmarkSet(doc_->state().character.landmarks, false);
    const std::shared_ptr<const parley::Mesh> mesh = mesh_;
    const std::shared_ptr<const ch::SourceRig> rig = rig_;
    const int project = project_;
    job_ = Job::Guess;
    setStatus(tr("Guessing the other landmarks of %1…").arg(characterName()));
    return jobRunner_->start([this, mesh, rig, placed, project](const parley::Progress&) -> CoreJob::Delivery {
        auto guessed = std::make_shared<const ch::LandmarkSet>(ch::guessLandmarks(*mesh, placed, *rig));
        return [this, guessed, placed, project] {
            if (project == project_) applyGuess(placed, *guessed);
        };
    });
}

void CharacterPanel::applyGuess(const ch::LandmarkSet& placed, const ch::LandmarkSet& guessed) {
    QVector<CharacterLandmark> landmarks;
    int added = 0;
    for (const ch::Landmark& l : guessed.landmarks) {
        const bool wasPlaced = placed.has(l.name);
        landmarks.append({QString::fromStdString(l.name), l.position, !wasPlaced});
        if (!wasPlaced) ++added;
    }
    doc_->setCharacterLandmarks(landmarks, added == 1 ? tr("Guess 1 Landmark") : tr("Guess %1 Landmarks").arg(added));
    setStatus(tr("Guessed %1 landmarks (orange); click on the character to correct any of them, then Fit.").arg(added));
}

bool CharacterPanel::startFit() {
    if (!canFit()) return false;
    const std::shared_ptr<const parley::Mesh> mesh = mesh_;
    const std::shared_ptr<const ch::SourceRig> rig = rig_;
    const ch::LandmarkSet landmarks = toLandmarkSet(doc_->state().character.landmarks, true);
    progress_->setValue(0);
    setStatus(tr("Fitting %1…").arg(characterName()));
    // The worker sees only its own copies; the result comes back by value on the GUI thread.
    const int project = project_;
    job_ = Job::Fit;
    return jobRunner_->start(
        [this, mesh, rig, landmarks, project](const parley::Progress& progress) -> CoreJob::Delivery {
            auto result = std::make_shared<const Binding>(ch::fitCharacter(*mesh, landmarks, *rig, {}, progress));
            return [this, result, project] {
                if (project == project_) onFitDone(result);  // not a fit of the project opened meanwhile
            };
        });
}

void CharacterPanel::cancelFit() {
    if (job_ == Job::Fit) jobRunner_->cancel();
}

void CharacterPanel::onFitDone(std::shared_ptr<const Binding> result) {
    progress_->setValue(1000);
    unsavedFit_ = result;
    // The fit replaces the binding as one undo step (undo brings the saved binding back); with no
    // binding file yet there is nothing to step back to.
    CharacterState c = doc_->state().character;
    if (!c.bindingPath.isEmpty()) {
        c.bindingPath.clear();
        doc_->setCharacter(c, tr("Fit Character %1").arg(characterName()));
    } else {
        sync();
    }
    heat_->setChecked(true);
    updateHeatMap();
    setStatus(tr("Fitted %1: %2 vertices bound to the template. Check the residual, then Use Character.")
                  .arg(characterName())
                  .arg(result->targetVertexCount()));
}

void CharacterPanel::setUseCharacter(bool on) {
    CharacterState c = doc_->state().character;
    if (c.inUse == on) return;
    if (on && !binding_) {
        use_->setChecked(false);
        return;
    }
    c.inUse = on;
    doc_->setCharacter(c, on ? tr("Use Character %1").arg(characterName()) : tr("Stop Using Character"));
}

void CharacterPanel::onDocumentChanged(const DocumentChange& change) {
    switch (change.kind) {
        case DocumentChange::Everything:
            // Another project: what this panel held belonged to the last one.
            if (jobRunner_->isRunning()) jobRunner_->cancel();
            ++project_;
            unsavedFit_.reset();
            meshes_.clear();
            bindings_.clear();
            reported_.clear();
            sync();
            break;
        case DocumentChange::Character: sync(); break;
        case DocumentChange::CharacterLandmarks:
            updateMarkers();
            updateOrientation(false);
            updateUi();
            break;
        default: break;
    }
}

void CharacterPanel::sync() {
    const CharacterState& c = doc_->state().character;
    QStringList problems;
    // The binding first: without a mesh path, the binding's own copy of the mesh is the character.
    std::shared_ptr<const Binding> binding;
    if (!c.bindingPath.isEmpty()) {
        QString error;
        binding = bindingFor(c.bindingPath, &error);
        if (!binding) {
            binding = binding_;  // the previous binding stays
            problems << error;
        }
    } else {
        binding = unsavedFit_;
    }
    binding_ = binding;

    std::shared_ptr<const parley::Mesh> mesh;
    if (!c.meshPath.isEmpty()) {
        QString error;
        mesh = meshFor(c.meshPath, &error);
        if (!mesh) problems << error;
    }
    if (!mesh && binding_ && (c.meshPath.isEmpty() || !problems.isEmpty()))
        mesh = std::shared_ptr<const parley::Mesh>(binding_, &binding_->target);
    const bool newMesh = mesh != mesh_;
    const bool newBinding = binding_ != shownBinding_;
    shownBinding_ = binding_;
    if (newMesh) {
        mesh_ = mesh;
        characterView_->showMesh(mesh_);
        if (mesh_ && selected_.isEmpty()) {  // ready to click: the first landmark still missing
            const int next = model_->nextMissing(-1);
            table_->selectRow(next >= 0 ? next : 0);
        }
    }
    if (mesh_)
        meshInfo_->setText(
            tr("%1 · %L2 vertices · %L3 faces").arg(characterName()).arg(mesh_->vertexCount()).arg(mesh_->faceCount()));
    else meshInfo_->setText(tr("No character loaded"));
    report_->setReport(binding_ ? &binding_->report : nullptr);

    const std::shared_ptr<const Binding> active = c.inUse ? binding_ : nullptr;
    if (active != active_) {
        active_ = active;
        emit activeBindingChanged(active_);
    }
    updateMarkers();
    updateOrientation(newMesh || newBinding);
    updateHeatMap();
    updateUi();
    // Each unreadable file is reported once, not again at every later change of the character.
    problems.erase(
        std::remove_if(problems.begin(), problems.end(), [this](const QString& p) { return reported_.contains(p); }),
        problems.end());
    for (const QString& p : problems) reported_.insert(p);
    if (!problems.isEmpty()) showError(tr("Cannot restore the character"), problems.join(QLatin1Char('\n')));
}

void CharacterPanel::updateMarkers() {
    QVector<LandmarkViewport::Marker> marks;
    for (const CharacterLandmark& l : doc_->state().character.landmarks)
        marks.append({l.name, glm::vec3(float(l.position[0]), float(l.position[1]), float(l.position[2])),
                      l.guessed ? LandmarkViewport::MarkerKind::Guessed : LandmarkViewport::MarkerKind::Placed});
    characterView_->setMarkers(marks);
    QVector<LandmarkViewport::Marker> templ;
    if (rig_)
        for (const ch::Landmark& l : rig_->landmarks.landmarks)
            templ.append({QString::fromStdString(l.name),
                          glm::vec3(float(l.position[0]), float(l.position[1]), float(l.position[2])),
                          LandmarkViewport::MarkerKind::Template});
    templateView_->setMarkers(templ);
}

void CharacterPanel::updateOrientation(bool force) {
    if (force) oriented_ = Oriented::No;
    const auto up = CharacterUp(up_->currentData().toInt());
    std::optional<glm::mat3> rotation;
    Oriented from = Oriented::No;
    if (up != CharacterUp::FromLandmarks) {
        if (!force) return;
        rotation = rotationForUpAxis(up);
    } else if (binding_ && mesh_ && binding_->targetVertexCount() == mesh_->vertexCount()) {
        if (oriented_ == Oriented::FromBinding) return;
        rotation = uprightRotation(binding_->sourceToTarget);
        from = Oriented::FromBinding;
    } else if (oriented_ == Oriented::No && rig_) {
        rotation = uprightFromLandmarks(*rig_, doc_->state().character.landmarks);
        if (rotation) from = Oriented::FromLandmarks;
        else if (force) rotation = glm::mat3(1.f);  // as modelled, until there are landmarks
    }
    if (!rotation && force) rotation = glm::mat3(1.f);
    if (!rotation) return;
    oriented_ = from;
    characterView_->setView(Camera::View::Front);
    characterView_->setModelRotation(*rotation);
    characterView_->frameAll();
}

void CharacterPanel::updateHeatMap() {
    const bool show =
        heat_->isChecked() && binding_ && mesh_ && binding_->report.targetResidual.size() == mesh_->vertexCount();
    if (show) {
        characterView_->setScalars(binding_->report.targetResidual, tr("fit residual"));
        characterView_->setDisplayMode(Viewport::DisplayMode::Scalars);
    } else {
        characterView_->setDisplayMode(Viewport::DisplayMode::Shaded);
    }
}

void CharacterPanel::updateUi() {
    const bool fitting = isBusy();  // a fit or a guess: both need the mesh and landmarks as they are
    const CharacterState& c = doc_->state().character;
    load_->setEnabled(!fitting);
    loadBinding_->setEnabled(!fitting);
    saveBinding_->setEnabled(!fitting && binding_);
    clear_->setEnabled(!fitting && std::any_of(c.landmarks.begin(), c.landmarks.end(),
                                               [&](const CharacterLandmark& l) { return l.name == selected_; }));
    guess_->setEnabled(canGuess());
    fit_->setEnabled(canFit());
    cancel_->setEnabled(fitting && job_ == Job::Fit);
    characterView_->setPickable(!fitting && mesh_ && !selected_.isEmpty());
    use_->setEnabled(!fitting && binding_);
    use_->setChecked(c.inUse && binding_);
    heat_->setEnabled(binding_ != nullptr);
    // What to do next, unless the status line reports something that happened.
    if (fitting || (!guidance_ && !status_->text().isEmpty())) return;
    if (!rig_ && templ_)
        setStatus(tr("The model's template cannot be matched to a character: %1").arg(rigError_), true);
    else if (!mesh_)
        setStatus(tr("Load a character mesh (OBJ, PLY, OFF, STL, FBX, glTF, GLB or Collada) to start."), true);
    else if (!seedsPresent(c.landmarks))
        setStatus(tr("Place the five starred landmarks (select one, click on the character), then Guess the Rest."),
                  true);
    else if (!binding_ && c.landmarks.size() < model_->rowCount())
        setStatus(tr("Guess the Rest, or place more landmarks yourself; then Fit."), true);
    else if (!binding_) setStatus(tr("Check the landmarks (guessed ones are orange), then Fit."), true);
    else setStatus(QString(), true);
}

}  // namespace parley::widgets
