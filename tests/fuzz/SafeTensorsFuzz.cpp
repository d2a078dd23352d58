// libFuzzer target for the safetensors reader (HuBERT weights): the length prefix, the JSON header
// with its dtypes, shapes and data_offsets, then every tensor converted to float32. Torch-free.
#include "FuzzInput.h"
#include "parley/hubert/SafeTensors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "input.safetensors");
    try {
        const hubert::SafeTensorsFile file(path);
        for (const auto& [name, info] : file.tensors()) {
            fuzz::require(info.end - info.begin == info.elementCount() * hubert::dtypeSize(info.dtype),
                          "a tensor's byte range matches dtype x shape");
            fuzz::require(file.readRaw(name).size() == info.end - info.begin, "raw bytes match the range");
            fuzz::require(file.readFloat(name).size() == info.elementCount(), "one float per element");
        }
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
