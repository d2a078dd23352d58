// --precision's names, and bf16 only on CPUs that compute it: emulated bf16 made HuBERT-base 31x
// slower than fp32 on an AVX2-only EPYC, so there the request falls back to fp32 with a reason.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "parley/base/Error.h"
#include "parley/hubert/Precision.h"

namespace parley::hubert {
namespace {

TEST(Precision, ParsesItsNamesAndRefusesOthers) {
    EXPECT_EQ(parsePrecision("fp32"), Precision::Float32);
    EXPECT_EQ(parsePrecision("bfloat16"), Precision::BFloat16);
    EXPECT_STREQ(precisionName(parsePrecision("bf16")), "bf16");
    EXPECT_EQ(parsePrecision("int8"), Precision::Int8);
    EXPECT_STREQ(precisionName(Precision::Int8), "int8");
    EXPECT_THROW(parsePrecision("fp16"), Error);
}

TEST(Precision, TheCpuFlagIsReadFromCpuinfo) {
    std::ifstream cpuinfo("/proc/cpuinfo");
    const std::string text((std::istreambuf_iterator<char>(cpuinfo)), std::istreambuf_iterator<char>());
    const bool listed = text.find(" avx512_bf16") != std::string::npos || text.find(" amx_bf16") != std::string::npos;
    EXPECT_EQ(cpuHasNativeBf16(), listed);
}

TEST(Precision, Bf16RunsOnlyWhereTheCpuHasIt) {
    std::string notice = "stale";
    EXPECT_EQ(precisionForThisCpu(Precision::Float32, notice), Precision::Float32);
    EXPECT_TRUE(notice.empty());
    EXPECT_EQ(precisionForThisCpu(Precision::Int8, notice), Precision::Int8);  // every x86-64 CPU runs it
    EXPECT_TRUE(notice.empty());
    const Precision chosen = precisionForThisCpu(Precision::BFloat16, notice);
    if (cpuHasNativeBf16()) {
        EXPECT_EQ(chosen, Precision::BFloat16);
        EXPECT_TRUE(notice.empty());
    } else {
        EXPECT_EQ(chosen, Precision::Float32);
        EXPECT_NE(notice.find("no bf16 instructions"), std::string::npos) << notice;
        EXPECT_NE(notice.find("fp32"), std::string::npos) << notice;
    }
}

}  // namespace
}  // namespace parley::hubert
