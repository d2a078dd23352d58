// `parley-cli metrics` on the hand-computed case of tests/base/MetricsTest.cpp, for single files
// and for folders of matching .npy files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "CliRunner.h"
#include "parley/base/Npy.h"

namespace fs = std::filesystem;
using namespace parley;
using namespace parley::test;

namespace {

using Frames = std::vector<std::vector<float>>;  // per frame: x y z of each vertex

void writeSeq(const std::string& path, const Frames& frames) {
    std::vector<float> flat;
    for (const auto& f : frames) flat.insert(flat.end(), f.begin(), f.end());
    writeNpy(path, flat.data(), {frames.size(), frames[0].size()});
}

// Sequence A and B of MetricsTest.AccumulatorMatchesTheHandComputation (3 vertices; lips {0, 1},
// upper {2}; template at the origin, which is also each ground truth's first frame).
void writeCase(const ScratchDir& dir) {
    fs::create_directories(dir.path() / "pred");
    fs::create_directories(dir.path() / "gt");
    writeSeq(dir.file("gt/A.npy"), {{0, 0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0, 2}});
    writeSeq(dir.file("pred/A.npy"),
             {{3, 4, 0, 0, 0, 0, 1, 0, 0}, {0, 0, 1, 0, 2, 0, 0, 0, 2}, {100, 0, 0, 0, 0, 0, 0, 0, 0}});
    writeSeq(dir.file("gt/B.npy"), {{0, 0, 0, 0, 0, 0, 0, 0, 0}});
    writeSeq(dir.file("pred/B.npy"), {{0, 0, 0, 0, 6, 8, 0, 0, 0}});
    writeBytes(dir.file("lips.txt"), "0, 1\n");
    writeBytes(dir.file("upper.txt"), "2\n");
    const std::vector<float> zero(9, 0.f);
    writeNpy(dir.file("template.npy"), zero.data(), {3, 3});
}

// The value of "key": NUMBER in one-line JSON.
double jsonNumber(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) {
        ADD_FAILURE() << key << " missing in " << json;
        return -1;
    }
    return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

std::vector<std::string> metricArgs(const ScratchDir& dir, const std::string& pred, const std::string& gt) {
    return {"metrics",
            "--pred",
            dir.file(pred),
            "--gt",
            dir.file(gt),
            "--lip",
            dir.file("lips.txt"),
            "--upper",
            dir.file("upper.txt")};
}

}  // namespace

TEST(MetricsCommand, FoldersAccumulateOverSequences) {
    ScratchDir dir("metrics");
    writeCase(dir);
    auto args = metricArgs(dir, "pred", "gt");
    args.insert(args.end(), {"--template", dir.file("template.npy"), "--json"});
    const auto r = runCli(dir, args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(jsonNumber(r.out, "sequences"), 2);
    EXPECT_EQ(jsonNumber(r.out, "frames"), 3);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "lipMax"), 17.0 / 3);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "lipMean"), 3.0);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "upperMean"), 1.0 / 3);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "faceMean"), 19.0 / 9);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "lve"), 43.0);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "fdd"), 0.25);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "fdtw"), 19.0 / 6);
    EXPECT_NE(r.out.find("\"fddReference\": \"template\""), std::string::npos);
    EXPECT_NE(r.err.find("1 pair(s) differ in length"), std::string::npos) << r.err;
}

TEST(MetricsCommand, SingleFilesPrintATable) {
    ScratchDir dir("metrics");
    writeCase(dir);
    const auto r = runCli(dir, metricArgs(dir, "pred/A.npy", "gt/A.npy"));
    ASSERT_EQ(r.status, 0) << r.err;
    // Sequence A alone: lip max (5+2)/2 = 3.5, F-DTW 3, FDD 0.5 (first gt frame = origin).
    EXPECT_NE(r.out.find("sequences      1\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frames         2\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("L_max^lip      3.5 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("F-DTW          3 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FDD            0.5 "), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("no --template given"), std::string::npos) << r.err;
}

TEST(MetricsCommand, FaceMaskRestrictsTheFaceMetrics) {
    ScratchDir dir("metrics");
    writeCase(dir);
    writeBytes(dir.file("face.txt"), "1 2");
    auto args = metricArgs(dir, "pred/B.npy", "gt/B.npy");
    args.insert(args.end(), {"--face", dir.file("face.txt"), "--json"});
    const auto r = runCli(dir, args);
    ASSERT_EQ(r.status, 0) << r.err;
    // B: distances 0, 10, 0; face {1, 2} -> 5 (instead of 10/3 over all vertices).
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "faceMean"), 5.0);
    EXPECT_DOUBLE_EQ(jsonNumber(r.out, "fdtw"), 5.0);
}

TEST(MetricsCommand, ReportsMissingAndMismatchedInputs) {
    ScratchDir dir("metrics");
    writeCase(dir);
    writeSeq(dir.file("pred/C.npy"), {{0, 0, 0, 0, 0, 0, 0, 0, 0}});
    auto r = runCli(dir, metricArgs(dir, "pred", "gt"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(dir.file("gt/C.npy")), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    fs::remove(dir.file("pred/C.npy"));

    writeSeq(dir.file("four.npy"), {{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}});
    r = runCli(dir, metricArgs(dir, "four.npy", "gt/A.npy"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(dir.file("four.npy")), std::string::npos) << r.err;

    writeBytes(dir.file("upper.txt"), "7\n");  // vertex 7 of 3
    r = runCli(dir, metricArgs(dir, "pred", "gt"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(dir.file("upper.txt")), std::string::npos) << r.err;

    writeBytes(dir.file("upper.txt"), "2\n");
    auto args = metricArgs(dir, "pred", "gt");
    args.insert(args.end(), {"--template", dir.file("four.npy")});
    r = runCli(dir, args);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("template has 4 vertices"), std::string::npos) << r.err;

    r = runCli(dir, metricArgs(dir, "pred", "gt/A.npy"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("two files or two folders"), std::string::npos) << r.err;

    r = runCli(dir, {"metrics", "--pred", dir.file("pred")});
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("--gt"), std::string::npos) << r.err;
}

// A folder of <subject>.obj templates gives each sequence its own subject's neutral face for
// FDD: the same numbers as scoring each pair with that template explicitly.
TEST(MetricsCommand, PerSubjectTemplatesFromAFolder) {
    ScratchDir dir("metrics");
    fs::create_directories(dir.path() / "pred");
    fs::create_directories(dir.path() / "gt");
    fs::create_directories(dir.path() / "templates");
    writeBytes(dir.file("templates/S1.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    writeBytes(dir.file("templates/S10.obj"), "v 5 0 0\nv 6 0 0\nv 6 1 0\nv 5 1 0\nf 1 2 3 4\n");
    // S10_b must get S10 (the longest matching name), not S1; its vertex 2 moves along x, the
    // axis on which the two templates differ, so the wrong template would change FDD.
    writeSeq(dir.file("gt/S1_a.npy"), {{0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 1, 1, 3, 0, 1, 2}});
    writeSeq(dir.file("pred/S1_a.npy"), {{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 0, 1, 1, 2, 0, 1, 1}});
    writeSeq(dir.file("gt/S10_b.npy"), {{5, 0, 0, 6, 0, 0, 6, 1, 1, 5, 1, 0}, {5, 0, 0, 6, 0, 0, 7, 1, 4, 5, 1, 0}});
    writeSeq(dir.file("pred/S10_b.npy"),
             {{5, 0, 0, 6, 0, 0, 6, 1, 0, 5, 1, 0}, {5, 0, 0, 6, 0, 0, 6.5f, 1, 1, 5, 1, 3}});
    writeBytes(dir.file("lips.txt"), "0 1");
    writeBytes(dir.file("upper.txt"), "2 3");
    auto run = [&](const std::string& pred, const std::string& gt, const std::string& templ) {
        auto args = metricArgs(dir, pred, gt);
        args.insert(args.end(), {"--template", dir.file(templ), "--json"});
        const auto r = runCli(dir, args);
        EXPECT_EQ(r.status, 0) << r.err;
        return jsonNumber(r.out, "fdd");
    };
    const double both = run("pred", "gt", "templates");
    const double s1 = run("pred/S1_a.npy", "gt/S1_a.npy", "templates/S1.obj");
    const double s10 = run("pred/S10_b.npy", "gt/S10_b.npy", "templates/S10.obj");
    EXPECT_DOUBLE_EQ(both, (s1 + s10) / 2);
    const double s10WithS1 = run("pred/S10_b.npy", "gt/S10_b.npy", "templates/S1.obj");
    EXPECT_GT(std::abs(s10WithS1 - s10), 0.1);
}

TEST(MetricsCommand, HelpDescribesEveryMetric) {
    ScratchDir dir("metrics");
    const auto r = runCli(dir, {"metrics", "--help"});
    EXPECT_EQ(r.status, 0);
    for (const char* word : {"L_max^lip", "L_mean^lip", "L_mean^upper", "L_mean^face", "F-DTW", "LVE", "FDD", "--json"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word;
}
