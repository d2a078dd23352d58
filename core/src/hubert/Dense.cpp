#include "hubert/Dense.h"

#include <ATen/Context.h>
#include <ATen/core/dispatch/Dispatcher.h>

#include <algorithm>

#include "hubert/Int8Scope.h"
#include "parley/base/Error.h"

namespace parley::hubert {

thread_local bool Int8Scope::active_ = false;

namespace {

// Looked up once: the dispatcher's table is searched by name.
const c10::OperatorHandle& prepackOp() {
    static const c10::OperatorHandle handle =
        c10::Dispatcher::singleton().findSchemaOrThrow("quantized::linear_prepack", "");
    return handle;
}
const c10::OperatorHandle& linearDynamicOp() {
    static const c10::OperatorHandle handle =
        c10::Dispatcher::singleton().findSchemaOrThrow("quantized::linear_dynamic", "");
    return handle;
}

}  // namespace

bool int8Available() {
    const auto& engines = at::globalContext().supportedQEngines();
    return std::find(engines.begin(), engines.end(), at::QEngine::ONEDNN) != engines.end();
}

torch::Tensor DenseImpl::forward(const torch::Tensor& x) {
    // Training and GPUs keep the float path: int8 is an inference option on the CPU.
    if (!Int8Scope::active() || !x.device().is_cpu() || torch::GradMode::is_enabled())
        return torch::linear(x, weight, bias);
    if (!int8Available())
        throw Error("int8 needs libtorch's oneDNN quantised engine, which this libtorch does not have");
    if (packedVersion_ != int64_t(weight._version()) || packed_.isNone()) {
        at::globalContext().setQEngine(at::QEngine::ONEDNN);
        // Per-tensor scale: per-channel scales measured 2-5x the error on this libtorch.
        const double scale = std::max(weight.abs().max().item<double>(), 1e-12) / 127.0;
        std::vector<c10::IValue> stack{at::quantize_per_tensor(weight.contiguous(), scale, 0, at::kQInt8), bias};
        prepackOp().callBoxed(stack);
        packed_ = stack[0];
        packedVersion_ = int64_t(weight._version());
    }
    std::vector<c10::IValue> stack{x.to(torch::kFloat32).contiguous(), packed_, false};
    linearDynamicOp().callBoxed(stack);
    return stack[0].toTensor();
}

}  // namespace parley::hubert
