#pragma once
// Turns the document's regional adjustments into the model's per-element gains. An adjustment
// on chosen elements scales them directly; one on a painted vertex set scales each element by
// the share of its W-mass that lies inside the region, so a local element (one that moves only
// the brows) gets nearly the full gain and a global one almost none.
#include <QVector>
#include <vector>

#include "document/ProjectState.h"

namespace parley::widgets {

// `magnitudes` is row-major C x N (Animator::elementMagnitudes()). Returns C gains, all 1 when
// there are no adjustments. Out-of-range element or vertex indices are ignored.
std::vector<float> elementGainsFor(const QVector<RegionAdjustment>& regions, const std::vector<float>& magnitudes,
                                   std::size_t channels, std::size_t vertices);

// Share of element c's mass inside `region`, for each c.
std::vector<float> regionShares(const QVector<int>& region, const std::vector<float>& magnitudes, std::size_t channels,
                                std::size_t vertices);

}  // namespace parley::widgets
