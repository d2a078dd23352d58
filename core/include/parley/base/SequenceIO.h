#pragma once
// Vertex-sequence files by extension: .npy (T, 3N) float32, .pc2 (little-endian point cache),
// .mdd (big-endian), and OBJ sequences (a folder, or a pattern like frames/face_####.obj).
// Exactly the layouts of docs/formats; every write is atomic.
#include <functional>
#include <string>

#include "parley/base/Mesh.h"
#include "parley/base/Progress.h"
#include "parley/base/VertexSequence.h"

namespace parley {

enum class SequenceFormat { Npy, Pc2, Mdd, ObjSequence };

// .npy/.pc2/.mdd by extension; anything else (a folder, a name without extension, a pattern with
// '#' or '%0Nd') is an OBJ sequence.
SequenceFormat sequenceFormatFor(const std::string& path);

struct SequenceWriteOptions {
    std::size_t firstFrame = 0;   // frame range [firstFrame, lastFrame)
    std::size_t lastFrame = 0;    // 0 = to the end
    double fps = 0;               // 0 = the sequence's own
    double startFrameNumber = 0;  // PC2 start frame / OBJ numbering offset (OBJ numbers from 1)
};

// `topology` supplies faces and UVs for OBJ output (required there, ignored elsewhere).
// OBJ output goes to a pattern as given, to dir/name_0001.obj... for "dir/name.obj", or into a
// folder with files named after it. Frames are written into a hidden staging folder and moved
// into place only when all succeeded: on error or cancel (Cancelled) the target is unchanged.
// After a successful export, older frames of the same name beyond the new range are removed.
void writeSequence(const std::string& path, const VertexSequence& sequence, const Mesh* topology = nullptr,
                   const SequenceWriteOptions& options = {}, const Progress& progress = {});
// An export's frames: [first, last) of `animation` at `fps` (0: its own), resampled in time as
// resampleInTime() would (the same duration, more or fewer frames) and, with `mapFrame`, each
// carried onto another mesh of `mappedVertices` vertices (a character); `topology` is the mesh
// written (OBJ faces). Streamed a chunk at a time like writeSequence: the range, its resampled
// copy and the mapped frames are never held whole, so an export of any length needs a chunk.
using FrameMap = std::function<void(const float* source, float* target)>;
void writeFrames(const std::string& path, const VertexSequence& animation, std::size_t first, std::size_t last,
                 double fps, const Mesh* topology, const FrameMap& mapFrame = {}, std::size_t mappedVertices = 0,
                 const Progress& progress = {});
// Reads any of the formats. `fps` applies where the file has none (npy, obj); PC2/MDD carry theirs.
VertexSequence readSequence(const std::string& path, double fps = 30.0, std::size_t expectedVertices = 0);

void writePc2(const std::string& path, const VertexSequence& s, float startFrame = 0.f);
void writeMdd(const std::string& path, const VertexSequence& s);
// PC2 stores no rate, only frames per sample: the result's fps is `fps` / that sample rate.
VertexSequence readPc2(const std::string& path, double fps = 30.0, std::size_t expectedVertices = 0);
// MDD stores each frame's time: the fps comes from them (`fallbackFps` for a single frame).
VertexSequence readMdd(const std::string& path, double fallbackFps = 30.0, std::size_t expectedVertices = 0);
// A single .obj file (one frame), a folder of numbered .obj files, a pattern (face_####.obj,
// face_%04d.obj), or name.obj naming the sequence name_0001.obj ... that writeSequence makes.
// Frames are ordered by number; a gap or a vertex count that changes is an Error naming the file.
VertexSequence readObjSequence(const std::string& path, double fps = 30.0, std::size_t expectedVertices = 0);
// Writes name_0001.obj ... into `folder` (created); names are zero-padded to at least 4 digits.
void writeObjSequence(const std::string& folder, const std::string& baseName, const VertexSequence& s,
                      const Mesh& topology, const Progress& progress = {});

}  // namespace parley
