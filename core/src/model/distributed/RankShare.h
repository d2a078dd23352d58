#pragma once
// Which samples of a global batch a rank takes: a contiguous share, the first `size % world`
// ranks one more than the rest, so the shares are disjoint, cover the batch and keep its order.
#include <cstddef>
#include <utility>

namespace parley::model {

inline std::pair<std::size_t, std::size_t> rankShare(std::size_t size, int world, int rank) {
    const std::size_t w = std::size_t(world), r = std::size_t(rank);
    const std::size_t base = size / w, extra = size % w;
    const std::size_t begin = r * base + std::min(r, extra);
    return {begin, begin + base + (r < extra ? 1 : 0)};
}

}  // namespace parley::model
