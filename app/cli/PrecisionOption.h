#pragma once
// --precision bf16 where it pays: on a CPU without bf16 instructions libtorch emulates bf16 at a
// fraction of fp32's speed, so the verbs run fp32 there and say so on stderr.
#include <string>

#include "parley/hubert/Precision.h"

namespace parley::cli {

// `requested` for a run on `device` (as --device gives it: auto, cpu, cuda[:N]); on the CPU,
// parley::hubert::precisionForThisCpu's choice, its notice printed as "parley-cli: note: ...".
hubert::Precision precisionFor(hubert::Precision requested, const std::string& device);

}  // namespace parley::cli
