#pragma once
// parley --bench-viewport N: what the viewport costs per frame on this machine's OpenGL (on a
// machine without a GPU, Mesa's llvmpipe). For the procedural head (5k vertices) and its
// midpoint subdivision (21k), N frames each with new vertex positions and recomputed normals,
// as during playback, at the main window's viewport size; with and without 4x MSAA, and
// against the same frames without back-face culling (the baseline, printed as a ratio).
namespace parley::gui {

int runViewportBenchmark(int frames);

}  // namespace parley::gui
