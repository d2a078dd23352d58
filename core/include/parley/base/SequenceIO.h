#pragma once
// Vertex-sequence files by extension: .npy (T, 3N) float32, .pc2 (little-endian point cache),
// .mdd (big-endian), and OBJ sequences (a folder, or a pattern like frames/face_####.obj).
// Exactly the layouts of docs/formats; every write is atomic.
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
    std::size_t firstFrame = 0;      // frame range [firstFrame, lastFrame)
    std::size_t lastFrame = 0;       // 0 = to the end
    double fps = 0;                  // 0 = the sequence's own
    double startFrameNumber = 0;     // PC2 start frame / OBJ numbering offset (OBJ numbers from 1)
};

// `topology` supplies faces and UVs for OBJ output (required there, ignored elsewhere).
void writeSequence(const std::string& path, const VertexSequence& sequence, const Mesh* topology = nullptr,
                   const SequenceWriteOptions& options = {}, const Progress& progress = {});
// Reads any of the formats. `fps` applies where the file has none (npy, obj); PC2/MDD carry theirs.
VertexSequence readSequence(const std::string& path, double fps = 30.0, std::size_t expectedVertices = 0);

void writePc2(const std::string& path, const VertexSequence& s, float startFrame = 0.f);
void writeMdd(const std::string& path, const VertexSequence& s);
// Writes name_0001.obj ... into `folder` (created); names are zero-padded to at least 4 digits.
void writeObjSequence(const std::string& folder, const std::string& baseName, const VertexSequence& s,
                      const Mesh& topology, const Progress& progress = {});

}  // namespace parley
