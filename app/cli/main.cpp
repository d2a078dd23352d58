// parley-cli: the command-line face of Parley's core. Every verb prints its own --help;
// errors go to stderr naming the file and the problem, with exit status 1 (2 for usage errors).
#include <algorithm>
#include <iostream>
#include <set>
#include <string>

#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/base/RuntimeTuning.h"

namespace {

void printOverview() {
    std::cout << "parley-cli - speech-driven 3D face animation (Parley " PARLEY_VERSION
                 ")\n\n"
                 "usage: parley-cli VERB [OPTIONS]\n\nverbs:\n";
    const auto commands = parley::cli::CommandRegistry::instance().sorted();
    std::size_t width = 0;
    for (const auto* c : commands) width = std::max(width, c->name.size());
    for (const auto* c : commands)
        std::cout << "  " << c->name << std::string(width + 2 - c->name.size(), ' ') << c->summary << "\n";
    std::cout << "\nRun 'parley-cli VERB --help' for the options of one verb.\n";
}

}  // namespace

int main(int argc, char** argv) {
    // Verbs that run for minutes start again with their runtimes tuned (RuntimeTuning.h: passive
    // OpenMP waits, OpenBLAS's AVX-512 kernels). One-shot verbs (animate a line) skip the second
    // start-up, which costs them more (0.6 s) than it saves (docs/model-evaluation.md#speed).
    static const std::set<std::string> kLongRunning = {
        "train", "eval", "eval-speech", "bench", "bench-hubert", "bench-character", "features"};
    if (argc >= 2 && kLongRunning.count(argv[1])) parley::relaunchWithTunedRuntimes(argv);
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
        std::string(argv[1]) == "help") {
        printOverview();
        return argc < 2 ? 2 : 0;
    }
    if (std::string(argv[1]) == "--version") {
        std::cout << "parley-cli " PARLEY_VERSION "\n";
        return 0;
    }
    const auto* command = parley::cli::CommandRegistry::instance().find(argv[1]);
    if (!command) {
        std::cerr << "parley-cli: unknown verb '" << argv[1] << "' (see parley-cli --help)\n";
        return 2;
    }
    parley::cli::Arguments args(std::vector<std::string>(argv + 2, argv + argc));
    if (args.helpRequested()) {
        std::cout << command->usage << "\n";
        return 0;
    }
    try {
        return command->run(args);
    } catch (const parley::Cancelled&) {
        std::cerr << "parley-cli " << command->name << ": cancelled\n";
        return 130;
    } catch (const std::exception& e) {
        std::cerr << "parley-cli " << command->name << ": error: " << e.what() << "\n";
        return 1;
    }
}
