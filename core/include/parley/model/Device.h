#pragma once
// Where the network runs: "auto" (CUDA when the libtorch Parley was built against has it and a
// GPU is visible, else the CPU), "cpu", "cuda" or "cuda:N". Torch-free for its users.
#include <string>

namespace parley::model {

// The concrete device for a choice: "cpu" or "cuda:N". A data-parallel rank asking for "auto" or
// "cuda" gets its local rank's GPU. Throws parley::Error naming the choice when it is malformed
// or asks for CUDA that this build or machine lacks.
std::string resolveDevice(const std::string& choice, int localRank = 0);

// Whether this libtorch can run on a GPU here (built with CUDA and one is visible).
bool cudaAvailable();

}  // namespace parley::model
