// libFuzzer target for the zip directory check run before libtorch opens a checkpoint or a
// torch.save file (end record, zip64 locator and record, directory entries, zip64 extra fields).
// The in-memory and the on-disk variants must agree.
#include "FuzzInput.h"
#include "base/ZipRecordCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "input.parleymodel");
    bool memoryOk = true, diskOk = true;
    try {
        checkZipRecordSizes(path, reinterpret_cast<const char*>(data), size);
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
        memoryOk = false;
    }
    try {
        checkZipRecordSizes(path);
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
        diskOk = false;
    }
    fuzz::require(memoryOk == diskOk, "the in-memory and the on-disk checks agree");
    return 0;
}
