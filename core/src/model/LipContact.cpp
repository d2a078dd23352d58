#include "model/LipContact.h"

#include <cmath>
#include <string>

#include "parley/base/Error.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::model {

namespace {

torch::Tensor coordinatesOf(const std::vector<LipPair>& pairs, int side) {
    std::vector<int64_t> coords;
    for (const auto& p : pairs)
        for (int64_t k = 0; k < 3; ++k) coords.push_back(3 * int64_t(p[std::size_t(side)]) + k);
    return torch::tensor(coords, torch::kLong);
}

}  // namespace

void checkLipPairs(const std::vector<LipPair>& pairs, std::size_t vertexCount) {
    if (pairs.empty()) throw Error("lip contact: no lip vertex pairs");
    for (const auto& p : pairs) {
        if (p[0] >= vertexCount || p[1] >= vertexCount)
            throw Error("lip contact: vertex pair [" + std::to_string(p[0]) + ", " + std::to_string(p[1]) +
                        "] is out of range for " + std::to_string(vertexCount) + " vertices");
        if (p[0] == p[1])
            throw Error("lip contact: vertex pair [" + std::to_string(p[0]) + ", " + std::to_string(p[1]) +
                        "] names one vertex twice (an upper and a lower lip vertex are needed)");
    }
}

LipContact::LipContact(double weight, const std::vector<LipPair>& pairs, std::size_t vertexCount, double elsewhere)
    : weight_(weight), elsewhere_(elsewhere) {
    checkLipPairs(pairs, vertexCount);
    upper_ = coordinatesOf(pairs, 0);
    lower_ = coordinatesOf(pairs, 1);
    scale_ = double(vertexCount) / double(pairs.size());
}

torch::Tensor LipContact::offsets(const torch::Tensor& frames) const {
    const auto upper = upper_.to(frames.device()), lower = lower_.to(frames.device());
    return frames.index_select(-1, upper) - frames.index_select(-1, lower);
}

torch::Tensor LipContact::offsetsOfMotion(const torch::Tensor& W, const torch::Tensor& z, double alpha) const {
    // (C, 3P): the pairs' columns of W, upper minus lower; the template cancels in the error.
    const auto columns = offsets(W);
    return alpha * torch::matmul(z, columns);
}

torch::Tensor LipContact::term(const torch::Tensor& error, const torch::Tensor& mask) const {
    const auto perFrame = error.pow(2).sum(-1);  // (B, T)
    const auto m = mask.to(perFrame.dtype());
    const auto weights = elsewhere_ > 0 ? m + elsewhere_ * (1 - m) : m;
    return weight_ * scale_ * (perFrame * weights).sum() / double(perFrame.numel());
}

std::vector<LipPair> proceduralHeadLipPairs() {
    const synth::HeadModel head = synth::buildHead();
    std::vector<LipPair> pairs;
    for (std::size_t i = 0; i < head.upperLip.size() && i < head.lowerLip.size(); ++i)
        if (head.upperLip[i] != head.lowerLip[i]) pairs.push_back({head.upperLip[i], head.lowerLip[i]});
    return pairs;
}

torch::Tensor contactFrames(const std::vector<std::pair<double, double>>& spans, int64_t frames, double fps) {
    auto mask = torch::zeros({frames});
    if (frames <= 0 || !(fps > 0)) return mask;
    auto* m = mask.data_ptr<float>();
    for (const auto& [start, end] : spans) {
        if (!(end > start)) continue;
        // Frames t with start <= t / fps < end.
        const auto first = int64_t(std::ceil(start * fps - 1e-9)), last = int64_t(std::ceil(end * fps - 1e-9)) - 1;
        if (last < first) {
            const auto middle = int64_t(std::lround(0.5 * (start + end) * fps));
            if (middle >= 0 && middle < frames) m[middle] = 1.f;
            continue;
        }
        for (int64_t t = std::max<int64_t>(first, 0); t <= std::min(last, frames - 1); ++t) m[t] = 1.f;
    }
    return mask;
}

}  // namespace parley::model
