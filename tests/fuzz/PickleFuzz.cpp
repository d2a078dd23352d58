// libFuzzer target for the pickle reader (templates.pkl, FLAME_masks.pkl): any bytes must end in
// a value or a parley::Error, never a crash, leak, hang or undefined behaviour. Not part of the
// normal build or CI; see tests/fuzz/README.md for how to build and run it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/NumpyPickle.h"
#include "base/PickleReader.h"
#include "parley/base/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    parley::pickle::Arena arena;
    try {
        const parley::pickle::Value* root = parley::pickle::parse("fuzz.pkl", bytes, arena);
        // What readArrayDict does with the parsed dict: every value as a numpy array.
        if (root->kind == parley::pickle::Kind::Dict)
            for (std::size_t i = 0; i + 1 < root->items.size(); i += 2) {
                try {
                    const auto array = parley::pickle::toNdArray("fuzz.pkl", "key", *root->items[i + 1]);
                    if (array.kind != 'f') (void)array.toIntegers();
                    (void)array.toDoubles();
                } catch (const parley::Error&) {
                }
            }
    } catch (const parley::Error&) {
    }
    return 0;
}
