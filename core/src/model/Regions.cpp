#include "model/Regions.h"

namespace parley::model {

RegionSet regionsOf(const Dataset& data, std::string* warning) {
    const auto& masks = data.masks();
    auto pick = [&](std::initializer_list<const char*> names) -> const VertexIndices* {
        for (const char* n : names) {
            auto it = masks.find(n);
            if (it != masks.end() && !it->second.empty()) return &it->second;
        }
        return nullptr;
    };
    RegionSet r;
    VertexIndices all(data.vertexCount());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
    std::string missing;
    if (auto* m = pick({"lips", "lip", "lve"})) r.lips = *m;
    else {
        r.lips = all;
        missing += " lips";
    }
    if (auto* m = pick({"upper", "upper_face", "fdd"})) r.upper = *m;
    else {
        r.upper = all;
        missing += " upper";
    }
    if (auto* m = pick({"face"})) r.face = *m;
    if (warning && !missing.empty())
        *warning = data.root() + ": no region mask for" + missing + "; those metrics use all vertices";
    return r;
}

}  // namespace parley::model
