// The small pieces of a data-parallel job: batch shares, torchrun's environment, device choice.
#include <gtest/gtest.h>

#include <cstdlib>

#include "ErrorOf.h"
#include "model/distributed/RankShare.h"
#include "parley/model/Device.h"
#include "parley/model/Distributed.h"

namespace parley::model {
namespace {

TEST(RankShare, SharesAreDisjointCoverTheBatchAndDifferByAtMostOne) {
    for (std::size_t size : {1u, 7u, 8u, 9u}) {
        for (int world : {1, 2, 3, 4}) {
            std::size_t next = 0, smallest = size, largest = 0;
            for (int r = 0; r < world; ++r) {
                const auto [begin, end] = rankShare(size, world, r);
                EXPECT_EQ(begin, next) << size << " over " << world;
                next = end;
                smallest = std::min(smallest, end - begin);
                largest = std::max(largest, end - begin);
            }
            EXPECT_EQ(next, size);
            EXPECT_LE(largest - smallest, 1u);
        }
    }
}

TEST(DistributedEnvironment, ReadsTorchrunsVariablesAndNamesAMalformedOne) {
    setenv("WORLD_SIZE", "4", 1);
    setenv("RANK", "2", 1);
    setenv("LOCAL_RANK", "0", 1);
    setenv("LOCAL_WORLD_SIZE", "2", 1);
    setenv("MASTER_ADDR", "10.0.0.7", 1);
    setenv("MASTER_PORT", "29555", 1);
    const DistributedOptions o = distributedFromEnvironment();
    EXPECT_TRUE(o.active());
    EXPECT_EQ(o.rank, 2);
    EXPECT_EQ(o.worldSize, 4);
    EXPECT_EQ(o.localWorldSize, 2);
    EXPECT_EQ(o.masterAddr, "10.0.0.7");
    EXPECT_EQ(o.masterPort, 29555);
    setenv("RANK", "4", 1);
    EXPECT_NE(test::errorOf([] { distributedFromEnvironment(); }).find("RANK=4"), std::string::npos);
    setenv("MASTER_PORT", "port", 1);
    setenv("RANK", "1", 1);
    EXPECT_NE(test::errorOf([] { distributedFromEnvironment(); }).find("MASTER_PORT"), std::string::npos);
    for (const char* name : {"WORLD_SIZE", "RANK", "LOCAL_RANK", "LOCAL_WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT"})
        unsetenv(name);
    EXPECT_FALSE(distributedFromEnvironment().active());
}

TEST(Device, AutoAndCpuAlwaysWorkAndCudaWithoutItSaysSo) {
    EXPECT_EQ(resolveDevice("cpu"), "cpu");
    EXPECT_EQ(resolveDevice("auto"), cudaAvailable() ? "cuda:0" : "cpu");
    EXPECT_NE(test::errorOf([] { resolveDevice("gpu"); }).find("expected auto, cpu, cuda or cuda:N"),
              std::string::npos);
    EXPECT_NE(test::errorOf([] { resolveDevice("cuda:x"); }).find("cuda:x"), std::string::npos);
    if (cudaAvailable()) GTEST_SKIP() << "CUDA is available: the CPU-only error cannot be shown here";
    EXPECT_NE(test::errorOf([] { resolveDevice("cuda"); }).find("CUDA is not available"), std::string::npos);
}

}  // namespace
}  // namespace parley::model
