#pragma once
// parley --bench-viewport N: what the viewport costs per frame on this machine's OpenGL (on a
// machine without a GPU, Mesa's llvmpipe). For the procedural head (5k vertices), its midpoint
// subdivisions (21k, 85k) and the 85k head with a denser face (~100k, a user character's size),
// N frames each with new vertex positions, as during playback, at the main window's viewport
// size: every vertex moving, and for the big meshes only the front 30% (the face; the rest stays
// put, as a character's skull, hair and shoulders do). Each case runs the current renderer and
// the one before issue 17 (MeshRenderer::setLegacyPath) in alternating rounds in the same run, so a
// busy machine slows both alike, and prints their ratio; wall-clock fps and the process's CPU
// time per frame (less sensitive to other jobs on a shared machine). Each frame is waited for, as
// a window's buffer swap does. The big meshes are also timed as the viewport draws them while playing
// on a software renderer, as their level of detail (LevelOfDetail, its build timed), in alternating
// rounds with the full mesh.
namespace parley::gui {

int runViewportBenchmark(int frames);

}  // namespace parley::gui
