#include "settings/HubertWeightsSetting.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <optional>

#include "parley/hubert/WeightsLocation.h"

namespace parley::widgets {
namespace {
const QString kKey = QStringLiteral("hubert/weights");
const QStringList kStateDicts = {QStringLiteral("pytorch_model.bin"), QStringLiteral("model.pt"),
                                 QStringLiteral("model.pth")};

// What parley::hubert::loadHubert would miss in `path`, or empty. resolveWeights only checks
// that an explicit path exists; checking the files here turns a failure at load time (minutes
// into training) into a message in the dialog.
QString missingFiles(const QString& path) {
    const QFileInfo info(path);
    if (info.isDir()) {
        const QDir d(path);
        if (d.exists(QStringLiteral("model.safetensors")))
            return d.exists(QStringLiteral("config.json"))
                       ? QString()
                       : QObject::tr("%1 has model.safetensors but no config.json beside it").arg(path);
        for (const QString& f : kStateDicts)
            if (d.exists(f)) return {};
        return QObject::
            tr("%1 holds neither model.safetensors (with config.json) nor a pytorch_model.bin / model.pt state dict")
                .arg(path);
    }
    const QString suffix = info.suffix().toLower();
    if (suffix == QLatin1String("safetensors"))
        return QFileInfo::exists(info.dir().filePath(QStringLiteral("config.json")))
                   ? QString()
                   : QObject::tr("%1 needs its config.json beside it").arg(path);
    if (suffix == QLatin1String("pt") || suffix == QLatin1String("pth") || suffix == QLatin1String("bin")) return {};
    return QObject::tr("%1 is not a HuBERT weights file (expected a folder, .safetensors, .pt, .pth or .bin)")
        .arg(path);
}
}  // namespace

QString HubertWeightsSetting::path() { return QSettings().value(kKey).toString(); }

void HubertWeightsSetting::setPath(const QString& path) {
    QSettings s;
    if (path.trimmed().isEmpty()) s.remove(kKey);
    else s.setValue(kKey, QDir::cleanPath(path.trimmed()));
}

QString HubertWeightsSetting::downloadInstructions() {
    return QString::fromStdString(parley::hubert::downloadInstructions());
}

HubertWeightsCheck HubertWeightsSetting::check(const QString& path) {
    HubertWeightsCheck c;
    const QString requested = path.trimmed();
    try {
        const std::optional<std::string> want =
            requested.isEmpty() ? std::nullopt : std::optional(requested.toStdString());
        c.resolved = QString::fromStdString(parley::hubert::resolveWeights(want));
    } catch (const std::exception& e) {
        c.message = QString::fromUtf8(e.what());
        return c;
    }
    if (const QString missing = missingFiles(c.resolved); !missing.isEmpty()) {
        c.message = missing;
        c.resolved.clear();
        return c;
    }
    c.found = true;
    c.message = requested.isEmpty() ? QObject::tr("Found HuBERT weights in the default place: %1").arg(c.resolved)
                                    : QObject::tr("Found HuBERT weights: %1").arg(c.resolved);
    return c;
}

}  // namespace parley::widgets
