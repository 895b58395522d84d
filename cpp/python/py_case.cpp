#include "py_case.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <pybind11/stl.h>

#include "py_bindings.hpp"

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact::python {
namespace {

// The derived constants, default mass note and all: what load_case of the command line does
// after reading (cpp/app/cli_support.cpp).
void derive(PyCase& pc) {
    try {
        pc.mat = derive_material(pc.c.material);
    } catch (const ParameterError& e) {
        pc.refuse(e);
    }
    if (const auto note = default_mass_note(pc.c.material)) pc.notices.push_back({Notice::Kind::note, pc.located(*note)});
}

std::string known_keys() {
    std::string s;
    for (const CaseKey& k : case_keys()) s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}

[[noreturn]] void type_error(const std::string& text) { throw py::type_error(text); }

[[noreturn]] void os_error(PyObject* type, const std::string& text) {
    PyErr_SetString(type, text.c_str());
    throw py::error_already_set();
}

// Case.to_file: `text` as `path`, whole or not at all (io's write_file_atomically); an
// existing file is kept unless `overwrite` (FileExistsError), a failed write is an OSError.
void write_case_file(const std::string& path, const std::string& text, bool overwrite) {
    if (path.find('\0') != std::string::npos)
        value_error(printable(path) + ": cannot write: the file name holds a NUL character");
    std::error_code ec;
    if (!overwrite && std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
        os_error(PyExc_FileExistsError, printable(path) + ": cannot write: a file of that name exists (overwrite=True "
                                                          "replaces it)");
    try {
        write_file_atomically(path, [&](std::ostream& out) { out << text; });
    } catch (const OutputError& e) {
        os_error(PyExc_OSError, e.what());
    }
}

std::string type_name(const py::handle& value) { return py::str(py::type::handle_of(value).attr("__name__")); }

// A str as UTF-8, a lone surrogate ("\udcff") as its escape: pybind11's own cast would
// raise its internal cast error, and a message can show the escape.
std::string utf8_text(const py::handle& text) {
    return py::reinterpret_borrow<py::str>(text).attr("encode")("utf-8", "backslashreplace").cast<std::string>();
}

// What a key takes, from its slot: a new kind of slot does not compile until it is said here
// how Python gives and shows its values.
enum class KeyKind { real, optional_real, integer, word, velocity_list };
KeyKind kind_of(const CaseKey& key) {
    return std::visit(
        [](auto get) {
            using T = std::remove_cvref_t<decltype(get(std::declval<Case&>()))>;
            if constexpr (std::is_same_v<T, double>) return KeyKind::real;
            else if constexpr (std::is_same_v<T, std::optional<double>>) return KeyKind::optional_real;
            else if constexpr (std::is_same_v<T, std::int64_t>) return KeyKind::integer;
            else if constexpr (std::is_same_v<T, AdhesionLaw> || std::is_same_v<T, GridSpacing> ||
                               std::is_same_v<T, PullOff>)
                return KeyKind::word;
            else {
                static_assert(std::is_same_v<T, std::vector<double>>, "a new kind of key: say how Python gives and shows it");
                return KeyKind::velocity_list;
            }
        },
        key.slot);
}

// The words a word key takes, as the reader's type error says them.
std::string word_choices(const CaseKey& key) {
    if (std::holds_alternative<GridSpacingSlot>(key.slot)) return "\"log\" or \"linear\"";
    if (std::holds_alternative<PullOffSlot>(key.slot)) return "\"dmt\", \"jkr\" or \"tomas\"";
    return "\"tomas\" or \"plastic-core\"";
}

bool is_instance(const py::handle& value, const char* abc) {
    return py::isinstance(value, py::module_::import("numbers").attr(abc));
}

// A sequence of real numbers (a list, a tuple, a 1-D numpy array) as the items of an array
// value, each the float it is (velocities = [...] of a case file).
std::vector<CaseValue> velocity_items(const std::string& name, const py::handle& value) {
    const auto expected = [&] {
        type_error(name + ": expected a sequence of velocities (velocities=[0.1, 0.5, 2]), got " + type_name(value));
    };
    if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || !py::hasattr(value, "__len__") ||
        !py::hasattr(value, "__getitem__"))
        expected();
    if (py::hasattr(value, "ndim") && value.attr("ndim").cast<int>() != 1) expected();
    std::vector<CaseValue> items;
    for (const py::handle item : py::iter(value)) {
        CaseValue x;
        x.type = ValueType::real;
        x.real = real_argument(name + "[" + std::to_string(items.size() + 1) + "]", item);
        items.push_back(std::move(x));
    }
    return items;
}

// A Python value as a case file's value of the type the key takes, in the words of the case
// file's type errors ("expected a number, got ..."): a real key takes any real number but a
// bool, an integer key an integral number (not 1e6: int(1e6)), the adhesion law a str.
CaseValue case_value(const CaseKey& key, const py::handle& value) {
    const std::string name(key.name);
    CaseValue v;
    const bool boolean = PyBool_Check(value.ptr());
    const KeyKind kind = kind_of(key);
    if (kind == KeyKind::word) {
        if (!py::isinstance<py::str>(value))
            type_error(name + ": expected a string (" + word_choices(key) + "), got " + type_name(value));
        v.type = ValueType::string;
        v.text = utf8_text(value);
    } else if (kind == KeyKind::velocity_list) {
        v.type = ValueType::array;
        v.items = velocity_items(name, value);
    } else if (kind == KeyKind::integer) {
        if (boolean || !is_instance(value, "Integral"))
            type_error(name + ": expected an integer, got " + type_name(value) +
                       (is_instance(value, "Real") ? " (write the number as an int: 1000000, or int(1e6))" : ""));
        int overflow = 0;
        const long long n = PyLong_AsLongLongAndOverflow(py::int_(py::reinterpret_borrow<py::object>(value)).ptr(), &overflow);
        if (overflow != 0) value_error(name + ": integer out of the 64-bit range");
        v.type = ValueType::integer;
        v.integer = n;
        v.real = static_cast<double>(n);
    } else {
        v.type = ValueType::real;
        v.real = real_argument(name, value);
    }
    return v;
}

// A key that may be absent (None): an optional real, or the list (absent: a computed grid).
bool optional_key(const CaseKey& key) {
    return kind_of(key) == KeyKind::optional_real || kind_of(key) == KeyKind::velocity_list;
}

// A given value as Python sees it: a real key's value as the float it was read as (an
// integer's text too, -0 as -0.0).
py::object python_value(const CaseSetting& s) {
    const CaseValue& v = s.entry.value;
    if (v.type == ValueType::string) return py::str(v.text);
    if (v.type == ValueType::array) {
        py::list l;
        for (const CaseValue& x : v.items) l.append(py::float_(x.real));
        return l;
    }
    if (kind_of(*s.key) == KeyKind::integer) return py::int_(v.integer);
    return py::float_(v.real);
}

}  // namespace

double real_argument(std::string_view name, const py::handle& value) {
    if (PyBool_Check(value.ptr()) || !is_instance(value, "Real"))
        type_error(std::string(name) + ": expected a number, got " + type_name(value));
    // float() of an int is correctly rounded, as the reader reads an integer's text.
    try {
        return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
    } catch (const py::error_already_set& e) {
        if (!e.matches(PyExc_OverflowError)) throw;
        value_error(std::string(name) + ": beyond the range of a double");
    }
}

std::string PyCase::located(std::string_view text) const { return with_source(source, text); }

void PyCase::refuse(const ParameterError& e) const { value_error(message(e, source)); }

void value_error(const std::string& text) { throw py::value_error(text); }

PyCase case_from_file(const std::string& path) {
    // The C library would open the file name up to the NUL: "a.toml\0junk" as a.toml.
    if (path.find('\0') != std::string::npos)
        value_error(printable(path) + ": cannot open: the file name holds a NUL character");
    PyCase pc;
    pc.source = path;
    std::string text;
    try {
        text = read_case_text(path);
    } catch (const InputError& e) {
        // The reader's reasons, as Python's errors: missing, a directory, not readable, or
        // readable but no case file (larger than a case file can be: /dev/zero).
        std::error_code ec;
        const std::filesystem::file_status status = std::filesystem::status(path, ec);
        PyObject* type = !std::filesystem::exists(status)      ? PyExc_FileNotFoundError
                         : std::filesystem::is_directory(status) ? PyExc_IsADirectoryError
                         : std::ifstream(path)                   ? PyExc_ValueError
                                                                 : PyExc_OSError;
        PyErr_SetString(type, e.what());
        throw py::error_already_set();
    }
    try {
        pc.settings = case_settings(text, path);
        pc.c = case_from_settings(pc.settings, path);
    } catch (const InputError& e) {
        value_error(e.what());
    }
    derive(pc);
    return pc;
}

PyCase case_from_keys(const py::dict& keys, const std::string& source) {
    PyCase pc;
    pc.source = source;
    for (const auto& [name_object, value] : keys) {
        const std::string name = utf8_text(py::str(name_object));
        const CaseKey* key = find_case_key(name);
        if (!key) type_error(name + ": unknown key (expected one of: " + known_keys() + ")");
        if (value.is_none()) {
            if (optional_key(*key)) continue;  // absent, as in a file without the key
            type_error(name + ": expected a value, got None (only keys that may be absent take None)");
        }
        CaseEntry entry;
        entry.key = name;
        entry.value = case_value(*key, value);
        pc.settings.push_back({key, std::move(entry)});
    }
    try {
        pc.c = case_from_settings(pc.settings, pc.source);
    } catch (const InputError& e) {
        value_error(e.what());
    }
    derive(pc);
    return pc;
}

py::dict case_values(const PyCase& pc) {
    py::dict d;
    Case& slots = const_cast<Case&>(pc.c);  // the slots are only read
    for (const CaseKey& key : case_keys()) {
        if (!listed_in_outputs(pc.c, key)) continue;  // as the tables' inputs
        if (set_by_literature_key(pc.c.material, key.name)) {  // None, as the tables' inputs
            d[py::str(std::string(key.name))] = py::none();
            continue;
        }
        d[py::str(std::string(key.name))] = std::visit(
            [&](auto get) -> py::object {
                using T = std::remove_cvref_t<decltype(get(slots))>;
                if constexpr (std::is_same_v<T, double>) return py::float_(get(slots));
                else if constexpr (std::is_same_v<T, std::optional<double>>)
                    return get(slots) ? py::object(py::float_(*get(slots))) : py::object(py::none());
                else if constexpr (std::is_same_v<T, std::int64_t>) return py::int_(get(slots));
                else if constexpr (std::is_same_v<T, PullOff>)
                    return get(slots) == PullOff::none ? py::object(py::none())
                                                       : py::object(py::str(std::string(to_string(get(slots)))));
                else if constexpr (std::is_same_v<T, AdhesionLaw> || std::is_same_v<T, GridSpacing>)
                    return py::str(std::string(to_string(get(slots))));
                else {
                    static_assert(std::is_same_v<T, std::vector<double>>, "a new kind of key: say how Python sees it");
                    if (get(slots).empty()) return py::none();  // a computed grid
                    return py::cast(get(slots));
                }
            },
            key.slot);
    }
    return d;
}

py::dict given_values(const PyCase& pc) {
    py::dict d;
    for (const CaseSetting& s : pc.settings) d[py::str(std::string(s.key->name))] = python_value(s);
    return d;
}

py::dict derived_constants(const PyCase& pc) {
    const Material& m = pc.mat;
    // The header of every table (write_material_comments): null where the model leaves it undefined.
    const auto plastic = [&](double x) { return m.elastic ? py::object(py::none()) : py::object(py::float_(x)); };
    py::dict d;
    d["E_star"] = m.E_star;
    d["k_H"] = m.k_H;
    d["h_Y"] = plastic(m.h_Y);
    d["F_Y"] = plastic(m.F_Y);
    d["kappa_p"] = plastic(m.kappa_p);
    d["p_vdW"] = m.p_vdW;
    d["gamma"] = m.gamma;
    d["s_c"] = m.s_c;
    return d;
}

py::list notice_list(const Notices& notices) {
    py::list l;
    for (const Notice& n : notices) {
        const char* kind = n.kind == Notice::Kind::note ? "note" : n.kind == Notice::Kind::warning ? "warning" : "failure";
        l.append(py::make_tuple(kind, n.text));
    }
    return l;
}

void bind_case(py::module_& m) {
    py::class_<PyCase>(m, "CaseData", "A validated case (use microimpact.Case)")
        .def_readonly("source", &PyCase::source)
        .def("values", &case_values, "every key, None where absent")
        .def("given", &given_values, "the keys given, in order")
        .def("derived", &derived_constants, "the derived constants of the tables' header")
        .def("notices", [](const PyCase& pc) { return notice_list(pc.notices); });
    m.def("case_from_file", &case_from_file, py::arg("path"));
    m.def("case_from_keys", &case_from_keys, py::arg("keys"), py::arg("source") = "");
    m.def("write_case_file", &write_case_file, py::arg("path"), py::arg("text"), py::arg("overwrite"));
    py::list keys;
    for (const CaseKey& k : case_keys()) {
        if (is_oblique_key(k)) continue;  // KEYS: the head-on keys (the oblique ones: docs/python.md)
        constexpr const char* names[] = {"real", "optional real", "integer", "word", "velocity list"};
        const char* kind = names[static_cast<int>(kind_of(k))];
        keys.append(py::make_tuple(std::string(k.name), std::string(k.unit), kind, std::string(k.meaning),
                                   std::string(k.range)));
    }
    m.attr("KEYS") = py::tuple(keys);
}

}  // namespace microimpact::python
