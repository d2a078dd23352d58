// Stream writers of the single-file caches (.npy, .pc2, .mdd): the header first (every count is
// known up front), then the frames as they arrive, through one AtomicFile.
#include <limits>
#include <vector>

#include "NpyHeader.h"
#include "PointCacheLayout.h"
#include "SequenceSink.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"

namespace parley {
namespace {

void checkInt32(const std::string& path, std::size_t value, const char* what) {
    if (value > std::size_t(std::numeric_limits<std::int32_t>::max()))
        throw Error(path, std::string("too many ") + what + " for the format (" + std::to_string(value) + ")");
}

class CacheSink : public SequenceSink {
public:
    CacheSink(const std::string& path, std::string header, std::size_t vertices, bool bigEndian)
        : file_(path), vertices_(vertices), bigEndian_(bigEndian) {
        file_.write(header);
    }
    void append(const float* frames, std::size_t count) override {
        const std::size_t n = count * vertices_ * 3;
        if (bytes::hostIsBigEndian() == bigEndian_) return file_.write(frames, n * 4);  // the bulk of a cache: no copy
        buffer_.resize(n * 4);
        bytes::encodeF32(frames, n, bigEndian_, buffer_.data());
        file_.write(buffer_.data(), buffer_.size());
    }
    void commit() override { file_.commit(); }

private:
    AtomicFile file_;
    std::size_t vertices_;
    bool bigEndian_;
    std::vector<char> buffer_;
};

std::string pc2Header(const std::string& path, std::size_t frames, std::size_t vertices, float startFrame) {
    checkInt32(path, vertices, "points");
    checkInt32(path, frames, "frames");
    std::string h(pointcache::kPc2Magic, sizeof pointcache::kPc2Magic);
    bytes::putI32(h, 1, false);
    bytes::putI32(h, std::int32_t(vertices), false);
    bytes::putF32(h, startFrame, false);
    bytes::putF32(h, 1.0f, false);
    bytes::putI32(h, std::int32_t(frames), false);
    return h;
}

std::string mddHeader(const std::string& path, std::size_t frames, std::size_t vertices, double fps) {
    checkInt32(path, vertices, "points");
    checkInt32(path, frames, "frames");
    if (!(fps > 0)) throw Error(path, "MDD needs a positive frame rate");
    std::string h;
    bytes::putI32(h, std::int32_t(frames), true);
    bytes::putI32(h, std::int32_t(vertices), true);
    for (std::size_t t = 0; t < frames; ++t) bytes::putF32(h, float(double(t) / fps), true);
    return h;
}

}  // namespace

std::unique_ptr<SequenceSink> makeCacheSink(SequenceFormat format, const std::string& path, std::size_t frames,
                                            std::size_t vertices, double fps, float startFrame) {
    switch (format) {
        case SequenceFormat::Pc2:
            return std::make_unique<CacheSink>(path, pc2Header(path, frames, vertices, startFrame), vertices, false);
        case SequenceFormat::Mdd:
            return std::make_unique<CacheSink>(path, mddHeader(path, frames, vertices, fps), vertices, true);
        case SequenceFormat::Npy:
            return std::make_unique<CacheSink>(path, npy::fileHeader({frames, vertices * 3}), vertices, false);
        case SequenceFormat::ObjSequence: break;
    }
    throw Error(path, "not a single-file cache format");
}

}  // namespace parley
