#include "parley/model/Device.h"

#include <torch/torch.h>

#include "parley/base/Error.h"

namespace parley::model {

bool cudaAvailable() { return torch::cuda::is_available(); }

std::string resolveDevice(const std::string& choice, int localRank) {
    if (choice == "cpu") return "cpu";
    if (choice == "auto" && !cudaAvailable()) return "cpu";
    int index = -1;
    if (choice.rfind("cuda:", 0) == 0) {
        const std::string digits = choice.substr(5);
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 4)
            throw Error("device '" + choice + "': expected auto, cpu, cuda or cuda:N");
        index = std::stoi(digits);
    } else if (choice != "cuda" && choice != "auto") {
        throw Error("device '" + choice + "': expected auto, cpu, cuda or cuda:N");
    }
    if (!cudaAvailable())
        throw Error("device '" + choice +
                    "': CUDA is not available (this libtorch was built without it, or no GPU is "
                    "visible); use cpu or auto, or build against a CUDA libtorch (README: -DTorch_DIR=...)");
    const int count = int(torch::cuda::device_count());
    // Unnumbered: the local rank's GPU; ranks beyond the GPUs share them.
    if (index < 0) index = localRank % std::max(1, count);
    if (index >= count)
        throw Error("device '" + choice + "': GPU " + std::to_string(index) + " asked for, but " +
                    std::to_string(count) + " visible");
    return "cuda:" + std::to_string(index);
}

}  // namespace parley::model
