// `parley-cli render` end to end: the file it writes decodes to the baseline the library render
// of the same pose matches, so the CLI's options reach the renderer unchanged.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "BaselineCheck.h"
#include "CliRunner.h"
#include "PngDecoder.h"

using namespace parley::test;

TEST(CliRenderBaseline, HeadWithControlsMatchesTheLibraryBaseline) {
    const char* bless = std::getenv("PARLEY_UPDATE_BASELINES");
    if (bless && std::string(bless) == "1") GTEST_SKIP() << "blessing: the library tests write head_jaw_open";
    ScratchDir scratch("render-cli");
    const std::string png = scratch.file("open.png");
    const CliResult r =
        runCli(scratch, {"render", "--head", "--controls", "jawOpen=1", "--size", "192x192", "--out", png});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(matchesBaseline(readPng(png), "head_jaw_open"));
}
