#pragma once
// The message of the parley::Error a call throws, or "no error": for tests of what an error says.
#include <functional>
#include <string>

#include "parley/base/Error.h"

namespace parley::test {

inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace parley::test
