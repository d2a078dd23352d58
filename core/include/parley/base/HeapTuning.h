#pragma once

namespace parley {

// Keeps freed blocks of up to 512 MB on the heap instead of returning them to the system.
// Network passes allocate and free activations of tens of MB over and over; glibc serves blocks
// above its 32 MB adaptive ceiling from a fresh mmap each time, so every touch of them page-faults
// (that made HuBERT's first conv layer 3x slower than its arithmetic). Idempotent; no-op off glibc.
void keepTensorBlocksOnHeap();

}  // namespace parley
