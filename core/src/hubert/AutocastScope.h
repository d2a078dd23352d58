#pragma once
// RAII for libtorch 1.13's CPU autocast (it has no C++ guard of its own): inside the scope,
// matmuls and convolutions run in bf16 while norms and softmax stay fp32. Weight casts are
// cached for the scope's lifetime, so windows of one clip share them.
#include <ATen/autocast_mode.h>

namespace parley::hubert {

class AutocastScope {
public:
    explicit AutocastScope(bool enabled) : enabled_(enabled) {
        if (!enabled_) return;
        previousEnabled_ = at::autocast::is_cpu_enabled();
        previousType_ = at::autocast::get_autocast_cpu_dtype();
        at::autocast::set_cpu_enabled(true);
        at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
        at::autocast::increment_nesting();
    }
    ~AutocastScope() {
        if (!enabled_) return;
        if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
        at::autocast::set_cpu_enabled(previousEnabled_);
        at::autocast::set_autocast_cpu_dtype(previousType_);
    }
    AutocastScope(const AutocastScope&) = delete;
    AutocastScope& operator=(const AutocastScope&) = delete;

private:
    bool enabled_;
    bool previousEnabled_ = false;
    at::ScalarType previousType_ = at::kBFloat16;
};

}  // namespace parley::hubert
