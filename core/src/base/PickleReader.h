#pragma once
// A strict reader for the pickle virtual machine's data opcodes (protocols 0-5, in-band only).
// It builds Values without importing or calling anything. Every length is checked against the
// bytes that remain, so truncated or hostile input ends in a parley::Error naming the file,
// never a crash, a huge allocation or a hang.
#include <string>

#include "base/PickleValue.h"

namespace parley::pickle {

// Parses `bytes` (the content of `path`, used in messages) and returns the value STOP returns.
Value* parse(const std::string& path, const std::string& bytes, Arena& arena);

}  // namespace parley::pickle
