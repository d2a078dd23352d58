#include "base/DatasetLoader.h"

#include <algorithm>
#include <map>
#include <set>

#include "base/DatasetFiles.h"
#include "parley/base/Error.h"
#include "parley/base/MeshFaces.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"

namespace parley {
namespace fs = std::filesystem;
using datasets::isAudioFile;
using datasets::isMeshFile;
using datasets::sortedEntries;

namespace {

bool isBiwiSubject(const std::string& s) {
    static const std::set<std::string> kBiwi = {"F1", "F2", "F3", "F4", "F5", "F6", "F7",
                                                "F8", "M1", "M2", "M3", "M4", "M5", "M6"};
    return kBiwi.count(s) > 0;
}

bool isVocasetSubject(const std::string& s) { return s.rfind("FaceTalk_", 0) == 0; }

bool isNpy(const fs::path& p) { return p.extension() == ".npy"; }

}  // namespace

DatasetLoader::DatasetLoader(const std::string& root, const DatasetOptions& options) : root_(root), options_(options) {
    data_.root_ = root;
}

std::string DatasetLoader::relative(const fs::path& p) const { return p.lexically_relative(root_).string(); }

Dataset DatasetLoader::load() {
    std::error_code ec;
    if (!fs::exists(root_, ec)) throw Error(root_.string(), "no such folder");
    if (!fs::is_directory(root_, ec)) throw Error(root_.string(), "not a folder (a dataset is a folder)");
    if (fs::is_directory(root_ / "wav", ec) || fs::is_directory(root_ / "vertices_npy", ec)) loadFaceFormerLayout();
    else loadPerSubjectLayout();
    if (data_.clips_.empty()) {
        std::string detail = data_.warnings_.empty() ? "" : " (first problem: " + data_.warnings_.front() + ")";
        throw Error(root_.string(), "dataset has no complete clip (audio + vertices + template)" + detail);
    }
    std::sort(data_.clips_.begin(), data_.clips_.end(), [](const ClipRef& a, const ClipRef& b) {
        return a.subject != b.subject ? a.subject < b.subject : a.sentence < b.sentence;
    });
    std::set<std::string> subjects;
    for (const ClipRef& c : data_.clips_) subjects.insert(c.subject);
    data_.subjects_.assign(subjects.begin(), subjects.end());
    checkVertexCounts();
    decideKind();
    loadMasks();
    return std::move(data_);
}

void DatasetLoader::loadFaceFormerLayout() {
    data_.layout_ = DatasetLayout::FaceFormer;
    std::error_code ec;
    if (!fs::is_directory(root_ / "wav", ec))
        throw Error(root_.string(), "has vertices_npy/ but no wav/ folder (the FaceFormer layout needs both)");
    if (!fs::is_directory(root_ / "vertices_npy", ec))
        throw Error(root_.string(), "has wav/ but no vertices_npy/ folder (the FaceFormer layout needs both)");
    loadFaceFormerTemplates();

    std::map<std::string, fs::path> audio, vertices;
    for (const fs::path& p : sortedEntries(root_ / "wav", false))
        if (isAudioFile(p) && !audio.emplace(p.stem().string(), p).second)
            data_.warnings_.push_back(relative(p) + ": another audio file has the same name; ignored");
    for (const fs::path& p : sortedEntries(root_ / "vertices_npy", false))
        if (isNpy(p)) vertices.emplace(p.stem().string(), p);

    // Subject names contain underscores (FaceTalk_170728_03272_TA_sentence01): match the longest
    // template name that prefixes the file name, so the sentence is whatever follows it.
    std::vector<std::string> names;
    for (const auto& [name, mesh] : data_.templates_) names.push_back(name);
    std::sort(names.begin(), names.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    std::set<std::string> stems;
    for (const auto& [stem, p] : audio) stems.insert(stem);
    for (const auto& [stem, p] : vertices) stems.insert(stem);
    for (const std::string& stem : stems) {
        const auto a = audio.find(stem);
        const auto v = vertices.find(stem);
        const fs::path any = a != audio.end() ? a->second : v->second;
        auto subject = std::find_if(names.begin(), names.end(), [&](const std::string& n) {
            return stem.size() > n.size() + 1 && stem.compare(0, n.size(), n) == 0 && stem[n.size()] == '_';
        });
        if (subject == names.end()) {
            data_.warnings_.push_back(relative(any) + ": no template for its subject (names are <subject>_<sentence>)");
            continue;
        }
        if (a == audio.end()) {
            data_.warnings_.push_back(relative(v->second) + ": no matching audio in wav/; skipped");
            continue;
        }
        if (v == vertices.end()) {
            data_.warnings_.push_back(relative(a->second) + ": no matching vertices in vertices_npy/; skipped");
            continue;
        }
        data_.clips_.push_back({*subject, stem.substr(subject->size() + 1), a->second.string(), v->second.string()});
    }
}

void DatasetLoader::loadFaceFormerTemplates() {
    std::error_code ec;
    const fs::path pickle = root_ / "templates.pkl";
    const fs::path folder = root_ / "templates";
    if (fs::is_regular_file(pickle, ec)) {
        for (auto& [subject, positions] : readTemplatesPickle(pickle.string())) {
            Mesh mesh;
            mesh.positions = std::move(positions);
            data_.templates_[subject] = std::move(mesh);
        }
        data_.templateSource_ = "templates.pkl";
        adoptTopology();
        return;
    }
    if (fs::is_directory(folder, ec)) {
        for (const fs::path& p : sortedEntries(folder, false)) {
            if (!isMeshFile(p)) continue;
            const std::string subject = p.stem().string();
            if (data_.templates_.count(subject)) {
                data_.warnings_.push_back(relative(p) + ": another template for " + subject +
                                          " was read first; ignored");
                continue;
            }
            data_.templates_[subject] = readMesh(p.string());
        }
        if (!data_.templates_.empty()) {
            data_.templateSource_ = "templates/ (one mesh per subject)";
            return;
        }
    }
    throw Error(root_.string(),
                "FaceFormer layout without templates: expected templates.pkl or templates/<subject>.ply|.obj");
}

// templates.pkl holds positions only. The faces (and UVs, groups, materials) come from a mesh of the same topology
// beside it, as FaceFormer's FLAME_sample.ply or BIWI.ply, so templates can be exported.
void DatasetLoader::adoptTopology() {
    if (data_.templates_.empty()) return;
    const std::size_t n = data_.templates_.begin()->second.vertexCount();
    std::vector<fs::path> candidates = sortedEntries(root_, false);
    for (const fs::path& p : sortedEntries(root_ / "templates", false)) candidates.push_back(p);
    for (const fs::path& p : candidates) {
        if (!isMeshFile(p)) continue;
        Mesh topology;
        try {
            topology = readMesh(p.string());
        } catch (const Error& e) {
            data_.warnings_.push_back(std::string(e.what()) + " (ignored as a topology source)");
            continue;
        }
        if (topology.vertexCount() != n || topology.faceCount() == 0) continue;
        for (auto& [subject, mesh] : data_.templates_) borrowFaces(mesh, topology);  // same vertex count only
        data_.templateSource_ += " (faces from " + relative(p) + ")";
        return;
    }
}

void DatasetLoader::loadPerSubjectLayout() {
    data_.layout_ = DatasetLayout::PerSubject;
    data_.templateSource_ = "<subject>/template mesh";
    for (const fs::path& dir : sortedEntries(root_, true)) {
        const std::vector<fs::path> files = sortedEntries(dir, false);
        std::vector<fs::path> meshes;
        bool hasNpy = false;
        for (const fs::path& p : files) {
            if (isMeshFile(p)) meshes.push_back(p);
            hasNpy = hasNpy || isNpy(p);
        }
        const auto named =
            std::find_if(meshes.begin(), meshes.end(), [](const fs::path& p) { return p.stem() == "template"; });
        fs::path templatePath;
        if (named != meshes.end()) templatePath = *named;
        else if (meshes.size() == 1) templatePath = meshes.front();
        if (templatePath.empty()) {
            if (hasNpy)
                data_.warnings_.push_back(
                    relative(dir) + "/: " +
                    (meshes.empty() ? "clips but no template mesh" : "several meshes and none named template.*") +
                    "; skipped");
            continue;
        }
        const std::string subject = dir.filename().string();
        std::map<std::string, fs::path> audio, vertices;
        for (const fs::path& p : files) {
            if (isAudioFile(p) && !audio.emplace(p.stem().string(), p).second)
                data_.warnings_.push_back(relative(p) + ": another audio file has the same name; ignored");
            if (isNpy(p)) vertices.emplace(p.stem().string(), p);
        }
        if (audio.empty() && vertices.empty()) continue;  // a folder of something else (masks/, renders/)
        data_.templates_[subject] = readMesh(templatePath.string());
        for (const auto& [stem, a] : audio)
            if (!vertices.count(stem))
                data_.warnings_.push_back(relative(a) + ": no matching " + stem + ".npy; skipped");
        for (const auto& [stem, v] : vertices) {
            const auto a = audio.find(stem);
            if (a == audio.end()) data_.warnings_.push_back(relative(v) + ": no matching audio file; skipped");
            else data_.clips_.push_back({subject, stem, a->second.string(), v.string()});
        }
    }
    if (data_.templates_.empty())
        throw Error(root_.string(),
                    "not a dataset: expected wav/ + vertices_npy/ + templates.pkl (FaceFormer layout) or one "
                    "folder per subject holding a template mesh, audio clips and same-named .npy files");
}

void DatasetLoader::checkVertexCounts() {
    const std::string& first = data_.subjects_.front();
    data_.vertexCount_ = data_.templates_.at(first).vertexCount();
    for (const std::string& s : data_.subjects_) {
        const std::size_t n = data_.templates_.at(s).vertexCount();
        if (n != data_.vertexCount_)
            throw Error(root_.string(), "templates disagree on the vertex count: " + first + " has " +
                                            std::to_string(data_.vertexCount_) + ", " + s + " has " +
                                            std::to_string(n));
    }
    // Each clip's npy header (a few hundred bytes) against its template, so `info` reports a clip
    // that training could not use, and training skips it with a warning instead of failing late.
    std::vector<ClipRef> usable;
    for (ClipRef& clip : data_.clips_) {
        const std::size_t expected = data_.templates_.at(clip.subject).vertexCount();
        std::string problem;
        try {
            const std::vector<std::size_t> shape = readNpyShape(clip.verticesPath);
            const std::size_t n = shape.size() == 2 && shape[1] % 3 == 0 ? shape[1] / 3
                                  : shape.size() == 3 && shape[2] == 3   ? shape[1]
                                                                         : 0;
            if (n == 0) problem = "not a vertex sequence (expected a (T, 3N) or (T, N, 3) array)";
            else if (n != expected)
                problem = std::to_string(n) + " vertices per frame, but the template of " + clip.subject + " has " +
                          std::to_string(expected);
        } catch (const Error& e) {
            data_.warnings_.push_back(std::string(e.what()) + "; skipped");  // names the file itself
            continue;
        }
        if (problem.empty()) usable.push_back(std::move(clip));
        else data_.warnings_.push_back(relative(clip.verticesPath) + ": " + problem + "; skipped");
    }
    data_.clips_ = std::move(usable);
    if (data_.clips_.empty())
        throw Error(root_.string(), "dataset has no usable clip (first problem: " + data_.warnings_.back() + ")");
}

void DatasetLoader::decideKind() {
    std::error_code ec;
    std::optional<datasets::DatasetManifest> manifest;
    const fs::path corpus = root_ / "parley-corpus.json";
    const fs::path own = root_ / "parley-dataset.json";
    const auto& subjects = data_.subjects_;
    if (fs::is_regular_file(corpus, ec)) {
        data_.kind_ = DatasetKind::Synthetic;
        manifest = datasets::readManifest(corpus.string());
    } else {
        if (fs::is_regular_file(own, ec)) manifest = datasets::readManifest(own.string());
        if (std::all_of(subjects.begin(), subjects.end(), isVocasetSubject)) data_.kind_ = DatasetKind::Vocaset;
        else if (std::all_of(subjects.begin(), subjects.end(), isBiwiSubject)) data_.kind_ = DatasetKind::Biwi;
        else data_.kind_ = DatasetKind::Custom;
    }

    if (data_.kind_ == DatasetKind::Vocaset) {
        data_.fps_ = 30.0;  // the files are 60 fps; every second frame is used
        data_.stride_ = 2;
    } else if (data_.kind_ == DatasetKind::Biwi) {
        data_.fps_ = 25.0;
        data_.stride_ = 1;
    } else {
        data_.fps_ = manifest && manifest->fps ? *manifest->fps : options_.fps > 0 ? options_.fps : 30.0;
        data_.stride_ = 1;
    }

    if (manifest && manifest->splits) {
        data_.splits_ = datasets::applySplits(*manifest->splits, data_.clips_);
        for (const auto* list : {&manifest->splits->train, &manifest->splits->val, &manifest->splits->test})
            for (const auto& r : *list)
                if (!std::binary_search(subjects.begin(), subjects.end(), r.subject))
                    data_.warnings_.push_back("splits name subject '" + r.subject + "', which has no clips");
    } else if (data_.kind_ == DatasetKind::Vocaset) {
        data_.splits_ = datasets::applySplits(datasets::vocasetSplits(), data_.clips_);
    } else if (data_.kind_ == DatasetKind::Biwi) {
        data_.splits_ = datasets::applySplits(datasets::biwiSplits(options_.biwiUnseenTest), data_.clips_);
    } else {
        data_.splits_ = datasets::tailSplits(data_.clips_);
    }
}

void DatasetLoader::addMask(const std::string& name, VertexIndices indices, const std::string& source) {
    if (!indices.empty() && indices.back() >= data_.vertexCount_)
        throw Error(source, "mask '" + name + "' refers to vertex " + std::to_string(indices.back()) +
                                " but the templates have " + std::to_string(data_.vertexCount_) + " vertices");
    data_.masks_[name] = std::move(indices);
}

void DatasetLoader::loadMasks() {
    std::error_code ec;
    for (const fs::path& dir : {root_, root_ / "regions"}) {
        const fs::path flame = dir / "FLAME_masks.pkl";
        if (fs::is_regular_file(flame, ec))
            for (auto& [name, indices] : readFlameMasks(flame.string()))
                addMask(name, std::move(indices), flame.string());
    }
    for (const fs::path& dir : {root_, root_ / "regions"}) {
        for (const auto& [file, name] : {std::pair{"lve.txt", "lips"}, std::pair{"fdd.txt", "upper"}}) {
            const fs::path p = dir / file;
            if (fs::is_regular_file(p, ec)) addMask(name, readIndexList(p.string(), data_.vertexCount_), p.string());
        }
    }
    if (fs::is_directory(root_ / "masks", ec))
        for (const fs::path& p : sortedEntries(root_ / "masks", false))
            if (p.extension() == ".txt")
                addMask(p.stem().string(), readIndexList(p.string(), data_.vertexCount_), p.string());
}

}  // namespace parley
