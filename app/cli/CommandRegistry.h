#pragma once
// The verbs of parley-cli. Each verb lives in commands/<Verb>Command.cpp and registers itself
// with a static ParleyCommand object, so main() needs no list of them.
#include <functional>
#include <string>
#include <vector>

#include "Arguments.h"

namespace parley::cli {

struct Command {
    std::string name;
    std::string summary;  // one line for `parley-cli --help`
    std::string usage;    // the full text for `parley-cli VERB --help`
    std::function<int(Arguments&)> run;
};

class CommandRegistry {
public:
    static CommandRegistry& instance();
    void add(Command command);
    const Command* find(const std::string& name) const;
    std::vector<const Command*> sorted() const;

private:
    std::vector<Command> commands_;
};

struct RegisterCommand {
    explicit RegisterCommand(Command command) { CommandRegistry::instance().add(std::move(command)); }
};

}  // namespace parley::cli
