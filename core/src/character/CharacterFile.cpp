#include "parley/character/CharacterFile.h"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "LandmarksJson.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley::character {
namespace {

using nlohmann::json;
constexpr const char* kMagic = "PARLEYCHAR";

std::uint32_t crcOf(const void* data, std::size_t bytes) {
    uLong crc = crc32(0L, Z_NULL, 0);
    const auto* p = static_cast<const Bytef*>(data);
    while (bytes > 0) {  // zlib takes 32-bit lengths
        const uInt chunk = uInt(std::min<std::size_t>(bytes, 1u << 30));
        crc = crc32(crc, p, chunk);
        p += chunk;
        bytes -= chunk;
    }
    return std::uint32_t(crc);
}

template <typename T>
const char* dtypeOf();
template <>
const char* dtypeOf<float>() {
    return "f4";
}
template <>
const char* dtypeOf<std::uint32_t>() {
    return "u4";
}
template <>
const char* dtypeOf<std::uint8_t>() {
    return "u1";
}

// Collects the arrays of the payload and their directory entries.
class PayloadWriter {
public:
    template <typename T>
    void add(const std::string& name, const std::vector<T>& values) {
        const std::size_t bytes = values.size() * sizeof(T);
        directory_[name] = {{"dtype", dtypeOf<T>()},
                            {"count", values.size()},
                            {"offset", payload_.size()},
                            {"crc32", crcOf(values.data(), bytes)}};
        payload_.append(reinterpret_cast<const char*>(values.data()), bytes);
        payload_.append((8 - payload_.size() % 8) % 8, '\0');  // keep every array 8-byte aligned
    }
    const json& directory() const { return directory_; }
    const std::string& payload() const { return payload_; }

private:
    json directory_ = json::object();
    std::string payload_;
};

class PayloadReader {
public:
    PayloadReader(const std::string& path, const json& directory, const char* payload, std::size_t bytes)
        : path_(path), directory_(directory), payload_(payload), bytes_(bytes) {}

    template <typename T>
    std::vector<T> get(const std::string& name, bool optional = false) const {
        if (!directory_.contains(name)) {
            if (optional) return {};
            throw Error(path_, "missing array '" + name + "'");
        }
        const json& e = directory_[name];
        // find(), not a const operator[]: a missing key there is undefined behaviour (found by fuzzing).
        auto isUnsigned = [&](const char* key) {
            const auto it = e.find(key);
            return it != e.end() && it->is_number_unsigned();
        };
        if (!e.is_object() || e.value("dtype", "") != dtypeOf<T>() || !isUnsigned("count") || !isUnsigned("offset") ||
            !isUnsigned("crc32"))
            throw Error(path_, "array '" + name + "' has a malformed directory entry");
        const std::uint64_t count = e["count"].get<std::uint64_t>(), offset = e["offset"].get<std::uint64_t>();
        // Checked against the file before anything is allocated.
        if (offset > bytes_ || count > (bytes_ - offset) / sizeof(T))
            throw Error(path_, "array '" + name + "' runs past the end of the file (truncated?)");
        std::vector<T> values(count);
        if (count > 0) std::memcpy(values.data(), payload_ + offset, count * sizeof(T));  // data() may be null
        if (crcOf(values.data(), count * sizeof(T)) != e["crc32"].get<std::uint32_t>())
            throw Error(path_, "array '" + name + "' is corrupt (checksum mismatch)");
        return values;
    }

private:
    const std::string& path_;
    const json& directory_;
    const char* payload_;
    std::size_t bytes_;
};

std::vector<std::uint8_t> motionBytes(const std::vector<PartMotion>& motion) {
    std::vector<std::uint8_t> out(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i) out[i] = std::uint8_t(motion[i]);
    return out;
}

json reportToJson(const FitReport& r) {
    json regions = json::array();
    for (const auto& g : r.regions)
        regions.push_back({{"region", g.region}, {"rms", g.rms}, {"max", g.max}, {"vertices", g.vertices}});
    return {{"regions", regions},      {"landmark_rms", r.landmarkRms}, {"unmatched", r.unmatched},
            {"head_size", r.headSize}, {"seconds", r.seconds},          {"iterations", r.iterations}};
}

FitReport reportFromJson(const json& j) {
    FitReport r;
    if (!j.is_object()) return r;
    for (const auto& g : j.value("regions", json::array()))
        r.regions.push_back(
            {g.value("region", ""), g.value("rms", 0.0), g.value("max", 0.0), g.value("vertices", std::size_t(0))});
    r.landmarkRms = j.value("landmark_rms", 0.0);
    r.unmatched = j.value("unmatched", std::size_t(0));
    r.headSize = j.value("head_size", 0.0);
    r.seconds = j.value("seconds", 0.0);
    r.iterations = j.value("iterations", 0);
    return r;
}

}  // namespace

void writeCharacter(const std::string& path, const CharacterBinding& b) {
    b.validate(path);
    const std::size_t nt = b.targetVertexCount();
    std::vector<std::uint32_t> triangle(nt);
    std::vector<float> bary(3 * nt), offset(nt), weight(nt);
    for (std::size_t v = 0; v < nt; ++v) {
        triangle[v] = b.bindings[v].triangle;
        for (int k = 0; k < 3; ++k) bary[3 * v + k] = b.bindings[v].barycentric[k];
        offset[v] = b.bindings[v].normalOffset;
        weight[v] = b.bindings[v].weight;
    }
    PayloadWriter payload;
    payload.add("target.positions", b.target.positions);
    payload.add("target.face_start", b.target.faceStart);
    payload.add("target.face_vertices", b.target.faceVertices);
    payload.add("target.uvs", b.target.uvs);
    payload.add("target.face_uvs", b.target.faceUvs);
    payload.add("target.face_group", b.target.faceGroup);
    payload.add("target.face_material", b.target.faceMaterial);
    payload.add("template.rest", b.sourceRest);
    payload.add("template.triangles", b.sourceTriangles);
    payload.add("template.registered", b.registered);
    payload.add("template.jaw_vertices", b.jawVertices);
    payload.add("binding.triangle", triangle);
    payload.add("binding.barycentric", bary);
    payload.add("binding.normal_offset", offset);
    payload.add("binding.weight", weight);
    payload.add("binding.motion", motionBytes(b.motion));
    payload.add("report.target_residual", b.report.targetResidual);

    json parts = json::array();
    for (const auto& p : b.parts)
        parts.push_back({{"name", p.name},
                         {"motion", int(p.motion)},
                         {"motion_name", partMotionName(p.motion)},
                         {"reason", p.reason},
                         {"vertices", p.vertices}});
    const auto& s = b.sourceToTarget;
    json header{
        {"format", "parleychar"},
        {"version", kCharacterFileVersion},
        {"model", {{"fingerprint", b.modelFingerprint}, {"template_vertices", b.sourceVertexCount()}}},
        {"target",
         {{"vertices", nt},
          {"faces", b.target.faceCount()},
          {"groups", b.target.groupNames},
          {"materials", b.target.materialNames},
          {"material_library", b.target.materialLibrary}}},
        {"transform",
         {{"scale", s.scale},
          {"rotation",
           {s.rotation(0, 0), s.rotation(0, 1), s.rotation(0, 2), s.rotation(1, 0), s.rotation(1, 1), s.rotation(1, 2),
            s.rotation(2, 0), s.rotation(2, 1), s.rotation(2, 2)}},
          {"translation", {s.translation.x(), s.translation.y(), s.translation.z()}}}},
        {"landmarks",
         {{"target", landmarksToJson(b.targetLandmarks)["landmarks"]},
          {"template", landmarksToJson(b.sourceLandmarks)["landmarks"]}}},
        {"parts", parts},
        {"report", reportToJson(b.report)},
        {"arrays", payload.directory()},
    };
    std::string text = header.dump(1);
    text.append((8 - (text.size() + 1) % 8) % 8, ' ');
    text += '\n';
    AtomicFile file(path);
    file.write(std::string(kMagic) + " " + std::to_string(kCharacterFileVersion) + " " + std::to_string(text.size()) +
               "\n");
    file.write(text);
    file.write(payload.payload());
    file.commit();
}

CharacterBinding readCharacter(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw Error(path, "cannot open character file");
    const std::streamoff size = in.tellg();
    in.seekg(0);
    std::string first;
    std::getline(in, first);
    char magic[16] = {0};
    int version = 0;
    unsigned long long headerBytes = 0;
    if (first.size() > 64 || std::sscanf(first.c_str(), "%15s %d %llu", magic, &version, &headerBytes) != 3 ||
        std::string(magic) != kMagic)
        throw Error(path, "not a Parley character file (.parleychar)");
    if (version > kCharacterFileVersion || version < 1)
        throw Error(path, "character file version " + std::to_string(version) +
                              " is not supported (this Parley reads up to " + std::to_string(kCharacterFileVersion) +
                              ")");
    const std::uint64_t start = first.size() + 1;
    // A file of one line (no newline after it) ends before its header starts (found by fuzzing:
    // the subtraction below wrapped around and a 2^64-byte header was allocated).
    if (start > std::uint64_t(size) || headerBytes > std::uint64_t(size) - start) throw Error(path, "truncated header");
    std::string headerText(headerBytes, '\0');
    in.read(headerText.data(), std::streamsize(headerBytes));
    const std::uint64_t payloadBytes = std::uint64_t(size) - start - headerBytes;
    std::string payload(payloadBytes, '\0');
    in.read(payload.data(), std::streamsize(payloadBytes));
    if (!in) throw Error(path, "could not read the whole file");
    json header;
    try {
        header = json::parse(headerText);
    } catch (const json::exception& e) {
        throw Error(path, std::string("corrupt header: ") + e.what());
    }
    try {
        const PayloadReader arrays(path, header.at("arrays"), payload.data(), payload.size());
        CharacterBinding b;
        b.modelFingerprint = header.at("model").value("fingerprint", "");
        const json& target = header.at("target");
        b.target.positions = arrays.get<float>("target.positions");
        b.target.faceStart = arrays.get<std::uint32_t>("target.face_start");
        b.target.faceVertices = arrays.get<std::uint32_t>("target.face_vertices");
        b.target.uvs = arrays.get<float>("target.uvs");
        b.target.faceUvs = arrays.get<std::uint32_t>("target.face_uvs");
        b.target.faceGroup = arrays.get<std::uint32_t>("target.face_group");
        b.target.faceMaterial = arrays.get<std::uint32_t>("target.face_material");
        b.target.groupNames = target.value("groups", std::vector<std::string>{});
        b.target.materialNames = target.value("materials", std::vector<std::string>{});
        b.target.materialLibrary = target.value("material_library", "");
        b.sourceRest = arrays.get<float>("template.rest");
        b.sourceTriangles = arrays.get<std::uint32_t>("template.triangles");
        b.registered = arrays.get<float>("template.registered");
        b.jawVertices = arrays.get<std::uint32_t>("template.jaw_vertices");
        const auto triangle = arrays.get<std::uint32_t>("binding.triangle");
        const auto bary = arrays.get<float>("binding.barycentric");
        const auto offset = arrays.get<float>("binding.normal_offset");
        const auto weight = arrays.get<float>("binding.weight");
        const auto motion = arrays.get<std::uint8_t>("binding.motion");
        const std::size_t nt = b.target.positions.size() / 3;
        if (triangle.size() != nt || bary.size() != 3 * nt || offset.size() != nt || weight.size() != nt ||
            motion.size() != nt)
            throw Error(path, "the binding arrays do not match the character's vertex count");
        b.bindings.resize(nt);
        b.motion.resize(nt);
        for (std::size_t v = 0; v < nt; ++v) {
            b.bindings[v].triangle = triangle[v];
            for (int k = 0; k < 3; ++k) b.bindings[v].barycentric[k] = bary[3 * v + k];
            b.bindings[v].normalOffset = offset[v];
            b.bindings[v].weight = weight[v];
            if (motion[v] > 2) throw Error(path, "vertex " + std::to_string(v) + " has an unknown part motion");
            b.motion[v] = PartMotion(motion[v]);
        }
        const json& t = header.at("transform");
        b.sourceToTarget.scale = t.at("scale").get<double>();
        for (int k = 0; k < 9; ++k) b.sourceToTarget.rotation(k / 3, k % 3) = t.at("rotation").at(k).get<double>();
        for (int k = 0; k < 3; ++k) b.sourceToTarget.translation[k] = t.at("translation").at(k).get<double>();
        b.targetLandmarks = landmarksFromJson({{"landmarks", header.at("landmarks").at("target")}}, path);
        b.sourceLandmarks = landmarksFromJson({{"landmarks", header.at("landmarks").at("template")}}, path);
        for (const auto& p : header.value("parts", json::array())) {
            const int m = p.value("motion", 0);
            if (m < 0 || m > 2) throw Error(path, "a part has an unknown motion");
            b.parts.push_back(
                {p.value("name", ""), PartMotion(m), p.value("reason", ""), p.value("vertices", std::size_t(0))});
        }
        b.report = reportFromJson(header.value("report", json::object()));
        b.report.targetResidual = arrays.get<float>("report.target_residual", true);
        if (!(b.sourceToTarget.scale > 0) || !std::isfinite(b.sourceToTarget.scale))
            throw Error(path, "the transform's scale is not positive");
        b.validate(path);
        return b;
    } catch (const json::exception& e) {
        throw Error(path, std::string("malformed header: ") + e.what());
    }
}

}  // namespace parley::character
