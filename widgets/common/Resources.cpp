#include "common/Resources.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "common/AudioFileFilter.h"

namespace parley::widgets {

QString resourceDir() {
    const QString env = qEnvironmentVariable("PARLEY_RESOURCE_DIR");
    if (!env.isEmpty() && QFileInfo(env).isDir()) return env;
    const QString besideBinary = QCoreApplication::applicationDirPath() + QStringLiteral("/../share/parley");
    if (QFileInfo(besideBinary + QStringLiteral("/samples")).isDir()) return QDir::cleanPath(besideBinary);
    const QString installed = QStringLiteral(PARLEY_INSTALLED_RESOURCE_DIR);
    if (QFileInfo(installed + QStringLiteral("/samples")).isDir()) return installed;
    return QStringLiteral(PARLEY_RESOURCE_DIR);
}

QString defaultCheckpointPath() {
    const QString p = resourceDir() + QStringLiteral("/models/default.parleymodel");
    return QFileInfo::exists(p) ? p : QString();
}

QString defaultSampleAudioPath() {
    const QDir samples(resourceDir() + QStringLiteral("/samples"));
    if (samples.exists(QStringLiteral("hello.wav"))) return samples.absoluteFilePath(QStringLiteral("hello.wav"));
    const QStringList any = samples.entryList(audioNamePatterns(), QDir::Files, QDir::Name);
    return any.isEmpty() ? QString() : samples.absoluteFilePath(any.front());
}

}  // namespace parley::widgets
