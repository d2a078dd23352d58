#include "model/distributed/SyncBatchNorm.h"

#include <cstdint>

#include "model/distributed/Communicator.h"

namespace parley::model {

namespace {

thread_local SyncBatchNormScope* t_scope = nullptr;

// A sum over ranks that autograd can see through: the gradient of every rank's share is the sum
// of all ranks' gradients of the result. The communicator travels as an integer in saved_data,
// not in a thread-local: on CUDA, backward runs on the engine's device thread.
struct AllReduceSum : torch::autograd::Function<AllReduceSum> {
    static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x, int64_t comm) {
        ctx->saved_data["comm"] = comm;
        auto out = x.detach().clone();
        reinterpret_cast<Communicator*>(comm)->allReduceSum(out, "BatchNorm statistics");
        return out;
    }
    static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                   torch::autograd::variable_list grads) {
        auto* comm = reinterpret_cast<Communicator*>(ctx->saved_data["comm"].toInt());
        auto g = grads[0].contiguous().clone();
        comm->allReduceSum(g, "BatchNorm gradients");
        return {g, torch::Tensor()};
    }
};

}  // namespace

SyncBatchNormScope::SyncBatchNormScope(Communicator& communicator, bool hasSamples)
    : previous_(t_scope), communicator_(&communicator), hasSamples_(hasSamples) {
    t_scope = this;
}

SyncBatchNormScope::~SyncBatchNormScope() { t_scope = previous_; }

torch::Tensor batchNorm(torch::nn::BatchNorm1dImpl& bn, const torch::Tensor& x) {
    if (!t_scope || !bn.is_training()) return bn.forward(x);
    const auto comm = reinterpret_cast<int64_t>(t_scope->communicator_);
    const int64_t C = x.size(1);
    std::vector<int64_t> dims{0};
    for (int64_t d = 2; d < x.dim(); ++d) dims.push_back(d);
    std::vector<int64_t> shape(std::size_t(x.dim()), 1);
    shape[1] = C;
    const double w = t_scope->hasSamples_ ? 1.0 : 0.0;
    const double localCount = w * double(x.numel() / C);

    // One collective for the statistics (and one in backward): the sums, the sums of squares and
    // the count together, in double, so E[x^2] - E[x]^2 loses nothing a float two-pass would keep.
    const auto xd = x.to(torch::kFloat64);
    auto local = torch::cat({xd.sum(dims) * w, xd.pow(2).sum(dims) * w, torch::full({1}, localCount, xd.options())});
    auto sums = AllReduceSum::apply(local, comm);
    const double n = sums[2 * C].item<double>();
    auto meanD = sums.narrow(0, 0, C) / n;
    auto varD = (sums.narrow(0, C, C) / n - meanD.pow(2)).clamp_min(0.0);
    auto mean = meanD.to(x.scalar_type()), var = varD.to(x.scalar_type());
    auto y = (x - mean.view(shape)) * torch::rsqrt(var + bn.options.eps()).view(shape);
    if (bn.options.affine()) y = y * bn.weight.view(shape) + bn.bias.view(shape);

    if (bn.options.track_running_stats()) {
        // As libtorch's BatchNorm: momentum, or a cumulative average when it is unset.
        torch::NoGradGuard guard;
        bn.num_batches_tracked += 1;
        const double factor =
            bn.options.momentum() ? *bn.options.momentum() : 1.0 / bn.num_batches_tracked.item<double>();
        bn.running_mean.mul_(1 - factor).add_(mean.detach(), factor);
        bn.running_var.mul_(1 - factor).add_(var.detach() * (n / std::max(1.0, n - 1)), factor);
    }
    return y;
}

}  // namespace parley::model
