#pragma once
// A small strict argument parser: `--name value`, `--name=value`, repeatable options, flags and
// positionals. Unknown or unused options are an error, so a typo never silently does nothing.
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace parley::cli {

class Arguments {
public:
    explicit Arguments(std::vector<std::string> args) : args_(std::move(args)) {}

    bool flag(const std::string& name);                          // --name
    std::optional<std::string> option(const std::string& name);  // --name VALUE
    std::string option(const std::string& name, const std::string& fallback);
    std::string required(const std::string& name);  // throws if absent
    double number(const std::string& name, double fallback);
    // --name A,B,...: comma-separated finite numbers, each checked like number(); the fallback
    // when absent.
    std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback);
    long integer(const std::string& name, long fallback);
    // An integer that must be at least `minimum` when given (--epochs -1 is a mistake, not "the
    // default"); the fallback is returned untouched when the option is absent.
    long atLeast(const std::string& name, long fallback, long minimum);
    // A number that must be > 0 when given (--fps 0); the fallback when absent.
    double positive(const std::string& name, double fallback);
    // --threads N (or the given name): 0 when absent (all cores); below 1 is an error, and more
    // than the hardware's threads is capped there with a note on stderr, since creating tens of
    // thousands of compute threads only hangs the machine.
    int threads(const std::string& name = "threads");
    std::vector<std::string> repeated(const std::string& name);  // --name A --name B
    std::vector<std::string> positionals();                      // after options are taken
    // The first argument when it is a word (not an option): a verb's sub-verb, e.g. "fit" in
    // `parley-cli character fit ...`; empty when there is none.
    std::string subcommand();
    // Every argument as given, without --name VALUE / --name=VALUE (to start copies of the verb,
    // e.g. the ranks of --nproc, without it).
    std::vector<std::string> without(const std::string& name) const;
    // Call after taking everything: throws parley::Error naming any argument nobody asked for.
    void finish();
    bool helpRequested() const;

private:
    std::vector<std::string> args_;
    std::vector<bool> used_;
    void ensureUsed();
};

}  // namespace parley::cli
