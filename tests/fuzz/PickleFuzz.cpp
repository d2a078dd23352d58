// libFuzzer target for the pickle reader (templates.pkl, FLAME_masks.pkl): the opcode machine on
// the bytes in memory, then what readArrayDict, readTemplatesPickle and readFlameMasks do with a
// dict: every value as a numpy array, converted to doubles and (for integer kinds) to integers.
#include "FuzzInput.h"
#include "base/NumpyPickle.h"
#include "base/PickleReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = "fuzz.pkl";
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    pickle::Arena arena;
    try {
        const pickle::Value* root = pickle::parse(path, bytes, arena);
        fuzz::require(root != nullptr, "parse returns a value");
        if (root->kind == pickle::Kind::Dict)
            for (std::size_t i = 0; i + 1 < root->items.size(); i += 2) {
                try {
                    const pickle::NdArray array = pickle::toNdArray(path, "key", *root->items[i + 1]);
                    const std::vector<double> values = array.toDoubles();
                    fuzz::require(values.size() == array.count(), "one double per element");
                    if (array.kind != 'f')
                        fuzz::require(array.toIntegers().size() == array.count(), "one integer per element");
                    (void)array.dtypeName();
                    (void)array.shapeText();
                } catch (const Error& e) {
                    fuzz::requireNamesFile(e, path);
                }
            }
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
