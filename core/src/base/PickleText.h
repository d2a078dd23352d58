#pragma once
// Decoders for the text forms inside pickles. Each returns nullopt for malformed input; the
// pickle reader turns that into an Error naming the file and the opcode.
#include <optional>
#include <string>

namespace parley::pickle {

// A quoted Python 2 string literal ('abc', "a\x00b") -> its bytes.
std::optional<std::string> decodeStringLiteral(const std::string& literal);
// raw-unicode-escape text (\uXXXX, \UXXXXXXXX, other bytes latin-1) -> UTF-8.
std::optional<std::string> decodeRawUnicodeEscape(const std::string& raw);
// UTF-8 -> latin-1 bytes, as Python 3's _codecs.encode(s, 'latin1'); nullopt if not latin-1.
std::optional<std::string> utf8ToLatin1(const std::string& text);

}  // namespace parley::pickle
