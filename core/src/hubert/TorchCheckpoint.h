#pragma once
// Tensors of a torch.save() file (the zip format of PyTorch >= 1.6), read without Python.
// libtorch 1.13's torch::pickle_load cannot read real state dicts (an OrderedDict's BUILD of its
// _metadata yields None; single-item dicts use SETITEM, which it lacks), and it aborts on the
// argparse/omegaconf objects fairseq stores beside the weights. This reader interprets only the
// data-building opcodes: it never calls anything, rebuilds tensors from _rebuild_tensor_v2 /
// _rebuild_parameter, and treats every other object as opaque.
#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

namespace parley::hubert {

// (key, tensor) for every string-keyed tensor of the top-level dict, or of the dict under
// "model" / "state_dict" / "model_state_dict" when there is one (fairseq, training scripts).
// Throws parley::Error naming the file for anything it cannot read.
std::vector<std::pair<std::string, torch::Tensor>> readTorchStateDict(const std::string& path);

}  // namespace parley::hubert
