#include "document/InputGate.h"

#include <QDir>
#include <QFileInfo>
#include <QMessageBox>

#include "document/InputFileCheck.h"
#include "document/ProjectDocument.h"

namespace parley::widgets {

InputGate::InputGate(ProjectDocument* document, QWidget* dialogParent)
    : QObject(dialogParent), doc_(document), dialogParent_(dialogParent) {}

void InputGate::setVertexCounts(std::function<std::size_t()> model, std::size_t fallback) {
    modelVertices_ = std::move(model);
    fallbackVertices_ = fallback;
}

bool InputGate::setAudio(const QString& path) {
    const QString problem = InputFileCheck::audioProblem(path);
    if (!problem.isEmpty()) {
        refuse(path, tr("audio"), problem);
        return false;
    }
    doc_->setAudioPath(QFileInfo(path).absoluteFilePath());
    return true;
}

bool InputGate::setTemplate(const QString& path) {
    const QString problem =
        InputFileCheck::templateProblem(path, modelVertices_ ? modelVertices_() : 0, fallbackVertices_);
    if (!problem.isEmpty()) {
        refuse(path, tr("the template mesh"), problem);
        return false;
    }
    doc_->setTemplatePath(QFileInfo(path).absoluteFilePath());
    return true;
}

void InputGate::refuse(const QString& path, const QString& what, const QString& problem) {
    // Window-modal but not blocking (open(), not exec()): the app keeps animating behind it.
    auto* box = new QMessageBox(
        QMessageBox::Warning, tr("File Not Used"),
        tr("%1 cannot be used as %2; the project keeps its current one.").arg(QFileInfo(path).fileName(), what),
        QMessageBox::Ok, dialogParent_);
    box->setInformativeText(tr("%1: %2").arg(QDir::toNativeSeparators(path), problem));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit rejected(path, problem);
}

}  // namespace parley::widgets
