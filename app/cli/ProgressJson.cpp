#include "ProgressJson.h"

#include <unistd.h>

#include <cerrno>

namespace parley::cli {

void writeJsonLine(const nlohmann::json& record) {
    // Invalid UTF-8 in a message (a file name) is replaced, never a throw in the middle of a run.
    const std::string line = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    // One write() of a line shorter than PIPE_BUF is atomic on a pipe; longer ones (never written
    // here in practice) may interleave but still arrive whole.
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(STDOUT_FILENO, line.data() + done, line.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // the reader went away
        done += std::size_t(n);
    }
}

}  // namespace parley::cli
