#include "TerminalProgress.h"

#include <csignal>
#include <iostream>

namespace parley::cli {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void onTerminalInterrupt(int) { interrupted.store(true); }

}  // namespace

TerminalProgress::TerminalProgress(std::string label, bool quiet) : label_(std::move(label)) {
    interrupted.store(false);
    std::signal(SIGINT, onTerminalInterrupt);
    std::signal(SIGTERM, onTerminalInterrupt);
    Progress::Sink sink;
    if (!quiet)
        sink = [this](double fraction, const std::string& message) {
            const int percent = int(100 * fraction);
            if (percent == lastPercent_) return;
            lastPercent_ = percent;
            printed_ = true;
            std::cerr << "\r" << label_ << ": " << percent << "% " << message << "\033[K" << std::flush;
        };
    progress_ = Progress(sink, &interrupted);
}

TerminalProgress::~TerminalProgress() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (printed_) std::cerr << "\n";
}

}  // namespace parley::cli
