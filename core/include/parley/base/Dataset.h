#pragma once
// A 4D speech dataset: subjects, each with a neutral template and clips of (audio, vertices).
// Layouts read:
//  * FaceFormer: wav/<subject>_<sentence>.wav, vertices_npy/<subject>_<sentence>.npy,
//    templates.pkl (or templates/<subject>.ply|.obj) — VOCASET, BIWI and Parley's synthetic corpus.
//  * Parley's own: <subject>/template.(obj|ply) + <subject>/<clip>.(wav|flac|...) + <clip>.npy.
// The kind (VOCASET, BIWI, synthetic, custom) decides fps, frame stride and the standard splits.
//
// Kind detection: a `parley-corpus.json` at the root -> Synthetic; every subject named like
// FaceTalk_* -> VOCASET (60 fps files, stride 2, delivered at 30 fps); every subject one of
// F1..F8, M1..M6 -> BIWI (25 fps); otherwise Custom (30 fps, or what an optional
// `parley-dataset.json` says).
// Manifests (parley-corpus.json / parley-dataset.json) are JSON objects; read, all optional, extra
// fields ignored: "fps" (number: the rate of the vertex files) and "splits": {"train": L,
// "val": L, "test": L} where L is a list of subject names, a list of
// {"subject": S, "sentences": [first, last]} objects, or {"subjects": [...], "sentences": [first, last]};
// sentence ranges are inclusive and compare the trailing number of a clip's sentence name.
// Splits without a manifest list: VOCASET and BIWI use the standard FaceFormer/CodeTalker splits
// (data-and-metrics.md); Custom/Synthetic use, per subject, clips sorted by sentence name: the last
// 10% (at least one when a subject has 3 or more clips) test, the 10% before that val, the rest
// train.
// Clips with a missing half (audio without vertices or the other way round) or without a template
// are skipped and listed in warnings(); a dataset with no complete clip is an error.
// templates.pkl holds positions only: faces and UVs are taken from a mesh with the same vertex
// count at the root or in templates/ (FaceFormer's FLAME_sample.ply, BIWI.ply), if there is one.
// Masks: FLAME_masks.pkl (root or regions/), lve.txt -> "lips" and fdd.txt -> "upper" (root or
// regions/), then masks/<name>.txt (e.g. lips, upper, eyelids, face), later ones overriding.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/RegionMask.h"
#include "parley/base/VertexSequence.h"

namespace parley {

enum class DatasetKind { Vocaset, Biwi, Synthetic, Custom };
enum class Split { Train, Val, Test };

struct ClipRef {
    std::string subject;
    std::string sentence;
    std::string audioPath;
    std::string verticesPath;
};

struct DatasetSplits {
    std::vector<ClipRef> train, val, test;
    // BIWI only: the paper's unseen-subject test (F1 F5 F6 F7 F8 M1 M2 M6, e37-e40) beside `test`
    // (test-A: the training subjects' e37-e40); DatasetOptions::biwiUnseenTest swaps the two.
    std::vector<ClipRef> testUnseen;
    std::string rule;  // how the splits were made, e.g. "VOCASET standard (FaceFormer)"
    const std::vector<ClipRef>& get(Split s) const { return s == Split::Train ? train : s == Split::Val ? val : test; }
};

enum class DatasetLayout { FaceFormer, PerSubject };

struct DatasetOptions {
    // Rate of the vertex files for Synthetic/Custom data whose manifest has no "fps" (0 = 30).
    double fps = 0;
    // BIWI: make `test` the paper's unseen-subject test instead of test-A.
    bool biwiUnseenTest = false;
};

class Dataset {
public:
    // Detects the layout and kind; throws naming the folder and what is missing.
    static Dataset open(const std::string& root);
    static Dataset open(const std::string& root, const DatasetOptions& options);

    const std::string& root() const { return root_; }
    DatasetKind kind() const { return kind_; }
    std::string kindName() const;
    double fps() const { return fps_; }          // the rate clips are delivered at
    int frameStride() const { return stride_; }  // 2 for VOCASET's 60 fps files, else 1
    std::size_t vertexCount() const { return vertexCount_; }
    const std::vector<std::string>& subjects() const { return subjects_; }
    const std::vector<ClipRef>& clips() const { return clips_; }
    const Mesh& templateOf(const std::string& subject) const;  // throws for unknown subject
    const DatasetSplits& splits() const { return splits_; }
    // Region masks found beside the data (lips, upper, eyelids, face, ...), may be empty.
    const std::map<std::string, VertexIndices>& masks() const { return masks_; }
    DatasetLayout layout() const { return layout_; }
    double sourceFps() const { return fps_ * stride_; }  // the rate of the vertex files
    // Problems that did not stop loading: skipped clips (missing audio/vertices/template), ...
    const std::vector<std::string>& warnings() const { return warnings_; }
    // Where the subjects' templates came from (templates.pkl, templates/, per-subject meshes).
    const std::string& templateSource() const { return templateSource_; }

    // Loads one clip's vertices at fps() (stride applied), checking the vertex count against the
    // subject's template; throws naming the npy file and both counts on mismatch.
    VertexSequence loadVertices(const ClipRef& clip) const;

private:
    std::string root_;
    DatasetKind kind_ = DatasetKind::Custom;
    double fps_ = 30.0;
    int stride_ = 1;
    std::size_t vertexCount_ = 0;
    std::vector<std::string> subjects_;
    std::vector<ClipRef> clips_;
    std::map<std::string, Mesh> templates_;
    DatasetSplits splits_;
    std::map<std::string, VertexIndices> masks_;
    DatasetLayout layout_ = DatasetLayout::FaceFormer;
    std::vector<std::string> warnings_;
    std::string templateSource_;
    friend class DatasetLoader;
};

// templates.pkl: a pickled dict subject -> float64 ndarray (N, 3). Strict: anything else is an
// Error naming the file and what was found.
std::map<std::string, std::vector<float>> readTemplatesPickle(const std::string& path);

}  // namespace parley
