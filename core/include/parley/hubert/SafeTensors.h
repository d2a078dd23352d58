#pragma once
// A reader for the safetensors format: an 8-byte little-endian header length N, N bytes of JSON
// {"name": {"dtype": "F32", "shape": [..], "data_offsets": [begin, end]}, "__metadata__": {..}},
// then the raw little-endian tensor bytes (offsets relative to the end of the header).
// Torch-free. Every structural problem (truncated file, bad JSON, overlapping or out-of-range
// offsets, a byte count that disagrees with dtype x shape) throws parley::Error naming the file.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace parley::hubert {

enum class TensorDType { F64, F32, F16, BF16, I64, I32, I16, I8, U8, Bool };

struct SafeTensorInfo {
    std::string name;
    TensorDType dtype = TensorDType::F32;
    std::string dtypeName;  // as written: "F32", "BF16", ...
    std::vector<std::int64_t> shape;
    std::uint64_t begin = 0;  // byte offsets into the data section
    std::uint64_t end = 0;
    std::size_t elementCount() const;
};

std::size_t dtypeSize(TensorDType dtype);

class SafeTensorsFile {
public:
    // Reads and validates the header; tensor data is read on demand.
    explicit SafeTensorsFile(std::string path);

    const std::string& path() const { return path_; }
    const std::map<std::string, SafeTensorInfo>& tensors() const { return tensors_; }
    const std::map<std::string, std::string>& metadata() const { return metadata_; }
    bool contains(const std::string& name) const { return tensors_.count(name) != 0; }
    const SafeTensorInfo& info(const std::string& name) const;  // throws naming the tensor

    // The tensor's raw little-endian bytes.
    std::vector<std::uint8_t> readRaw(const std::string& name) const;
    // The tensor converted to float32 (F64/F32/F16/BF16 and the integer types), C order.
    std::vector<float> readFloat(const std::string& name) const;

private:
    std::string path_;
    std::uint64_t dataStart_ = 0;
    std::map<std::string, SafeTensorInfo> tensors_;
    std::map<std::string, std::string> metadata_;
};

// Writes tensors (float32 data) in the safetensors layout; used by tests and tools. Atomic.
struct SafeTensorToWrite {
    std::string name;
    std::vector<std::int64_t> shape;
    std::vector<float> data;
};
void writeSafeTensors(const std::string& path, const std::vector<SafeTensorToWrite>& tensors,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace parley::hubert
