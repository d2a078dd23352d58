#pragma once
// The open project. State changes only through small QUndoCommands on undoStack(); after each
// one the document emits changed() saying what changed, so views update just that part.
#include <QObject>
#include <QString>
#include <QUndoStack>

#include "document/ProjectState.h"

namespace parley::widgets {

struct DocumentChange {
    enum Kind {
        Checkpoint,
        Template,
        Audio,
        StyleMix,
        StyleWeight,
        Regions,
        RegionGain,
        ExportSettings,
        Character,           // the character's mesh, binding or use
        CharacterLandmarks,  // only its landmarks
        Everything
    };
    Kind kind = Everything;
    int index = -1;  // the row for StyleWeight / RegionGain, -1 otherwise
};

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    explicit ProjectDocument(QObject* parent = nullptr);

    const ProjectState& state() const { return state_; }
    QUndoStack* undoStack() { return &undo_; }
    QString filePath() const { return filePath_; }
    QString displayName() const;
    bool isModified() const { return !undo_.isClean(); }

    // Edits: each pushes one undoable command. Weight and gain edits made in a row on the same
    // item merge (a slider drag is one undo step).
    void setCheckpointPath(const QString& path);
    void setTemplatePath(const QString& path);
    void setAudioPath(const QString& path);
    void addStyleClips(const QVector<StyleEntry>& clips, int row = -1);  // skips ids already present
    void removeStyleClip(int row);
    void setStyleWeight(int row, double weight);
    void soloStyleClip(int row);  // this clip weight 1, all others 0
    void resetStyleWeights();     // every clip weight 1
    void addRegion(const RegionAdjustment& region);
    void removeRegion(int row);
    void setRegionGain(int row, double gain);
    // Calls with the same non-zero `session` (one export dialog) are one undo step.
    void setExportSettings(const ExportSettings& settings, quintptr session = 0);
    // The character: `text` is the undo step's (translated) name.
    void setCharacter(const CharacterState& character, const QString& text);
    void setCharacterLandmarks(const QVector<CharacterLandmark>& landmarks, const QString& text);
    int styleRow(const QString& id) const;

    // Whole-document operations (not undoable: they reset the stack). load/save throw parley::Error.
    void reset(const ProjectState& state, const QString& filePath = {});
    void load(const QString& path);
    void save(const QString& path);

    // For the commands only.
    ProjectState& mutableState() { return state_; }
    void notify(DocumentChange change) { emit changed(change); }

signals:
    void changed(const parley::widgets::DocumentChange& change);
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    ProjectState state_;
    QUndoStack undo_;
    QString filePath_;
};

}  // namespace parley::widgets
