// Region masks of the procedural head: where they are and how they relate.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "parley/synth/ProceduralHead.h"

using namespace parley;
using namespace parley::synth;

namespace {

const HeadModel& head() {
    static const HeadModel h = buildHead();
    return h;
}

const std::map<std::string, VertexIndices>& masks() {
    static const auto m = headRegionMasks(head());
    return m;
}

}  // namespace

TEST(RegionMasks, AllRegionsExistSortedAndInRange) {
    for (const char* name : {"lips", "upper", "eyelids", "eyes", "face", "brows"}) {
        ASSERT_TRUE(masks().count(name)) << name;
        const auto& m = masks().at(name);
        EXPECT_FALSE(m.empty()) << name;
        EXPECT_TRUE(std::is_sorted(m.begin(), m.end())) << name;
        EXPECT_EQ(std::adjacent_find(m.begin(), m.end()), m.end()) << name << " has duplicates";
        EXPECT_LT(m.back(), head().rest.size()) << name;
    }
}

TEST(RegionMasks, LipsSurroundTheMouth) {
    const auto& lips = masks().at("lips");
    EXPECT_GT(lips.size(), 80u);
    for (std::uint32_t v : lips) EXPECT_LT(length(head().rest[v] - head().mouthCenter), 4.0) << v;
    const std::set<std::uint32_t> set(lips.begin(), lips.end());
    for (std::size_t i = 0; i < head().upperLip.size(); ++i) {
        EXPECT_TRUE(set.count(head().upperLip[i]));
        EXPECT_TRUE(set.count(head().lowerLip[i]));
    }
}

TEST(RegionMasks, UpperFaceIsAboveTheEyesLowerEdgeAndDisjointFromLips) {
    double eyeBottom = 1e9;
    for (const auto& lid : head().lowerLid)
        for (std::uint32_t v : lid) eyeBottom = std::min(eyeBottom, head().rest[v].y);
    const auto& upper = masks().at("upper");
    EXPECT_GT(upper.size(), 400u);
    for (std::uint32_t v : upper) EXPECT_GE(head().rest[v].y, eyeBottom - 0.06) << v;
    // Forehead and both eyes are in it.
    const std::set<std::uint32_t> set(upper.begin(), upper.end());
    for (const auto& lid : head().upperLid) EXPECT_TRUE(set.count(lid[lid.size() / 2]));
    for (std::uint32_t v : masks().at("lips")) EXPECT_FALSE(set.count(v)) << v;
}

TEST(RegionMasks, EyelidsAndFaceContainWhatTheyShould) {
    const auto& lids = masks().at("eyelids");
    const std::set<std::uint32_t> lidSet(lids.begin(), lids.end());
    for (int e = 0; e < 2; ++e)
        for (std::size_t i = 0; i < head().upperLid[e].size(); ++i) {
            EXPECT_TRUE(lidSet.count(head().upperLid[e][i]));
            EXPECT_TRUE(lidSet.count(head().lowerLid[e][i]));
        }
    const auto& face = masks().at("face");
    const std::set<std::uint32_t> faceSet(face.begin(), face.end());
    for (const char* name : {"lips", "upper", "eyelids"})
        for (std::uint32_t v : masks().at(name)) EXPECT_TRUE(faceSet.count(v)) << name << " " << v;
    EXPECT_LT(face.size(), head().rest.size());  // not the back of the head or the neck
}

// The brows preset of the W inspector: skin above the eyes, inside the upper face.
TEST(RegionMasks, BrowsSitAboveTheEyesInTheUpperFace) {
    const auto& brows = masks().at("brows");
    const auto& upper = masks().at("upper");
    EXPECT_GT(brows.size(), 20u);
    double eyeTop = -1e9;
    for (std::uint32_t v : masks().at("eyes")) eyeTop = std::max(eyeTop, head().rest[v].y);
    for (std::uint32_t v : brows) {
        EXPECT_GT(head().rest[v].y, eyeTop - 0.5) << v;
        EXPECT_TRUE(std::binary_search(upper.begin(), upper.end(), v)) << v;
    }
}
