#include "parley/hubert/Precision.h"

#include "parley/base/Error.h"

namespace parley::hubert {

Precision parsePrecision(const std::string& text) {
    if (text == "fp32" || text == "float32" || text == "f32") return Precision::Float32;
    if (text == "bf16" || text == "bfloat16") return Precision::BFloat16;
    throw Error("unknown precision '" + text + "' (expected fp32 or bf16)");
}

const char* precisionName(Precision precision) { return precision == Precision::BFloat16 ? "bf16" : "fp32"; }

}  // namespace parley::hubert
