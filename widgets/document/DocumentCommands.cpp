#include "document/DocumentCommands.h"

#include <QFileInfo>

namespace parley::widgets {
namespace {
QString& pathOf(ProjectState& s, PathField f) {
    switch (f) {
        case PathField::Checkpoint: return s.checkpointPath;
        case PathField::Template: return s.templatePath;
        case PathField::Audio: break;
    }
    return s.audioPath;
}
DocumentChange::Kind kindOf(PathField f) {
    switch (f) {
        case PathField::Checkpoint: return DocumentChange::Checkpoint;
        case PathField::Template: return DocumentChange::Template;
        case PathField::Audio: break;
    }
    return DocumentChange::Audio;
}
// Translated by SetPathCommand::tr(); marked here for lupdate.
const char* labelOf(PathField f) {
    switch (f) {
        case PathField::Checkpoint: return QT_TRANSLATE_NOOP("SetPathCommand", "Set Model");
        case PathField::Template: return QT_TRANSLATE_NOOP("SetPathCommand", "Set Template Mesh");
        case PathField::Audio: break;
    }
    return QT_TRANSLATE_NOOP("SetPathCommand", "Set Audio");
}
}  // namespace

SetPathCommand::SetPathCommand(ProjectDocument* doc, PathField field, QString path)
    : doc_(doc), field_(field), before_(pathOf(doc->mutableState(), field)), after_(std::move(path)) {
    const QString name = QFileInfo(after_).fileName();
    setText(name.isEmpty() ? tr(labelOf(field))
                           : tr("%1 %2", "an undo step: the edit, then the file").arg(tr(labelOf(field)), name));
}

void SetPathCommand::apply(const QString& value) {
    pathOf(doc_->mutableState(), field_) = value;
    doc_->notify({kindOf(field_), -1});
}

AddStyleClipsCommand::AddStyleClipsCommand(ProjectDocument* doc, QVector<StyleEntry> clips, int row)
    : doc_(doc), clips_(std::move(clips)), row_(row) {
    const int size = doc->state().styleMix.size();
    if (row_ < 0 || row_ > size) row_ = size;
    setText(clips_.size() == 1 ? tr("Add Style Clip %1").arg(clips_.front().name)
                               : tr("Add %n Style Clips", nullptr, int(clips_.size())));
}

void AddStyleClipsCommand::redo() {
    auto& mix = doc_->mutableState().styleMix;
    for (int i = 0; i < clips_.size(); ++i) mix.insert(row_ + i, clips_[i]);
    doc_->notify({DocumentChange::StyleMix, -1});
}

void AddStyleClipsCommand::undo() {
    doc_->mutableState().styleMix.remove(row_, clips_.size());
    doc_->notify({DocumentChange::StyleMix, -1});
}

RemoveStyleClipCommand::RemoveStyleClipCommand(ProjectDocument* doc, int row)
    : doc_(doc), row_(row), removed_(doc->state().styleMix.at(row)) {
    setText(tr("Remove Style Clip %1").arg(removed_.name));
}

void RemoveStyleClipCommand::redo() {
    doc_->mutableState().styleMix.remove(row_);
    doc_->notify({DocumentChange::StyleMix, -1});
}

void RemoveStyleClipCommand::undo() {
    doc_->mutableState().styleMix.insert(row_, removed_);
    doc_->notify({DocumentChange::StyleMix, -1});
}

SetStyleWeightCommand::SetStyleWeightCommand(ProjectDocument* doc, int row, double weight)
    : doc_(doc), row_(row), before_(doc->state().styleMix.at(row).weight), after_(weight) {
    setText(tr("Set Weight of %1").arg(doc->state().styleMix.at(row).name));
}

bool SetStyleWeightCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetStyleWeightCommand*>(other);
    if (o->row_ != row_) return false;
    after_ = o->after_;
    return true;
}

void SetStyleWeightCommand::apply(double w) {
    doc_->mutableState().styleMix[row_].weight = w;
    doc_->notify({DocumentChange::StyleWeight, row_});
}

SetStyleWeightsCommand::SetStyleWeightsCommand(ProjectDocument* doc, QVector<double> weights, const QString& text)
    : doc_(doc), after_(std::move(weights)) {
    for (const StyleEntry& e : doc->state().styleMix) before_.append(e.weight);
    setText(text);
}

void SetStyleWeightsCommand::apply(const QVector<double>& w) {
    auto& mix = doc_->mutableState().styleMix;
    for (int i = 0; i < mix.size() && i < w.size(); ++i) mix[i].weight = w[i];
    doc_->notify({DocumentChange::StyleWeight, -1});
}

AddRegionCommand::AddRegionCommand(ProjectDocument* doc, RegionAdjustment region)
    : doc_(doc), region_(std::move(region)) {
    setText(tr("Add Region %1").arg(region_.name));
}

void AddRegionCommand::redo() {
    doc_->mutableState().regions.append(region_);
    doc_->notify({DocumentChange::Regions, -1});
}

void AddRegionCommand::undo() {
    doc_->mutableState().regions.removeLast();
    doc_->notify({DocumentChange::Regions, -1});
}

RemoveRegionCommand::RemoveRegionCommand(ProjectDocument* doc, int row)
    : doc_(doc), row_(row), removed_(doc->state().regions.at(row)) {
    setText(tr("Remove Region %1").arg(removed_.name));
}

void RemoveRegionCommand::redo() {
    doc_->mutableState().regions.remove(row_);
    doc_->notify({DocumentChange::Regions, -1});
}

void RemoveRegionCommand::undo() {
    doc_->mutableState().regions.insert(row_, removed_);
    doc_->notify({DocumentChange::Regions, -1});
}

SetRegionGainCommand::SetRegionGainCommand(ProjectDocument* doc, int row, double gain)
    : doc_(doc), row_(row), before_(doc->state().regions.at(row).gain), after_(gain) {
    setText(tr("Set Intensity of %1").arg(doc->state().regions.at(row).name));
}

bool SetRegionGainCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetRegionGainCommand*>(other);
    if (o->row_ != row_) return false;
    after_ = o->after_;
    return true;
}

void SetRegionGainCommand::apply(double g) {
    doc_->mutableState().regions[row_].gain = g;
    doc_->notify({DocumentChange::RegionGain, row_});
}

SetExportSettingsCommand::SetExportSettingsCommand(ProjectDocument* doc, ExportSettings settings, quintptr session)
    : doc_(doc), before_(doc->state().exportSettings), after_(std::move(settings)), session_(session) {
    setText(tr("Change Export Settings"));
}

bool SetExportSettingsCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetExportSettingsCommand*>(other);
    if (session_ == 0 || o->session_ != session_) return false;
    after_ = o->after_;
    return true;
}

void SetExportSettingsCommand::apply(const ExportSettings& s) {
    doc_->mutableState().exportSettings = s;
    doc_->notify({DocumentChange::ExportSettings, -1});
}

SetCharacterCommand::SetCharacterCommand(ProjectDocument* doc, CharacterState character, const QString& text)
    : doc_(doc), before_(doc->state().character), after_(std::move(character)) {
    setText(text);
}

void SetCharacterCommand::apply(const CharacterState& c) {
    doc_->mutableState().character = c;
    doc_->notify({DocumentChange::Character, -1});
}

SetCharacterLandmarksCommand::SetCharacterLandmarksCommand(ProjectDocument* doc, QVector<CharacterLandmark> landmarks,
                                                           const QString& text)
    : doc_(doc), before_(doc->state().character.landmarks), after_(std::move(landmarks)) {
    setText(text);
}

void SetCharacterLandmarksCommand::apply(const QVector<CharacterLandmark>& l) {
    doc_->mutableState().character.landmarks = l;
    doc_->notify({DocumentChange::CharacterLandmarks, -1});
}

}  // namespace parley::widgets
