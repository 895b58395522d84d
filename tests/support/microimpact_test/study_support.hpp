// What the tests of the application layer (cpp/study) share: each front end's argument names
// and the text of the InputError a call throws.
#pragma once

#include <functional>
#include <string>

#include "microimpact/io/case_file.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::test {

inline constexpr study::ArgumentNames flags{"--"}, arguments{""};

// The message of the InputError that f throws, or "(no InputError)".
inline std::string input_error_text(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

}  // namespace microimpact::test
