#pragma once
// Which clips of a dataset train, validate and test: the published splits of VOCASET and BIWI,
// lists from a manifest, and the deterministic fallback for data that lists none.
#include <climits>
#include <string>
#include <vector>

#include "parley/base/Dataset.h"

namespace parley::datasets {

// The trailing number of a sentence name ("sentence07" -> 7, "e33" -> 33), or -1 if it has none.
int sentenceNumber(const std::string& sentence);

struct SubjectRange {
    std::string subject;
    int first = 0;  // inclusive sentence-number range
    int last = INT_MAX;
};

struct SplitSpec {
    std::vector<SubjectRange> train, val, test, testUnseen;
    std::string rule;
};

SplitSpec vocasetSplits();
SplitSpec biwiSplits(bool unseenSubjectsAsTest);
DatasetSplits applySplits(const SplitSpec& spec, const std::vector<ClipRef>& clips);
// Per subject, clips sorted by sentence name: last 10% test, the 10% before val, the rest train.
DatasetSplits tailSplits(const std::vector<ClipRef>& clips);

}  // namespace parley::datasets
