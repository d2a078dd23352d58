#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "BlendShapeFixtures.h"
#include "parley/base/Error.h"
#include "parley/base/WeightsTable.h"

namespace parley {
namespace {

using test::tempPath;

BlendShapeWeights sample() {
    auto w = test::wavyWeights(5, 40, 25.0);
    w.names = {"e0_lips", "e1_lips", "e2", "e3_eyelids", "e4_chin"};
    return w;
}

TEST(WeightsTable, CsvAndJsonRoundTripExactly) {
    const auto w = sample();
    for (const char* name : {"weights.csv", "weights.json"}) {
        const auto path = tempPath(name);
        writeWeightsTable(path, w, "hello.wav");
        const auto back = readWeightsTable(path);
        EXPECT_EQ(back.names, w.names) << name;
        EXPECT_EQ(back.frames, w.frames) << name;
        EXPECT_DOUBLE_EQ(back.fps, 25.0) << name;
        EXPECT_EQ(back.values, w.values) << name;
    }
}

TEST(WeightsTable, CsvHeaderStartsWithTimeAndOneColumnPerElement) {
    const auto path = tempPath("header.csv");
    writeWeightsTable(path, sample());
    std::ifstream in(path);
    std::string header, first;
    std::getline(in, header);
    std::getline(in, first);
    EXPECT_EQ(header, "time,e0_lips,e1_lips,e2,e3_eyelids,e4_chin");
    EXPECT_EQ(first.substr(0, 2), "0,");
}

TEST(WeightsTable, ColumnsMatchByNameOrIndexPrefixInAnyOrder) {
    BlendShapeWeights edited;
    edited.names = {"e2_renamed", "e0_lips"};
    edited.frames = 2;
    edited.fps = 30;
    edited.values = {1.f, 2.f, 3.f, 4.f};
    std::vector<std::string> missing;
    const auto m = matchWeightColumns(edited, {"e0_lips", "e1_lips", "e2_jaw"}, &missing);
    EXPECT_EQ(m.values, (std::vector<float>{2.f, 0.f, 1.f, 4.f, 0.f, 3.f}));
    EXPECT_EQ(missing, std::vector<std::string>{"e1_lips"});
    edited.names = {"mouthOpen", "e0"};
    EXPECT_THROW(matchWeightColumns(edited, {"e0_lips"}), Error);
    edited.names = {"e0", "e0_lips"};
    EXPECT_THROW(matchWeightColumns(edited, {"e0_lips"}), Error);
}

TEST(WeightsTable, BrokenFilesNameTheLine) {
    const auto path = tempPath("broken.csv");
    std::ofstream(path) << "time,e0\n0,1\n0.033,abc\n";
    try {
        readWeightsTable(path);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    std::ofstream(tempPath("broken.json")) << "{\"elements\": [{\"name\": \"e0\"}]}";
    EXPECT_THROW(readWeightsTable(tempPath("broken.json")), Error);
}

}  // namespace
}  // namespace parley
