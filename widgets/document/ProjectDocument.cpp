#include "document/ProjectDocument.h"

#include <QFileInfo>

#include "document/DocumentCommands.h"
#include "document/ProjectFile.h"

namespace parley::widgets {

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
    connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

QString ProjectDocument::displayName() const {
    return filePath_.isEmpty() ? tr("Untitled") : QFileInfo(filePath_).fileName();
}

void ProjectDocument::setCheckpointPath(const QString& path) {
    if (path != state_.checkpointPath) undo_.push(new SetPathCommand(this, PathField::Checkpoint, path));
}

void ProjectDocument::setTemplatePath(const QString& path) {
    if (path != state_.templatePath) undo_.push(new SetPathCommand(this, PathField::Template, path));
}

void ProjectDocument::setAudioPath(const QString& path) {
    if (path != state_.audioPath) undo_.push(new SetPathCommand(this, PathField::Audio, path));
}

int ProjectDocument::styleRow(const QString& id) const {
    for (int i = 0; i < state_.styleMix.size(); ++i)
        if (state_.styleMix[i].id == id) return i;
    return -1;
}

void ProjectDocument::addStyleClips(const QVector<StyleEntry>& clips, int row) {
    QVector<StyleEntry> fresh;
    for (const StyleEntry& e : clips) {
        const bool duplicate = styleRow(e.id) >= 0 || std::any_of(fresh.begin(), fresh.end(),
                                                                  [&](const StyleEntry& f) { return f.id == e.id; });
        if (!duplicate) fresh.append(e);
    }
    if (!fresh.isEmpty()) undo_.push(new AddStyleClipsCommand(this, fresh, row));
}

void ProjectDocument::removeStyleClip(int row) {
    if (row >= 0 && row < state_.styleMix.size()) undo_.push(new RemoveStyleClipCommand(this, row));
}

void ProjectDocument::setStyleWeight(int row, double weight) {
    if (row < 0 || row >= state_.styleMix.size()) return;
    weight = std::max(0.0, weight);
    if (weight != state_.styleMix[row].weight) undo_.push(new SetStyleWeightCommand(this, row, weight));
}

void ProjectDocument::soloStyleClip(int row) {
    if (row < 0 || row >= state_.styleMix.size()) return;
    QVector<double> w(state_.styleMix.size(), 0.0);
    w[row] = 1.0;
    undo_.push(new SetStyleWeightsCommand(this, w, tr("Solo %1").arg(state_.styleMix[row].name)));
}

void ProjectDocument::resetStyleWeights() {
    if (state_.styleMix.isEmpty()) return;
    undo_.push(
        new SetStyleWeightsCommand(this, QVector<double>(state_.styleMix.size(), 1.0), tr("Reset Style Weights")));
}

void ProjectDocument::addRegion(const RegionAdjustment& region) { undo_.push(new AddRegionCommand(this, region)); }

void ProjectDocument::removeRegion(int row) {
    if (row >= 0 && row < state_.regions.size()) undo_.push(new RemoveRegionCommand(this, row));
}

void ProjectDocument::setRegionGain(int row, double gain) {
    if (row < 0 || row >= state_.regions.size()) return;
    gain = std::max(0.0, gain);
    if (gain != state_.regions[row].gain) undo_.push(new SetRegionGainCommand(this, row, gain));
}

void ProjectDocument::setExportSettings(const ExportSettings& settings, quintptr session) {
    if (!(settings == state_.exportSettings)) undo_.push(new SetExportSettingsCommand(this, settings, session));
}

void ProjectDocument::setCharacter(const CharacterState& character, const QString& text) {
    if (!(character == state_.character)) undo_.push(new SetCharacterCommand(this, character, text));
}

void ProjectDocument::setCharacterLandmarks(const QVector<CharacterLandmark>& landmarks, const QString& text) {
    if (landmarks != state_.character.landmarks) undo_.push(new SetCharacterLandmarksCommand(this, landmarks, text));
}

void ProjectDocument::reset(const ProjectState& state, const QString& filePath) {
    state_ = state;
    undo_.clear();
    undo_.setClean();
    if (filePath != filePath_) {
        filePath_ = filePath;
        emit filePathChanged(filePath_);
    }
    emit changed({DocumentChange::Everything, -1});
}

void ProjectDocument::load(const QString& path) {
    ProjectState loaded = readProjectFile(path);  // throws before anything changes
    reset(loaded, QFileInfo(path).absoluteFilePath());
}

void ProjectDocument::save(const QString& path) {
    writeProjectFile(path, state_);
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (absolute != filePath_) {
        filePath_ = absolute;
        emit filePathChanged(filePath_);
    }
    undo_.setClean();
}

}  // namespace parley::widgets
