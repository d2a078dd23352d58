#pragma once
// torch.save files and Parley checkpoints are zip archives, and libtorch's reader allocates each
// record at the size the central directory claims before reading a byte of it. A few hundred
// bytes of hostile directory can so ask for terabytes. This walks the directory first (without
// libtorch) and refuses records that could not fit in the file.
#include <cstddef>
#include <string>

namespace parley {

// Throws parley::Error(path, ...) when the zip's central directory is unreadable or any record
// claims more bytes than the file could hold. `data`/`size`: the whole file in memory.
void checkZipRecordSizes(const std::string& path, const char* data, std::size_t size);

// The same, reading only the file's tail and central directory from disk.
void checkZipRecordSizes(const std::string& path);

}  // namespace parley
