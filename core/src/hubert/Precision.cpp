#include "parley/hubert/Precision.h"

#include <fstream>
#include <sstream>

#include "parley/base/Error.h"

namespace parley::hubert {

Precision parsePrecision(const std::string& text) {
    if (text == "fp32" || text == "float32" || text == "f32") return Precision::Float32;
    if (text == "bf16" || text == "bfloat16") return Precision::BFloat16;
    if (text == "int8") return Precision::Int8;
    throw Error("unknown precision '" + text + "' (expected fp32, bf16 or int8)");
}

const char* precisionName(Precision precision) {
    switch (precision) {
        case Precision::BFloat16: return "bf16";
        case Precision::Int8: return "int8";
        case Precision::Float32: break;
    }
    return "fp32";
}

bool cpuHasNativeBf16() {
    static const bool has = [] {
        std::ifstream cpuinfo("/proc/cpuinfo");
        std::string line;
        while (std::getline(cpuinfo, line)) {
            if (line.rfind("flags", 0) != 0) continue;
            std::istringstream flags(line.substr(line.find(':') + 1));
            for (std::string flag; flags >> flag;)
                if (flag == "avx512_bf16" || flag == "amx_bf16") return true;
            return false;  // the first processor's flags speak for all
        }
        return false;
    }();
    return has;
}

Precision precisionForThisCpu(Precision requested, std::string& notice) {
    notice.clear();
    if (requested != Precision::BFloat16 || cpuHasNativeBf16()) return requested;
    notice =
        "this CPU has no bf16 instructions (AVX-512 BF16 or AMX), where libtorch emulates bf16 at a "
        "fraction of fp32's speed: running in fp32";
    return Precision::Float32;
}

}  // namespace parley::hubert
