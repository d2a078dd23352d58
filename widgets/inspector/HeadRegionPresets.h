#pragma once
// The preset regions the inspector offers for a template: the procedural head's named vertex
// regions (lips, upper face, eyelids, eyes), but only for a template with the head's vertex count,
// since the regions are vertex indices and mean nothing on another topology. "face" (the whole
// face, which the locality figures are measured on) is not a region to scale and is left out.
#include <QMap>
#include <QString>
#include <QVector>

#include "parley/base/Mesh.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::widgets {

class HeadRegionPresets {
public:
    explicit HeadRegionPresets(const parley::synth::HeadModel& head);

    // Name -> vertex indices; empty for no template or another topology.
    QMap<QString, QVector<int>> forTemplate(const parley::Mesh* templ) const;

private:
    std::size_t vertexCount_;
    QMap<QString, QVector<int>> presets_;
};

}  // namespace parley::widgets
