// The evaluation metrics of data-and-metrics.md. Sums are kept in double: over thousands of
// frames of 1e-3-sized distances, float accumulation would already disturb the third digit.
#include "parley/base/Metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "parley/base/Error.h"

namespace parley {
namespace {

double distance(const float* a, const float* b, std::uint32_t v) {
    const double dx = double(a[3 * v]) - b[3 * v], dy = double(a[3 * v + 1]) - b[3 * v + 1],
                 dz = double(a[3 * v + 2]) - b[3 * v + 2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

VertexIndices allVertices(std::size_t n) {
    VertexIndices all(n);
    std::iota(all.begin(), all.end(), 0u);
    return all;
}

void checkIndices(const VertexIndices& indices, std::size_t vertices, const char* region) {
    for (auto v : indices)
        if (v >= vertices)
            throw Error(std::string(region) + " region refers to vertex " + std::to_string(v) + ", the meshes have " +
                        std::to_string(vertices));
}

// Mean vertex distance over `face` between frame a and frame b.
double frameCost(const float* a, const float* b, const VertexIndices& face) {
    double sum = 0;
    for (auto v : face) sum += distance(a, b, v);
    return sum / double(face.size());
}

// DTW over the first `ta` frames of a and `tb` of b, keeping only two rows of the table:
// D(0,0) = c(0,0); D(0,j) = D(0,j-1) + c(0,j); D(i,0) = D(i-1,0) + c(i,0);
// D(i,j) = c(i,j) + min(D(i-1,j), D(i,j-1), D(i-1,j-1)).
// (The paper's reference code leaves row 0 at zero, which lets the path skip the start of one
// sequence for free; this is the textbook recursion.)
double dtw(const VertexSequence& a, std::size_t ta, const VertexSequence& b, std::size_t tb,
           const VertexIndices& face) {
    std::vector<double> previous(tb), current(tb);
    for (std::size_t i = 0; i < ta; ++i) {
        const float* fa = a.frame(i);
        for (std::size_t j = 0; j < tb; ++j) {
            const double c = frameCost(fa, b.frame(j), face);
            double best;
            if (i == 0 && j == 0) best = 0;
            else if (i == 0) best = current[j - 1];
            else if (j == 0) best = previous[0];
            else best = std::min({previous[j], current[j - 1], previous[j - 1]});
            current[j] = c + best;
        }
        std::swap(previous, current);
    }
    return previous[tb - 1];
}

void checkPair(const VertexSequence& a, const VertexSequence& b) {
    if (a.vertices != b.vertices)
        throw Error("prediction has " + std::to_string(a.vertices) + " vertices, ground truth " +
                    std::to_string(b.vertices));
    if (a.data.size() != a.frames * a.vertices * 3 || b.data.size() != b.frames * b.vertices * 3)
        throw Error("sequence data size disagrees with its frame and vertex counts");
    if (a.frames == 0 || b.frames == 0) throw Error("cannot compare an empty sequence");
}

// Welford's running mean and variance, for the per-vertex std over time that FDD needs.
struct RunningStd {
    double mean = 0, m2 = 0;
    std::size_t n = 0;
    void add(double x) {
        ++n;
        const double delta = x - mean;
        mean += delta / double(n);
        m2 += delta * (x - mean);
    }
    double std() const { return n ? std::sqrt(std::max(0.0, m2 / double(n))) : 0.0; }  // population std, as np.std
};

double squaredOffset(const float* frame, const std::vector<float>& templ, std::uint32_t v) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = double(frame[3 * v + k]) - templ[3 * v + k];
        s += d * d;
    }
    return s;
}

}  // namespace

double frameDtw(const VertexSequence& a, const VertexSequence& b, const VertexIndices& face) {
    checkPair(a, b);
    checkIndices(face, a.vertices, "face");
    const VertexIndices& region = face.empty() ? allVertices(a.vertices) : face;
    return dtw(a, a.frames, b, b.frames, region);
}

void MetricAccumulator::add(const VertexSequence& prediction, const VertexSequence& groundTruth,
                            const std::vector<float>& templ) {
    checkPair(prediction, groundTruth);
    const std::size_t n = prediction.vertices;
    if (templ.size() != 3 * n)
        throw Error("template has " + std::to_string(templ.size() / 3) + " vertices, the sequences " +
                    std::to_string(n));
    if (regions_.lips.empty()) throw Error("the lip region is empty");
    if (regions_.upper.empty()) throw Error("the upper-face region is empty");
    checkIndices(regions_.lips, n, "lip");
    checkIndices(regions_.upper, n, "upper-face");
    checkIndices(regions_.face, n, "face");
    const VertexIndices face = regions_.face.empty() ? allVertices(n) : regions_.face;

    const std::size_t frames = std::min(prediction.frames, groundTruth.frames);
    std::vector<double> d(n);
    std::vector<RunningStd> gtMotion(regions_.upper.size()), predMotion(regions_.upper.size());
    for (std::size_t t = 0; t < frames; ++t) {
        const float* p = prediction.frame(t);
        const float* g = groundTruth.frame(t);
        for (std::uint32_t v = 0; v < n; ++v) d[v] = distance(p, g, v);
        double lipMax = 0, lipSum = 0, lipMaxSq = 0, upperSum = 0, faceSum = 0;
        for (auto v : regions_.lips) {
            // Not std::max: it drops a NaN distance, and NaN predictions then score a perfect 0.
            if (!(d[v] <= lipMax)) lipMax = d[v];
            lipSum += d[v];
        }
        lipMaxSq = lipMax * lipMax;  // the max of squares is the square of the max
        for (auto v : regions_.upper) upperSum += d[v];
        for (auto v : face) faceSum += d[v];
        sumLipMax_ += lipMax;
        sumLipMean_ += lipSum / double(regions_.lips.size());
        sumUpper_ += upperSum / double(regions_.upper.size());
        sumFace_ += faceSum / double(face.size());
        sumLve_ += lipMaxSq;
        for (std::size_t k = 0; k < regions_.upper.size(); ++k) {
            gtMotion[k].add(squaredOffset(g, templ, regions_.upper[k]));
            predMotion[k].add(squaredOffset(p, templ, regions_.upper[k]));
        }
    }
    double fdd = 0;
    for (std::size_t k = 0; k < regions_.upper.size(); ++k) fdd += gtMotion[k].std() - predMotion[k].std();
    sumFdd_ += fdd / double(regions_.upper.size());
    sumFdtw_ += dtw(prediction, frames, groundTruth, frames, face);
    frames_ += frames;
    ++sequences_;
}

MetricRow MetricAccumulator::result() const {
    MetricRow r;
    r.frames = frames_;
    r.sequences = sequences_;
    if (frames_ == 0) return r;
    const double f = double(frames_), s = double(sequences_);
    r.lipMax = sumLipMax_ / f;
    r.lipMean = sumLipMean_ / f;
    r.upperMean = sumUpper_ / f;
    r.faceMean = sumFace_ / f;
    r.lve = sumLve_ / f;
    r.fdtw = sumFdtw_ / s;
    r.fdd = sumFdd_ / s;
    return r;
}

}  // namespace parley
