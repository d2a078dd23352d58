#pragma once
// The training objective: squared error summed over all 3N coordinates, averaged over batch and
// frames (the reference implementation's form of the paper's L2 term), plus beta * sum |W|.
#include <torch/torch.h>

#include "model/FaceModel.h"

namespace parley::model {

struct Loss {
    torch::Tensor total, reconstruction, l1;  // l1 already scaled by beta (zero when beta is 0)
};

Loss trainingLoss(FaceModelImpl& model, const torch::Tensor& prediction, const torch::Tensor& target);

}  // namespace parley::model
