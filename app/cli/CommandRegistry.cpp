#include "CommandRegistry.h"

#include <algorithm>

namespace parley::cli {

CommandRegistry& CommandRegistry::instance() {
    static CommandRegistry registry;
    return registry;
}

void CommandRegistry::add(Command command) { commands_.push_back(std::move(command)); }

const Command* CommandRegistry::find(const std::string& name) const {
    for (const auto& c : commands_)
        if (c.name == name) return &c;
    return nullptr;
}

std::vector<const Command*> CommandRegistry::sorted() const {
    std::vector<const Command*> out;
    for (const auto& c : commands_) out.push_back(&c);
    std::sort(out.begin(), out.end(), [](auto a, auto b) { return a->name < b->name; });
    return out;
}

}  // namespace parley::cli
