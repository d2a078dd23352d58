#include "PrecisionOption.h"

#include <iostream>

#include "parley/model/Device.h"

namespace parley::cli {

hubert::Precision precisionFor(hubert::Precision requested, const std::string& device) {
    if (requested != hubert::Precision::BFloat16 || model::resolveDevice(device) != "cpu") return requested;
    std::string notice;
    const hubert::Precision chosen = hubert::precisionForThisCpu(requested, notice);
    if (!notice.empty()) std::cerr << "parley-cli: note: " << notice << "\n";
    return chosen;
}

}  // namespace parley::cli
