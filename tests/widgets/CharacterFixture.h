#pragma once
// A character made inside the test: the procedural head in centimetres, moved off the origin
// (another unit and place than the template's, as a user's mesh would be), written as OBJ.
#include <QString>
#include <QTemporaryDir>
#include <array>
#include <string>

#include "parley/base/Mesh.h"
#include "parley/base/MeshIO.h"
#include "parley/character/SourceRig.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::widgets::testing {

inline const parley::synth::HeadModel& testHead() {
    static const parley::synth::HeadModel head = parley::synth::buildHead();
    return head;
}

constexpr double kCharacterScale = 100.0;                          // metres -> centimetres
constexpr std::array<double, 3> kCharacterOffset{4.0, -3.0, 2.5};  // centimetres

inline std::array<double, 3> toCharacter(const std::array<double, 3>& p) {
    return {p[0] * kCharacterScale + kCharacterOffset[0], p[1] * kCharacterScale + kCharacterOffset[1],
            p[2] * kCharacterScale + kCharacterOffset[2]};
}

// Writes the character into `dir` and returns its path.
inline QString writeCharacterMesh(const QTemporaryDir& dir, const QString& name = QStringLiteral("character.obj")) {
    parley::Mesh m = testHead().mesh;
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        for (std::size_t k = 0; k < 3; ++k)
            m.positions[3 * v + k] = float(m.positions[3 * v + k] * kCharacterScale + kCharacterOffset[k]);
    const QString path = dir.filePath(name);
    parley::writeMesh(path.toStdString(), m);
    return path;
}

// Where the template's landmark `name` lies on the character.
inline std::array<double, 3> characterLandmark(const parley::character::SourceRig& rig, const std::string& name) {
    const auto* l = rig.landmarks.find(name);
    return l ? toCharacter(l->position) : std::array<double, 3>{0, 0, 0};
}

}  // namespace parley::widgets::testing
