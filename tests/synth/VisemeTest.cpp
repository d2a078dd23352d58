// Phoneme -> viseme mapping and the dominance-function coarticulation.
#include <gtest/gtest.h>

#include "parley/synth/Coarticulation.h"
#include "parley/synth/Visemes.h"

using namespace parley::synth;

TEST(Visemes, ClassesFollowArticulation) {
    EXPECT_EQ(visemesOf("p").front().viseme.name, "bilabial");
    EXPECT_EQ(visemesOf("m").front().viseme.target[kPress], 1.0);
    EXPECT_EQ(visemesOf("f").front().viseme.name, "labiodental");
    EXPECT_GT(visemesOf("uː").front().viseme.target[kRound], 0.9);  // length mark ignored
    EXPECT_GT(visemesOf("a").front().viseme.target[kJaw], visemesOf("i").front().viseme.target[kJaw]);
    EXPECT_GT(visemesOf("i").front().viseme.target[kStretch], 0.5);
    EXPECT_EQ(visemesOf("_").front().viseme.name, "rest");
    EXPECT_TRUE(isBilabialStop("b"));
    EXPECT_TRUE(isBilabialStop("mː"));
    EXPECT_FALSE(isBilabialStop("f"));
    EXPECT_FALSE(isBilabialStop("a"));
}

TEST(Visemes, DiphthongsAndClustersSplitAffricatesDoNot) {
    const auto ai = visemesOf("aɪ");
    ASSERT_EQ(ai.size(), 2u);
    EXPECT_EQ(ai[0].viseme.name, "open-vowel");
    EXPECT_EQ(ai[1].viseme.name, "close-vowel");
    EXPECT_NEAR(ai[0].share + ai[1].share, 1.0, 1e-12);
    const auto pf = visemesOf("pf");
    ASSERT_EQ(pf.size(), 2u);
    EXPECT_EQ(pf[0].viseme.name, "bilabial");
    EXPECT_EQ(pf[1].viseme.name, "labiodental");
    const auto tsh = visemesOf("tʃ");
    ASSERT_EQ(tsh.size(), 1u);
    EXPECT_EQ(tsh[0].viseme.name, "postalveolar");
}

TEST(Coarticulation, BilabialsDominateLipClosureRoundingSpreads) {
    // /a m u/ at 22050 Hz: 150 ms each.
    const int rate = 22050;
    std::vector<PhonemeEvent> ph = {
        {"_", 0, 3307}, {"a", 3307, 6615}, {"m", 6615, 9922}, {"u", 9922, 13230}, {"_", 13230, 16537}};
    const double fps = 100;
    const auto frames = coarticulate(ph, rate, fps, 75, 1.0);
    auto at = [&](double seconds) { return frames[std::size_t(seconds * fps)]; };
    EXPECT_GT(at(0.375)[kPress], 0.9);  // middle of /m/
    EXPECT_LT(at(0.225)[kPress], 0.2);  // middle of /a/
    EXPECT_GT(at(0.225)[kJaw], 0.6);
    EXPECT_GT(at(0.525)[kRound], 0.7);  // /u/
    // Anticipation: the lips round during /m/ before /u/ more than during /a/.
    EXPECT_GT(at(0.40)[kRound], at(0.225)[kRound] + 0.1);
    EXPECT_LT(at(0.02)[kJaw], 0.15);  // rest before speech
    // Sharper articulation means less spill-over of /a/'s jaw into /m/.
    const auto sharp = coarticulate(ph, rate, fps, 75, 1.6);
    EXPECT_LT(sharp[std::size_t(0.375 * fps)][kJaw], at(0.375)[kJaw]);
}
