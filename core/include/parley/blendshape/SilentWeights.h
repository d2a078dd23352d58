#pragma once
// Rest in silence for blend-shape weights, so a .glb or weights table rests where the .npy of
// the same audio does. The vertex gate (parley/model/SilenceGate.h) scales each vertex's offset
// by how much of the mouth it is, which no per-element scaling of the weights reproduces (an
// element reaching from the lips onto the cheek would close its cheek part too). So the frames
// the gate touches are rebuilt from the weights, gated as vertices, and projected back onto the
// targets by least squares: the closest weights to what the vertex export shows.
#include "parley/base/Audio.h"
#include "parley/base/BlendShapes.h"
#include "parley/base/Mesh.h"

namespace parley::blendshape {

struct SilentWeightsReport {
    std::size_t gatedFrames = 0;  // frames with less than full speech presence
    double residualMax = 0;       // largest per-vertex distance the targets could not express
};

// Leaves the weights as they are for a topology without a known mouth (as the vertex gate does).
SilentWeightsReport restWeightsInSilence(BlendShapeWeights& weights, const BlendShapes& shapes, const Mesh& templ,
                                         const AudioClip& audio);

}  // namespace parley::blendshape
