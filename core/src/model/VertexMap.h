#pragma once
// Decoded feature rows to vertices in the data's units, in one pass over the output: the
// network's toVertices followed by de-normalisation is invert(t + alpha W^T z), and because
// invert is x * std + mean, that equals invert(t) + (alpha std W)^T z. Both terms are made once
// per template, so each frame costs one fused multiply-add (addmm) instead of a matmul, a
// broadcast add and two de-normalising passes over every vertex — the bulk of a long clip.
#include <torch/torch.h>

#include "model/FaceModel.h"
#include "model/Normalisation.h"

namespace parley::model {

class VertexMap {
public:
    // templN: the template normalised, (1, 3N), on the model's device.
    VertexMap(const FaceModelImpl& model, const Normalisation& normalisation, const torch::Tensor& templN);

    // (n, C) rows of Z_pred on the model's device -> (n, 3N) vertices, contiguous, on the CPU.
    torch::Tensor rows(const torch::Tensor& zRows) const;
    // (1, C, n) as the decoder returns it -> the same (n, 3N).
    torch::Tensor frames(const torch::Tensor& zPred) const { return rows(zPred[0].t()); }

private:
    torch::Tensor base_;    // invert(t): (1, 3N)
    torch::Tensor scaled_;  // alpha std W: (C, 3N)
};

}  // namespace parley::model
