#pragma once
// One checkpoint file holds everything: the config JSON, the model's parameters and buffers, the
// optimizer state and RNG state (for an exact resume), epoch and step, the normalisation, the
// vertex count, a topology fingerprint, the default template and the neutral style. Written
// atomically (temporary + rename); optionally fp16 for shipping (training state dropped).
#include <optional>
#include <string>

#include <torch/torch.h>

#include "model/FaceModel.h"
#include "model/ModelConfig.h"
#include "model/Normalisation.h"
#include "parley/base/Mesh.h"

namespace parley::model {

struct TrainingState {
    std::string rng;                   // std::mt19937_64 state, as text
    torch::Tensor torchRng;            // libtorch's CPU generator state
    std::vector<int64_t> permutation;  // this epoch's clip order
    int64_t position = 0;              // next index into permutation
};

struct CheckpointMeta {
    ModelConfig config;
    int64_t epoch = 0, step = 0;
    Normalisation normalisation;
    int64_t vertexCount = 0;
    std::string topology;  // fingerprint of the template's faces
    Mesh templ;            // default template, data units
    double fps = 30.0;
    std::vector<float> neutralSigma, neutralMu;
    std::string dataset;  // where it was trained (informational)
    bool fp16 = false;
};

std::string topologyFingerprint(const Mesh& mesh);

struct CheckpointWrite {
    const CheckpointMeta* meta = nullptr;
    FaceModelImpl* model = nullptr;
    const torch::optim::Optimizer* optimizer = nullptr;  // null: inference-only file
    const TrainingState* training = nullptr;
    bool fp16 = false;
};
void saveCheckpoint(const std::string& path, const CheckpointWrite& what);

// Reading: open() parses the file and its metadata; the model and optimizer are filled after the
// caller has built them from meta().config.
class CheckpointReader {
public:
    explicit CheckpointReader(const std::string& path);  // throws parley::Error naming the file
    const CheckpointMeta& meta() const { return meta_; }
    void loadModel(FaceModelImpl& model);
    bool hasTrainingState();
    void loadTraining(torch::optim::Optimizer& optimizer, TrainingState& state);

private:
    std::string path_;
    torch::serialize::InputArchive archive_;
    torch::serialize::InputArchive checksums_;
    bool hasChecksums_ = false;
    CheckpointMeta meta_;

    // Throws when the file has checksums and `t` (stored as `key`) does not match its own.
    void verify(const std::string& key, const std::string& name, const torch::Tensor& t);
    void checkTemplateFaces() const;
};

// Builds the model for a checkpoint and loads its weights (eval mode). `hubertWeights`: where a
// hubert-encoder checkpoint finds the encoder's architecture (empty: the default place).
FaceModel loadModel(const std::string& path, CheckpointMeta* meta = nullptr, const std::string& hubertWeights = {});

}  // namespace parley::model
