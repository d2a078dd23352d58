// parley-cli bench-audio: the long-audio path timed with both converters in one run. On a short
// test signal the two animations agree to well under 1% of the largest motion (a converter
// that misplaced or dropped the signal would not), and bad options are refused by name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "CliRunner.h"

using ::testing::HasSubstr;

namespace {

TEST(BenchAudioCommand, TimesBothConvertersAndTheirAnimationsAgree) {
    const auto run = parley::test::runCliCombined("bench-audio --seconds 3 --rate 44100 --channels 2 --threads 1");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_THAT(run.output, HasSubstr("3 s at 44100 Hz, 2 channel(s)"));
    EXPECT_THAT(run.output, HasSubstr("read and convert"));
    EXPECT_THAT(run.output, HasSubstr("audio to PC2"));
    const auto at = run.output.find("largest vertex difference:");
    ASSERT_NE(at, std::string::npos) << run.output;
    double diff = 0, motion = 0, percent = 0;
    ASSERT_EQ(std::sscanf(run.output.c_str() + at,
                          "largest vertex difference: %lf m, against a largest motion of %lf m (%lf%%)", &diff, &motion,
                          &percent),
              3)
        << run.output;
    EXPECT_GT(motion, 1e-3);  // the face moved
    EXPECT_LT(percent, 1.0);
}

TEST(BenchAudioCommand, RefusesNonsenseOptions) {
    auto run = parley::test::runCliCombined("bench-audio --seconds 0");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("--seconds"));
    run = parley::test::runCliCombined("bench-audio --rate 100");
    EXPECT_EQ(run.status, 1);
    EXPECT_THAT(run.output, HasSubstr("--rate"));
}

}  // namespace
