// Reading a case: the language's settings (case_syntax.hpp: lexer, key table, types) stored into
// a Case, then the core's rules (validate_case), in the same order as
// legacy_fortran/io/case_input.f90, so that both programs reject a bad case with the same line.
#include "microimpact/io/case_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {
namespace {

// A case file is a few hundred bytes; refusing anything huge keeps `run /dev/zero` from
// reading forever.
constexpr std::size_t max_case_file_bytes = 1 << 20;

// The texts of the word keys, checked after the types of all keys, as the Fortran does.
struct WordTexts {
    std::optional<std::string> adhesion_law, grid, pull_off;
};

// Store one value into its key's slot; case_settings checked that its type fits.
void assign(Case& c, WordTexts& words, const CaseSetting& s) {
    const CaseValue& v = s.entry.value;
    std::visit(
        [&](auto slot) {
            using T = std::remove_cvref_t<decltype(slot(c))>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
                slot(c) = v.real;  // an integer's text read as a double, as the Fortran reads it
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                slot(c) = v.integer;
            } else if constexpr (std::is_same_v<T, AdhesionLaw>) {
                words.adhesion_law = v.text;
            } else if constexpr (std::is_same_v<T, GridSpacing>) {
                words.grid = v.text;
            } else if constexpr (std::is_same_v<T, PullOff>) {
                words.pull_off = v.text;
            } else {
                static_assert(std::is_same_v<T, std::vector<double>>);
                slot(c).clear();
                for (const CaseValue& item : v.items) slot(c).push_back(item.real);
            }
        },
        s.key->slot);
}

AdhesionLaw adhesion_law(const std::string& text, const std::string& source) {
    if (text == "tomas") return AdhesionLaw::tomas;
    if (text == "plastic-core") return AdhesionLaw::plastic_core;
    throw CaseValueError(with_source(
        source, fmt::format("adhesion_law: unknown value \"{}\" (expected \"tomas\" or \"plastic-core\")", printable(text))));
}

PullOff pull_off(const std::string& text, const std::string& source) {
    for (const PullOff rule : {PullOff::dmt, PullOff::jkr, PullOff::tomas})
        if (text == to_string(rule)) return rule;
    throw CaseValueError(with_source(
        source, fmt::format("pull_off: unknown value \"{}\" (expected \"dmt\", \"jkr\" or \"tomas\")", printable(text))));
}

// A key that a literature alternative of the case replaces (docs/model.md section 1.5), in
// the order of the keys.
void refuse_replaced_keys(const MaterialParameters& p, const std::vector<std::string_view>& given,
                          const std::string& source) {
    for (const std::string_view key : {"young", "poisson", "substrate_young", "substrate_poisson", "adhesion_force", "damping"}) {
        if (std::find(given.begin(), given.end(), key) == given.end()) continue;
        try {
            refuse_if_replaced(p, key);
        } catch (const ParameterError& err) {
            throw CaseValueError(message(err, source));
        }
    }
}

GridSpacing grid_spacing(const std::string& text, const std::string& source) {
    if (text == "log") return GridSpacing::log;
    if (text == "linear") return GridSpacing::linear;
    throw CaseValueError(
        with_source(source, fmt::format("grid: unknown value \"{}\" (expected \"log\" or \"linear\")", printable(text))));
}

// A list is the whole grid: it excludes the keys of a computed one (docs/model.md section 1.4).
void refuse_grid_keys_with_list(std::span<const CaseSetting> settings, const std::vector<std::string_view>& given,
                                const std::string& source) {
    for (const std::string_view other : {"v_min", "v_max", "n_points", "grid"})
        if (std::find(given.begin(), given.end(), other) != given.end()) {
            const ParameterError e("velocities", Rule::both_given, std::string(other) + ": a list is the whole grid", 0.0);
            throw CaseValueError(message(e, error_source(e, settings, source)));
        }
}

}  // namespace

Case case_from_settings(std::span<const CaseSetting> settings, const std::string& source) {
    Case c;
    WordTexts words;
    std::vector<std::string_view> given;
    for (const CaseSetting& s : settings) {
        assign(c, words, s);
        given.push_back(s.key->name);
    }
    const auto was_given = [&](std::string_view key) { return std::find(given.begin(), given.end(), key) != given.end(); };
    // The substrate defaults to the particle, also when the particle's values are overridden.
    if (!was_given("substrate_young")) c.material.substrate_young = c.material.young;
    if (!was_given("substrate_poisson")) c.material.substrate_poisson = c.material.poisson;
    // A message names the --set that gave the key it is about, or the file.
    const auto source_of = [&](std::string_view key) { return key_source(key, settings, source); };
    if (words.adhesion_law) c.material.adhesion_law = adhesion_law(*words.adhesion_law, source_of("adhesion_law"));
    if (words.pull_off) c.material.pull_off = pull_off(*words.pull_off, source_of("pull_off"));
    c.material.hamaker_given = was_given("hamaker");
    if (words.grid) c.grid.spacing = grid_spacing(*words.grid, source_of("grid"));
    if (was_given("velocities")) {
        refuse_grid_keys_with_list(settings, given, source);
        c.grid = list_grid(std::move(c.grid.velocities));
    }
    refuse_replaced_keys(c.material, given, source);
    try {
        validate_case(c);
    } catch (const ParameterError& err) {
        throw CaseValueError(message(err, error_source(err, settings, source)));
    }
    return c;
}

Case parse_case(std::string_view text, const std::string& source) {
    return case_from_settings(case_settings(text, source), source);
}

namespace {

// At most max_bytes of `in`, named `name` in messages.
std::string read_stream(std::istream& in, const std::string& name, std::size_t max_bytes, std::string_view what) {
    std::string text;
    std::array<char, 65536> chunk{};
    while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_bytes)
            throw InputError(fmt::format("{}: cannot read: larger than {} bytes, not {}", name, max_bytes, what));
    }
    if (in.bad()) throw InputError(fmt::format("{}: cannot read: {}", name, std::strerror(errno)));
    return text;
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes, std::string_view what) {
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
    return read_stream(in, path, max_bytes, what);
}

std::string case_source(const std::string& path) { return path == "-" ? std::string(standard_input) : path; }

std::string read_case_text(const std::string& path) {
    if (path == "-") return read_stream(std::cin, case_source(path), max_case_file_bytes, "a case file");
    return read_text_file(path, max_case_file_bytes, "a case file");
}

Case read_case_file(const std::string& path) { return parse_case(read_case_text(path), path); }

}  // namespace microimpact
