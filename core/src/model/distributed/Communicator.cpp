#include "model/distributed/Communicator.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>

#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include "model/distributed/NcclGroup.h"

namespace parley::model {

namespace {

std::string messageOf(const std::exception& e) {
    if (const auto* c = dynamic_cast<const c10::Error*>(&e)) return c->what_without_backtrace();
    return e.what();
}

bool isLoopback(const std::string& host) { return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1"; }

// Gloo's network device: the interface GLOO_SOCKET_IFNAME names (as in PyTorch), the loopback
// when the whole job is on this machine, else the address this host's name resolves to.
std::shared_ptr<::gloo::transport::Device> glooDevice(const DistributedOptions& o) {
    if (const char* interface = std::getenv("GLOO_SOCKET_IFNAME"); interface && *interface)
        return c10d::ProcessGroupGloo::createDeviceForInterface(interface);
    if (isLoopback(o.masterAddr)) return c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1");
    return c10d::ProcessGroupGloo::createDefaultDevice();
}

std::string thisHost() {
    char name[256] = {};
    if (gethostname(name, sizeof name - 1) != 0) return "unknown host";
    return std::string(name) + " (pid " + std::to_string(getpid()) + ")";
}

}  // namespace

Communicator::Communicator(const DistributedOptions& options, bool cuda) : options_(options) {
    const auto timeout = std::chrono::milliseconds(long(options.timeoutSeconds * 1000));
    // Before the rendezvous: a build without NCCL fails on every rank at once, not at a timeout.
    if (cuda) requireNccl();
    try {
        c10d::TCPStoreOptions so;
        so.port = std::uint16_t(options.masterPort);
        so.isServer = options.rank == 0;
        so.numWorkers = std::size_t(options.worldSize);
        so.waitWorkers = true;
        so.timeout = timeout;
        store_ = c10::make_intrusive<c10d::TCPStore>(options.masterAddr, so);
        auto device = glooDevice(options);
        auto group = [&](const std::string& prefix) {
            auto o = c10d::ProcessGroupGloo::Options::create(timeout);
            o->devices.push_back(device);
            return c10::intrusive_ptr<c10d::ProcessGroup>(c10::make_intrusive<c10d::ProcessGroupGloo>(
                c10::make_intrusive<c10d::PrefixStore>(prefix, store_), options.rank, options.worldSize, o));
        };
        gradients_ = cuda ? makeNcclGroup(c10::make_intrusive<c10d::PrefixStore>("gradients/", store_), options.rank,
                                          options.worldSize, timeout)
                          : group("gradients/");
        step_ = group("step/");
    } catch (const DistributedError&) {
        throw;
    } catch (const std::exception& e) {
        throw failure("joining the " + std::to_string(options.worldSize) + " ranks at " + options.masterAddr + ":" +
                          std::to_string(options.masterPort),
                      messageOf(e));
    }
}

DistributedError Communicator::failure(const std::string& what, const std::string& cause) const {
    return DistributedError("distributed training, rank " + std::to_string(options_.rank) + " of " +
                            std::to_string(options_.worldSize) + ": " + what + " failed: " + cause +
                            " (another rank died, or did not answer within the " +
                            std::to_string(long(options_.timeoutSeconds)) + " s timeout)");
}

DistributedError Communicator::failure(const std::string& what, const std::exception& cause) const {
    return failure(what, messageOf(cause));
}

void Communicator::wait(const c10::intrusive_ptr<c10d::Work>& work, const std::string& what) const {
    const auto started = std::chrono::steady_clock::now();
    try {
        work->wait();
    } catch (const std::exception& e) {
        throw failure(what, messageOf(e));
    }
    blockingSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

void Communicator::allReduceSum(torch::Tensor& t, const std::string& what) {
    std::vector<torch::Tensor> ts{t};
    wait(step_->allreduce(ts), what);
}

void Communicator::allReduceMax(torch::Tensor& t, const std::string& what) {
    std::vector<torch::Tensor> ts{t};
    c10d::AllreduceOptions o;
    o.reduceOp = c10d::ReduceOp::MAX;
    wait(step_->allreduce(ts, o), what);
}

void Communicator::broadcast(std::vector<torch::Tensor>& tensors, const std::string& what) {
    for (auto& t : tensors) {
        std::vector<torch::Tensor> one{t};
        wait(step_->broadcast(one), what);
    }
}

std::vector<std::string> Communicator::hosts() {
    const std::string me = thisHost();
    try {
        store_->set("host/" + std::to_string(options_.rank), std::vector<uint8_t>(me.begin(), me.end()));
        std::vector<std::string> all;
        for (int r = 0; r < options_.worldSize; ++r) {
            const auto bytes = store_->get("host/" + std::to_string(r));
            all.emplace_back(bytes.begin(), bytes.end());
        }
        return all;
    } catch (const std::exception& e) {
        throw failure("exchanging host names", messageOf(e));
    }
}

}  // namespace parley::model
