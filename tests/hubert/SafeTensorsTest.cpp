// The safetensors reader against hand-made files: dtype conversion, and every structural
// problem it must reject with an error naming the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "ScratchDir.h"
#include "parley/base/Error.h"
#include "parley/hubert/SafeTensors.h"

using namespace parley::hubert;
using parley::test::readBytes;
using parley::test::ScratchDir;
using parley::test::writeBytes;
using ::testing::HasSubstr;

namespace {

// A file from a header text and data bytes.
std::string fileBytes(const std::string& header, const std::string& data) {
    std::string out(8, '\0');
    const std::uint64_t n = header.size();
    for (int i = 0; i < 8; ++i) out[i] = char((n >> (8 * i)) & 0xff);
    return out + header + data;
}

template <typename T>
std::string bytesOf(std::initializer_list<T> values) {
    std::string out;
    for (T v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
    return out;
}

std::string errorOf(const std::string& path) {
    try {
        SafeTensorsFile file(path);
    } catch (const parley::Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(SafeTensors, WriteThenReadRoundTrips) {
    ScratchDir dir("st");
    const auto path = dir.file("a.safetensors");
    writeSafeTensors(path, {{"x.weight", {2, 3}, {1, 2, 3, 4, 5, 6}}, {"b", {3}, {-1, 0.5f, 7}}}, {{"format", "pt"}});
    SafeTensorsFile f(path);
    ASSERT_EQ(f.tensors().size(), 2u);
    EXPECT_EQ(f.info("x.weight").shape, (std::vector<std::int64_t>{2, 3}));
    EXPECT_EQ(f.readFloat("x.weight"), (std::vector<float>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(f.readFloat("b"), (std::vector<float>{-1, 0.5f, 7}));
    EXPECT_EQ(f.metadata().at("format"), "pt");
    EXPECT_THAT([&] { f.info("nope"); }, ::testing::Throws<parley::Error>());
}

TEST(SafeTensors, ConvertsHalfBfloatAndDouble) {
    ScratchDir dir("st");
    const auto path = dir.file("d.safetensors");
    // F16: 1.0 = 0x3c00, -2.5 = 0xc100, 65504 = 0x7bff, smallest subnormal 0x0001 = 2^-24.
    const std::string f16 = bytesOf<std::uint16_t>({0x3c00, 0xc100, 0x7bff, 0x0001});
    // BF16: 1.0 = 0x3f80, -3.0 = 0xc040.
    const std::string bf16 = bytesOf<std::uint16_t>({0x3f80, 0xc040});
    const std::string f64 = bytesOf<double>({0.25, -1e3});
    const std::string header = R"({"h":{"dtype":"F16","shape":[2,2],"data_offsets":[0,8]},)"
                               R"("b":{"dtype":"BF16","shape":[2],"data_offsets":[8,12]},)"
                               R"("d":{"dtype":"F64","shape":[2],"data_offsets":[12,28]}})";
    writeBytes(path, fileBytes(header, f16 + bf16 + f64));
    SafeTensorsFile f(path);
    const auto h = f.readFloat("h");
    EXPECT_FLOAT_EQ(h[0], 1.0f);
    EXPECT_FLOAT_EQ(h[1], -2.5f);
    EXPECT_FLOAT_EQ(h[2], 65504.0f);
    EXPECT_FLOAT_EQ(h[3], 5.9604645e-08f);
    EXPECT_EQ(f.readFloat("b"), (std::vector<float>{1.0f, -3.0f}));
    EXPECT_EQ(f.readFloat("d"), (std::vector<float>{0.25f, -1000.0f}));
    EXPECT_EQ(f.info("h").dtypeName, "F16");
}

TEST(SafeTensors, RejectsTruncatedFiles) {
    ScratchDir dir("st");
    const auto good = dir.file("good.safetensors");
    writeSafeTensors(good, {{"w", {4, 4}, std::vector<float>(16, 1.0f)}});
    const auto bytes = readBytes(good);

    writeBytes(dir.file("cut.safetensors"), bytes.substr(0, bytes.size() - 5));
    EXPECT_THAT(errorOf(dir.file("cut.safetensors")), HasSubstr("truncated"));
    EXPECT_THAT(errorOf(dir.file("cut.safetensors")), HasSubstr("cut.safetensors"));
    EXPECT_THAT(errorOf(dir.file("cut.safetensors")), HasSubstr("'w'"));

    writeBytes(dir.file("header.safetensors"), bytes.substr(0, 20));
    EXPECT_THAT(errorOf(dir.file("header.safetensors")), HasSubstr("truncated"));
    writeBytes(dir.file("tiny.safetensors"), bytes.substr(0, 5));
    EXPECT_THAT(errorOf(dir.file("tiny.safetensors")), HasSubstr("truncated"));
    EXPECT_THAT(errorOf(dir.file("absent.safetensors")), HasSubstr("cannot open"));
}

TEST(SafeTensors, RejectsCorruptHeaders) {
    ScratchDir dir("st");
    auto check = [&](const std::string& name, const std::string& content, const std::string& expected) {
        writeBytes(dir.file(name), content);
        const auto error = errorOf(dir.file(name));
        EXPECT_THAT(error, HasSubstr(expected)) << name;
        EXPECT_THAT(error, HasSubstr(name)) << name;
    };
    const std::string data(16, '\0');
    check("json.safetensors", fileBytes("{\"w\": {\"dtype\": ", data), "not valid JSON");
    check("array.safetensors", fileBytes("[1, 2]", data), "not an object");
    std::string huge(8, '\xff');
    check("length.safetensors", huge + "{}", "declared header length");
    check("dtype.safetensors", fileBytes(R"({"w":{"dtype":"Q7","shape":[4],"data_offsets":[0,16]}})", data),
          "unsupported dtype Q7");
    check("size.safetensors", fileBytes(R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,16]}})", data),
          "holds 16 bytes but F32 of its shape needs 12");
    check("order.safetensors", fileBytes(R"({"w":{"dtype":"F32","shape":[0],"data_offsets":[8,0]}})", data),
          "end before they begin");
    check("keys.safetensors", fileBytes(R"({"w":{"dtype":"F32","shape":[4]}})", data), "data_offsets");
    check("negative.safetensors", fileBytes(R"({"w":{"dtype":"F32","shape":[-4],"data_offsets":[0,16]}})", data),
          "negative");
    check("overlap.safetensors",
          fileBytes(R"({"a":{"dtype":"F32","shape":[3],"data_offsets":[0,12]},)"
                    R"("b":{"dtype":"F32","shape":[3],"data_offsets":[4,16]}})",
                    data),
          "overlap");
    check("beyond.safetensors", fileBytes(R"({"w":{"dtype":"F32","shape":[8],"data_offsets":[0,32]}})", data),
          "truncated");
}

}  // namespace
