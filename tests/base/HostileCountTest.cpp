// Memory bombs (issue 15): headers whose counts the file cannot back, in every reader of arrays
// (npy, PC2, MDD, pickle). Each must be a parley::Error naming the file, found before anything
// large is allocated, so every case is timed too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <functional>

#include "ScratchDir.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/Npy.h"
#include "parley/base/SequenceIO.h"

using namespace parley;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

void put32(std::string& out, std::uint32_t v, bool big = false) {
    for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * (big ? 3 - i : i))) & 0xff));
}

// Writes `bytes`, runs `read` on the path, returns its error (failing when none, or when slow).
std::string hostile(const ScratchDir& dir, const std::string& name, const std::string& bytes,
                    const std::function<void(const std::string&)>& read) {
    const std::string path = dir.file(name);
    writeBytes(path, bytes);
    const auto start = std::chrono::steady_clock::now();
    std::string message = "no error";
    try {
        read(path);
    } catch (const Error& e) {
        message = e.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.0) << name << " took " << seconds << " s";
    EXPECT_THAT(message, HasSubstr(path + ": ")) << name;
    return message;
}

void readSeq(const std::string& path) { readSequence(path); }

std::string pc2Header(std::int32_t points, std::int32_t samples) {
    std::string h("POINTCACHE2\0", 12);
    put32(h, 1);
    put32(h, std::uint32_t(points));
    put32(h, 0);           // start frame 0.0f
    put32(h, 0x3f800000);  // sample rate 1.0f
    put32(h, std::uint32_t(samples));
    return h;
}

}  // namespace

TEST(HostileCounts, NpyShapeLargerThanTheFile) {
    ScratchDir dir("hostile-npy");
    std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (1000000000, 15), }";
    dict += std::string(118 - dict.size() - 1, ' ') + "\n";
    const std::string bytes =
        std::string("\x93NUMPY\x01\x00", 8) + char(dict.size()) + '\0' + dict + std::string(60, '\0');
    EXPECT_THAT(hostile(dir, "bomb.npy", bytes, readSeq), HasSubstr("truncated data"));
}

TEST(HostileCounts, Pc2AndMddCountsLargerThanTheFile) {
    ScratchDir dir("hostile-cache");
    EXPECT_THAT(hostile(dir, "bomb.pc2", pc2Header(1000000, 1000000) + std::string(12, '\0'), readSeq),
                HasSubstr("truncated data"));
    EXPECT_THAT(hostile(dir, "negative.pc2", pc2Header(-5, 3), readSeq), HasSubstr("negative"));
    std::string mdd;
    put32(mdd, 2000000000u, true);
    put32(mdd, 1000u, true);
    EXPECT_THAT(hostile(dir, "bomb.mdd", mdd + std::string(16, '\0'), readSeq), HasSubstr("truncated MDD header"));
}

TEST(HostileCounts, ZeroPointCacheIsNotAnAnimation) {
    ScratchDir dir("hostile-empty");
    EXPECT_THAT(hostile(dir, "empty.pc2", pc2Header(0, 100), readSeq), HasSubstr("0 points"));
    std::string mdd;
    put32(mdd, 2u, true);
    put32(mdd, 0u, true);
    put32(mdd, 0u, true);
    put32(mdd, 0x3d088889u, true);
    EXPECT_THAT(hostile(dir, "empty.mdd", mdd, readSeq), HasSubstr("0 points"));
    std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (7, 0), }";
    dict += std::string(118 - dict.size() - 1, ' ') + "\n";
    const std::string npy = std::string("\x93NUMPY\x01\x00", 8) + char(dict.size()) + '\0' + dict;
    EXPECT_THAT(hostile(dir, "empty.npy", npy, readSeq), HasSubstr("has no vertices"));
}

TEST(HostileCounts, PickleOfHalfAMillionEmptyTuplesStopsEarly) {
    ScratchDir dir("hostile-pickle");
    const std::string bytes = std::string("\x80\x02", 2) + std::string(1 << 19, ')') + ".";
    EXPECT_THAT(hostile(dir, "bomb.pkl", bytes, [](const std::string& p) { readTemplatesPickle(p); }),
                HasSubstr("more than 262144 objects"));
}

TEST(HostileCounts, PickleNamingOneArrayUnderManyKeysIsRefused) {
    // {key0: array, key1: <memo of the same array>, ...}: each key would copy 1 MB.
    std::string p = std::string("\x80\x02}(", 4);
    auto key = [&](int i) {
        const std::string k = "k" + std::to_string(i);
        p += char(0x8c);
        p += char(k.size());
        p += k;
    };
    key(0);
    p += "cnumpy.core.numeric\n_frombuffer\n(";
    p += 'B';
    put32(p, 1u << 20);
    p += std::string(1u << 20, '\0');
    p += "cnumpy\ndtype\n(";
    p += char(0x8c);
    p += char(2);
    p += "f4";
    p += "tR";
    p += "(J";
    put32(p, 1u << 18);
    p += "t";
    p += char(0x8c);
    p += char(1);
    p += "C";
    p += "tR";
    p += "q";
    p += char(0);
    for (int i = 1; i < 40; ++i) {
        key(i);
        p += "h";
        p += char(0);
    }
    p += "u.";
    ScratchDir dir("hostile-shared");
    EXPECT_THAT(hostile(dir, "shared.pkl", p, [](const std::string& path) { readTemplatesPickle(path); }),
                HasSubstr("same data referenced over and over"));
}
