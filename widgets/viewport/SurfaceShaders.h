#pragma once
// GLSL of the mesh renderer. The surface shader is compiled once per shading mode, with only the
// varyings and arithmetic that mode needs: on a software renderer (llvmpipe) every varying costs
// triangle setup and interpolation and every instruction runs for every 4x4 block a triangle
// touches, and at 100k vertices most triangles are a pixel or two. Same formulas as the single
// run-time-switched shader it replaces (kept as the legacy program for the viewport benchmark),
// so the pictures are the same.
#include <QByteArray>

namespace parley::widgets::shaders {

enum class Surface { Lit, LitColors, Heat, Highlight, Flat };
constexpr int kSurfaceVariants = 5;

QByteArray surfaceVertex(Surface variant);
QByteArray surfaceFragment(Surface variant);

// One program for every mode, chosen at run time by uMode (0 lit, 1 heat, 2 highlight, 3 flat)
// and uUseColors: the renderer before issue 17.
extern const char* const kLegacySurfaceVertex;
extern const char* const kLegacySurfaceFragment;

extern const char* const kBackgroundVertex;
extern const char* const kBackgroundFragment;

}  // namespace parley::widgets::shaders
