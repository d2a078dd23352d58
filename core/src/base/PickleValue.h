#pragma once
// The values a pickle stream can build, as plain data: the reader never calls anything, it only
// records what a `REDUCE`/`BUILD` would have called, and NumpyPickle interprets the few shapes it
// knows. Values live in an arena and refer to each other by raw pointer, so shared (memoised) and
// even cyclic references are fine and destruction is flat (no recursion on hostile nesting).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace parley::pickle {

enum class Kind { None, Bool, Int, Float, Bytes, Text, Tuple, List, Dict, Set, Global, Object };

struct Value {
    Kind kind = Kind::None;
    bool boolean = false;
    std::int64_t integer = 0;
    double real = 0.0;
    std::string text;            // Bytes: raw bytes; Text: UTF-8; Global: "module.name"
    std::vector<Value*> items;   // Tuple/List/Set elements; Dict: key, value, key, value ...
    Value* callable = nullptr;   // Object: what REDUCE/NEWOBJ would call ...
    Value* arguments = nullptr;  // ... with these arguments (a Tuple)
    Value* state = nullptr;      // Object: what BUILD passed to __setstate__

    bool isText() const { return kind == Kind::Text || kind == Kind::Bytes; }
};

// A Python-ish name for error messages: "dict", "list", "numpy.core.multiarray._reconstruct(...)".
std::string describe(const Value& value);

class Arena {
public:
    Value* make(Kind kind) {
        values_.push_back(std::make_unique<Value>());
        values_.back()->kind = kind;
        return values_.back().get();
    }

private:
    std::vector<std::unique_ptr<Value>> values_;
};

}  // namespace parley::pickle
