// Case files: flat TOML (toml++) with the keys of docs/model.md section 1.1, checked by the
// rules of the core (validate_case) in the same order as legacy_fortran/io/case_input.f90, so
// that both programs reject a bad case with the same line.
#include "microimpact/io/case_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact {

namespace {

// A case file is a few hundred bytes; refusing anything huge keeps `run /dev/zero` from
// reading forever.
constexpr std::size_t max_case_file_bytes = 1 << 20;

std::string known_names() {
    std::string s;
    for (const CaseKey& k : case_keys()) s += (s.empty() ? "" : ", ") + std::string(k.name);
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


// One `key = value` of the file, located for messages as file:line:column.
struct Entry {
    std::string key;
    const toml::node* value;
    toml::source_position where;
};

std::string located(const std::string& source, const toml::source_position& where) {
    return fmt::format("{}:{}:{}", source, where.line, where.column);
}

// Store one value into its key's slot, refusing a value of the wrong type.
void assign(Case& c, std::optional<std::string>& law_text, const CaseKey& key, const Entry& e,
            const std::string& source) {
    const toml::node& v = *e.value;
    const auto wrong_type = [&](std::string_view expected) {
        return InputError(fmt::format("{}: {}: expected {}, got {}", located(source, e.where), key.name,
                                      expected, type_phrase(v.type())));
    };
    // A real key takes a TOML float or integer; an integer key only a TOML integer.
    const auto real_value = [&]() -> double {
        if (const auto* f = v.as_floating_point()) return f->get();
        if (const auto* i = v.as_integer()) return static_cast<double>(i->get());
        throw wrong_type("a number");
    };
    std::visit(
        [&](auto slot) {
            using T = std::remove_cvref_t<decltype(slot(c))>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
                slot(c) = real_value();
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                const auto* i = v.as_integer();
                if (!i) throw wrong_type("an integer");
                slot(c) = i->get();
            } else {
                static_assert(std::is_same_v<T, AdhesionLaw>);
                const auto* s = v.as_string();
                if (!s) throw wrong_type("a string (\"tomas\" or \"plastic-core\")");
                law_text = s->get();  // checked after the types of all keys, as the Fortran does
            }
        },
        key.slot);
}

}  // namespace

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
        const CaseKey* field = find_case_key(e.key);
        if (!field)
            throw InputError(fmt::format("{}: {}: unknown key (expected one of: {})",
                                         located(source, e.where), key, known_names()));
        assign(c, law_text, *field, e, source);
        substrate_young_set = substrate_young_set || field->name == "substrate_young";
        substrate_poisson_set = substrate_poisson_set || field->name == "substrate_poisson";
    }
    // The substrate defaults to the particle, also when the particle's values are overridden.
    if (!substrate_young_set) c.material.substrate_young = c.material.young;
    if (!substrate_poisson_set) c.material.substrate_poisson = c.material.poisson;

    if (law_text) {
        if (*law_text == "tomas")
            c.material.adhesion_law = AdhesionLaw::tomas;
        else if (*law_text == "plastic-core")
            c.material.adhesion_law = AdhesionLaw::plastic_core;
        else
            throw InputError(
                fmt::format("{}: adhesion_law: unknown value \"{}\" (expected \"tomas\" or \"plastic-core\")",
                            source, printable(*law_text)));
    }

    try {
        validate_case(c);
    } catch (const ParameterError& err) {
        throw input_error(err, source);
    }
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


}  // namespace microimpact
