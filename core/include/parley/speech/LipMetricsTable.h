#pragma once
// Lip metrics as the CLI prints them (a plain or Markdown table, one row per clip or pooled set)
// and as JSON for scripts: rates with their counts, so pooled figures can be recomputed.
#include <string>
#include <utility>
#include <vector>

#include "parley/speech/LipMetrics.h"

namespace parley::speech {

struct LipMetricsRow {
    std::string name;
    LipMetricsReport report;
};

// Columns: bilabial closure, labiodental contact, rounding, open-vowel aperture (percent, with
// hits/count), lip-envelope r, lips and jaw open in silence (percent of the speech range).
std::string formatLipMetricsTable(const std::vector<LipMetricsRow>& rows, bool markdown);

// {"info": {key: value, ...}, "rows": [...], "clips": [...]}, each row
// {"name", "clips", "frames", "speechFrames", "silentFrames", "gapRange",
//  "bilabialClosure": {"hits", "count", "rate"}, ... , "envelopeCorrelation",
//  "silenceLipOpening", "silenceJawOpening"}; NaN is written as null. Atomic.
void writeLipMetricsJson(const std::string& path, const std::vector<std::pair<std::string, std::string>>& info,
                         const std::vector<LipMetricsRow>& rows, const std::vector<LipMetricsRow>& clips);

}  // namespace parley::speech
