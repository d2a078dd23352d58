#pragma once
// The .parley format: readable, stable JSON. Paths are stored relative to the project file when
// they lie below its folder, so a project folder can be moved or shared as a whole.
#include <QByteArray>
#include <QString>

#include "document/ProjectState.h"

namespace parley::widgets {

constexpr int kProjectFormatVersion = 1;

QByteArray serializeProject(const ProjectState& state, const QString& projectPath);
// Throws parley::Error naming `projectPath` for malformed JSON, a newer format or bad values.
ProjectState deserializeProject(const QByteArray& json, const QString& projectPath);

ProjectState readProjectFile(const QString& path);
void writeProjectFile(const QString& path, const ProjectState& state);  // atomic

}  // namespace parley::widgets
