#pragma once
// --nproc N for a verb: starts N copies of `parley-cli VERB ...` (without --nproc) as the local
// ranks of a data-parallel job, each with its share of the cores unless --threads is given, and
// reports the first rank that failed. Ctrl-C reaches every rank (one process group); SIGTERM to
// this process is passed on to them.
#include <functional>
#include <string>
#include <vector>

#include "Arguments.h"

namespace parley::cli {

struct LocalRanksRun {
    int exitCode = 0;  // 0, 130 (stopped) or the failed rank's
};

// `arguments`: the verb's, for every rank (the caller's own without --nproc). Throws
// parley::Error when a rank failed, naming it (and how: exit status or signal). `onStarted` is
// told each rank's pid (besides the line on stderr).
LocalRanksRun runLocalRanks(const std::string& verb, const std::vector<std::string>& arguments, int processes,
                            const std::function<void(int rank, int pid)>& onStarted = {});

// The compute threads for this process: --threads when given, else its share of the cores among
// the ranks of this machine (LOCAL_WORLD_SIZE, as torchrun sets it).
int threadsForRank(int threadsOption);

}  // namespace parley::cli
