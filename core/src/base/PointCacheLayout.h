#pragma once
// The fixed parts of the point-cache layouts, shared by their reader and their stream writer.
//   PC2 (little-endian): "POINTCACHE2\0", int32 version 1, int32 points, float32 start frame,
//       float32 sample rate (frames per sample), int32 samples; then samples x points x xyz float32.
//   MDD (big-endian): int32 frames, int32 points, frames x float32 time in seconds; then
//       frames x points x xyz float32.
#include <cstddef>

namespace parley::pointcache {

constexpr char kPc2Magic[12] = {'P', 'O', 'I', 'N', 'T', 'C', 'A', 'C', 'H', 'E', '2', '\0'};
constexpr std::size_t kPc2HeaderSize = 32;

}  // namespace parley::pointcache
