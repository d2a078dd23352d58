#pragma once
// Style parameters of whole clips (eval mode, no grad), and the neutral style: their mean over
// the training set, stored in every checkpoint for animating without a reference.
#include <vector>

#include <torch/torch.h>

#include "model/FaceModel.h"
#include "model/TrainingSet.h"

namespace parley::model {

// {sigma, mu} of one normalised clip (T', 3N) with its normalised template (3N); (C) each.
std::pair<torch::Tensor, torch::Tensor> clipStyle(FaceModelImpl& model, const torch::Tensor& clip,
                                                  const torch::Tensor& templ);
// Mean sigma/mu over the clips long enough for the style encoder (identity style if none).
std::pair<std::vector<float>, std::vector<float>> neutralStyle(FaceModelImpl& model, const TrainingSet& set);

}  // namespace parley::model
