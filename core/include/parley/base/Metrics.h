#pragma once
// The paper's Table 1 metrics and the FaceFormer-convention LVE/FDD. All distances are in the
// data's units (after de-normalisation). Prediction and ground truth of unequal length are
// truncated to the shorter.
#include <vector>

#include "parley/base/RegionMask.h"
#include "parley/base/VertexSequence.h"

namespace parley {

struct MetricRow {
    double lipMax = 0;     // L_max^lip: mean over frames of the max lip-vertex distance
    double lipMean = 0;    // L_mean^lip
    double upperMean = 0;  // L_mean^upper
    double faceMean = 0;   // L_mean^face
    double fdtw = 0;       // F-DTW, correct recursion (the reference code zeroes row 0: a bug)
    double lve = 0;        // FaceFormer LVE: mean over frames of max squared lip distance
    double fdd = 0;        // FaceFormer FDD (gt minus prediction), averaged over sequences
    std::size_t frames = 0;
    std::size_t sequences = 0;
};

struct RegionSet {
    VertexIndices lips;
    VertexIndices upper;
    VertexIndices face;  // empty = all vertices
};

// Accumulates over many sequences the way the paper does: frame metrics averaged over all frames
// of all sequences; F-DTW and FDD averaged over sequences.
class MetricAccumulator {
public:
    explicit MetricAccumulator(RegionSet regions) : regions_(std::move(regions)) {}
    // `templ` is the subject's neutral face (3N), needed by FDD.
    void add(const VertexSequence& prediction, const VertexSequence& groundTruth, const std::vector<float>& templ);
    MetricRow result() const;

private:
    RegionSet regions_;
    double sumLipMax_ = 0, sumLipMean_ = 0, sumUpper_ = 0, sumFace_ = 0, sumLve_ = 0;
    double sumFdtw_ = 0, sumFdd_ = 0;
    std::size_t frames_ = 0, sequences_ = 0;
};

// F-DTW of two sequences: cost(i,j) = mean over `face` vertices of the distance between frame i
// of a and frame j of b; D(0,0)=cost, D(i,j)=cost + min(D(i-1,j), D(i,j-1), D(i-1,j-1)).
double frameDtw(const VertexSequence& a, const VertexSequence& b, const VertexIndices& face);

}  // namespace parley
