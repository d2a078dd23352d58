#include "model/TensorChecksum.h"

namespace parley::model {

std::int64_t tensorChecksum(const std::string& name, const torch::Tensor& tensor) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    };
    mix(name.data(), name.size());
    const auto dtype = static_cast<std::int32_t>(tensor.scalar_type());
    mix(&dtype, sizeof dtype);
    for (const std::int64_t d : tensor.sizes()) mix(&d, sizeof d);
    const torch::Tensor bytes = tensor.detach().cpu().contiguous();
    mix(bytes.data_ptr(), bytes.nbytes());
    return static_cast<std::int64_t>(h);  // an IValue holds signed 64-bit integers
}

}  // namespace parley::model
