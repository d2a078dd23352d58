#pragma once
// Numeric precision of HuBERT inference. BFloat16 runs the matmuls and convolutions in bf16
// (oneDNN uses AVX-512 BF16 / AMX where the CPU has them) and keeps norms and softmax in fp32.
// Int8 runs HuBERT's linear layers as dynamically quantised int8 GEMMs (oneDNN, CPU only) and
// everything else in fp32; it changes nothing in a model without HuBERT.
#include <string>

namespace parley::hubert {

enum class Precision { Float32, BFloat16, Int8 };

// "fp32"/"float32", "bf16"/"bfloat16" or "int8"; throws parley::Error for anything else.
Precision parsePrecision(const std::string& text);
const char* precisionName(Precision precision);

// Whether this CPU computes in bf16 itself (the avx512_bf16 or amx_bf16 flag of /proc/cpuinfo).
// Without it libtorch emulates bf16, far slower than fp32: on a Zen 3 EPYC (AVX2 only) HuBERT-
// base ran 31x slower, the default preset's decoder 10x and its training 5x.
bool cpuHasNativeBf16();

// What to run on the CPU for `requested`: bf16 only where the CPU has it. Otherwise fp32, and
// `notice` says why (it is left empty when the request stands).
Precision precisionForThisCpu(Precision requested, std::string& notice);

}  // namespace parley::hubert
