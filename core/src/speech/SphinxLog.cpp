#include "SphinxLog.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>

#include <sphinxbase/err.h>

namespace parley::speech::detail {

namespace {

struct LogState {
    std::mutex mutex;
    std::deque<std::string> errors;
    FILE* file = nullptr;
};

LogState& state() {
    static LogState s;
    return s;
}

void onLog(void*, err_lvl_t level, const char* format, ...) {
    char line[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    LogState& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.file) std::fputs(line, s.file);
    if (level != ERR_ERROR && level != ERR_FATAL) return;
    std::string text(line);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    s.errors.push_back(text);
    if (s.errors.size() > 4) s.errors.pop_front();  // the last ones say what finally failed
}

}  // namespace

void installSphinxLog() {
    static std::once_flag once;
    std::call_once(once, [] {
        LogState& s = state();
        if (const char* path = std::getenv("PARLEY_POCKETSPHINX_LOG"); path && *path) s.file = std::fopen(path, "a");
        // No log FILE first: sphinxbase also writes some things (the configuration table)
        // straight to it, past any callback.
        err_set_logfp(nullptr);
        err_set_callback(onLog, nullptr);
    });
}

std::string takeSphinxErrors() {
    LogState& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    std::string out;
    for (const auto& e : s.errors) out += (out.empty() ? "" : "; ") + e;
    s.errors.clear();
    return out;
}

}  // namespace parley::speech::detail
