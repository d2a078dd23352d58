#include "base/ZipRecordCheck.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "parley/base/Error.h"

namespace parley {
namespace {

constexpr std::uint32_t kEndOfDirectory = 0x06054b50;
constexpr std::uint32_t kZip64Locator = 0x07064b50;
constexpr std::uint32_t kZip64End = 0x06064b50;
constexpr std::uint32_t kDirectoryEntry = 0x02014b50;
constexpr std::size_t kMaxTail = 22 + 0xffff;  // end record + the longest archive comment
// Deflate cannot expand more than ~1032:1; a record claiming more than that is not deflate.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

std::uint64_t little(const unsigned char* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= std::uint64_t(p[i]) << (8 * i);
    return v;
}

// Random access to the file, either in memory or on disk.
class Source {
public:
    Source(const std::string& path, const char* data, std::size_t size) : path_(path), data_(data), size_(size) {}
    explicit Source(const std::string& path) : path_(path), in_(path, std::ios::binary) {
        if (!in_) throw Error(path, "cannot open for reading");
        in_.seekg(0, std::ios::end);
        size_ = static_cast<std::size_t>(in_.tellg());
    }
    std::size_t size() const { return size_; }
    std::vector<unsigned char> read(std::uint64_t offset, std::uint64_t length) {
        if (offset > size_ || length > size_ - offset)
            throw Error(path_, "corrupt zip archive: its directory points beyond the end of the file");
        std::vector<unsigned char> out(static_cast<std::size_t>(length));
        if (out.empty()) return out;  // an empty directory: memcpy must not get a null pointer
        if (data_) {
            std::memcpy(out.data(), data_ + offset, out.size());
        } else {
            in_.seekg(std::streamoff(offset));
            in_.read(reinterpret_cast<char*>(out.data()), std::streamsize(length));
            if (!in_) throw Error(path_, "read error in the zip directory");
        }
        return out;
    }

private:
    std::string path_;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    std::ifstream in_;
};

void check(const std::string& path, Source& file) {
    const std::size_t size = file.size();
    if (size < 22) throw Error(path, "not a zip archive (too short)");
    const std::size_t tailLength = std::min(size, kMaxTail);
    const std::vector<unsigned char> tail = file.read(size - tailLength, tailLength);
    std::size_t end = std::string::npos;
    for (std::size_t i = tailLength - 22 + 1; i-- > 0;)
        if (little(&tail[i], 4) == kEndOfDirectory) {
            end = i;
            break;
        }
    if (end == std::string::npos) throw Error(path, "not a zip archive (no end-of-directory record)");
    std::uint64_t entries = little(&tail[end + 10], 2);
    std::uint64_t directorySize = little(&tail[end + 12], 4);
    std::uint64_t directoryOffset = little(&tail[end + 16], 4);
    const std::uint64_t endAt = size - tailLength + end;
    if ((entries == 0xffff || directoryOffset == 0xffffffff || directorySize == 0xffffffff) && endAt >= 20) {
        const auto locator = file.read(endAt - 20, 20);
        if (little(locator.data(), 4) == kZip64Locator) {
            const auto record = file.read(little(&locator[8], 8), 56);
            if (little(record.data(), 4) != kZip64End) throw Error(path, "corrupt zip archive (bad zip64 record)");
            entries = little(&record[32], 8);
            directorySize = little(&record[40], 8);
            directoryOffset = little(&record[48], 8);
        }
    }
    // Each directory entry takes at least 46 bytes: the count cannot exceed what the directory holds.
    if (entries > directorySize / 46) throw Error(path, "corrupt zip archive (directory too small for its entries)");
    const std::vector<unsigned char> dir = file.read(directoryOffset, directorySize);
    std::size_t at = 0;
    for (std::uint64_t e = 0; e < entries; ++e) {
        if (at + 46 > dir.size() || little(&dir[at], 4) != kDirectoryEntry)
            throw Error(path, "corrupt zip archive (bad directory entry " + std::to_string(e) + ")");
        const unsigned method = unsigned(little(&dir[at + 10], 2));
        std::uint64_t compressed = little(&dir[at + 20], 4);
        std::uint64_t uncompressed = little(&dir[at + 24], 4);
        const std::size_t nameLength = std::size_t(little(&dir[at + 28], 2));
        const std::size_t extraLength = std::size_t(little(&dir[at + 30], 2));
        const std::size_t commentLength = std::size_t(little(&dir[at + 32], 2));
        std::uint64_t localOffset = little(&dir[at + 42], 4);
        if (at + 46 + nameLength + extraLength + commentLength > dir.size())
            throw Error(path, "corrupt zip archive (directory entry " + std::to_string(e) + " is cut off)");
        const std::string name(reinterpret_cast<const char*>(&dir[at + 46]), nameLength);
        // Zip64 sizes live in extra field 0x0001, in this order, for the fields set to 0xffffffff.
        for (std::size_t x = at + 46 + nameLength; x + 4 <= at + 46 + nameLength + extraLength;) {
            const unsigned id = unsigned(little(&dir[x], 2));
            const std::size_t length = std::size_t(little(&dir[x + 2], 2));
            std::size_t v = x + 4;
            const std::size_t stop = std::min(x + 4 + length, at + 46 + nameLength + extraLength);
            if (id == 1) {
                if (uncompressed == 0xffffffff && v + 8 <= stop) uncompressed = little(&dir[v], 8), v += 8;
                if (compressed == 0xffffffff && v + 8 <= stop) compressed = little(&dir[v], 8), v += 8;
                if (localOffset == 0xffffffff && v + 8 <= stop) localOffset = little(&dir[v], 8);
            }
            x += 4 + length;
        }
        const bool fits = localOffset <= size && compressed <= size - localOffset &&
                          (method == 0       ? uncompressed == compressed
                           : compressed == 0 ? uncompressed == 0
                                             : uncompressed / kMaxDeflateRatio <= compressed);
        if (!fits)
            throw Error(path, "corrupt zip archive: record '" + name + "' claims " + std::to_string(uncompressed) +
                                  " bytes, more than the " + std::to_string(size) + "-byte file can hold");
        at += 46 + nameLength + extraLength + commentLength;
    }
}

}  // namespace

void checkZipRecordSizes(const std::string& path, const char* data, std::size_t size) {
    Source source(path, data, size);
    check(path, source);
}

void checkZipRecordSizes(const std::string& path) {
    Source source(path);
    check(path, source);
}

}  // namespace parley
