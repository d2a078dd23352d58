#pragma once
// The undoable edits of a ProjectDocument. Each holds only the values it changes. Their texts
// (the Edit menu's "Undo Add Style Clip …", the history) are translatable: each class has tr().
#include <QCoreApplication>
#include <QUndoCommand>

#include "document/ProjectDocument.h"

namespace parley::widgets {

enum class PathField { Checkpoint, Template, Audio };

class SetPathCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetPathCommand)

public:
    SetPathCommand(ProjectDocument* doc, PathField field, QString path);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }

private:
    void apply(const QString& value);
    ProjectDocument* doc_;
    PathField field_;
    QString before_, after_;
};

class AddStyleClipsCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(AddStyleClipsCommand)

public:
    AddStyleClipsCommand(ProjectDocument* doc, QVector<StyleEntry> clips, int row);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* doc_;
    QVector<StyleEntry> clips_;
    int row_;
};

class RemoveStyleClipCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(RemoveStyleClipCommand)

public:
    RemoveStyleClipCommand(ProjectDocument* doc, int row);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* doc_;
    int row_;
    StyleEntry removed_;
};

class SetStyleWeightCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetStyleWeightCommand)

public:
    enum { Id = 0x5057 };
    SetStyleWeightCommand(ProjectDocument* doc, int row, double weight);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }
    int id() const override { return Id; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(double w);
    ProjectDocument* doc_;
    int row_;
    double before_, after_;
};

// Solo and reset: all weights at once.
class SetStyleWeightsCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetStyleWeightsCommand)

public:
    SetStyleWeightsCommand(ProjectDocument* doc, QVector<double> weights, const QString& text);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }

private:
    void apply(const QVector<double>& w);
    ProjectDocument* doc_;
    QVector<double> before_, after_;
};

class AddRegionCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(AddRegionCommand)

public:
    AddRegionCommand(ProjectDocument* doc, RegionAdjustment region);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* doc_;
    RegionAdjustment region_;
};

class RemoveRegionCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(RemoveRegionCommand)

public:
    RemoveRegionCommand(ProjectDocument* doc, int row);
    void undo() override;
    void redo() override;

private:
    ProjectDocument* doc_;
    int row_;
    RegionAdjustment removed_;
};

class SetRegionGainCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetRegionGainCommand)

public:
    enum { Id = 0x5047 };
    SetRegionGainCommand(ProjectDocument* doc, int row, double gain);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }
    int id() const override { return Id; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(double g);
    ProjectDocument* doc_;
    int row_;
    double before_, after_;
};

// `session` (non-zero: one export dialog) merges every change made in that dialog into one step.
class SetExportSettingsCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetExportSettingsCommand)

public:
    enum { Id = 0x5045 };
    SetExportSettingsCommand(ProjectDocument* doc, ExportSettings settings, quintptr session = 0);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }
    int id() const override { return Id; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const ExportSettings& s);
    ProjectDocument* doc_;
    ExportSettings before_, after_;
    quintptr session_;
};

// Load a character mesh or binding, use it or not: the whole character state at once.
class SetCharacterCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetCharacterCommand)

public:
    SetCharacterCommand(ProjectDocument* doc, CharacterState character, const QString& text);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }

private:
    void apply(const CharacterState& c);
    ProjectDocument* doc_;
    CharacterState before_, after_;
};

// Place, move, clear or guess landmarks: the list is small (the catalogue has ~20), so each step
// holds the list before and after, and a guess of many landmarks is one step.
class SetCharacterLandmarksCommand : public QUndoCommand {
    Q_DECLARE_TR_FUNCTIONS(SetCharacterLandmarksCommand)

public:
    SetCharacterLandmarksCommand(ProjectDocument* doc, QVector<CharacterLandmark> landmarks, const QString& text);
    void undo() override { apply(before_); }
    void redo() override { apply(after_); }

private:
    void apply(const QVector<CharacterLandmark>& l);
    ProjectDocument* doc_;
    QVector<CharacterLandmark> before_, after_;
};

}  // namespace parley::widgets
