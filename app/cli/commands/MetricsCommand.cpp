// `parley-cli metrics`: the paper's Table 1 metrics (plus FaceFormer's LVE/FDD) between predicted
// and ground-truth vertex sequences, for one pair of files or two folders of matching .npy files.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "CommandRegistry.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Metrics.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/base/SequenceIO.h"

namespace parley::cli {
namespace {

namespace fs = std::filesystem;

struct Pair {
    std::string prediction, groundTruth;
};

bool isNpy(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".npy";
}

// One pair for two files; for two folders, every prediction .npy with its same-named truth.
std::vector<Pair> pairsOf(const std::string& pred, const std::string& gt) {
    const bool predDir = fs::is_directory(pred), gtDir = fs::is_directory(gt);
    if (predDir != gtDir)
        throw Error(predDir ? gt : pred, "is " + std::string(predDir ? "not a folder" : "a folder") + ", but " +
                                             (predDir ? pred : gt) + " is " + (predDir ? "one" : "not") +
                                             " (give two files or two folders)");
    if (!predDir) return {{pred, gt}};
    std::vector<Pair> pairs;
    for (const auto& e : fs::directory_iterator(pred)) {
        if (!e.is_regular_file() || !isNpy(e.path())) continue;
        const fs::path truth = fs::path(gt) / e.path().filename();
        if (!fs::is_regular_file(truth))
            throw Error(truth.string(), "missing: every prediction needs a ground truth of the same name");
        pairs.push_back({e.path().string(), truth.string()});
    }
    if (pairs.empty()) throw Error(pred, "holds no .npy predictions");
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.prediction < b.prediction; });
    std::size_t truths = 0;
    for (const auto& e : fs::directory_iterator(gt)) truths += e.is_regular_file() && isNpy(e.path());
    if (truths > pairs.size())
        std::cerr << "note: " << truths - pairs.size() << " ground-truth file(s) in " << gt
                  << " have no prediction and are not scored\n";
    return pairs;
}

// The neutral face(s) for FDD: one mesh (OBJ/PLY/OFF/STL) or N x 3 .npy for every pair, or
// per subject from a FaceFormer templates.pkl or a folder of <subject>.obj|.ply, the subject
// being the longest one whose name prefixes the sequence file's (<subject>_<sentence>.npy).
class TemplateSource {
public:
    explicit TemplateSource(std::string path) : path_(std::move(path)) {
        if (fs::is_directory(path_)) {
            for (const auto& e : fs::directory_iterator(path_))
                if (e.is_regular_file() && e.path().extension() != ".npy" && e.path().extension() != ".txt")
                    files_[e.path().stem().string()] = e.path().string();
        } else if (fs::path(path_).extension() == ".pkl") {
            perSubject_ = readTemplatesPickle(path_);
        }
    }

    std::vector<float> forSequence(const std::string& sequencePath, std::size_t vertices) {
        if (files_.empty() && perSubject_.empty()) return checked(single(), path_, vertices);
        const std::string stem = fs::path(sequencePath).stem().string();
        std::string best;
        auto consider = [&](const std::string& subject) {
            const bool prefix = stem == subject || stem.rfind(subject + "_", 0) == 0;
            if (prefix && subject.size() > best.size()) best = subject;
        };
        for (const auto& [subject, file] : files_) consider(subject);
        for (const auto& [subject, positions] : perSubject_) consider(subject);
        if (best.empty()) throw Error(path_, "has no template for the subject of " + sequencePath);
        if (auto it = perSubject_.find(best); it != perSubject_.end())
            return checked(it->second, path_ + " [" + best + "]", vertices);
        const std::string& file = files_.at(best);
        return checked(readMesh(file).positions, file, vertices);
    }

private:
    std::string path_;
    std::map<std::string, std::string> files_;
    std::map<std::string, std::vector<float>> perSubject_;
    std::optional<std::vector<float>> cached_;

    const std::vector<float>& single() {
        if (!cached_) cached_ = isNpy(path_) ? readNpy(path_).data : readMesh(path_).positions;
        return *cached_;
    }
    static std::vector<float> checked(const std::vector<float>& positions, const std::string& where,
                                      std::size_t vertices) {
        if (positions.size() != 3 * vertices)
            throw Error(where, "template has " + std::to_string(positions.size() / 3) +
                                   " vertices, the sequences have " + std::to_string(vertices));
        return positions;
    }
};

std::string number(double v, const char* format) {
    if (!std::isfinite(v)) return "null";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

void printTable(const MetricRow& r, bool templateGiven) {
    auto row = [](const char* name, double v, const char* note) {
        std::printf("%-14s %-14s %s\n", name, number(v, "%.6g").c_str(), note);
    };
    std::printf("%-14s %zu\n%-14s %zu\n", "sequences", r.sequences, "frames", r.frames);
    row("L_max^lip", r.lipMax, "mean over frames of the largest lip-vertex error");
    row("L_mean^lip", r.lipMean, "mean lip-vertex error");
    row("L_mean^upper", r.upperMean, "mean upper-face vertex error");
    row("L_mean^face", r.faceMean, "mean face vertex error");
    row("F-DTW", r.fdtw, "frame DTW cost (textbook recursion), mean over sequences");
    row("LVE", r.lve, "FaceFormer lip vertex error (max squared lip error per frame)");
    row("FDD", r.fdd,
        templateGiven ? "FaceFormer upper-face dynamics deviation (gt - pred)"
                      : "FaceFormer upper-face dynamics deviation (gt - pred; vs. first gt frame)");
}

void printJson(const MetricRow& r, bool templateGiven) {
    std::printf(
        "{\"sequences\": %zu, \"frames\": %zu, \"lipMax\": %s, \"lipMean\": %s, \"upperMean\": %s, "
        "\"faceMean\": %s, \"fdtw\": %s, \"lve\": %s, \"fdd\": %s, \"fddReference\": \"%s\"}\n",
        r.sequences, r.frames, number(r.lipMax, "%.17g").c_str(), number(r.lipMean, "%.17g").c_str(),
        number(r.upperMean, "%.17g").c_str(), number(r.faceMean, "%.17g").c_str(), number(r.fdtw, "%.17g").c_str(),
        number(r.lve, "%.17g").c_str(), number(r.fdd, "%.17g").c_str(),
        templateGiven ? "template" : "first ground-truth frame");
}

int runMetrics(Arguments& args) {
    const std::string pred = args.required("pred");
    const std::string gt = args.required("gt");
    const std::string lipPath = args.required("lip");
    const std::string upperPath = args.required("upper");
    const auto facePath = args.option("face");
    const auto templatePath = args.option("template");
    const double fps = args.positive("fps", 30.0);
    const bool json = args.flag("json");
    args.finish();
    if (!(fps > 0)) throw Error("option --fps must be a positive frame rate");

    const std::vector<Pair> pairs = pairsOf(pred, gt);
    std::size_t vertices = 0;
    std::optional<TemplateSource> templates;
    if (templatePath) templates.emplace(*templatePath);
    std::optional<MetricAccumulator> accumulator;
    std::size_t truncated = 0;
    for (const auto& pair : pairs) {
        const VertexSequence truth = readSequence(pair.groundTruth, fps, vertices);
        const VertexSequence predicted = readSequence(pair.prediction, fps, truth.vertices);
        if (!accumulator) {
            vertices = truth.vertices;
            RegionSet regions;
            regions.lips = readIndexList(lipPath, vertices);
            regions.upper = readIndexList(upperPath, vertices);
            if (facePath) regions.face = readIndexList(*facePath, vertices);
            if (regions.lips.empty()) throw Error(lipPath, "lists no vertices");
            if (regions.upper.empty()) throw Error(upperPath, "lists no vertices");
            if (!templatePath)
                std::cerr
                    << "note: no --template given: FDD measures motion relative to each ground truth's first frame\n";
            accumulator.emplace(std::move(regions));
        }
        if (truth.frames == 0) throw Error(pair.groundTruth, "has no frames");
        if (predicted.frames == 0) throw Error(pair.prediction, "has no frames");
        if (std::abs(truth.fps - predicted.fps) > 1e-3 * truth.fps)
            throw Error(pair.prediction, "is at " + number(predicted.fps, "%g") + " fps but " + pair.groundTruth +
                                             " at " + number(truth.fps, "%g") +
                                             " fps (convert them to one rate first)");
        truncated += truth.frames != predicted.frames;
        if (templates) accumulator->add(predicted, truth, templates->forSequence(pair.groundTruth, vertices));
        else accumulator->add(predicted, truth, std::vector<float>(truth.frame(0), truth.frame(0) + 3 * vertices));
    }
    if (truncated)
        std::cerr << "note: " << truncated << " pair(s) differ in length; each was scored over the shorter\n";
    const MetricRow result = accumulator->result();
    if (json) printJson(result, templatePath.has_value());
    else printTable(result, templatePath.has_value());
    return 0;
}

const RegisterCommand reg{{
    "metrics",
    "score predicted vertex sequences against ground truth (lip, face, F-DTW, LVE, FDD)",
    R"(usage: parley-cli metrics --pred P --gt G --lip LIPFILE --upper UPPERFILE
                          [--face FACEFILE] [--template T] [--fps F] [--json]

Scores predicted vertex sequences against ground truth with the metrics of Wu et al. 2023
(Table 1) and the FaceFormer/CodeTalker convention beside them, in the data's units; lower is
better. P and G are two sequence files (.npy, .pc2, .mdd, OBJ sequence) or two folders, in which
every .npy of P is paired with the same-named .npy of G. Pairs of unequal length are scored over
the shorter. Frame metrics average over all frames of all pairs; F-DTW and FDD over pairs.

  L_max^lip     per frame the largest lip-vertex distance, averaged
  L_mean^lip    mean distance over lip vertices
  L_mean^upper  mean distance over upper-face vertices
  L_mean^face   mean distance over the face (FACEFILE, or every vertex)
  F-DTW         dynamic time warping of the frames, cost = mean face-vertex distance; the
                textbook recursion (the paper's reference code zeroes the table's first row)
  LVE           per frame the largest squared lip-vertex distance, averaged
  FDD           std over time of |vertex - template|^2 on the upper face, mean over those
                vertices, ground truth minus prediction

options:
  --pred P          predictions: a sequence file or a folder of .npy files
  --gt G            ground truth: the same kind as P
  --lip LIPFILE     lip vertex indices (comma- or space-separated, e.g. BIWI's lve.txt)
  --upper UPPERFILE upper-face vertex indices (e.g. BIWI's fdd.txt)
  --face FACEFILE   face vertex indices for L_mean^face and F-DTW (default: all vertices)
  --template T      the neutral face for FDD: a mesh (OBJ, PLY, OFF, STL) or N x 3 .npy used for
                    every pair, or per subject a FaceFormer templates.pkl or a folder of
                    <subject>.obj|.ply (subject = longest name prefixing <subject>_<clip>.npy).
                    Without it FDD is measured from each ground truth's first frame (noted).
  --fps F           rate of inputs that store none (default 30); both sides must agree
  --json            print one JSON object instead of the table

example:
  parley-cli metrics --pred out/test --gt BIWI/vertices_npy_test --lip lve.txt --upper fdd.txt \
      --template BIWI/templates/F1.obj)",
    runMetrics,
}};

}  // namespace
}  // namespace parley::cli
