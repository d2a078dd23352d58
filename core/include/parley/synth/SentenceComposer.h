#pragma once
// English sentences composed from a small grammar and word lists written for Parley: as many
// distinct sentences as a corpus needs, so a model cannot learn the sentences by heart and must
// learn how sounds move the mouth. The same seed gives the same sentence on every platform.
#include <cstdint>
#include <string>

namespace parley::synth {

std::string composeSentence(std::uint64_t seed);

}  // namespace parley::synth
