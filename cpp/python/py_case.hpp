// The Python module's case (docs/python.md): a validated Case with its derived constants,
// the settings it was made from and where it came from. It is made the way the command line
// makes one (io: the case-file reader and the one key table, core/case_keys.hpp), so that it
// is refused with the same words; the impacts are the core's. No physics here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>

#include "microimpact/core/case.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact::python {

namespace py = pybind11;

// What the command line prints on stderr as "microimpact: note: ..." or "microimpact:
// warning: ...", for the Python layer to give to warnings.warn. `failure` is a numerical
// failure (docs/model.md section 4.3), which the command line reports with exit status 3.
struct Notice {
    enum class Kind { note, warning, failure };
    Kind kind;
    std::string text;
};
using Notices = std::vector<Notice>;

// The case and everything made once from it.
struct PyCase {
    std::string source;                 // the file as given; empty for a case made from keywords
    std::vector<CaseSetting> settings;  // the keys given, in order
    Case c;
    Material mat;
    Notices notices;                    // the note on a default mass with another radius

    // "SOURCE: TEXT", or TEXT for a case made from keywords: the command line's words.
    std::string located(std::string_view text) const;
    // A ParameterError of this case as the ValueError the command line's message would be.
    [[noreturn]] void refuse(const ParameterError& e) const;
};

// Case.from_file: read and validate as `microimpact` does (FileNotFoundError or OSError when
// the file cannot be read, ValueError for anything the reader refuses).
PyCase case_from_file(const std::string& path);
// Case(**keys): keys of case_keys() with Python values of the types they take (TypeError
// naming the key otherwise), then the reader's rules (ValueError with its words). `source`
// names the file the keys were read from, for a case unpickled (empty: keywords).
PyCase case_from_keys(const py::dict& keys, const std::string& source);

// A Python real number (not a bool) as a double; TypeError naming `name` otherwise, ValueError
// beyond the range of a double.
double real_argument(std::string_view name, const py::handle& value);

// Every key (None where absent), the keys given, the derived constants of the tables' header.
py::dict case_values(const PyCase& pc);
py::dict given_values(const PyCase& pc);
py::dict derived_constants(const PyCase& pc);

// Notices as a list of (kind, text) tuples, kind "note", "warning" or "failure".
py::list notice_list(const Notices& notices);

// Raises ValueError with `text` (the message of the command line after "microimpact: error: ").
[[noreturn]] void value_error(const std::string& text);

}  // namespace microimpact::python
