#include "model/distributed/DataParallel.h"

namespace parley::model {

DataParallel::DataParallel(const DistributedOptions& options, bool syncBatchNorm, bool cuda)
    : communicator_(options, cuda), syncBatchNorm_(syncBatchNorm) {}

void DataParallel::broadcast(torch::nn::Module& model) {
    torch::NoGradGuard guard;
    std::vector<torch::Tensor> tensors;
    for (const auto& p : model.parameters()) tensors.push_back(p.detach());
    for (const auto& b : model.buffers()) tensors.push_back(b);
    communicator_.broadcast(tensors, "broadcasting rank 0's parameters");
}

GradientReducer& DataParallel::reducer(torch::nn::Module& model, bool findUnused) {
    std::vector<torch::Tensor> trainable;
    for (const auto& p : model.parameters())
        if (p.requires_grad()) trainable.push_back(p);
    const bool same = reducer_ && reducer_->parameters().size() == trainable.size() &&
                      std::equal(trainable.begin(), trainable.end(), reducer_->parameters().begin(),
                                 [](const torch::Tensor& a, const torch::Tensor& b) { return a.is_same(b); });
    if (!same) {
        reducer_.reset();  // its hooks leave the parameters before the new ones are installed
        reducer_ = std::make_unique<GradientReducer>(communicator_, std::move(trainable), findUnused);
    }
    return *reducer_;
}

std::optional<SyncBatchNormScope> DataParallel::batchNormScope(bool hasSamples) {
    if (!syncBatchNorm_) return std::nullopt;
    return std::optional<SyncBatchNormScope>(std::in_place, communicator_, hasSamples);
}

bool DataParallel::anyStop(bool local) {
    auto flag = torch::full({1}, local ? 1.0f : 0.0f);
    communicator_.allReduceMax(flag, "agreeing on whether to stop");
    return flag.item<float>() > 0;
}

std::vector<double> DataParallel::sum(const std::vector<double>& values) {
    auto t = torch::tensor(values, torch::kFloat64);
    communicator_.allReduceSum(t, "summing the step's losses");
    return std::vector<double>(t.data_ptr<double>(), t.data_ptr<double>() + t.numel());
}

std::vector<std::vector<double>> DataParallel::gather(const std::vector<double>& values) {
    const auto n = int64_t(values.size());
    auto t = torch::zeros({size(), n}, torch::kFloat64);
    t[rank()].copy_(torch::tensor(values, torch::kFloat64));
    communicator_.allReduceSum(t, "gathering the ranks' throughput");
    std::vector<std::vector<double>> rows;
    for (int r = 0; r < size(); ++r) rows.emplace_back(t[r].data_ptr<double>(), t[r].data_ptr<double>() + n);
    return rows;
}

ReductionTimes DataParallel::reductionTimes() const { return reducer_ ? reducer_->times() : ReductionTimes{}; }

}  // namespace parley::model
