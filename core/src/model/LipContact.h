#pragma once
// The lip contact term (ModelConfig::lipContact): at the frames of bilabial phones (/p b m/) the
// offset between paired upper- and lower-lip vertices must match the target's. The
// reconstruction averages over all 3N coordinates, so lips that stop a few millimetres short of
// meeting cost almost nothing there, and on voices unlike the corpus' that is what the network
// settles for; a lip contact loss on bilabial frames is Imitator's remedy (Thambiraja et al.,
// ICCV 2023). The term compares offsets, not distances, so it is smooth where the lips touch and
// asks for exactly the target's contact, not for more.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <torch/torch.h>

namespace parley::model {

using LipPair = std::array<std::uint32_t, 2>;  // upper-lip vertex, lower-lip vertex

// Throws parley::Error for no pairs, a pair beyond vertexCount or one naming a vertex twice.
void checkLipPairs(const std::vector<LipPair>& pairs, std::size_t vertexCount);

class LipContact {
public:
    // `weight` 1: at a contact frame the pairs' error per coordinate counts as much as the whole
    // face's does in the reconstruction; every other frame counts `elsewhere` times that, so
    // lips that close where the target's do not pay too. Throws parley::Error for an empty list,
    // a pair whose two vertices are one, or an index out of range of `vertexCount`.
    LipContact(double weight, const std::vector<LipPair>& pairs, std::size_t vertexCount, double elsewhere = 0.0);

    // weight * (3N / 3P) * sum over frames of m * |error|^2, divided by B*T as the
    // reconstruction is, with m = 1 at contact frames and `elsewhere` at the others. `error` (B, T, 3P): the predicted
    // pair offsets minus the target's; `mask` (B, T): 1 at contact frames.
    torch::Tensor term(const torch::Tensor& error, const torch::Tensor& mask) const;
    // The pairs' offsets (upper - lower) of vertex-space frames (..., 3N) -> (..., 3P).
    torch::Tensor offsets(const torch::Tensor& frames) const;
    // The same offsets of alpha W^T z for motion features z (B, T, C) -> (B, T, 3P): only the
    // pairs' columns of W are used.
    torch::Tensor offsetsOfMotion(const torch::Tensor& W, const torch::Tensor& z, double alpha) const;

    double weight() const { return weight_; }
    std::size_t pairs() const { return std::size_t(upper_.size(0) / 3); }

private:
    double weight_, elsewhere_, scale_;
    torch::Tensor upper_, lower_;  // (3P) coordinate indices into 3N
};

// The procedural head's lip rows, column by column (the corners, shared by both rows, left out):
// every synthetic speaker and the bundled model share its topology.
std::vector<LipPair> proceduralHeadLipPairs();

// (frames) 1 at the frames of time t / fps inside one of `spans` (seconds, [start, end)); a span
// shorter than a frame marks the frame nearest its middle, as the lip metrics' windows do.
torch::Tensor contactFrames(const std::vector<std::pair<double, double>>& spans, int64_t frames, double fps);

}  // namespace parley::model
