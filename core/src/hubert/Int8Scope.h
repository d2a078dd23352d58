#pragma once
// Inside the scope, HuBERT's linear layers (Dense) run as int8 GEMMs; everything else, and any
// other thread, is unaffected. A thread-local flag, like libtorch's autocast state.
namespace parley::hubert {

class Int8Scope {
public:
    explicit Int8Scope(bool enabled) : previous_(active_) { active_ = active_ || enabled; }
    ~Int8Scope() { active_ = previous_; }
    Int8Scope(const Int8Scope&) = delete;
    Int8Scope& operator=(const Int8Scope&) = delete;
    static bool active() { return active_; }

private:
    bool previous_;
    static thread_local bool active_;
};

}  // namespace parley::hubert
