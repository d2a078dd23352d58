// libFuzzer target for the .parleychar reader (readCharacter: the JSON directory, every array
// checked against the file's size and its CRC before use, then the binding's consistency): a
// binding that reads must carry its rest frame onto the character as finite positions.
#include <cmath>

#include "FuzzInput.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/Retargeter.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace parley;
    const std::string path = fuzz::writeInput(data, size, "input.parleychar");
    try {
        const character::CharacterBinding binding = character::readCharacter(path);
        fuzz::require(binding.bindings.size() == binding.targetVertexCount(), "every character vertex is bound");
        // Tiny bindings only: a valid hand-made file may describe a large mesh, which is not the
        // reader's business to refuse, and the retargeting of one is slow work, not a finding.
        if (binding.targetVertexCount() > 4096 || binding.sourceVertexCount() > 4096) return 0;
        std::vector<float> frame(binding.targetVertexCount() * 3);
        character::Retargeter(binding).apply(binding.sourceRest.data(), frame.data());
        for (float v : frame) fuzz::require(std::isfinite(v), "the rest frame retargets to finite positions");
    } catch (const Error& e) {
        fuzz::requireNamesFile(e, path);
    }
    return 0;
}
