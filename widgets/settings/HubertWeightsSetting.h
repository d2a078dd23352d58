#pragma once
// The HuBERT weights the user chose in Preferences (QSettings "hubert/weights"): a folder with
// model.safetensors + config.json, or a .pt/.pth/.bin state dict. Empty means "look in the
// default place" (parley::hubert::defaultWeightsRoot()). check() says what would be used, or
// exactly which files to download and where to put them.
#include <QString>

namespace parley::widgets {

struct HubertWeightsCheck {
    bool found = false;
    QString resolved;  // the folder or file that would be loaded (found only)
    QString message;   // what was found, or what is wrong / the download instructions
};

class HubertWeightsSetting {
public:
    static QString path();
    static void setPath(const QString& path);
    // Validates `path` (the stored one when null) the way the encoder will load it.
    static HubertWeightsCheck check(const QString& path);
    static HubertWeightsCheck check() { return check(path()); }
    static QString downloadInstructions();
};

}  // namespace parley::widgets
