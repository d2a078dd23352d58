#include "common/AudioFileFilter.h"

#include <QCoreApplication>

#include "parley/base/AudioFileTypes.h"

namespace parley::widgets {

QStringList audioNamePatterns() {
    QStringList patterns;
    for (const std::string& suffix : parley::audioFileSuffixes())
        patterns << QStringLiteral("*.") + QString::fromStdString(suffix);
    return patterns;
}

QString audioFileDialogFilter() {
    return QCoreApplication::translate("AudioFileFilter", "Audio (%1);;All files (*)")
        .arg(audioNamePatterns().join(' '));
}

bool isAudioFileName(const QString& fileName) { return parley::hasAudioFileSuffix(fileName.toStdString()); }

}  // namespace parley::widgets
