#pragma once
// --progress-json: a verb's machine-readable progress, one JSON object per line on stdout (the
// GUI's training monitor reads it instead of the terminal's human line). The ranks of --nproc
// share the launcher's stdout: each line goes out in one write(), so lines never interleave.
#include <nlohmann/json.hpp>

namespace parley::cli {

void writeJsonLine(const nlohmann::json& record);

}  // namespace parley::cli
