#pragma once
// Debian's libtorch-dev ships c10d/reducer.hpp but not the distributed-autograd header it
// includes, of which it uses two names only: the type of a gradient callback (checked by a
// static_assert) and the pointer type of a context it holds. This file gives exactly those, as
// upstream declares them; CMake adds it only when the real header is missing. Parley never uses
// distributed autograd (RPC), so no other part of that class is ever needed.
#include <functional>
#include <memory>

#include <ATen/core/Tensor.h>

namespace torch {
namespace distributed {
namespace autograd {

class DistAutogradContext {
public:
    using GradCallback = std::function<bool(at::Tensor&)>;
};
using ContextPtr = std::shared_ptr<DistAutogradContext>;

}  // namespace autograd
}  // namespace distributed
}  // namespace torch
