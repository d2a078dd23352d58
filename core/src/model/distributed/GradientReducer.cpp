#include "model/distributed/GradientReducer.h"

#include <algorithm>

#include "model/distributed/Communicator.h"

namespace parley::model {

using Clock = std::chrono::steady_clock;

struct GradientReducer::Timeline {
    std::mutex mutex;
    std::vector<std::pair<Clock::time_point, Clock::time_point>> buckets;  // this step's
    ReductionTimes total;
};

namespace {

// The comm hook: one asynchronous SUM all-reduce per bucket on the gradient group, timed from its
// launch to its completion. (libtorch's own AllReduceCommHook divides by the world size, and its
// parseCppCommHookResult is not exported; this needs neither.)
class TimedAllReduce : public c10d::CommHookInterface {
public:
    TimedAllReduce(c10::intrusive_ptr<c10d::ProcessGroup> group, std::shared_ptr<GradientReducer::Timeline> timeline)
        : group_(std::move(group)), timeline_(std::move(timeline)) {}

    c10::intrusive_ptr<c10::ivalue::Future> runHook(c10d::GradBucket& bucket) override {
        std::vector<at::Tensor> tensors{bucket.getBufferRef()};
        std::size_t slot;
        {
            std::lock_guard<std::mutex> lock(timeline_->mutex);
            slot = timeline_->buckets.size();
            timeline_->buckets.push_back({Clock::now(), Clock::time_point{}});
        }
        auto future = group_->allreduce(tensors)->getFuture();
        auto timeline = timeline_;
        future->addCallback([timeline, slot](c10::ivalue::Future&) {
            std::lock_guard<std::mutex> lock(timeline->mutex);
            timeline->buckets[slot].second = Clock::now();
        });
        return future;
    }

    at::Tensor parseHookResult(const c10::IValue& result) override {
        return result.isTensor() ? result.toTensor() : result.toTensorVector().at(0);
    }

private:
    c10::intrusive_ptr<c10d::ProcessGroup> group_;
    std::shared_ptr<GradientReducer::Timeline> timeline_;
};

}  // namespace

GradientReducer::GradientReducer(Communicator& communicator, std::vector<torch::Tensor> parameters, bool findUnused)
    : parameters_(std::move(parameters)), timeline_(std::make_shared<Timeline>()) {
    const std::vector<bool> sparse(parameters_.size(), false);
    auto [buckets, limits] = c10d::compute_bucket_assignment_by_size(
        parameters_, {std::size_t(c10d::kDefaultFirstBucketBytes), std::size_t(c10d::kDefaultBucketBytesCap)}, sparse);
    try {
        reducer_ = std::make_unique<c10d::Reducer>(parameters_, buckets, limits, communicator.gradientGroup(), sparse,
                                                   c10d::kDefaultBucketBytesCap, findUnused,
                                                   /*gradient_as_bucket_view=*/false,
                                                   std::unordered_map<std::size_t, std::string>{},
                                                   c10d::kDefaultFirstBucketBytes);
    } catch (const std::exception& e) {
        throw communicator.failure("setting up the gradient reducer", e.what());
    }
    reducer_->register_comm_hook(std::make_unique<TimedAllReduce>(communicator.gradientGroup(), timeline_));
}

GradientReducer::~GradientReducer() = default;

void GradientReducer::beforeForward() { reducer_->prepare_for_forward(); }

void GradientReducer::beforeBackward(const torch::Tensor& loss) {
    {
        std::lock_guard<std::mutex> lock(timeline_->mutex);
        timeline_->buckets.clear();
    }
    reducer_->prepare_for_backward({loss});
}

void GradientReducer::afterBackward() {
    // The Reducer has waited for every bucket before backward() returned.
    std::lock_guard<std::mutex> lock(timeline_->mutex);
    auto& b = timeline_->buckets;
    if (b.empty()) return;
    // A bucket's callback may not have run yet when the Reducer's wait returns; it is done by now.
    const Clock::time_point now = Clock::now();
    Clock::time_point lastLaunch{}, lastDone{};
    for (auto [launch, done] : b) {
        if (done == Clock::time_point{}) done = now;
        timeline_->total.busy += std::chrono::duration<double>(done - launch).count();
        lastLaunch = std::max(lastLaunch, launch);
        lastDone = std::max(lastDone, done);
    }
    timeline_->total.exposed += std::max(0.0, std::chrono::duration<double>(lastDone - lastLaunch).count());
    timeline_->total.buckets += long(b.size());
    ++timeline_->total.steps;
}

ReductionTimes GradientReducer::times() const {
    std::lock_guard<std::mutex> lock(timeline_->mutex);
    return timeline_->total;
}

void GradientReducer::resetTimes() {
    std::lock_guard<std::mutex> lock(timeline_->mutex);
    timeline_->total = {};
}

}  // namespace parley::model
