#pragma once
// PNG output (8-bit RGB, zlib-compressed, adaptive "Sub/Up" filtering) without Qt or libpng.
#include <string>

#include "parley/render/SoftwareRenderer.h"

namespace parley::render {

std::string encodePng(const Image& image);
void writePng(const std::string& path, const Image& image);  // atomic; throws naming the file

}  // namespace parley::render
