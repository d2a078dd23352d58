#include "model/StyleStatistics.h"

namespace parley::model {

std::pair<torch::Tensor, torch::Tensor> clipStyle(FaceModelImpl& model, const torch::Tensor& clip,
                                                  const torch::Tensor& templ) {
    if (!model.config().composite) {
        auto [s, m] = model.identityStyle(1);
        return {s[0], m[0]};
    }
    // The clips live on the CPU; the model may be on a GPU.
    const auto device = model.embedding().device();
    auto [s, m] = model.style(clip.unsqueeze(0).to(device), templ.unsqueeze(0).to(device));
    return {s[0], m[0]};
}

std::pair<std::vector<float>, std::vector<float>> neutralStyle(FaceModelImpl& model, const TrainingSet& set) {
    torch::NoGradGuard guard;
    const bool wasTraining = model.is_training();
    model.eval();
    const int C = model.config().channels;
    auto sumSigma = torch::zeros({C}), sumMu = torch::zeros({C});
    int count = 0;
    for (const auto& clip : set.clips()) {
        if (clip.frames < StyleEncoderImpl::kMinFrames) continue;
        auto [s, m] = clipStyle(model, clip.vertices, set.templateOf(clip.ref.subject));
        sumSigma += s.to(torch::kCPU);
        sumMu += m.to(torch::kCPU);
        ++count;
    }
    if (wasTraining) model.train();
    if (count == 0) {
        sumSigma.fill_(1.0);
        count = 1;
    }
    auto s = (sumSigma / count).contiguous(), m = (sumMu / count).contiguous();
    return {std::vector<float>(s.data_ptr<float>(), s.data_ptr<float>() + C),
            std::vector<float>(m.data_ptr<float>(), m.data_ptr<float>() + C)};
}

}  // namespace parley::model
