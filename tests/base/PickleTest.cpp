// The strict pickle reader: templates.pkl and FLAME_masks.pkl as numpy writes them under every
// protocol (Python 2 and 3 flavours of protocol 2 included), and a clear parley::Error -- never a
// crash, hang or other exception -- for anything else, truncated and bit-flipped files included.
// Fixtures: tests/data/make_pickle_fixtures.py.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "ScratchDir.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/RegionMask.h"

using namespace parley;
using parley::test::ScratchDir;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const fs::path kFixtures = fs::path(PARLEY_TEST_DATA_DIR) / "pickle";

std::string fixture(const std::string& name) { return (kFixtures / name).string(); }

// Same formula as make_pickle_fixtures.py's value().
float expectedValue(int subject, int vertex, int coord) {
    return float((subject + 1) * 10.0 + vertex * 1.5 + coord * 0.25 - 1.0);
}

void expectFixtureTemplates(const std::map<std::string, std::vector<float>>& t, const std::string& file) {
    ASSERT_EQ(t.size(), 2u) << file;
    const std::pair<const char*, int> subjects[] = {{"subjA", 0}, {"FaceTalk_170728_03272_TA", 1}};
    for (const auto& [name, index] : subjects) {
        ASSERT_TRUE(t.count(name)) << file << " lacks " << name;
        const auto& v = t.at(name);
        ASSERT_EQ(v.size(), 15u) << file;
        for (int i = 0; i < 5; ++i)
            for (int c = 0; c < 3; ++c) EXPECT_EQ(v[3 * i + c], expectedValue(index, i, c)) << file << " " << name;
    }
}

std::string templatesError(const std::string& path) {
    try {
        readTemplatesPickle(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST(Pickle, ReadsTemplatesOfEveryProtocolAndFlavour) {
    for (const char* name :
         {"templates_p2_py2.pkl", "templates_p2.pkl", "templates_p4.pkl", "templates_p5.pkl", "templates_p0.pkl",
          "templates_p0_py2.pkl", "templates_fortran_bigendian.pkl", "templates_float32.pkl"})
        expectFixtureTemplates(readTemplatesPickle(fixture(name)), name);
}

TEST(Pickle, ReadsFlameMasksAndAddsUpperFace) {
    for (const char* name : {"flame_masks_p2_py2.pkl", "flame_masks_p4.pkl"}) {
        const auto masks = readFlameMasks(fixture(name));
        ASSERT_EQ(masks.size(), 5u) << name;
        EXPECT_THAT(masks.at("lips"), ElementsAre(1, 2, 3)) << name;         // sorted, repeat removed
        EXPECT_THAT(masks.at("eye_region"), ElementsAre(4, 9, 10)) << name;  // int32 in the file
        EXPECT_THAT(masks.at("upper"), ElementsAre(4, 7, 8, 9, 10)) << name;
        EXPECT_EQ(masks.at("face").size(), 12u) << name;
    }
    // A templates pickle is floats, not indices.
    EXPECT_THAT(
        [] {
            try {
                readFlameMasks(fixture("templates_p2.pkl"));
            } catch (const Error& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        }(),
        HasSubstr("expected an integer index array, found float64"));
}

TEST(Pickle, RejectsWrongContentSayingWhatWasFound) {
    const std::pair<const char*, const char*> cases[] = {
        {"not_a_dict.pkl", "not_a_dict.pkl: expected a dict of numpy arrays, found list"},
        {"wrong_dtype.pkl", "expected a float array of shape (N, 3), found int64 array of shape (5, 3)"},
        {"wrong_shape.pkl", "found float64 array of shape (5, 2)"},
        {"not_arrays.pkl", "key 'subjA': expected a numpy array, found str"},
        {"object_array.pkl", "unsupported dtype 'O8'"},
        {"masked_array.pkl", "expected a numpy array, found numpy.ma.core._mareconstruct object"},
        {"int_keys.pkl", "expected a dict with string keys, found a int key"},
        {"empty_dict.pkl", "the templates dict is empty"},
        {"data_size_mismatch.pkl", "array data holds 112 bytes but shape (5, 3) of float64 needs 120"},
        {"not_a_pickle.pkl", "not_a_pickle.pkl: not a pickle file"},
    };
    for (const auto& [file, message] : cases) EXPECT_THAT(templatesError(fixture(file)), HasSubstr(message)) << file;
}

TEST(Pickle, RejectsCorruptStreams) {
    const std::pair<const char*, const char*> cases[] = {
        {"truncated.pkl", "truncated pickle"},
        {"no_stop.pkl", "ends before the STOP opcode"},
        {"huge_length.pkl", "truncated pickle: needs 2147483647 more bytes"},
        {"huge_bytes8.pkl", "truncated pickle"},
        {"bad_memo.pkl", "memo entry 5 was never stored"},
        {"stack_underflow.pkl", "stack underflow"},
        {"unknown_opcode.pkl", "unknown opcode 0xff"},
        {"bad_protocol.pkl", "unsupported pickle protocol 9"},
    };
    for (const auto& [file, message] : cases) {
        const std::string error = templatesError(fixture(file));
        EXPECT_THAT(error, HasSubstr(message)) << file;
        EXPECT_THAT(error, HasSubstr(file)) << "the message names the file";
    }
    EXPECT_THAT(templatesError(fixture("does_not_exist.pkl")), HasSubstr("no such file"));
}

// Every prefix of a valid file and a few hundred random byte corruptions: the reader either
// succeeds or throws parley::Error. Anything else (a crash, std::bad_alloc, a hang) fails the test.
// Each attempt gets a fresh file name: rewriting one file in place makes ext4 flush it every time.
TEST(Pickle, SurvivesEveryTruncationAndRandomCorruption) {
    ScratchDir dir("pickle");
    std::mt19937 rng(1234);
    int attempt = 0;
    auto writeAttempt = [&](const std::string& bytes) {
        const std::string path = dir.file("fuzz" + std::to_string(attempt++) + ".pkl");
        parley::test::writeBytes(path, bytes);
        return path;
    };
    for (const char* name : {"templates_p2_py2.pkl", "templates_p4.pkl", "templates_p0.pkl", "templates_p0_py2.pkl"}) {
        const std::string good = parley::test::readBytes(fixture(name));
        // Every prefix of the binary files; every 7th of the (longer, text) protocol-0 one.
        const std::size_t step = std::string(name).find("_p0") != std::string::npos ? 7 : 1;
        for (std::size_t n = 0; n < good.size(); n += step)
            EXPECT_THROW(readTemplatesPickle(writeAttempt(good.substr(0, n))), Error) << name << " cut at " << n;
        for (int trial = 0; trial < 100; ++trial) {
            std::string bad = good;
            const int flips = 1 + int(rng() % 3);
            for (int f = 0; f < flips; ++f) bad[rng() % bad.size()] = static_cast<char>(rng() & 0xFF);
            try {
                readTemplatesPickle(writeAttempt(bad));
            } catch (const Error&) {
            } catch (const std::exception& e) {
                ADD_FAILURE() << name << " trial " << trial << ": non-parley exception " << e.what();
            }
        }
    }
}
