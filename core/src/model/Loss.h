#pragma once
// The training objective: squared error summed over all 3N coordinates, averaged over batch and
// frames (the reference implementation's form of the paper's L2 term), plus beta * sum |W|, plus
// the lip contact term at bilabial frames when one is given (LipContact.h).
#include <torch/torch.h>

#include "model/FaceModel.h"
#include "model/LipContact.h"

namespace parley::model {

struct Loss {
    torch::Tensor total, reconstruction, l1;  // l1 already scaled by beta (zero when beta is 0)
    torch::Tensor contact;                    // already weighted; zero without a contact term
};

// `contact` and its (B, T) `mask` are optional: both or neither.
Loss trainingLoss(FaceModelImpl& model, const torch::Tensor& prediction, const torch::Tensor& target,
                  const LipContact* contact = nullptr, const torch::Tensor& mask = {});

// The same loss from the predicted motion features Z_pred (B, C, T), without making the (B, T, 3N)
// prediction: with D = target - template, the error |alpha W^T z - D|^2 of a frame is
// alpha^2 z^T (W W^T) z - 2 alpha z^T (W D) + |D|^2, so the vertex-space work is one
// (BT x 3N) x (3N x C) product for W D and one for its gradient, instead of the prediction, its
// difference from the target and the square, forward and backward (82% of a default-preset
// step). What training runs; trainingLoss stays the definition it is tested against.
Loss trainingLossOfMotion(FaceModelImpl& model, const torch::Tensor& zPred, const torch::Tensor& templates,
                          const torch::Tensor& target, const LipContact* contact = nullptr,
                          const torch::Tensor& mask = {});

}  // namespace parley::model
