#include "parley/blendshape/SilentWeights.h"

#include <algorithm>

#include "parley/base/BlendShapeProjection.h"
#include "parley/base/Error.h"
#include "parley/model/SilenceGate.h"

namespace parley::blendshape {

SilentWeightsReport restWeightsInSilence(BlendShapeWeights& w, const BlendShapes& shapes, const Mesh& templ,
                                         const AudioClip& audio) {
    SilentWeightsReport report;
    const std::vector<float> mouth = model::mouthRegionWeights(templ);
    if (mouth.empty() || w.frames == 0) return report;
    if (w.count() != shapes.count())
        throw Error("blend shapes",
                    std::to_string(w.count()) + " weight columns for " + std::to_string(shapes.count()) + " targets");
    const std::vector<float> presence = model::speechPresence(audio, w.fps, w.frames);
    std::vector<std::size_t> gated;
    for (std::size_t t = 0; t < w.frames; ++t)
        if (presence[t] < 1.f) gated.push_back(t);
    if (gated.empty()) return report;

    // Only the frames the gate touches, as their own short clip.
    BlendShapeWeights touched;
    touched.names = w.names;
    touched.fps = w.fps;
    touched.frames = gated.size();
    std::vector<float> touchedPresence;
    for (std::size_t t : gated) {
        touched.values.insert(touched.values.end(), w.frame(t), w.frame(t) + w.count());
        touchedPresence.push_back(presence[t]);
    }
    VertexSequence frames = evaluateBlendShapes(templ.positions, shapes, touched);
    model::restInSilence(frames, templ, touchedPresence, mouth);
    const BlendShapeProjection p = projectOntoBlendShapes(frames, templ.positions, shapes);
    for (std::size_t i = 0; i < gated.size(); ++i)
        std::copy(p.weights.frame(i), p.weights.frame(i) + w.count(),
                  w.values.begin() + std::ptrdiff_t(gated[i] * w.count()));
    report.gatedFrames = gated.size();
    report.residualMax = p.residualMax;
    return report;
}

}  // namespace parley::blendshape
