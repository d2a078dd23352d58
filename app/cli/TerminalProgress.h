#pragma once
// Progress of a long CLI job on stderr (one updating line), cancelled by Ctrl-C or SIGTERM: the
// handler only sets a flag the job polls, so the job unwinds cleanly and writes nothing partial.
#include <atomic>
#include <string>

#include "parley/base/Progress.h"

namespace parley::cli {

class TerminalProgress {
public:
    explicit TerminalProgress(std::string label, bool quiet = false);  // installs the signal handlers
    ~TerminalProgress();                                               // restores them, ends the line
    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;

    const Progress& progress() const { return progress_; }

private:
    std::string label_;
    Progress progress_;
    int lastPercent_ = -1;
    bool printed_ = false;
};

}  // namespace parley::cli
