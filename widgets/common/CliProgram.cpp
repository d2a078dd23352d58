#include "common/CliProgram.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>

namespace parley::widgets {

CliProgram findCliProgram() {
    const QDir here(QCoreApplication::applicationDirPath());
    const QStringList candidates{here.filePath(QStringLiteral("parley-cli")),
                                 QDir::cleanPath(here.filePath(QStringLiteral("../cli/parley-cli")))};
    for (const QString& c : candidates) {
        const QFileInfo f(c);
        if (f.isFile() && f.isExecutable()) return {f.absoluteFilePath(), {}};
    }
    return {{},
            QObject::tr("parley-cli was not found beside the application (looked for %1): it runs the processes of a "
                        "multi-process training run; reinstall Parley, or train with 1 process")
                .arg(candidates.join(QStringLiteral(", ")))};
}

}  // namespace parley::widgets
