#pragma once
// Reads the baseline images back: 8-bit RGB or RGBA PNGs (alpha dropped), non-interlaced, every
// filter type, which covers Parley's own encoder and the usual optimisers. Test-only: baselines
// are trusted files, so this is no hardened parser for the core.
#include <string>

#include "parley/render/SoftwareRenderer.h"

namespace parley::test {

render::Image decodePng(const std::string& bytes);  // throws parley::Error saying what it cannot read
render::Image readPng(const std::string& path);     // throws parley::Error naming the file

}  // namespace parley::test
