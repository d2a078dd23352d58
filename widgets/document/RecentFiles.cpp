#include "document/RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace parley::widgets {

static const char* kKey = "recentProjects";

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
    for (const QString& f : QSettings().value(kKey).toStringList())
        if (QFileInfo::exists(f)) files_.append(f);
}

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files_.removeAll(absolute);
    files_.prepend(absolute);
    while (files_.size() > kMaximum) files_.removeLast();
    store();
}

void RecentFiles::remove(const QString& path) {
    files_.removeAll(QFileInfo(path).absoluteFilePath());
    store();
}

void RecentFiles::clear() {
    files_.clear();
    store();
}

void RecentFiles::store() {
    QSettings().setValue(kKey, files_);
    emit changed();
}

}  // namespace parley::widgets
