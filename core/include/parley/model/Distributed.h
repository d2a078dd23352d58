#pragma once
// Data-parallel training across processes (and machines) on PyTorch's c10d: which rank this
// process is and where the rendezvous is, read from the environment torchrun sets. Torch-free.
#include <string>

#include "parley/base/Error.h"

namespace parley::model {

struct DistributedOptions {
    int rank = 0, worldSize = 1;
    int localRank = 0, localWorldSize = 1;  // among the ranks of this machine
    std::string masterAddr = "127.0.0.1";   // rank 0's host: it serves the TCPStore
    int masterPort = 29500;
    // A collective or the rendezvous that waits longer than this fails the run: a rank that hung
    // (or never started) ends it with an error instead of a silent wait. A rank that dies is
    // noticed at once, by its closed connections.
    double timeoutSeconds = 300;
    bool active() const { return worldSize > 1; }
};

// RANK, WORLD_SIZE, LOCAL_RANK, LOCAL_WORLD_SIZE, MASTER_ADDR, MASTER_PORT (torchrun's names);
// a single process when WORLD_SIZE is unset. Throws parley::Error naming a malformed variable.
DistributedOptions distributedFromEnvironment();

// A failure of the ranks' communication: a peer died or stopped answering within the timeout.
class DistributedError : public Error {
public:
    explicit DistributedError(const std::string& message) : Error(message) {}
};

}  // namespace parley::model
