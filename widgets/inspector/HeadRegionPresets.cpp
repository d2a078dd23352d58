#include "inspector/HeadRegionPresets.h"

namespace parley::widgets {

HeadRegionPresets::HeadRegionPresets(const parley::synth::HeadModel& head) : vertexCount_(head.mesh.vertexCount()) {
    for (const auto& [name, indices] : parley::synth::headRegionMasks(head))
        if (name != "face") presets_.insert(QString::fromStdString(name), QVector<int>(indices.begin(), indices.end()));
}

QMap<QString, QVector<int>> HeadRegionPresets::forTemplate(const parley::Mesh* templ) const {
    if (!templ || templ->vertexCount() != vertexCount_) return {};
    return presets_;
}

}  // namespace parley::widgets
