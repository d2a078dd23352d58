#pragma once
// Numeric precision of HuBERT inference. BFloat16 runs the matmuls and convolutions in bf16
// (oneDNN uses AVX-512 BF16 / AMX where the CPU has them) and keeps norms and softmax in fp32.
#include <string>

namespace parley::hubert {

enum class Precision { Float32, BFloat16 };

// "fp32"/"float32" or "bf16"/"bfloat16"; throws parley::Error for anything else.
Precision parsePrecision(const std::string& text);
const char* precisionName(Precision precision);

}  // namespace parley::hubert
