// Checkpoint integrity (issue 15): every stored tensor carries a checksum, so one flipped bit in
// a weight is a parley::Error naming the file and the tensor instead of an Inf in every frame;
// checkpoints written before checksums existed (the shipped default model) still load; and
// training names every clip it skips.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "ErrorOf.h"
#include "TrainedModel.h"
#include "model/Checkpoint.h"
#include "parley/base/Error.h"
#include "parley/model/Trainer.h"

using namespace parley;
using ::testing::HasSubstr;

namespace {

using parley::test::errorOf;

// Flips one bit in the middle of the stored bytes of the model's largest parameter, found by
// its contents (the copy is fp32, so the file holds exactly the parameter's bytes).
void flipABitInTheLargestWeight(const std::string& path) {
    model::FaceModel m = model::loadModel(path);
    torch::Tensor largest;
    for (const auto& p : m->named_parameters())
        if (!largest.defined() || p.value().numel() > largest.numel()) largest = p.value().detach().contiguous();
    const std::string needle(static_cast<const char*>(largest.data_ptr()), largest.nbytes());
    std::string bytes;
    {
        std::ifstream in(path, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::size_t at = bytes.find(needle);
    ASSERT_NE(at, std::string::npos);
    bytes[at + needle.size() / 2] = char(bytes[at + needle.size() / 2] ^ 0x40);
    std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace

TEST(CheckpointIntegrity, FlippedBitInAWeightIsRefusedNamingTheTensor) {
    const std::string dir = test::tempDir("integrity");
    const std::string copy = dir + "/copy.parleymodel";
    model::exportCheckpoint(test::trainedModel().checkpoint, copy, false);
    EXPECT_NO_THROW(model::loadModel(copy));
    flipABitInTheLargestWeight(copy);
    const std::string message = errorOf([&] { model::loadModel(copy); });
    EXPECT_THAT(message, HasSubstr(copy + ": damaged Parley model checkpoint: tensor '"));
    EXPECT_THAT(message, HasSubstr("does not match its checksum"));
}

TEST(CheckpointIntegrity, CheckpointsWithoutChecksumsStillLoad) {
    // The shipped model predates checksums; it must load as it always did.
    const std::string shipped = std::string(PARLEY_RESOURCE_DIR) + "/models/default.parleymodel";
    model::CheckpointMeta meta;
    EXPECT_NO_THROW(model::loadModel(shipped, &meta));
    EXPECT_GT(meta.vertexCount, 0);
}

TEST(TrainingWarnings, AClipWithoutAudioIsSkippedByName) {
    const std::string corpus = test::tempDir("warn-corpus");
    std::filesystem::remove_all(corpus);
    std::filesystem::copy(test::trainedModel().corpus, corpus, std::filesystem::copy_options::recursive);
    std::string removed;
    for (const auto& e : std::filesystem::directory_iterator(corpus + "/wav")) {
        removed = e.path().stem().string();
        std::filesystem::remove(e.path());
        break;
    }
    model::TrainOptions o;
    o.dataDir = corpus;
    o.runDir = test::tempDir("warn-run");
    std::filesystem::remove_all(o.runDir);
    o.config = "tiny";
    o.maxSteps = 1;
    o.threads = 1;
    std::vector<std::string> warnings;
    model::TrainEvents ev;
    ev.onWarning = [&warnings](const std::string& w) { warnings.push_back(w); };
    model::train(o, ev, {});
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_THAT(warnings[0], HasSubstr(removed + ".npy: no matching audio in wav/; skipped"));
}
