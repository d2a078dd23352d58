#pragma once
// The way files the user picks reach the document: checked first (InputFileCheck), and a file
// that cannot be used is refused with a dialog naming it and its problem, leaving the working
// audio or template in place. Before, the document took the path and the engine found the
// problem afterwards: the good audio was gone and the only trace was a status-bar message.
#include <QObject>
#include <QString>
#include <functional>

namespace parley::widgets {

class ProjectDocument;

class InputGate : public QObject {
    Q_OBJECT
public:
    InputGate(ProjectDocument* document, QWidget* dialogParent);

    // The current model's vertex count (0 without a model) and the fallback head's.
    void setVertexCounts(std::function<std::size_t()> model, std::size_t fallback);

    // True: the document now uses the file (an undo step). False: refused, document unchanged.
    bool setAudio(const QString& path);
    bool setTemplate(const QString& path);

signals:
    void rejected(const QString& path, const QString& problem);

private:
    void refuse(const QString& path, const QString& what, const QString& problem);

    ProjectDocument* doc_;
    QWidget* dialogParent_;
    std::function<std::size_t()> modelVertices_;
    std::size_t fallbackVertices_ = 0;
};

}  // namespace parley::widgets
