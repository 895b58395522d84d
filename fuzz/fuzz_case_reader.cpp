// libFuzzer target for the case-file reader: any input must either give a valid Case or
// throw InputError with a one-line message. Anything else (a crash, a sanitizer report,
// another exception, a multi-line message, a Case that fails its own validation) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/kernels/material.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const microimpact::Case c = microimpact::parse_case(text, "fuzz.toml");
        microimpact::validate_case(c);  // accepted cases stay valid
        try {
            (void)microimpact::derive_material(c.material);
        } catch (const microimpact::ParameterError& e) {
            throw microimpact::input_error(e, "fuzz.toml");
        }
    } catch (const microimpact::InputError& e) {
        const std::string_view message = e.what();
        if (message.empty() || message.find('\n') != std::string_view::npos) std::abort();
    }
    return 0;
}
