#include "Arguments.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "parley/base/Error.h"

namespace parley::cli {

void Arguments::ensureUsed() {
    if (used_.size() != args_.size()) used_.assign(args_.size(), false);
}

bool Arguments::helpRequested() const {
    for (const auto& a : args_)
        if (a == "--help" || a == "-h") return true;
    return false;
}

bool Arguments::flag(const std::string& name) {
    ensureUsed();
    bool found = false;
    for (std::size_t i = 0; i < args_.size(); ++i)
        if (!used_[i] && args_[i] == "--" + name) used_[i] = found = true;
    return found;
}

std::vector<std::string> Arguments::repeated(const std::string& name) {
    ensureUsed();
    std::vector<std::string> values;
    const std::string key = "--" + name, keyEq = key + "=";
    for (std::size_t i = 0; i < args_.size(); ++i) {
        if (used_[i]) continue;
        if (args_[i] == key) {
            if (i + 1 >= args_.size()) throw Error("option " + key + " needs a value");
            used_[i] = used_[i + 1] = true;
            values.push_back(args_[i + 1]);
            ++i;
        } else if (args_[i].rfind(keyEq, 0) == 0) {
            used_[i] = true;
            values.push_back(args_[i].substr(keyEq.size()));
        }
    }
    return values;
}

std::vector<std::string> Arguments::without(const std::string& name) const {
    std::vector<std::string> out;
    const std::string key = "--" + name, keyEq = key + "=";
    for (std::size_t i = 0; i < args_.size(); ++i) {
        if (args_[i] == key) ++i;
        else if (args_[i].rfind(keyEq, 0) != 0) out.push_back(args_[i]);
    }
    return out;
}

std::optional<std::string> Arguments::option(const std::string& name) {
    auto values = repeated(name);
    if (values.empty()) return std::nullopt;
    if (values.size() > 1) throw Error("option --" + name + " given more than once");
    return values.front();
}

std::string Arguments::option(const std::string& name, const std::string& fallback) {
    auto v = option(name);
    return v ? *v : fallback;
}

std::string Arguments::required(const std::string& name) {
    auto v = option(name);
    if (!v) throw Error("missing required option --" + name);
    return *v;
}

namespace {

double toNumber(const std::string& name, const std::string& v) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0') throw Error("option --" + name + " expects a number, got '" + v + "'");
    // strtod reads "nan" and "inf"; no option of Parley means either.
    if (!std::isfinite(d)) throw Error("option --" + name + " expects a finite number, got '" + v + "'");
    return d;
}

long toInteger(const std::string& name, const std::string& v) {
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0') throw Error("option --" + name + " expects an integer, got '" + v + "'");
    if (errno == ERANGE) throw Error("option --" + name + " is out of range: " + v);
    return n;
}

}  // namespace

double Arguments::number(const std::string& name, double fallback) {
    auto v = option(name);
    return v ? toNumber(name, *v) : fallback;
}

std::vector<double> Arguments::numbers(const std::string& name, const std::vector<double>& fallback) {
    auto v = option(name);
    if (!v) return fallback;
    std::vector<double> out;
    std::size_t from = 0;
    for (;;) {
        const auto comma = v->find(',', from);
        out.push_back(toNumber(name, v->substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
        if (comma == std::string::npos) return out;
        from = comma + 1;
    }
}

long Arguments::integer(const std::string& name, long fallback) {
    auto v = option(name);
    return v ? toInteger(name, *v) : fallback;
}

long Arguments::atLeast(const std::string& name, long fallback, long minimum) {
    auto v = option(name);
    if (!v) return fallback;
    const long n = toInteger(name, *v);
    if (n < minimum) throw Error("option --" + name + " must be at least " + std::to_string(minimum) + ", got " + *v);
    // Counts are kept in an int by most callers: refuse what would wrap there.
    if (n > 2147483647L) throw Error("option --" + name + " is out of range: " + *v);
    return n;
}

double Arguments::positive(const std::string& name, double fallback) {
    auto v = option(name);
    if (!v) return fallback;
    const double d = toNumber(name, *v);
    if (!(d > 0)) throw Error("option --" + name + " must be greater than 0, got " + *v);
    return d;
}

int Arguments::threads(const std::string& name) {
    const long n = atLeast(name, 0, 1);
    const long hardware = long(std::max(1u, std::thread::hardware_concurrency()));
    if (n > hardware) {
        std::cerr << "note: --" << name << " " << n << " is more than this machine's " << hardware
                  << " hardware threads; using " << hardware << "\n";
        return int(hardware);
    }
    return int(n);
}

std::vector<std::string> Arguments::positionals() {
    ensureUsed();
    std::vector<std::string> out;
    for (std::size_t i = 0; i < args_.size(); ++i) {
        if (used_[i]) continue;
        if (args_[i].size() > 1 && args_[i][0] == '-' && args_[i] != "-") continue;
        used_[i] = true;
        out.push_back(args_[i]);
    }
    return out;
}

std::string Arguments::subcommand() {
    ensureUsed();
    if (args_.empty() || used_[0] || (args_[0].size() > 1 && args_[0][0] == '-')) return {};
    used_[0] = true;
    return args_[0];
}

void Arguments::finish() {
    ensureUsed();
    for (std::size_t i = 0; i < args_.size(); ++i)
        if (!used_[i]) throw Error("unknown argument '" + args_[i] + "' (see --help)");
}

}  // namespace parley::cli
