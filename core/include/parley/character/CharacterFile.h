#pragma once
// .parleychar: a character binding in one file. A text line "PARLEYCHAR <version>", a readable
// JSON header (landmarks, transform, parts, fit report, group and material names, and a
// directory of arrays with dtype, shape, offset and CRC-32), then the binary arrays
// (little-endian). Every count is checked against the file size before anything is allocated.
#include <string>

#include "parley/character/CharacterBinding.h"

namespace parley::character {

constexpr int kCharacterFileVersion = 1;

void writeCharacter(const std::string& path, const CharacterBinding& binding);  // atomic
// Throws parley::Error naming the file: wrong magic, a newer version, a truncated or corrupt
// array (CRC mismatch), inconsistent sizes or indices.
CharacterBinding readCharacter(const std::string& path);

}  // namespace parley::character
