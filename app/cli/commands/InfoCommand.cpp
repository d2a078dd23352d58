// `parley-cli info FILE|DIR`: says what a file or folder is, in "key: value" lines, so a user can
// check an input before feeding it to training or export (and scripts can grep it).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "CommandRegistry.h"
#include "parley/base/Audio.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/base/SequenceIO.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/TemplateRegions.h"
#include "parley/model/Animator.h"
#include "parley/model/ElementLocality.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/RigFieldMagnitudes.h"

namespace parley::cli {
namespace {

namespace fs = std::filesystem;

void row(const std::string& key, const std::string& value) {
    std::cout << key << ':' << std::string(key.size() < 12 ? 12 - key.size() : 1, ' ') << value << '\n';
}

std::string number(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string general(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

void printAudio(const std::string& path) {
    const AudioInfo info = probeAudio(path);
    row("type", "audio");
    row("format", info.format);
    row("sample rate", std::to_string(info.sampleRate) + " Hz");
    row("channels", std::to_string(info.channels));
    row("frames", std::to_string(info.frames));
    row("duration", number(info.duration()) + " s");
}

void printMesh(const std::string& path) {
    const Mesh mesh = readMesh(path);
    std::size_t triangles = 0, quads = 0, other = 0;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
        const auto n = mesh.faceStart[f + 1] - mesh.faceStart[f];
        (n == 3 ? triangles : n == 4 ? quads : other)++;
    }
    float lo[3], hi[3];
    for (int c = 0; c < 3; ++c) {
        lo[c] = std::numeric_limits<float>::max();
        hi[c] = std::numeric_limits<float>::lowest();
    }
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], mesh.positions[3 * i + c]);
            hi[c] = std::max(hi[c], mesh.positions[3 * i + c]);
        }
    row("type", "mesh");
    row("vertices", std::to_string(mesh.vertexCount()));
    row("faces", std::to_string(mesh.faceCount()) + " (" + std::to_string(triangles) + " triangles, " +
                     std::to_string(quads) + " quads, " + std::to_string(other) + " other)");
    row("uvs", mesh.hasUvs() ? "yes (" + std::to_string(mesh.uvs.size() / 2) + ")" : "no");
    auto names = [](const std::vector<std::string>& list) {
        std::string joined;
        for (std::size_t i = 0; i < list.size() && i < 8; ++i) joined += (i ? ", " : "") + list[i];
        return std::to_string(list.size()) +
               (list.empty() ? "" : " (" + joined + (list.size() > 8 ? ", ..." : "") + ")");
    };
    if (mesh.hasGroups()) row("groups", names(mesh.groupNames));
    if (mesh.hasMaterials()) row("materials", names(mesh.materialNames));
    row("bbox min", general(lo[0]) + " " + general(lo[1]) + " " + general(lo[2]));
    row("bbox max", general(hi[0]) + " " + general(hi[1]) + " " + general(hi[2]));
    row("bbox size", general(hi[0] - lo[0]) + " " + general(hi[1] - lo[1]) + " " + general(hi[2] - lo[2]));
}

void printCharacter(const std::string& path) {
    const auto b = character::readCharacter(path);
    row("type", "character binding (.parleychar)");
    row("vertices", std::to_string(b.targetVertexCount()));
    row("faces", std::to_string(b.target.faceCount()));
    row("template vertices", std::to_string(b.sourceVertexCount()));
    row("scale", general(b.sourceToTarget.scale) + " character units per template unit");
    for (const auto& p : b.parts)
        row("part", p.name + " (" + std::to_string(p.vertices) + " vertices): " + character::partMotionName(p.motion));
    for (const auto& r : b.report.regions)
        row("residual " + r.region, "rms " + general(r.rms) + ", max " + general(r.max));
}

// Every used element's magnitude per vertex, 1 at its peak, as DIR/element_RR_eCC.npy in order of
// share of W (RR the rank, CC the row of W): heat maps for `render --heat`, W's regions without
// the GUI.
void writeElementHeat(const std::vector<float>& m, const ElementLocality& l, std::size_t vertices,
                      const std::string& dir) {
    std::vector<std::size_t> order;
    for (std::size_t c = 0; c < l.mass.size(); ++c)
        if (l.mass[c] > 0) order.push_back(c);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return l.mass[a] > l.mass[b]; });
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir, "cannot create the folder: " + ec.message());
    for (std::size_t r = 0; r < order.size(); ++r) {
        const float* row = m.data() + order[r] * vertices;
        const float peak = *std::max_element(row, row + vertices);
        std::vector<float> heat(row, row + vertices);
        for (float& x : heat) x /= peak;
        char name[64];
        std::snprintf(name, sizeof name, "/element_%02zu_e%02zu.npy", r, order[r]);
        writeNpy(dir + name, heat.data(), {vertices});
    }
    row("element heat", std::to_string(order.size()) + " maps in " + dir + " (render --heat FILE)");
}

void printModel(const std::string& path, bool elements, const std::string& heatDir) {
    const model::Animator animator(path);
    const auto& info = animator.info();
    row("type", "Parley model (.parleymodel)");
    row("preset", info.preset);
    row("audio encoder", info.audioEncoder);
    row("vertices", std::to_string(info.vertexCount));
    row("elements", std::to_string(info.channels) + " (rows of W)");
    row("fps", general(info.fps));
    row("composite", info.composite ? "yes" : "no (ablation)");
    row("beta", general(info.beta));
    row("trained", std::to_string(info.epochs) + " epochs, " + std::to_string(info.steps) + " steps");
    // The W inspector's figures (parley::elementLocality), with the face mask where the template
    // is Parley's head.
    const auto masks = character::templateRegionMasks(animator.defaultTemplate());
    const auto face = masks.find("face");
    const ElementLocality l = elementLocality(animator.elementMagnitudes(), info.channels, info.vertexCount,
                                              face != masks.end() ? &face->second : nullptr);
    row("W locality", "a median element holds 90% of its magnitude on " + number(100 * l.median, 1) +
                          "% of the vertices (mean " + number(100 * l.mean, 1) + "%)" +
                          (l.unused ? "; " + std::to_string(l.unused) + " elements are zero (unused)" : std::string()));
    if (l.outsideShare >= 0)
        row("W off face", number(100 * l.outsideShare, 1) + "% of W's magnitude lies outside the face mask");
    // On the procedural head, the same measure of the corpus' own rig: how local its motion lets
    // the elements be.
    if (synth::hasHeadTopology(animator.defaultTemplate())) {
        const auto fields = synth::rigFieldMagnitudes(synth::FaceRig(synth::buildHead()));
        const ElementLocality rig =
            elementLocality(fields.magnitudes, fields.controls.size(), fields.vertices, nullptr);
        row("rig reference", "the corpus' rig controls, measured the same way: median " + number(100 * rig.median, 1) +
                                 "% of the vertices (" + std::to_string(fields.controls.size() - rig.unused) +
                                 " controls)");
    }
    if (!heatDir.empty()) writeElementHeat(animator.elementMagnitudes(), l, info.vertexCount, heatDir);
    if (!elements) return;
    // Per element: its concentration and its share of W's magnitude (an element with a small
    // share is one the network hardly uses).
    for (std::size_t c = 0; c < l.concentration.size(); ++c)
        row("element " + std::to_string(c), number(100 * l.concentration[c], 1) + "% of the vertices hold 90%; " +
                                                number(l.totalMass > 0 ? 100 * l.mass[c] / l.totalMass : 0, 2) +
                                                "% of W");
}

void printNpy(const std::string& path, double fps) {
    const NpyArray array = readNpy(path);
    std::string shape = "(";
    for (std::size_t i = 0; i < array.shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(array.shape[i]);
    shape += array.shape.size() == 1 ? ",)" : ")";
    row("type", "npy array");
    row("shape", shape);
    row("dtype", array.dtype);
    row("npy version", std::to_string(array.version) + ".0");
    std::size_t frames = 0, vertices = 0;
    if (array.shape.size() == 2 && array.shape[1] % 3 == 0) {
        frames = array.shape[0];
        vertices = array.shape[1] / 3;
    } else if (array.shape.size() == 3 && array.shape[2] == 3) {
        frames = array.shape[0];
        vertices = array.shape[1];
    }
    if (vertices == 0) {
        row("sequence", "no (a vertex sequence is (T, 3N) or (T, N, 3))");
        return;
    }
    row("frames", std::to_string(frames));
    row("vertices", std::to_string(vertices));
    row("duration", number(frames / fps) + " s at " + general(fps) + " fps");
}

void printSequence(const std::string& path, double fps) {
    const VertexSequence s = readSequence(path, fps);
    const SequenceFormat format = sequenceFormatFor(path);
    row("type", format == SequenceFormat::Pc2   ? "point cache (PC2)"
                : format == SequenceFormat::Mdd ? "point cache (MDD)"
                : format == SequenceFormat::Npy ? "npy sequence"
                                                : "OBJ sequence");
    row("frames", std::to_string(s.frames));
    row("vertices", std::to_string(s.vertices));
    // Only MDD stores frame times; the others take the rate they are given.
    row("fps", general(s.fps) + (format == SequenceFormat::Mdd ? "" : " (assumed: --fps)"));
    row("duration", number(s.duration()) + " s");
}

void printPickle(const std::string& path) {
    try {
        const auto templates = readTemplatesPickle(path);
        row("type", "templates pickle");
        row("subjects", std::to_string(templates.size()));
        row("vertices", std::to_string(templates.begin()->second.size() / 3));
        std::string names;
        for (const auto& [name, positions] : templates) names += (names.empty() ? "" : " ") + name;
        row("names", names);
        return;
    } catch (const Error& asTemplates) {
        std::map<std::string, VertexIndices> masks;
        try {
            masks = readFlameMasks(path);
        } catch (const Error&) {
            throw asTemplates;  // neither: the templates reading says best what is wrong
        }
        row("type", "mask pickle (FLAME_masks style)");
        std::string list;
        for (const auto& [name, indices] : masks)
            list += (list.empty() ? "" : ", ") + name + " (" + std::to_string(indices.size()) + ")";
        row("masks", list);
    }
}

void printIndexList(const std::string& path) {
    const VertexIndices indices = readIndexList(path);
    row("type", "vertex index list");
    row("indices", std::to_string(indices.size()) + " (unique)");
    row("range", std::to_string(indices.front()) + " .. " + std::to_string(indices.back()));
}

void printDataset(const Dataset& d, bool allWarnings) {
    row("type", "dataset");
    row("kind", d.kindName());
    row("layout",
        d.layout() == DatasetLayout::FaceFormer ? "FaceFormer (wav/, vertices_npy/)" : "one folder per subject");
    row("templates", d.templateSource());
    row("subjects", std::to_string(d.subjects().size()));
    row("vertices", std::to_string(d.vertexCount()));
    row("clips", std::to_string(d.clips().size()));
    row("fps", general(d.fps()) + (d.frameStride() > 1 ? " (files at " + general(d.sourceFps()) + ", every " +
                                                             std::to_string(d.frameStride()) + ". frame)"
                                                       : ""));
    const DatasetSplits& s = d.splits();
    row("split rule", s.rule);
    row("train", std::to_string(s.train.size()) + " clips");
    row("val", std::to_string(s.val.size()) + " clips");
    row("test", std::to_string(s.test.size()) + " clips");
    if (d.kind() == DatasetKind::Biwi)
        row("test unseen", std::to_string(s.testUnseen.size()) + " clips (other BIWI test)");
    std::string masks;
    for (const auto& [name, indices] : d.masks())
        masks += (masks.empty() ? "" : ", ") + name + " (" + std::to_string(indices.size()) + ")";
    row("masks", masks.empty() ? "none" : masks);
    row("warnings", std::to_string(d.warnings().size()));
    const std::size_t shown = allWarnings ? d.warnings().size() : std::min<std::size_t>(d.warnings().size(), 5);
    for (std::size_t i = 0; i < shown; ++i) std::cout << "  warning: " << d.warnings()[i] << '\n';
    if (shown < d.warnings().size())
        std::cout << "  ... " << d.warnings().size() - shown << " more (use --warnings to list all)\n";
}

void printFolder(const std::string& path, const DatasetOptions& options, bool allWarnings, double fps) {
    try {
        printDataset(Dataset::open(path, options), allWarnings);
    } catch (const Error& notDataset) {
        // A folder of frame OBJs is a sequence, not a dataset.
        bool hasObj = false;
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(path, ec))
            if (lowerExtension(e.path()) == ".obj") hasObj = true;
        if (!hasObj) throw;
        printSequence(path, fps);
    }
}

int runInfo(Arguments& args) {
    const double fps = args.positive("fps", 30.0);
    DatasetOptions options;
    options.biwiUnseenTest = args.flag("biwi-unseen-test");
    options.fps = args.positive("dataset-fps", 0.0);
    const bool allWarnings = args.flag("warnings");
    const bool elements = args.flag("elements");
    const std::string heatDir = args.option("element-heat", "");
    const std::vector<std::string> paths = args.positionals();
    args.finish();
    if (paths.empty()) throw Error("info needs a FILE or DIR (see parley-cli info --help)");
    if (fps <= 0) throw Error("--fps must be positive");
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string& path = paths[i];
        if (i) std::cout << '\n';
        std::error_code ec;
        const fs::path p(path);
        const std::string ext = lowerExtension(p);
        const bool pattern = path.find('#') != std::string::npos || path.find('%') != std::string::npos;
        if (!pattern && !fs::exists(p, ec)) throw Error(path, "no such file or folder");
        // Collect the report first so a file that fails half-way prints nothing but the error.
        std::ostringstream report;
        std::streambuf* console = std::cout.rdbuf(report.rdbuf());
        try {
            row("path", path);
            if (fs::is_directory(p, ec)) printFolder(path, options, allWarnings, fps);
            else if (pattern || ext == ".pc2" || ext == ".mdd") printSequence(path, fps);
            else if (ext == ".npy") printNpy(path, fps);
            else if (ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl" || ext == ".fbx" ||
                     ext == ".gltf" || ext == ".glb" || ext == ".dae")
                printMesh(path);
            else if (ext == ".parleychar") printCharacter(path);
            else if (ext == ".parleymodel") printModel(path, elements, heatDir);
            else if (ext == ".pkl" || ext == ".pickle") printPickle(path);
            else if (ext == ".txt") printIndexList(path);
            else printAudio(path);  // libsndfile recognises audio by content, whatever the extension
        } catch (...) {
            std::cout.rdbuf(console);
            throw;
        }
        std::cout.rdbuf(console);
        std::cout << report.str() << std::flush;
    }
    return 0;
}

const RegisterCommand reg{
    {"info", "describe an audio, mesh, npy, point-cache, pickle or dataset",
     R"(usage: parley-cli info FILE|DIR... [--fps F] [--dataset-fps F] [--biwi-unseen-test] [--warnings] [--elements]

Prints what each FILE or DIR is, as "key: value" lines:
  audio (.wav .flac .ogg .opus .mp3 ...)  format, sample rate, channels, frames, duration
  mesh (.obj .ply .off .stl .fbx .gltf .glb .dae)
                                          vertices, faces, UVs, groups, materials, bounding box
  .parleychar                             a fitted character: its mesh, template, parts, fit residual
  .parleymodel                            preset, encoder, vertices, elements, training, how local W is
  .npy                                    shape, dtype, npy version, frames x vertices if a sequence
  .pc2 .mdd, OBJ sequence folder/pattern  frames, vertices, fps, duration
  .pkl                                    templates.pkl (subjects, vertices) or FLAME_masks.pkl (masks)
  .txt                                    a vertex index list (count, range)
  dataset folder                          kind, layout, subjects, clips, fps, split sizes, masks, warnings

options:
  --fps F              frame rate assumed for .npy and OBJ sequences (default 30)
  --dataset-fps F      frame rate of a custom dataset's vertex files when it has no manifest (default 30)
  --biwi-unseen-test   for BIWI, count the paper's unseen-subject test as the test split
  --warnings           list every dataset warning (default: the first 5)
  --elements           .parleymodel: also every element of W (concentration, share of W)
  --element-heat DIR   .parleymodel: write each used element's magnitude per vertex (1 at its
                       peak) as DIR/element_RR_eCC.npy, largest share of W first, for
                       `parley-cli render --head --heat FILE`

Errors name the file and the problem; the exit status is then 1.)",
     runInfo}};

}  // namespace
}  // namespace parley::cli
