// .npy: byte-exact writing (compared with numpy's own output), reading of every byte order and
// format version numpy writes, and rejection of broken files with messages naming the file.
#include "parley/base/Npy.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "ScratchDir.h"
#include "parley/base/Error.h"

namespace fs = std::filesystem;
using namespace parley;
using parley::test::ScratchDir;

namespace {

const fs::path kFixtures = fs::path(PARLEY_TEST_DATA_DIR) / "npy";

std::string slurp(const fs::path& p) { return parley::test::readBytes(p); }
void put(const std::string& p, const std::string& s) { parley::test::writeBytes(p, s); }

// The fixtures' content: value[i] = i * 0.25 - 1 in C order (see make_npy_fixtures.py).
std::vector<float> ramp(std::size_t n) {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = float(i) * 0.25f - 1.0f;
    return v;
}

// A version 1.0 file with an arbitrary header text (no alignment: readers must not require it).
std::string rawNpy(const std::string& header, const std::string& data) {
    std::string out("\x93NUMPY\x01\x00", 8);
    out += char(header.size() & 0xff);
    out += char(header.size() >> 8);
    return out + header + data;
}

std::string floats(std::size_t n) {
    auto v = ramp(n);
    return std::string(reinterpret_cast<const char*>(v.data()), n * 4);
}

// Expects readNpy(path) to throw an Error naming the file and containing `needle`.
void expectRejected(const std::string& path, const std::string& needle) {
    try {
        readNpy(path);
        ADD_FAILURE() << path << ": expected rejection containing '" << needle << "'";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << m;
        EXPECT_NE(m.find(needle), std::string::npos) << m;
    }
}

}  // namespace

TEST(Npy, WriterHeaderIsExactlyNumpys) {
    ScratchDir dir("npy");
    const auto data = ramp(12);
    writeNpy(dir.file("a.npy"), data.data(), {2, 6});
    const std::string bytes = slurp(dir.file("a.npy"));
    // 10 bytes of prefix + 118 of header = 128: the data starts 64-byte aligned. The dict is
    // followed by numpy's 21-1 "growth" spaces and padding (58 spaces in all), then '\n'.
    const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 6), }";
    const std::string expected = std::string("\x93NUMPY\x01\x00v\x00", 10) + dict + std::string(58, ' ') + "\n";
    ASSERT_EQ(bytes.size(), 128u + 48u);
    EXPECT_EQ(bytes.substr(0, 128), expected);
    EXPECT_EQ(bytes.substr(128), floats(12));
    // And the whole file equals what numpy 1.24 wrote for the same array.
    EXPECT_EQ(bytes, slurp(kFixtures / "le_f4_2x6.npy"));
}

TEST(Npy, WriterFormatsOneAndThreeDimensionalShapesLikePython) {
    ScratchDir dir("npy");
    const auto data = ramp(36);
    writeNpy(dir.file("v.npy"), data.data(), {5});
    writeNpy(dir.file("t.npy"), data.data(), {3, 4, 3});
    const std::string v = slurp(dir.file("v.npy")), t = slurp(dir.file("t.npy"));
    EXPECT_EQ(v.substr(10, 57), "{'descr': '<f4', 'fortran_order': False, 'shape': (5,), }");
    EXPECT_EQ(t.substr(10, 62), "{'descr': '<f4', 'fortran_order': False, 'shape': (3, 4, 3), }");
    EXPECT_EQ(v[127], '\n');
    EXPECT_EQ(t[127], '\n');
    EXPECT_EQ(readNpy(dir.file("t.npy")).shape, (std::vector<std::size_t>{3, 4, 3}));
}

TEST(Npy, WriterSwitchesToVersionTwoForHugeHeaders) {
    ScratchDir dir("npy");
    // 23000 unit dimensions make a dict longer than version 1's 16-bit length field allows.
    std::vector<std::size_t> shape(23000, 1);
    const float one = 1.5f;
    writeNpy(dir.file("wide.npy"), &one, shape);
    const std::string bytes = slurp(dir.file("wide.npy"));
    ASSERT_GT(bytes.size(), 12u);
    EXPECT_EQ(bytes[6], '\x02');
    EXPECT_EQ(bytes[7], '\x00');
    std::uint32_t len = 0;
    for (int i = 3; i >= 0; --i) len = (len << 8) | std::uint8_t(bytes[8 + i]);
    EXPECT_GT(len, 65535u);
    EXPECT_EQ((12 + len) % 64, 0u);
    EXPECT_EQ(bytes[12 + len - 1], '\n');
    const NpyArray back = readNpy(dir.file("wide.npy"));
    EXPECT_EQ(back.version, 2);
    EXPECT_EQ(back.shape, shape);
    EXPECT_EQ(back.data, std::vector<float>{1.5f});
}

TEST(Npy, RoundTripIsBitExact) {
    ScratchDir dir("npy");
    std::vector<float> data = {0.f, -0.f, 1e-38f, 3.4e38f, -1.2345678f, 1e-45f, 0.1f, 42.f, -7.f};
    writeNpy(dir.file("r.npy"), data.data(), {3, 3});
    const NpyArray a = readNpy(dir.file("r.npy"));
    EXPECT_EQ(a.dtype, "<f4");
    EXPECT_EQ(a.version, 1);
    ASSERT_EQ(a.data.size(), data.size());
    EXPECT_EQ(std::memcmp(a.data.data(), data.data(), data.size() * 4), 0);
}

TEST(Npy, ReadsNumpyFilesOfEveryByteOrderAndVersion) {
    struct Case {
        const char* name;
        const char* dtype;
        int version;
        std::vector<std::size_t> shape;
    };
    const std::vector<Case> cases = {
        {"le_f4_2x6.npy", "<f4", 1, {2, 6}},      {"be_f8_3x6.npy", ">f8", 1, {3, 6}},
        {"be_f4_2x2x3.npy", ">f4", 1, {2, 2, 3}}, {"le_f8_2x4x3_v2.npy", "<f8", 2, {2, 4, 3}},
        {"le_f4_3x3_v3.npy", "<f4", 3, {3, 3}},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const NpyArray a = readNpy((kFixtures / c.name).string());
        EXPECT_EQ(a.dtype, c.dtype);
        EXPECT_EQ(a.version, c.version);
        EXPECT_EQ(a.shape, c.shape);
        std::size_t n = 1;
        for (auto d : c.shape) n *= d;
        EXPECT_EQ(a.data, ramp(n));
    }
}

TEST(Npy, SequencesFromBothLayouts) {
    const auto flat = readSequenceNpy((kFixtures / "be_f8_3x6.npy").string(), 25.0);
    EXPECT_EQ(flat.frames, 3u);
    EXPECT_EQ(flat.vertices, 2u);
    EXPECT_EQ(flat.fps, 25.0);
    EXPECT_EQ(flat.data, ramp(18));
    const auto nested = readSequenceNpy((kFixtures / "le_f8_2x4x3_v2.npy").string(), 30.0, 4);
    EXPECT_EQ(nested.frames, 2u);
    EXPECT_EQ(nested.vertices, 4u);
    EXPECT_FLOAT_EQ(nested.frame(1)[0], 12 * 0.25f - 1.f);

    ScratchDir dir("npy");
    VertexSequence s(2, 3, 60.0);
    s.data = ramp(18);
    writeSequenceNpy(dir.file("s.npy"), s);
    EXPECT_EQ(readNpy(dir.file("s.npy")).shape, (std::vector<std::size_t>{2, 9}));
    EXPECT_EQ(readSequenceNpy(dir.file("s.npy"), 60.0, 3).data, s.data);
}

TEST(Npy, SequenceVertexCountMismatchNamesBothCounts) {
    const std::string path = (kFixtures / "be_f8_3x6.npy").string();
    try {
        readSequenceNpy(path, 30.0, 5023);
        FAIL();
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << m;
        EXPECT_NE(m.find("has 2 vertices"), std::string::npos) << m;
        EXPECT_NE(m.find("5023"), std::string::npos) << m;
    }
}

TEST(Npy, RejectsShapesThatAreNotSequences) {
    ScratchDir dir("npy");
    const auto data = ramp(8);
    writeNpy(dir.file("bad.npy"), data.data(), {2, 4});
    EXPECT_THROW(readSequenceNpy(dir.file("bad.npy"), 30.0), Error);
    writeNpy(dir.file("one.npy"), data.data(), {8});
    EXPECT_THROW(readSequenceNpy(dir.file("one.npy"), 30.0), Error);
    writeNpy(dir.file("last.npy"), data.data(), {2, 2, 2});
    EXPECT_THROW(readSequenceNpy(dir.file("last.npy"), 30.0), Error);
}

TEST(Npy, RejectsTruncatedData) {
    ScratchDir dir("npy");
    const std::string whole = slurp(kFixtures / "le_f4_2x6.npy");
    put(dir.file("short.npy"), whole.substr(0, whole.size() - 4));
    expectRejected(dir.file("short.npy"), "truncated data");
    put(dir.file("headeronly.npy"), whole.substr(0, 60));
    expectRejected(dir.file("headeronly.npy"), "truncated npy header");
    put(dir.file("long.npy"), whole + "xxxx");
    expectRejected(dir.file("long.npy"), "beyond the data");
}

TEST(Npy, RejectsWrongMagicAndVersions) {
    ScratchDir dir("npy");
    std::string bytes = slurp(kFixtures / "le_f4_2x6.npy");
    std::string wrong = bytes;
    wrong[1] = 'M';
    put(dir.file("magic.npy"), wrong);
    expectRejected(dir.file("magic.npy"), "bad magic");
    put(dir.file("tiny.npy"), "\x93NUM");
    expectRejected(dir.file("tiny.npy"), "bad magic");
    std::string v4 = bytes;
    v4[6] = '\x04';
    put(dir.file("v4.npy"), v4);
    expectRejected(dir.file("v4.npy"), "version 4.0");
    std::string minor = bytes;
    minor[7] = '\x01';
    put(dir.file("minor.npy"), minor);
    expectRejected(dir.file("minor.npy"), "version 1.1");
}

TEST(Npy, RejectsFortranOrderAndUnsupportedDtypes) {
    expectRejected((kFixtures / "fortran_f4_3x6.npy").string(), "Fortran");
    expectRejected((kFixtures / "int32_2x3.npy").string(), "unsupported dtype '<i4'");
    ScratchDir dir("npy");
    put(dir.file("pipe.npy"), rawNpy("{'descr': '|f4', 'fortran_order': False, 'shape': (1,), }\n", floats(1)));
    expectRejected(dir.file("pipe.npy"), "byte order");
    put(dir.file("f2.npy"), rawNpy("{'descr': '<f2', 'fortran_order': False, 'shape': (2,), }\n", floats(1)));
    expectRejected(dir.file("f2.npy"), "unsupported dtype");
    put(dir.file("rec.npy"), rawNpy("{'descr': [('x', '<f4')], 'fortran_order': False, 'shape': (1,), }\n", floats(1)));
    expectRejected(dir.file("rec.npy"), "structured");
}

TEST(Npy, HeaderParsingIsStrict) {
    ScratchDir dir("npy");
    struct Case {
        const char* header;
        const char* needle;
    };
    const std::vector<Case> bad = {
        {"{'descr': '<f4', 'fortran_order': False}\n", "lacks 'shape'"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (2,), 'extra': 1}\n", "unexpected key 'extra'"},
        {"{'descr': '<f4', 'descr': '<f4', 'fortran_order': False, 'shape': (2,)}\n", "appears twice"},
        {"{'descr': '<f4', 'fortran_order': false, 'shape': (2,)}\n", "True or False"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (2)}\n", "not a tuple"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (-2,)}\n", "negative dimension"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (2,)} junk\n", "after the header"},
        {"{'descr': '<f4' 'fortran_order': False, 'shape': (2,)}\n", "expected ','"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (2, x)}\n", "integer dimension"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (2,\n", "ends early"},
        {"'descr': '<f4'\n", "expected '{'"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (99999999999999999999999,)}\n", "too large"},
        {"{'descr': '<f4', 'fortran_order': False, 'shape': (4294967296, 4294967296, 4294967296)}\n", "too large"},
    };
    int i = 0;
    for (const auto& c : bad) {
        SCOPED_TRACE(c.header);
        const std::string path = dir.file("h" + std::to_string(i++) + ".npy");
        put(path, rawNpy(c.header, floats(2)));
        expectRejected(path, c.needle);
    }
}

TEST(Npy, AcceptsLiteralVariantsNumpyHasWritten) {
    ScratchDir dir("npy");
    // Double quotes, no trailing comma, unaligned header, Python 2 longs, big dims of zero size.
    put(dir.file("a.npy"), rawNpy("{\"shape\": (2L, 1L), \"fortran_order\": False, \"descr\": \"<f4\"}", floats(2)));
    const NpyArray a = readNpy(dir.file("a.npy"));
    EXPECT_EQ(a.shape, (std::vector<std::size_t>{2, 1}));
    EXPECT_EQ(a.data, ramp(2));
    put(dir.file("empty.npy"), rawNpy("{'descr': '>f8', 'fortran_order': False, 'shape': (0, 15), }\n", ""));
    const NpyArray e = readNpy(dir.file("empty.npy"));
    EXPECT_EQ(e.shape, (std::vector<std::size_t>{0, 15}));
    EXPECT_TRUE(e.data.empty());
}

TEST(Npy, MissingFileIsNamed) { expectRejected("/nonexistent/parley/none.npy", "cannot open"); }
