#include <cstdlib>
#include <string>

#include "parley/model/Distributed.h"

namespace parley::model {

namespace {

// An integer variable of torchrun's; `fallback` when unset.
int intVariable(const char* name, int fallback, int minimum) {
    const char* text = std::getenv(name);
    if (!text || !*text) return fallback;
    const std::string s(text);
    if (s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9 || std::stoi(s) < minimum)
        throw Error(std::string("environment variable ") + name + "='" + s + "': expected an integer of at least " +
                    std::to_string(minimum));
    return std::stoi(s);
}

}  // namespace

DistributedOptions distributedFromEnvironment() {
    DistributedOptions o;
    o.worldSize = intVariable("WORLD_SIZE", 1, 1);
    if (o.worldSize == 1) return o;
    o.rank = intVariable("RANK", -1, 0);
    if (o.rank < 0) throw Error("environment variable WORLD_SIZE is set but RANK is not (start ranks with torchrun)");
    if (o.rank >= o.worldSize)
        throw Error("environment variable RANK=" + std::to_string(o.rank) +
                    " is not below WORLD_SIZE=" + std::to_string(o.worldSize));
    o.localRank = intVariable("LOCAL_RANK", 0, 0);
    o.localWorldSize = intVariable("LOCAL_WORLD_SIZE", 1, 1);
    if (const char* addr = std::getenv("MASTER_ADDR"); addr && *addr) o.masterAddr = addr;
    o.masterPort = intVariable("MASTER_PORT", o.masterPort, 1);
    if (o.masterPort > 65535)
        throw Error("environment variable MASTER_PORT=" + std::to_string(o.masterPort) + " is not a TCP port");
    return o;
}

}  // namespace parley::model
