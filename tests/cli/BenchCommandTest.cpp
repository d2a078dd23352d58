// parley-cli bench --twin: the Python twin runs after each preset with the same settings and
// bench prints Parley's speed-up against it; a twin that fails or is missing is an error that
// names the script. A stand-in twin (a shell script printing the twin's JSON line) makes the
// ratios known without Python's torch.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "CliRunner.h"
#include "ScratchDir.h"

using parley::test::ScratchDir;
using parley::test::shellQuote;
using ::testing::HasSubstr;

namespace {

const std::string kTiny = "bench --preset tiny --seconds 1 --train-steps 1 --threads 1 --python /bin/sh ";

std::string writeScript(const ScratchDir& dir, const std::string& name, const std::string& body) {
    const std::string path = dir.file(name);
    std::ofstream(path) << body;
    return path;
}

TEST(BenchCommand, PrintsTheTwinsFiguresAndParleysSpeedUp) {
    ScratchDir dir("bench-twin");
    // The arguments bench passes are echoed into the JSON's "args" so the test can check them.
    const auto twin = writeScript(dir, "twin.sh",
                                  "echo 'warming up'\n"
                                  "echo \"{\\\"args\\\": \\\"$*\\\", \\\"decoder_per_second\\\": 1.0, "
                                  "\\\"end_to_end_per_second\\\": 2.0, \\\"train_steps_per_second\\\": 0.001}\"\n");
    const auto run = parley::test::runCliCombined(kTiny + "--twin " + shellQuote(twin));
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_THAT(run.output,
                HasSubstr("python twin:   decoder 1.00000, end to end 2.00000 s per second, training 0.00 steps/s"));
    // Parley's tiny decoder is far faster than 1 s per second and trains far above 0.001 steps/s.
    EXPECT_THAT(run.output, HasSubstr("parley/twin:"));
    const auto line = run.output.substr(run.output.find("parley/twin:"));
    double decoder = 0, endToEnd = 0, training = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "parley/twin: decoder %lfx, end to end %lfx, training %lfx", &decoder,
                          &endToEnd, &training),
              3)
        << line;
    EXPECT_GT(decoder, 10);
    EXPECT_GT(endToEnd, 10);
    EXPECT_GT(training, 100);
}

TEST(BenchCommand, AFailingOrMissingTwinIsAnErrorNamingIt) {
    ScratchDir dir("bench-twin-bad");
    const auto twin = writeScript(dir, "broken.sh", "echo 'ModuleNotFoundError: No module named torch'\nexit 1\n");
    auto run = parley::test::runCliCombined(kTiny + "--twin " + shellQuote(twin));
    EXPECT_EQ(run.status, 1) << run.output;
    EXPECT_THAT(run.output, HasSubstr(twin));
    EXPECT_THAT(run.output, HasSubstr("No module named torch"));
    run = parley::test::runCliCombined(kTiny + "--twin " + shellQuote(dir.file("absent.py")));
    EXPECT_EQ(run.status, 1) << run.output;
    EXPECT_THAT(run.output, HasSubstr("no such twin script"));
}

TEST(BenchCommand, ATwinThatHangsIsStoppedAfterTheTimeout) {
    ScratchDir dir("bench-twin-hang");
    const auto twin = writeScript(dir, "hang.sh", "echo 'loading'\nsleep 300\n");
    const auto run = parley::test::runCliCombined(kTiny + "--twin-timeout 1 --twin " + shellQuote(twin));
    EXPECT_EQ(run.status, 1) << run.output;
    EXPECT_THAT(run.output, HasSubstr(twin));
    EXPECT_THAT(run.output, HasSubstr("did not finish within 1.000 s"));
}

}  // namespace
