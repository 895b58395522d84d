// Case files: flat TOML with the keys of docs/model.md section 1.1 (cases/*.toml, or any file
// a user writes the same way); absent keys take their defaults.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "microimpact/core/case.hpp"

namespace microimpact {

// Bad input from a user, as one line naming the file and the key (or flag). The command line
// maps it to exit status 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parse and validate TOML text; `source` names the file in messages. Throws InputError.
Case parse_case(std::string_view toml_text, const std::string& source);

// Read and validate a case file. Throws InputError (unreadable file, bad TOML, unknown key,
// wrong type, bad value), the message naming the file and the key.
Case read_case_file(const std::string& path);

}  // namespace microimpact
