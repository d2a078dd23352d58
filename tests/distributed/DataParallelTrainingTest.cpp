// Data-parallel training end to end, through parley-cli: ranks are real processes on c10d (TCPStore
// + Gloo), started by --nproc or, as torchrun would, with RANK/WORLD_SIZE/... in the environment.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <torch/torch.h>

#include "RankProcesses.h"
#include "TinyCorpus.h"
#include "model/Checkpoint.h"
#include "parley/base/Error.h"
#include "parley/model/LocalLauncher.h"
#include "parley/model/Trainer.h"

namespace parley::model {
namespace {

namespace fs = std::filesystem;
using test::Ended;
using test::readText;

// Tiny-preset runs are quick but load a corpus: generous, never a timing assertion.
constexpr double kRunDeadline = 240;

class DataParallelTraining : public ::testing::Test {
protected:
    static void SetUpTestSuite() { corpus_ = test::writeTinyCorpus(test::tempDir("dp-corpus")); }

    std::string run(const std::string& name) const { return test::tempDir(name) + "/run"; }

    // parley-cli train on the tiny corpus; returns the run folder. Fails the test on a bad exit.
    std::string train(const std::string& name, std::vector<std::string> extra, bool fresh = true) const {
        const std::string out = run(name);
        if (fresh) fs::remove_all(out);
        std::vector<std::string> args{"train",    "--data", corpus_,   "--out",  out,
                                      "--config", "tiny",   "--quiet", "--seed", "3"};
        args.insert(args.end(), extra.begin(), extra.end());
        const std::string log = test::tempDir(name) + "/output.txt";
        const Ended e = test::waitFor(test::startCli(args, log), kRunDeadline);
        EXPECT_TRUE(e.ended && e.exitCode == 0) << "exit " << e.exitCode << " signal " << e.signal << ":\n"
                                                << readText(log);
        return out;
    }

    static std::map<std::string, torch::Tensor> tensorsOf(const std::string& runDir, bool buffers) {
        FaceModel model = loadModel(runCheckpointPath(runDir));
        std::map<std::string, torch::Tensor> t;
        for (const auto& p : buffers ? model->named_buffers() : model->named_parameters())
            t[p.key()] = p.value().detach().clone();
        return t;
    }

    // Per tensor, the largest difference between two runs relative to the tensor's scale.
    static std::map<std::string, double> differences(const std::string& a, const std::string& b, bool buffers) {
        const auto ta = tensorsOf(a, buffers), tb = tensorsOf(b, buffers);
        EXPECT_EQ(ta.size(), tb.size());
        std::map<std::string, double> d;
        for (const auto& [name, x] : ta) {
            const auto& y = tb.at(name);
            if (!x.is_floating_point()) {
                EXPECT_TRUE(torch::equal(x, y)) << name;
                continue;
            }
            const double scale = std::max(1e-3, x.abs().max().item<double>());
            d[name] = (x - y).abs().max().item<double>() / scale;
        }
        return d;
    }

    // How many tensors of `run` differ from `reference` by more than the float noise allows: the
    // larger of `tolerance` and 4x the difference between two single-process runs that differ only
    // in summation order (`floor`). Adam divides each gradient by its own running size, so an
    // element whose gradient is pure rounding noise (a BatchNorm bias that the next normalisation
    // removes) moves by whole steps either way; only the floor run can say which those are.
    static int beyondNoise(const std::map<std::string, double>& run, const std::map<std::string, double>& floor,
                           double tolerance) {
        int n = 0;
        for (const auto& [name, d] : run) {
            const double allowed = std::max(tolerance, 4 * floor.at(name));
            if (std::getenv("PARLEY_TEST_VERBOSE"))
                std::cout << "  " << name << " " << d << " allowed " << allowed << "\n";
            if (d > allowed) {
                ++n;
                std::cout << "  " << name << ": " << d << " (allowed " << allowed << ")\n";
            }
        }
        return n;
    }

    // Two ranks of an endless run, started as torchrun would (no process watches them); each
    // writes DIR/rankR.txt.
    static std::vector<test::Process> startTorchrunRanks(const std::string& dir, const std::string& out,
                                                         const std::vector<std::string>& extra) {
        const std::string port = std::to_string(freeTcpPort());
        std::vector<test::Process> ranks;
        for (int r = 0; r < 2; ++r) {
            std::vector<std::string> args{"train",   "--data",    corpus_, "--out",   out,       "--config", "tiny",
                                          "--quiet", "--threads", "1",     "--steps", "1000000", "--epochs", "100000"};
            args.insert(args.end(), extra.begin(), extra.end());
            ranks.push_back(
                test::startCli(args, dir + "/rank" + std::to_string(r) + ".txt",
                               {"RANK=" + std::to_string(r), "WORLD_SIZE=2", "LOCAL_RANK=" + std::to_string(r),
                                "LOCAL_WORLD_SIZE=2", "MASTER_ADDR=127.0.0.1", "MASTER_PORT=" + port}));
        }
        return ranks;
    }

    static std::string corpus_;
};
std::string DataParallelTraining::corpus_;

// Float tolerance (relative to each tensor's largest element): the global batch's sums are taken
// in another order (per rank, then across ranks), and Adam carries the rounding through the steps.
constexpr double kTolerance = 1e-4;

TEST(LocalLauncher, RefusesRankCountsNoMachineCouldRunBeforeStartingAny) {
    LocalLaunch launch;
    launch.command = {"/bin/true"};
    launch.processes = 100000;
    try {
        launchLocalRanks(launch);
        FAIL() << "100000 ranks were started";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cannot start 100000 local ranks"), std::string::npos) << e.what();
    }
    launch.processes = 0;
    EXPECT_THROW(launchLocalRanks(launch), Error);
    launch.processes = 3;  // more than this machine's cores is still allowed
    EXPECT_EQ(launchLocalRanks(launch).exitCode, 0);
}

TEST_F(DataParallelTraining, TwoRanksOfBatchFourReachTheParametersOfOneRankOfBatchEight) {
    const auto one = train("one-rank", {"--batch", "8", "--steps", "6", "--threads", "2"});
    const auto oneOtherOrder = train("one-rank-1-thread", {"--batch", "8", "--steps", "6", "--threads", "1"});
    const auto two = train("two-ranks", {"--nproc", "2", "--batch", "4", "--steps", "6"});
    for (const bool buffers : {false, true}) {
        const auto floor = differences(one, oneOtherOrder, buffers);
        EXPECT_EQ(beyondNoise(differences(one, two, buffers), floor, kTolerance), 0)
            << (buffers ? "buffers" : "parameters");
    }

    // The comparison has teeth: per-rank BatchNorm (statistics of 4 clips, not 8) ends elsewhere.
    const auto local =
        train("two-ranks-local-bn", {"--nproc", "2", "--batch", "4", "--steps", "6", "--batchnorm", "local"});
    EXPECT_GT(beyondNoise(differences(one, local, false), differences(one, oneOtherOrder, false), kTolerance), 10);

    // Only rank 0 writes, and its log's start record names the world and every rank's host.
    std::ifstream log(fs::path(two) / "log.jsonl");
    std::string first;
    std::getline(log, first);
    EXPECT_NE(first.find("\"world_size\":2"), std::string::npos) << first;
    EXPECT_NE(first.find("\"hosts\":["), std::string::npos) << first;
    EXPECT_NE(first.find("\"global_batch\":8"), std::string::npos) << first;
}

TEST_F(DataParallelTraining, UnevenSharesOfTheLastBatchStillMatchOneProcess) {
    // 3 ranks of 3 clips: global batches of 9 over a training split that 9 does not divide, so
    // the last batch of each epoch is shared unevenly (and may leave a rank without a clip).
    const auto one = train("uneven-one", {"--batch", "9", "--steps", "5", "--threads", "2"});
    const auto floor = train("uneven-one-1-thread", {"--batch", "9", "--steps", "5", "--threads", "1"});
    const auto three = train("uneven-three", {"--nproc", "3", "--batch", "3", "--steps", "5"});
    EXPECT_EQ(beyondNoise(differences(one, three, false), differences(one, floor, false), kTolerance), 0);
}

TEST_F(DataParallelTraining, ResumesATwoRankCheckpointOnOneRank) {
    const auto straight = train("straight", {"--batch", "8", "--steps", "6", "--threads", "2"});
    const auto floor = train("straight-1-thread", {"--batch", "8", "--steps", "6", "--threads", "1"});
    const auto resumed = train("resumed", {"--nproc", "2", "--batch", "4", "--steps", "3"});
    train("resumed", {"--resume", "--batch", "8", "--steps", "6", "--threads", "2"}, /*fresh=*/false);
    EXPECT_EQ(beyondNoise(differences(straight, resumed, false), differences(straight, floor, false), kTolerance), 0);
    CheckpointReader reader(runCheckpointPath(resumed));
    EXPECT_EQ(reader.meta().step, 6);
}

TEST_F(DataParallelTraining, AKilledRankEndsTheRunWithAnErrorNamingIt) {
    const std::string dir = test::tempDir("killed"), out = dir + "/run", output = dir + "/output.txt";
    fs::remove_all(out);
    const auto job = test::startCli({"train", "--data", corpus_, "--out", out, "--config", "tiny", "--quiet", "--nproc",
                                     "2", "--steps", "1000000", "--epochs", "100000"},
                                    output);
    ASSERT_TRUE(test::waitForLines(out + "/log.jsonl", "\"type\":\"loss\"", 3, kRunDeadline)) << readText(output);
    const auto victim = test::rankPid(output, 1);
    ASSERT_TRUE(victim) << readText(output);
    kill(*victim, SIGKILL);
    const Ended e = test::waitFor(job, 60);
    std::cout << "the job ended " << e.seconds << " s after rank 1 was killed\n";
    ASSERT_TRUE(e.ended) << "still running a minute after a rank died:\n" << readText(output);
    EXPECT_EQ(e.exitCode, 1);
    const std::string text = readText(output);
    EXPECT_NE(text.find("rank 1 (pid " + std::to_string(*victim) + ") was killed by signal 9"), std::string::npos)
        << text;
}

// Without --nproc nobody watches the ranks: the survivor must notice by itself.
TEST_F(DataParallelTraining, UnderTorchrunARankWhosePeerDiedFailsByItself) {
    const std::string dir = test::tempDir("torchrun-killed"), out = dir + "/run";
    fs::remove_all(out);
    const auto ranks = startTorchrunRanks(dir, out, {});
    ASSERT_TRUE(test::waitForLines(out + "/log.jsonl", "\"type\":\"loss\"", 3, kRunDeadline))
        << readText(dir + "/rank0.txt");
    kill(ranks[1].pid, SIGKILL);
    test::waitFor(ranks[1], 10);
    const Ended e = test::waitFor(ranks[0], 60);
    std::cout << "rank 0 ended " << e.seconds << " s after rank 1 was killed\n";
    ASSERT_TRUE(e.ended) << readText(dir + "/rank0.txt");
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_NE(readText(dir + "/rank0.txt").find("distributed training, rank 0 of 2"), std::string::npos)
        << readText(dir + "/rank0.txt");
}

TEST_F(DataParallelTraining, ARankThatHangsEndsTheRunAfterTheTimeout) {
    const std::string dir = test::tempDir("hung"), out = dir + "/run";
    fs::remove_all(out);
    const auto ranks = startTorchrunRanks(dir, out, {"--timeout", "5"});
    ASSERT_TRUE(test::waitForLines(out + "/log.jsonl", "\"type\":\"loss\"", 3, kRunDeadline))
        << readText(dir + "/rank0.txt");
    kill(ranks[1].pid, SIGSTOP);  // alive, connections open, silent
    const Ended e = test::waitFor(ranks[0], 60);
    kill(ranks[1].pid, SIGKILL);
    test::waitFor(ranks[1], 10);
    std::cout << "rank 0 ended " << e.seconds << " s after rank 1 stopped answering (timeout 5 s)\n";
    ASSERT_TRUE(e.ended) << readText(dir + "/rank0.txt");
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_NE(readText(dir + "/rank0.txt").find("5 s timeout"), std::string::npos) << readText(dir + "/rank0.txt");
}

TEST_F(DataParallelTraining, TwoRanksOnCudaMatchOneRank) {
    if (!torch::cuda::is_available())
        GTEST_SKIP() << "no CUDA: this libtorch was built without it, or no GPU is visible";
    const auto one = train("cuda-one", {"--batch", "8", "--steps", "6", "--device", "cuda"});
    const auto floor = train("cuda-one-cpu", {"--batch", "8", "--steps", "6", "--device", "cpu"});
    const auto two = train("cuda-two", {"--nproc", "2", "--batch", "4", "--steps", "6", "--device", "cuda"});
    EXPECT_EQ(beyondNoise(differences(one, two, false), differences(one, floor, false), 10 * kTolerance), 0);
}

}  // namespace
}  // namespace parley::model
