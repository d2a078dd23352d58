#pragma once
// Which OpenGL implementations rasterise on the CPU (Mesa's llvmpipe, softpipe, swrast): there
// multisampling is dropped and big meshes are drawn with a level of detail while they move.
#include <QString>

namespace parley::widgets {

bool isSoftwareRenderer(const QString& glRenderer);  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

}  // namespace parley::widgets
