#pragma once
// Autosave and crash recovery: while the document has unsaved changes, a copy is written every
// interval to the recovery folder (with the path it belongs to). A clean save or a normal close
// removes it; a copy found at startup means the last session ended without either.
#include <QObject>
#include <QString>
#include <QTimer>

namespace parley::widgets {

class ProjectDocument;

struct RecoveryCandidate {
    QString recoveryFile;  // the autosaved copy
    QString originalPath;  // the project it was autosaved from (empty: untitled)
    QString savedAt;       // ISO time of the autosave
};

class Autosave : public QObject {
    Q_OBJECT
public:
    Autosave(ProjectDocument* document, QString recoveryDir, QObject* parent = nullptr);
    static QString defaultRecoveryDir();

    void setInterval(int milliseconds) { timer_.setInterval(milliseconds); }
    QString recoveryFile() const;
    bool saveNow();                               // writes if modified; returns whether it wrote
    void discard();                               // removes this session's copy
    QList<RecoveryCandidate> candidates() const;  // copies left by earlier sessions
    // Loads a candidate into the document as an unsaved edit of its original path.
    void recover(const RecoveryCandidate& candidate);

private:
    ProjectDocument* doc_;
    QString dir_;
    QString sessionId_;
    QTimer timer_;
};

}  // namespace parley::widgets
