#include "base/SndfileOpen.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"

namespace parley {

SndfilePtr openForReading(const std::string& path, SF_INFO& info) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw Error(path, "no such file");
    if (std::filesystem::is_directory(path, ec)) throw Error(path, "is a folder, not an audio file");
    info = SF_INFO{};
    SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
    if (!file) {
        if (!std::ifstream(path, std::ios::binary)) throw Error(path, "cannot open for reading (permission denied?)");
        // libsndfile's own text for a file it cannot parse is sometimes "file does not exist",
        // which misleads when it plainly does; say what the code means instead.
        const int code = sf_error(nullptr);
        const std::string detail = sf_strerror(nullptr);
        const std::string reason = code == SF_ERR_UNRECOGNISED_FORMAT    ? "format not recognised"
                                   : code == SF_ERR_MALFORMED_FILE       ? "malformed file"
                                   : code == SF_ERR_UNSUPPORTED_ENCODING ? "unsupported encoding"
                                   : detail.find("not exist") != std::string::npos
                                       ? "format not recognised or file corrupt"
                                       : "format not recognised or file corrupt: " + detail;
        throw Error(path, "not a readable audio file (" + reason + ")");
    }
    if (info.channels <= 0 || info.samplerate <= 0) {
        sf_close(file);
        throw Error(path, "audio header has no channels or no sample rate");
    }
    return SndfilePtr(file);
}

void requireFiniteAudio(const std::string& path, const float* data, std::size_t count, std::size_t framesBefore,
                        int channels, int sampleRate) {
    const std::size_t bad = firstNonFinite(data, count);
    if (bad == count) return;
    const auto c = static_cast<std::size_t>(channels);
    const std::size_t at = framesBefore * c + bad;
    char buf[200];
    std::snprintf(buf, sizeof buf, "audio sample %zu (channel %zu, at %.3f s) is not a finite number", at / c, at % c,
                  double(at / c) / sampleRate);
    throw Error(path, buf);
}

}  // namespace parley
