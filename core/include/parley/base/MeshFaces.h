#pragma once
// A mesh's faces as something to draw. A checkpoint may carry its template's positions without
// faces, or a face table that cannot be drawn (a zero-filled one); any mesh of the same vertex
// order, such as the procedural head, can then lend its faces.
#include "parley/base/Mesh.h"

namespace parley {

// True when there are faces and they can be drawn: offsets start at 0, grow by at least 3 corners
// a face and end at faceVertices' size, every corner names a vertex of the mesh, and not every
// corner is vertex 0 (what a zero-filled table holds).
bool hasDrawableFaces(const Mesh& mesh);

// Removes the faces and everything kept for them (UVs, groups, materials); positions stay.
void clearFaces(Mesh& mesh);

// Gives `mesh` the faces, UVs, groups and materials of `donor` when both have the same vertex
// count (the positions stay `mesh`'s); false, leaving `mesh` as it was, otherwise.
bool borrowFaces(Mesh& mesh, const Mesh& donor);

}  // namespace parley
