// Case files: flat TOML (toml++) with the names of MODEL.md section 1, and the validation
// rules of legacy_fortran/src/case_input.f90, checked in the same order with the same
// messages, so that both programs reject a bad case with the same line.
#include "microimpact/case.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "fortran_text.hpp"
#include "microimpact/material.hpp"

namespace microimpact {

using detail::fortran_g0;
namespace {

// Which Case member a name sets; the member's type decides what the file may give.
using Member =
    std::variant<double Case::*, std::optional<double> Case::*, std::int64_t Case::*, AdhesionLaw Case::*>;

struct Field {
    std::string_view name;
    Member member;
};

// MODEL.md section 1, in its order, plus `v0` (trajectory cases).
const std::array<Field, 20> fields{{
    {"radius", &Case::radius},
    {"mass", &Case::mass},
    {"young", &Case::young},
    {"poisson", &Case::poisson},
    {"substrate_young", &Case::substrate_young},
    {"substrate_poisson", &Case::substrate_poisson},
    {"a0", &Case::a0},
    {"adhesion_force", &Case::adhesion_force},
    {"hamaker", &Case::hamaker},
    {"yield_strength", &Case::yield_strength},
    {"damping", &Case::damping},
    {"adhesion_law", &Case::adhesion_law},
    {"tail_eps", &Case::tail_eps},
    {"n_hertz", &Case::n_hertz},
    {"n_gap", &Case::n_gap},
    {"max_steps", &Case::max_steps},
    {"v_min", &Case::v_min},
    {"v_max", &Case::v_max},
    {"n_points", &Case::n_points},
    {"v0", &Case::v0},
}};

// Physical-range guards of case_input.f90 (docs/model.md): the model is for micro-particles,
// and fewer steps per Hertz contact time cannot resolve the contact.
constexpr double max_radius = 1.0e-3;
constexpr std::int64_t min_n_hertz = 50;

// A case file is a few hundred bytes; refusing anything huge keeps `run /dev/zero` from
// reading forever.
constexpr std::size_t max_case_file_bytes = 1 << 20;

std::string known_names() {
    std::string s;
    for (const Field& f : fields) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
}

// User text echoed in a message stays on one line and readable: control bytes and
// non-ASCII bytes become \xNN.
std::string printable(std::string_view text) {
    std::string s;
    for (const char ch : text) {
        const auto byte = static_cast<unsigned char>(ch);
        if (byte >= 0x20 && byte < 0x7f)
            s += ch;
        else
            s += fmt::format("\\x{:02x}", byte);
    }
    return s;
}

std::string_view type_phrase(toml::node_type type) {
    switch (type) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a floating-point number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::date: return "a date";
        case toml::node_type::time: return "a time";
        case toml::node_type::date_time: return "a date-time";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        case toml::node_type::none: break;
    }
    return "nothing";
}


// The checks of case_input.f90 (positive, non_negative, poisson_ratio, at_least).
void check_positive(const std::string& source, std::string_view name, double x) {
    if (!(x > 0.0 && x <= std::numeric_limits<double>::max()))
        throw InputError(
            fmt::format("{}: {}: must be a finite number > 0 (got {})", source, name, fortran_g0(x)));
}

void check_non_negative(const std::string& source, std::string_view name, double x) {
    if (!(x >= 0.0 && x <= std::numeric_limits<double>::max()))
        throw InputError(
            fmt::format("{}: {}: must be a finite number >= 0 (got {})", source, name, fortran_g0(x)));
}

void check_poisson_ratio(const std::string& source, std::string_view name, double x) {
    if (!(x > -1.0 && x < 0.5))
        throw InputError(fmt::format("{}: {}: must be in (-1, 0.5) (got {})", source, name, fortran_g0(x)));
}

void check_at_least(const std::string& source, std::string_view name, std::int64_t n, std::int64_t lowest) {
    if (!(n >= lowest))
        throw InputError(fmt::format("{}: {}: must be an integer >= {} (got {})", source, name, lowest, n));
}

// One `key = value` of the file, located for messages as file:line:column.
struct Entry {
    std::string key;
    const toml::node* value;
    toml::source_position where;
};

std::string located(const std::string& source, const toml::source_position& where) {
    return fmt::format("{}:{}:{}", source, where.line, where.column);
}

// Store one value into its member, refusing a value of the wrong type.
void assign(Case& c, std::optional<std::string>& law_text, const Field& field, const Entry& e,
            const std::string& source) {
    const toml::node& v = *e.value;
    const auto wrong_type = [&](std::string_view expected) {
        return InputError(fmt::format("{}: {}: expected {}, got {}", located(source, e.where), field.name,
                                      expected, type_phrase(v.type())));
    };
    // A real key takes a TOML float or integer; an integer key only a TOML integer.
    const auto real_value = [&]() -> double {
        if (const auto* f = v.as_floating_point()) return f->get();
        if (const auto* i = v.as_integer()) return static_cast<double>(i->get());
        throw wrong_type("a number");
    };
    std::visit(
        [&](auto member) {
            using T = std::remove_cvref_t<decltype(c.*member)>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
                c.*member = real_value();
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                const auto* i = v.as_integer();
                if (!i) throw wrong_type("an integer");
                c.*member = i->get();
            } else {
                static_assert(std::is_same_v<T, AdhesionLaw>);
                const auto* s = v.as_string();
                if (!s) throw wrong_type("a string (\"tomas\" or \"plastic-core\")");
                law_text = s->get();  // checked after the types of all names, as the Fortran does
            }
        },
        field.member);
}

}  // namespace

std::string_view to_string(AdhesionLaw law) {
    switch (law) {
        case AdhesionLaw::tomas: return "tomas";
        case AdhesionLaw::plastic_core: break;
    }
    return "plastic-core";
}

namespace {

// Case files are ASCII except on comment lines. Checked before toml++ sees the text: its 3.3
// parser reaches __builtin_unreachable on some non-ASCII characters where it expects
// whitespace, a value or string content (found by fuzz/fuzz_case_reader, e.g. on
// `n_points=\u035b`), which is undefined behaviour. Multi-line strings are refused too: a case
// file has no use for them, and without them a line starting with `#` is surely a comment.
void require_ascii_outside_comment_lines(std::string_view text, const std::string& source) {
    std::size_t line_no = 0;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view line = text.substr(start, end - start);
        ++line_no;
        start = end + 1;
        const std::size_t first = line.find_first_not_of(" \t");
        if (first != std::string_view::npos && line[first] == '#') continue;
        for (const std::string_view quotes : {R"(""")", "'''"})
            if (const std::size_t at = line.find(quotes); at != std::string_view::npos)
                throw InputError(fmt::format("{}:{}:{}: multi-line strings are not allowed in a case file",
                                             source, line_no, at + 1));
        for (std::size_t i = 0; i < line.size(); ++i)
            if (static_cast<unsigned char>(line[i]) >= 0x80)
                throw InputError(fmt::format("{}:{}:{}: non-ASCII character (case files are ASCII; only "
                                             "comment lines, starting with #, may hold other text)",
                                             source, line_no, i + 1));
    }
}

}  // namespace

Case parse_case(std::string_view toml_text, const std::string& source) {
    require_ascii_outside_comment_lines(toml_text, source);
    toml::table table;
    try {
        table = toml::parse(toml_text, source);
    } catch (const toml::parse_error& err) {
        throw InputError(fmt::format("{}: TOML syntax error: {}", located(source, err.source().begin),
                                     printable(err.description())));
    }

    // Check the entries in file order, so that the first problem reported is the first
    // in the file (toml::table itself is ordered by key).
    std::vector<Entry> entries;
    for (const auto& [key, value] : table)
        entries.push_back({std::string(key.str()), &value, key.source().begin});
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.where.line != b.where.line ? a.where.line < b.where.line : a.where.column < b.where.column;
    });

    Case c;
    std::optional<std::string> law_text;
    bool substrate_young_set = false, substrate_poisson_set = false;
    for (const Entry& e : entries) {
        const std::string key = printable(e.key);
        if (e.value->is_table() || e.value->is_array())
            throw InputError(fmt::format(
                "{}: {}: {} is not allowed (a case file holds top-level `name = value` lines only)",
                located(source, e.where), key, e.value->is_table() ? "a table" : "an array"));
        const auto field =
            std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.name == e.key; });
        if (field == fields.end())
            throw InputError(fmt::format("{}: {}: unknown key (expected one of: {})",
                                         located(source, e.where), key, known_names()));
        assign(c, law_text, *field, e, source);
        substrate_young_set = substrate_young_set || field->name == "substrate_young";
        substrate_poisson_set = substrate_poisson_set || field->name == "substrate_poisson";
    }
    // The substrate defaults to the particle, also when the particle's values are overridden.
    if (!substrate_young_set) c.substrate_young = c.young;
    if (!substrate_poisson_set) c.substrate_poisson = c.poisson;

    if (law_text) {
        if (*law_text == "tomas")
            c.adhesion_law = AdhesionLaw::tomas;
        else if (*law_text == "plastic-core")
            c.adhesion_law = AdhesionLaw::plastic_core;
        else
            throw InputError(
                fmt::format("{}: adhesion_law: unknown value \"{}\" (expected \"tomas\" or \"plastic-core\")",
                            source, printable(*law_text)));
    }

    validate_case(c, source);
    return c;
}

Case read_case_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(fmt::format("{}: cannot open: is a directory", path));
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw InputError(
            fmt::format("{}: cannot open: {}", path, err != 0 ? std::strerror(err) : "cannot open the file"));
    }
    std::string text;
    std::array<char, 65536> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_case_file_bytes)
            throw InputError(fmt::format("{}: cannot read: larger than {} bytes, not a case file", path,
                                         max_case_file_bytes));
    }
    if (in.bad()) throw InputError(fmt::format("{}: cannot read: {}", path, std::strerror(errno)));
    return parse_case(text, path);
}


// Same rules, same order and same messages as read_case in legacy_fortran/src/case_input.f90
// (the adhesion_law value is checked while parsing, before these, as there).
void validate_case(const Case& c, const std::string& source) {
    check_positive(source, "radius", c.radius);
    if (!(c.radius <= max_radius))
        throw InputError(
            fmt::format("{}: radius: must be <= 1e-3 m: the contact model is for micro-particles (got {})",
                        source, fortran_g0(c.radius)));
    check_positive(source, "mass", c.mass);
    check_positive(source, "young", c.young);
    check_poisson_ratio(source, "poisson", c.poisson);
    check_positive(source, "substrate_young", c.substrate_young);
    check_poisson_ratio(source, "substrate_poisson", c.substrate_poisson);
    check_positive(source, "a0", c.a0);
    check_non_negative(source, "adhesion_force", c.adhesion_force);
    check_non_negative(source, "hamaker", c.hamaker);
    if (c.yield_strength) check_positive(source, "yield_strength", *c.yield_strength);
    check_non_negative(source, "damping", c.damping);
    if (!(c.tail_eps > 0.0 && c.tail_eps <= 1.0))
        throw InputError(
            fmt::format("{}: tail_eps: must be in (0, 1] (got {})", source, fortran_g0(c.tail_eps)));
    if (!(c.n_hertz >= min_n_hertz))
        throw InputError(
            fmt::format("{}: n_hertz: must be an integer >= {} (got {}): fewer steps per "
                        "Hertz contact time cannot resolve the contact",
                        source, min_n_hertz, c.n_hertz));
    check_at_least(source, "n_gap", c.n_gap, 1);
    check_at_least(source, "max_steps", c.max_steps, 1);
    check_at_least(source, "n_points", c.n_points, 2);
    check_positive(source, "v_min", c.v_min);
    check_positive(source, "v_max", c.v_max);
    if (!(c.v_max > c.v_min))
        throw InputError(fmt::format("{}: v_max: must be greater than v_min (got {} <= {})", source,
                                     fortran_g0(c.v_max), fortran_g0(c.v_min)));
    if (c.v0) check_positive(source, "v0", *c.v0);
}

}  // namespace microimpact
