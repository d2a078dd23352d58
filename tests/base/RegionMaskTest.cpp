// Index-list masks (lve.txt / fdd.txt style): separators, validation against the vertex count,
// atomic round trip.
#include "parley/base/RegionMask.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "ScratchDir.h"
#include "parley/base/Error.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

std::string errorOf(const std::string& path, std::size_t vertexCount = 0) {
    try {
        readIndexList(path, vertexCount);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(RegionMask, ReadsCommaAndWhitespaceSeparatedIndicesAsASortedSet) {
    ScratchDir dir("mask");
    writeBytes(dir.file("lve.txt"), "12, 3,7\n 5\t9 3\r\n[0,1]\n");
    EXPECT_THAT(readIndexList(dir.file("lve.txt")), ElementsAre(0, 1, 3, 5, 7, 9, 12));
    EXPECT_THAT(readIndexList(dir.file("lve.txt"), 13), ElementsAre(0, 1, 3, 5, 7, 9, 12));
}

TEST(RegionMask, RejectsBadIndicesNamingFileAndLine) {
    ScratchDir dir("mask");
    writeBytes(dir.file("range.txt"), "1, 2,\n3, 13\n");
    EXPECT_THAT(errorOf(dir.file("range.txt"), 13),
                HasSubstr("range.txt: line 2: vertex index 13 is out of range for a mesh of 13 vertices"));
    writeBytes(dir.file("word.txt"), "1, two, 3");
    EXPECT_THAT(errorOf(dir.file("word.txt")), HasSubstr("word.txt: line 1: 'two' is not a vertex index"));
    writeBytes(dir.file("float.txt"), "1.5");
    EXPECT_THAT(errorOf(dir.file("float.txt")), HasSubstr("'1.5' is not a vertex index"));
    writeBytes(dir.file("neg.txt"), "4 -2");
    EXPECT_THAT(errorOf(dir.file("neg.txt")), HasSubstr("negative vertex index -2"));
    writeBytes(dir.file("empty.txt"), " \n, \n");
    EXPECT_THAT(errorOf(dir.file("empty.txt")), HasSubstr("empty.txt: index list is empty"));
    EXPECT_THAT(errorOf(dir.file("missing.txt")), HasSubstr("missing.txt: cannot open"));
}

TEST(RegionMask, WriteReadRoundTrip) {
    ScratchDir dir("mask");
    VertexIndices many;
    for (std::uint32_t i = 0; i < 100; ++i) many.push_back(i * 7 + 1);
    writeIndexList(dir.file("m.txt"), many);
    EXPECT_EQ(readIndexList(dir.file("m.txt"), 1000), many);
    EXPECT_EQ(dir.names(), std::vector<std::string>{"m.txt"});
    EXPECT_THROW(writeIndexList(dir.file("no/such/dir.txt"), many), Error);
}
