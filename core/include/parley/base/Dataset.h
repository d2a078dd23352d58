#pragma once
// A 4D speech dataset: subjects, each with a neutral template and clips of (audio, vertices).
// Layouts read:
//  * FaceFormer: wav/<subject>_<sentence>.wav, vertices_npy/<subject>_<sentence>.npy,
//    templates.pkl (or templates/<subject>.ply|.obj) — VOCASET, BIWI and Parley's synthetic corpus.
//  * Parley's own: <subject>/template.(obj|ply) + <subject>/<clip>.(wav|flac|...) + <clip>.npy.
// The kind (VOCASET, BIWI, synthetic, custom) decides fps, frame stride and the standard splits.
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
    const std::vector<ClipRef>& get(Split s) const { return s == Split::Train ? train : s == Split::Val ? val : test; }
};

class Dataset {
public:
    // Detects the layout and kind; throws naming the folder and what is missing.
    static Dataset open(const std::string& root);

    const std::string& root() const { return root_; }
    DatasetKind kind() const { return kind_; }
    std::string kindName() const;
    double fps() const { return fps_; }             // the rate clips are delivered at
    int frameStride() const { return stride_; }     // 2 for VOCASET's 60 fps files, else 1
    std::size_t vertexCount() const { return vertexCount_; }
    const std::vector<std::string>& subjects() const { return subjects_; }
    const std::vector<ClipRef>& clips() const { return clips_; }
    const Mesh& templateOf(const std::string& subject) const;  // throws for unknown subject
    const DatasetSplits& splits() const { return splits_; }
    // Region masks found beside the data (lips, upper, eyelids, face, ...), may be empty.
    const std::map<std::string, VertexIndices>& masks() const { return masks_; }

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
    friend class DatasetLoader;
};

// templates.pkl: a pickled dict subject -> float64 ndarray (N, 3). Strict: anything else is an
// Error naming the file and what was found.
std::map<std::string, std::vector<float>> readTemplatesPickle(const std::string& path);

}  // namespace parley
