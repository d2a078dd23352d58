#pragma once
// A readable name for a libsndfile format code, e.g. "WAV PCM 24-bit", "FLAC 16-bit", "Ogg Opus".
#include <string>

namespace parley {

std::string audioFormatName(int sndfileFormat);

}  // namespace parley
