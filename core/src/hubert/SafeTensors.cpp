// safetensors reader/writer. The header is untrusted input: every offset is checked against the
// file size and the dtype x shape byte count before anything is read.
#include "parley/hubert/SafeTensors.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "parley/base/AtomicFile.h"
#include "parley/base/ByteOrder.h"
#include "parley/base/Error.h"

namespace parley::hubert {
namespace {

// Real checkpoints have headers of a few hundred kB; anything near this is corrupt.
constexpr std::uint64_t kMaxHeaderBytes = 100ull * 1024 * 1024;

struct DTypeName {
    const char* name;
    TensorDType dtype;
};
constexpr DTypeName kDTypes[] = {{"F64", TensorDType::F64},   {"F32", TensorDType::F32}, {"F16", TensorDType::F16},
                                 {"BF16", TensorDType::BF16}, {"I64", TensorDType::I64}, {"I32", TensorDType::I32},
                                 {"I16", TensorDType::I16},   {"I8", TensorDType::I8},   {"U8", TensorDType::U8},
                                 {"BOOL", TensorDType::Bool}};

float halfToFloat(std::uint16_t h) {
    const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16;
    std::uint32_t exponent = (h >> 10) & 0x1fu;
    std::uint32_t mantissa = h & 0x3ffu;
    std::uint32_t bits;
    if (exponent == 0) {
        if (mantissa == 0) {
            bits = sign;
        } else {  // subnormal: renormalise
            exponent = 127 - 15 + 1;
            while ((mantissa & 0x400u) == 0) {
                mantissa <<= 1;
                --exponent;
            }
            mantissa &= 0x3ffu;
            bits = sign | (exponent << 23) | (mantissa << 13);
        }
    } else if (exponent == 0x1f) {
        bits = sign | 0x7f800000u | (mantissa << 13);
    } else {
        bits = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
    }
    float out;
    std::memcpy(&out, &bits, sizeof out);
    return out;
}

float bfloat16ToFloat(std::uint16_t b) {
    const std::uint32_t bits = std::uint32_t(b) << 16;
    float out;
    std::memcpy(&out, &bits, sizeof out);
    return out;
}

template <typename T>
T loadLittleEndian(const std::uint8_t* p) {
    return bytes::load<T>(p, false);
}

std::uint64_t checkedProduct(const std::vector<std::int64_t>& shape, std::uint64_t elementSize, bool& overflow) {
    std::uint64_t n = elementSize;
    overflow = false;
    for (auto d : shape) {
        if (d != 0 && n > std::numeric_limits<std::uint64_t>::max() / std::uint64_t(d)) overflow = true;
        n *= std::uint64_t(d);
    }
    return n;
}

}  // namespace

std::size_t dtypeSize(TensorDType dtype) {
    switch (dtype) {
        case TensorDType::F64:
        case TensorDType::I64: return 8;
        case TensorDType::F32:
        case TensorDType::I32: return 4;
        case TensorDType::F16:
        case TensorDType::BF16:
        case TensorDType::I16: return 2;
        case TensorDType::I8:
        case TensorDType::U8:
        case TensorDType::Bool: return 1;
    }
    return 1;
}

std::size_t SafeTensorInfo::elementCount() const {
    std::size_t n = 1;
    for (auto d : shape) n *= std::size_t(d);
    return n;
}

SafeTensorsFile::SafeTensorsFile(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error(path_, "cannot open safetensors file");
    std::error_code ec;
    const std::uint64_t fileSize = std::filesystem::file_size(path_, ec);
    if (ec) throw Error(path_, "cannot read file size: " + ec.message());
    if (fileSize < 8)
        throw Error(path_, "truncated safetensors file (" + std::to_string(fileSize) + " bytes, no header)");

    std::uint8_t lengthBytes[8];
    in.read(reinterpret_cast<char*>(lengthBytes), 8);
    const std::uint64_t headerLength = bytes::getU64(lengthBytes, false);
    if (headerLength == 0 || headerLength > kMaxHeaderBytes)
        throw Error(path_,
                    "corrupt safetensors header (declared header length " + std::to_string(headerLength) + " bytes)");
    if (8 + headerLength > fileSize)
        throw Error(path_, "truncated safetensors file (header needs " + std::to_string(headerLength) +
                               " bytes, file has " + std::to_string(fileSize - 8) + " after the length)");
    std::string headerText(headerLength, '\0');
    in.read(headerText.data(), std::streamsize(headerLength));
    if (!in) throw Error(path_, "cannot read safetensors header");
    dataStart_ = 8 + headerLength;
    const std::uint64_t dataSize = fileSize - dataStart_;

    nlohmann::json header;
    try {
        header = nlohmann::json::parse(headerText);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path_, std::string("corrupt safetensors header (not valid JSON: ") + e.what() + ")");
    }
    if (!header.is_object()) throw Error(path_, "corrupt safetensors header (JSON is not an object)");

    std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
    for (auto it = header.begin(); it != header.end(); ++it) {
        const std::string& name = it.key();
        const auto& entry = it.value();
        if (name == "__metadata__") {
            if (!entry.is_object()) throw Error(path_, "corrupt safetensors header (__metadata__ is not an object)");
            for (auto m = entry.begin(); m != entry.end(); ++m)
                if (m.value().is_string()) metadata_[m.key()] = m.value().get<std::string>();
            continue;
        }
        auto bad = [&](const std::string& what) {
            return Error(path_, "corrupt safetensors header: tensor '" + name + "' " + what);
        };
        if (!entry.is_object() || !entry.contains("dtype") || !entry.contains("shape") ||
            !entry.contains("data_offsets"))
            throw bad("needs dtype, shape and data_offsets");
        SafeTensorInfo info;
        info.name = name;
        if (!entry["dtype"].is_string()) throw bad("has a non-string dtype");
        info.dtypeName = entry["dtype"].get<std::string>();
        const auto* found = std::find_if(std::begin(kDTypes), std::end(kDTypes),
                                         [&](const DTypeName& d) { return info.dtypeName == d.name; });
        if (found == std::end(kDTypes)) throw bad("has unsupported dtype " + info.dtypeName);
        info.dtype = found->dtype;
        if (!entry["shape"].is_array()) throw bad("has a shape that is not a list");
        for (const auto& d : entry["shape"]) {
            if (!d.is_number_integer() || d.get<std::int64_t>() < 0)
                throw bad("has a negative or non-integer dimension");
            info.shape.push_back(d.get<std::int64_t>());
        }
        const auto& offsets = entry["data_offsets"];
        if (!offsets.is_array() || offsets.size() != 2 || !offsets[0].is_number_unsigned() ||
            !offsets[1].is_number_unsigned())
            throw bad("needs data_offsets [begin, end] of non-negative integers");
        info.begin = offsets[0].get<std::uint64_t>();
        info.end = offsets[1].get<std::uint64_t>();
        if (info.end < info.begin) throw bad("has data_offsets that end before they begin");
        bool overflow = false;
        const std::uint64_t expected = checkedProduct(info.shape, dtypeSize(info.dtype), overflow);
        if (overflow || info.end - info.begin != expected)
            throw bad("holds " + std::to_string(info.end - info.begin) + " bytes but " + info.dtypeName +
                      " of its shape needs " + std::to_string(expected));
        if (info.end > dataSize)
            throw Error(path_, "truncated safetensors file: tensor '" + name + "' ends at byte " +
                                   std::to_string(info.end) + " of the data but the file holds only " +
                                   std::to_string(dataSize));
        if (info.end > info.begin) ranges.emplace_back(info.begin, info.end);
        tensors_.emplace(name, std::move(info));
    }
    std::sort(ranges.begin(), ranges.end());
    for (std::size_t i = 1; i < ranges.size(); ++i)
        if (ranges[i].first < ranges[i - 1].second)
            throw Error(path_, "corrupt safetensors header: two tensors' data_offsets overlap");
}

const SafeTensorInfo& SafeTensorsFile::info(const std::string& name) const {
    auto it = tensors_.find(name);
    if (it == tensors_.end()) throw Error(path_, "no tensor named '" + name + "'");
    return it->second;
}

std::vector<std::uint8_t> SafeTensorsFile::readRaw(const std::string& name) const {
    const auto& t = info(name);
    std::vector<std::uint8_t> bytes(t.end - t.begin);
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error(path_, "cannot reopen safetensors file");
    in.seekg(std::streamoff(dataStart_ + t.begin));
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!in || std::size_t(in.gcount()) != bytes.size()) throw Error(path_, "truncated data for tensor '" + name + "'");
    return bytes;
}

std::vector<float> SafeTensorsFile::readFloat(const std::string& name) const {
    const auto& t = info(name);
    const auto bytes = readRaw(name);
    const std::size_t n = t.elementCount();
    std::vector<float> out(n);
    const std::uint8_t* p = bytes.data();
    const std::size_t step = dtypeSize(t.dtype);
    for (std::size_t i = 0; i < n; ++i, p += step) {
        switch (t.dtype) {
            case TensorDType::F64: out[i] = float(loadLittleEndian<double>(p)); break;
            case TensorDType::F32: out[i] = loadLittleEndian<float>(p); break;
            case TensorDType::F16: out[i] = halfToFloat(loadLittleEndian<std::uint16_t>(p)); break;
            case TensorDType::BF16: out[i] = bfloat16ToFloat(loadLittleEndian<std::uint16_t>(p)); break;
            case TensorDType::I64: out[i] = float(loadLittleEndian<std::int64_t>(p)); break;
            case TensorDType::I32: out[i] = float(loadLittleEndian<std::int32_t>(p)); break;
            case TensorDType::I16: out[i] = float(loadLittleEndian<std::int16_t>(p)); break;
            case TensorDType::I8: out[i] = float(loadLittleEndian<std::int8_t>(p)); break;
            case TensorDType::U8:
            case TensorDType::Bool: out[i] = float(*p); break;
        }
    }
    return out;
}

void writeSafeTensors(const std::string& path, const std::vector<SafeTensorToWrite>& tensors,
                      const std::map<std::string, std::string>& metadata) {
    nlohmann::json header = nlohmann::json::object();
    if (!metadata.empty()) header["__metadata__"] = metadata;
    std::uint64_t offset = 0;
    for (const auto& t : tensors) {
        std::size_t n = 1;
        for (auto d : t.shape) n *= std::size_t(d);
        if (n != t.data.size())
            throw Error(path, "tensor '" + t.name + "' has " + std::to_string(t.data.size()) +
                                  " values but its shape needs " + std::to_string(n));
        header[t.name] = {{"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + 4 * n}}};
        offset += 4 * n;
    }
    std::string text = header.dump();
    while ((8 + text.size()) % 8 != 0) text.push_back(' ');  // keep the data 8-byte aligned
    AtomicFile file(path);
    std::uint8_t length[8];
    for (int i = 0; i < 8; ++i) length[i] = std::uint8_t((std::uint64_t(text.size()) >> (8 * i)) & 0xffu);
    file.write(length, 8);
    file.write(text);
    for (const auto& t : tensors) file.write(t.data.data(), t.data.size() * sizeof(float));
    file.commit();
}

}  // namespace parley::hubert
