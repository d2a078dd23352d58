#include "base/DatasetSplitRules.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace parley::datasets {
namespace {

std::vector<SubjectRange> ranges(std::initializer_list<const char*> subjects, int first, int last) {
    std::vector<SubjectRange> out;
    for (const char* s : subjects) out.push_back({s, first, last});
    return out;
}

bool matches(const std::vector<SubjectRange>& list, const ClipRef& clip) {
    const int number = sentenceNumber(clip.sentence);
    for (const auto& r : list) {
        const bool wholeSubject = r.first <= 0 && r.last == INT_MAX;
        if (r.subject == clip.subject && (wholeSubject || (number >= r.first && number <= r.last))) return true;
    }
    return false;
}

}  // namespace

int sentenceNumber(const std::string& sentence) {
    std::size_t end = sentence.size();
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(sentence[begin - 1]))) --begin;
    if (begin == end || end - begin > 9) return -1;
    return std::stoi(sentence.substr(begin));
}

SplitSpec vocasetSplits() {
    SplitSpec spec;
    spec.train = ranges({"FaceTalk_170728_03272_TA", "FaceTalk_170904_00128_TA", "FaceTalk_170725_00137_TA",
                         "FaceTalk_170915_00223_TA", "FaceTalk_170811_03274_TA", "FaceTalk_170913_03279_TA",
                         "FaceTalk_170904_03276_TA", "FaceTalk_170912_03278_TA"},
                        1, 40);
    spec.val = ranges({"FaceTalk_170811_03275_TA", "FaceTalk_170908_03277_TA"}, 21, 40);
    spec.test = ranges({"FaceTalk_170809_00138_TA", "FaceTalk_170731_00024_TA"}, 21, 40);
    spec.rule = "VOCASET standard (FaceFormer): 8 train subjects s1-40, 2 val and 2 test subjects s21-40";
    return spec;
}

SplitSpec biwiSplits(bool unseenSubjectsAsTest) {
    SplitSpec spec;
    const auto seen = {"F2", "F3", "F4", "M3", "M4", "M5"};
    spec.train = ranges(seen, 1, 32);
    spec.val = ranges(seen, 33, 36);
    spec.test = ranges(seen, 37, 40);
    spec.testUnseen = ranges({"F1", "F5", "F6", "F7", "F8", "M1", "M2", "M6"}, 37, 40);
    spec.rule = "BIWI standard (FaceFormer): F2 F3 F4 M3 M4 M5 train e01-e32, val e33-e36, test-A e37-e40";
    if (unseenSubjectsAsTest) {
        std::swap(spec.test, spec.testUnseen);
        spec.rule += "; test = the paper's unseen subjects F1 F5 F6 F7 F8 M1 M2 M6 e37-e40";
    }
    return spec;
}

DatasetSplits applySplits(const SplitSpec& spec, const std::vector<ClipRef>& clips) {
    DatasetSplits splits;
    splits.rule = spec.rule;
    for (const ClipRef& clip : clips) {
        if (matches(spec.train, clip)) splits.train.push_back(clip);
        if (matches(spec.val, clip)) splits.val.push_back(clip);
        if (matches(spec.test, clip)) splits.test.push_back(clip);
        if (matches(spec.testUnseen, clip)) splits.testUnseen.push_back(clip);
    }
    return splits;
}

DatasetSplits tailSplits(const std::vector<ClipRef>& clips) {
    std::map<std::string, std::vector<const ClipRef*>> bySubject;
    for (const ClipRef& clip : clips) bySubject[clip.subject].push_back(&clip);
    DatasetSplits splits;
    splits.rule = "per subject, clips sorted by name: last 10% test, previous 10% val, rest train";
    for (auto& [subject, list] : bySubject) {
        std::sort(list.begin(), list.end(),
                  [](const ClipRef* a, const ClipRef* b) { return a->sentence < b->sentence; });
        const std::size_t n = list.size();
        const std::size_t held = n >= 3 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(n * 0.1))) : 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (i >= n - held) splits.test.push_back(*list[i]);
            else if (i >= n - 2 * held) splits.val.push_back(*list[i]);
            else splits.train.push_back(*list[i]);
        }
    }
    return splits;
}

}  // namespace parley::datasets
