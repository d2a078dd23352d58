#include "document/Autosave.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QUuid>

#include "document/ProjectDocument.h"
#include "document/ProjectFile.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley::widgets {

Autosave::Autosave(ProjectDocument* document, QString recoveryDir, QObject* parent)
    : QObject(parent), doc_(document), dir_(std::move(recoveryDir)),
      sessionId_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {
    timer_.setInterval(60 * 1000);
    connect(&timer_, &QTimer::timeout, this, [this] { saveNow(); });
    timer_.start();
    // A clean document has nothing to recover.
    connect(doc_, &ProjectDocument::modifiedChanged, this, [this](bool modified) {
        if (!modified) discard();
    });
}

QString Autosave::defaultRecoveryDir() {
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QStringLiteral("/recovery");
}

QString Autosave::recoveryFile() const { return dir_ + QStringLiteral("/") + sessionId_ + QStringLiteral(".parley"); }

bool Autosave::saveNow() {
    if (!doc_->isModified()) return false;
    QDir().mkpath(dir_);
    // The copy is written as if it sat at the original's place, so relative paths resolve the same.
    const QString anchor = doc_->filePath().isEmpty() ? recoveryFile() : doc_->filePath();
    try {
        writeFileAtomically(recoveryFile().toStdString(), serializeProject(doc_->state(), anchor).toStdString());
        QJsonObject meta;
        meta[QStringLiteral("original")] = doc_->filePath();
        meta[QStringLiteral("anchor")] = anchor;
        meta[QStringLiteral("savedAt")] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
        writeFileAtomically((recoveryFile() + QStringLiteral(".json")).toStdString(),
                            QJsonDocument(meta).toJson().toStdString());
    } catch (const Error&) {
        return false;  // autosave is best effort; the next tick tries again
    }
    return true;
}

void Autosave::discard() {
    QFile::remove(recoveryFile());
    QFile::remove(recoveryFile() + QStringLiteral(".json"));
}

QList<RecoveryCandidate> Autosave::candidates() const {
    QList<RecoveryCandidate> out;
    const QDir dir(dir_);
    for (const QString& name : dir.entryList({QStringLiteral("*.parley")}, QDir::Files, QDir::Time)) {
        const QString file = dir.absoluteFilePath(name);
        if (file == recoveryFile()) continue;
        QFile metaFile(file + QStringLiteral(".json"));
        RecoveryCandidate c;
        c.recoveryFile = file;
        if (metaFile.open(QIODevice::ReadOnly)) {
            const QJsonObject meta = QJsonDocument::fromJson(metaFile.readAll()).object();
            c.originalPath = meta.value(QStringLiteral("original")).toString();
            c.savedAt = meta.value(QStringLiteral("savedAt")).toString();
        }
        out.append(c);
    }
    return out;
}

void Autosave::recover(const RecoveryCandidate& candidate) {
    QFile f(candidate.recoveryFile);
    if (!f.open(QIODevice::ReadOnly)) throw Error(candidate.recoveryFile.toStdString(), f.errorString().toStdString());
    QFile metaFile(candidate.recoveryFile + QStringLiteral(".json"));
    QString anchor = candidate.recoveryFile;
    if (metaFile.open(QIODevice::ReadOnly))
        anchor = QJsonDocument::fromJson(metaFile.readAll()).object().value(QStringLiteral("anchor")).toString(anchor);
    const ProjectState recovered = deserializeProject(f.readAll(), anchor);
    f.close();
    // Recovered content is an edit on top of the original (or an empty project), so it is unsaved.
    ProjectState original;
    if (!candidate.originalPath.isEmpty() && QFile::exists(candidate.originalPath)) {
        try {
            original = readProjectFile(candidate.originalPath);
        } catch (const Error&) {}
    }
    doc_->reset(original, candidate.originalPath);
    ProjectState& s = doc_->mutableState();
    s = recovered;
    doc_->undoStack()->resetClean();  // Qt: no clean state, so the document counts as modified
    doc_->notify({DocumentChange::Everything, -1});
    QFile::remove(candidate.recoveryFile);
    QFile::remove(candidate.recoveryFile + QStringLiteral(".json"));
}

}  // namespace parley::widgets
