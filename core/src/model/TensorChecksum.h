#pragma once
// A checksum of one stored tensor: FNV-1a 64 over its name, dtype, shape and bytes. libtorch's
// zip reader does not verify CRCs, so one flipped bit inside a weight loads without complaint and
// gives an Inf in every frame; Parley checkpoints carry this per tensor and check it on load.
#include <cstdint>
#include <string>

#include <torch/torch.h>

namespace parley::model {

std::int64_t tensorChecksum(const std::string& name, const torch::Tensor& tensor);

}  // namespace parley::model
