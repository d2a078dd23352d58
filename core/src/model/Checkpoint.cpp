#include "model/Checkpoint.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "base/ZipRecordCheck.h"
#include "model/TensorChecksum.h"
#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"
#include "parley/base/FiniteCheck.h"

namespace parley::model {

namespace {

constexpr const char* kFormat = "parley-model/1";

torch::Tensor floatVector(const std::vector<float>& v) {
    return torch::from_blob(const_cast<float*>(v.data()), {int64_t(v.size())}, torch::kFloat32).clone();
}
std::vector<float> toFloats(const torch::Tensor& t) {
    auto c = t.to(torch::kFloat32).contiguous();
    return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}
torch::Tensor uintVector(const std::vector<std::uint32_t>& v) {
    auto t = torch::empty({int64_t(v.size())}, torch::kInt64);
    auto* p = t.data_ptr<int64_t>();
    for (std::size_t i = 0; i < v.size(); ++i) p[i] = v[i];
    return t;
}
std::vector<std::uint32_t> toUints(const torch::Tensor& t) {
    auto c = t.to(torch::kInt64).contiguous();
    std::vector<std::uint32_t> v(std::size_t(c.numel()));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::uint32_t(c.data_ptr<int64_t>()[i]);
    return v;
}

}  // namespace

std::string topologyFingerprint(const Mesh& mesh) {
    // FNV-1a over the face offsets and indices: equal faces, equal fingerprint.
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](std::uint32_t x) {
        for (int b = 0; b < 4; ++b) {
            h ^= (x >> (8 * b)) & 0xffu;
            h *= 1099511628211ull;
        }
    };
    mix(std::uint32_t(mesh.vertexCount()));
    for (auto x : mesh.faceStart) mix(x);
    for (auto x : mesh.faceVertices) mix(x);
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void saveCheckpoint(const std::string& path, const CheckpointWrite& what) {
    const CheckpointMeta& m = *what.meta;
    torch::serialize::OutputArchive archive;
    archive.write("format", c10::IValue(std::string(kFormat)));
    archive.write("config", c10::IValue(m.config.toJson().dump()));
    archive.write("epoch", c10::IValue(m.epoch));
    archive.write("step", c10::IValue(m.step));
    archive.write("norm_std", c10::IValue(double(m.normalisation.std)));
    archive.write("vertex_count", c10::IValue(m.vertexCount));
    archive.write("topology", c10::IValue(m.topology));
    archive.write("fps", c10::IValue(m.fps));
    archive.write("dataset", c10::IValue(m.dataset));
    archive.write("fp16", c10::IValue(what.fp16));
    // Every tensor that inference reads gets a checksum under the same name (see TensorChecksum.h).
    torch::serialize::OutputArchive checksums;
    auto meta = [&](const std::string& name, const torch::Tensor& t) {
        archive.write(name, t);
        checksums.write(name, c10::IValue(tensorChecksum(name, t)));
    };
    meta("norm_mean", torch::tensor({m.normalisation.mean[0], m.normalisation.mean[1], m.normalisation.mean[2]}));
    meta("template_positions", floatVector(m.templ.positions));
    meta("template_face_start", uintVector(m.templ.faceStart));
    meta("template_faces", uintVector(m.templ.faceVertices));
    meta("neutral_sigma", floatVector(m.neutralSigma));
    meta("neutral_mu", floatVector(m.neutralMu));

    torch::serialize::OutputArchive weights;
    torch::NoGradGuard guard;
    auto store = [&](const std::string& name, const torch::Tensor& t, bool buffer) {
        auto v = t.detach();
        if (what.fp16 && v.is_floating_point()) v = v.to(torch::kFloat16);
        weights.write(name, v, buffer);
        checksums.write("model." + name, c10::IValue(tensorChecksum(name, v)));
    };
    for (const auto& p : what.model->named_parameters()) store(p.key(), p.value(), false);
    for (const auto& b : what.model->named_buffers()) store(b.key(), b.value(), true);
    archive.write("model", weights);
    archive.write("checksums", checksums);

    if (what.optimizer && what.training) {
        torch::serialize::OutputArchive opt;
        what.optimizer->save(opt);
        archive.write("optimizer", opt);
        archive.write("rng", c10::IValue(what.training->rng));
        archive.write("torch_rng", what.training->torchRng);
        archive.write("permutation", torch::tensor(what.training->permutation, torch::kInt64));
        archive.write("position", c10::IValue(what.training->position));
    }

    std::ostringstream bytes;
    archive.save_to(bytes);
    writeFileAtomically(path, bytes.str());
}

CheckpointReader::CheckpointReader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open model checkpoint");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) throw Error(path, "empty file, not a Parley model checkpoint");
    // libtorch allocates each record at its claimed size; refuse claims the file cannot back.
    try {
        checkZipRecordSizes(path, bytes.data(), bytes.size());
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + " (not a Parley model checkpoint, or a damaged one)");
    }
    try {
        archive_.load_from(bytes.data(), bytes.size());
    } catch (const std::exception&) {
        throw Error(path, "not a Parley model checkpoint (corrupt or truncated file)");
    }
    try {
        c10::IValue v;
        if (!archive_.try_read("format", v) || !v.isString() || v.toStringRef() != kFormat)
            throw Error(path, "not a Parley model checkpoint (unknown format)");
        archive_.read("config", v);
        meta_.config = ModelConfig::fromJson(nlohmann::json::parse(v.toStringRef()));
        archive_.read("epoch", v);
        meta_.epoch = v.toInt();
        archive_.read("step", v);
        meta_.step = v.toInt();
        // Each tensor is read into a fresh handle: InputArchive::read into a defined tensor
        // calls set_(), which keeps the old dtype and reinterprets the bytes (int64 faces
        // read after float positions came back as zeros).
        // Checkpoints written before checksums existed (the first shipped model) have none and
        // still load; a file that has them must match every one.
        hasChecksums_ = archive_.try_read("checksums", checksums_);
        auto readTensor = [this](const char* key) {
            torch::Tensor fresh;
            archive_.read(key, fresh);
            verify(key, key, fresh);
            return fresh;
        };
        torch::Tensor t = readTensor("norm_mean");
        auto mean = toFloats(t);
        if (mean.size() != 3) throw Error(path, "bad normalisation statistics");
        for (int a = 0; a < 3; ++a) meta_.normalisation.mean[a] = mean[a];
        archive_.read("norm_std", v);
        meta_.normalisation.std = float(v.toDouble());
        archive_.read("vertex_count", v);
        meta_.vertexCount = v.toInt();
        archive_.read("topology", v);
        meta_.topology = v.toStringRef();
        archive_.read("fps", v);
        meta_.fps = v.toDouble();
        archive_.read("dataset", v);
        meta_.dataset = v.toStringRef();
        archive_.read("fp16", v);
        meta_.fp16 = v.toBool();
        t = readTensor("template_positions");
        meta_.templ.positions = toFloats(t);
        t = readTensor("template_face_start");
        meta_.templ.faceStart = toUints(t);
        t = readTensor("template_faces");
        meta_.templ.faceVertices = toUints(t);
        t = readTensor("neutral_sigma");
        meta_.neutralSigma = toFloats(t);
        t = readTensor("neutral_mu");
        meta_.neutralMu = toFloats(t);
    } catch (const Error&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(path, std::string("damaged Parley model checkpoint: ") + e.what());
    }
    requireFinite(path, meta_.templ.positions.data(), meta_.templ.positions.size(), "template positions");
    requireFinite(path, meta_.neutralSigma.data(), meta_.neutralSigma.size(), "neutral style statistics");
    requireFinite(path, meta_.neutralMu.data(), meta_.neutralMu.size(), "neutral style statistics");
    if (!std::isfinite(meta_.normalisation.std) || !(meta_.normalisation.std > 0) || !std::isfinite(meta_.fps) ||
        !(meta_.fps > 0))
        throw Error(path, "damaged Parley model checkpoint (normalisation or frame rate is not a positive number)");
    checkTemplateFaces();
    if (meta_.templ.vertexCount() != std::size_t(meta_.vertexCount) ||
        meta_.neutralSigma.size() != std::size_t(meta_.config.channels) ||
        meta_.neutralMu.size() != std::size_t(meta_.config.channels))
        throw Error(path, "inconsistent Parley model checkpoint (template or neutral style has the wrong size)");
}

void CheckpointReader::loadModel(FaceModelImpl& model) {
    torch::serialize::InputArchive weights;
    try {
        archive_.read("model", weights);
    } catch (const std::exception&) {
        throw Error(path_, "checkpoint has no model weights");
    }
    torch::NoGradGuard guard;
    auto fill = [&](const std::string& name, torch::Tensor& target, bool buffer) {
        torch::Tensor t;
        if (!weights.try_read(name, t, buffer)) throw Error(path_, "checkpoint lacks tensor '" + name + "'");
        if (t.sizes() != target.sizes())
            throw Error(path_, "tensor '" + name + "' has the wrong shape for this network");
        verify("model." + name, name, t);
        target.copy_(t);
    };
    for (auto& p : model.named_parameters()) fill(p.key(), p.value(), false);
    for (auto& b : model.named_buffers()) fill(b.key(), b.value(), true);
}

void CheckpointReader::verify(const std::string& key, const std::string& name, const torch::Tensor& t) {
    if (!hasChecksums_) return;
    c10::IValue stored;
    if (!checksums_.try_read(key, stored) || !stored.isInt())
        throw Error(path_, "damaged Parley model checkpoint: no checksum for tensor '" + name + "'");
    if (stored.toInt() != tensorChecksum(name, t))
        throw Error(path_, "damaged Parley model checkpoint: tensor '" + name +
                               "' does not match its checksum (the file was corrupted after it was written; "
                               "copy or download it again)");
}

// Faces index the template: a damaged index would read outside the vertices when rendering.
void CheckpointReader::checkTemplateFaces() const {
    const Mesh& m = meta_.templ;
    const bool startsOk = !m.faceStart.empty() && m.faceStart.front() == 0 &&
                          m.faceStart.back() == m.faceVertices.size() &&
                          std::is_sorted(m.faceStart.begin(), m.faceStart.end());
    const std::size_t n = m.vertexCount();
    const bool indicesOk =
        std::all_of(m.faceVertices.begin(), m.faceVertices.end(), [n](std::uint32_t v) { return v < n; });
    if (!(m.faceStart.empty() && m.faceVertices.empty()) && (!startsOk || !indicesOk))
        throw Error(path_, "damaged Parley model checkpoint (template faces index outside its vertices)");
}

bool CheckpointReader::hasTrainingState() {
    c10::IValue v;
    return archive_.try_read("rng", v);
}

void CheckpointReader::loadTraining(torch::optim::Optimizer& optimizer, TrainingState& state) {
    if (!hasTrainingState()) throw Error(path_, "checkpoint has no training state (an inference-only copy?)");
    torch::serialize::InputArchive opt;
    archive_.read("optimizer", opt);
    optimizer.load(opt);
    c10::IValue v;
    archive_.read("rng", v);
    state.rng = v.toStringRef();
    archive_.read("torch_rng", state.torchRng);
    torch::Tensor perm;
    archive_.read("permutation", perm);
    perm = perm.contiguous();
    state.permutation.assign(perm.data_ptr<int64_t>(), perm.data_ptr<int64_t>() + perm.numel());
    archive_.read("position", v);
    state.position = v.toInt();
}

FaceModel loadModel(const std::string& path, CheckpointMeta* metaOut, const std::string& hubertWeights) {
    CheckpointReader reader(path);
    FaceModel model(reader.meta().config, reader.meta().vertexCount, hubertWeights);
    reader.loadModel(*model);
    model->setFps(reader.meta().fps);
    model->eval();
    if (metaOut) *metaOut = reader.meta();
    return model;
}

}  // namespace parley::model
