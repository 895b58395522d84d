// Reading a case: the language's settings (case_syntax.hpp: lexer, key table, types) stored into
// a Case, then the core's rules (validate_case), in the same order as
// legacy_fortran/io/case_input.f90, so that both programs reject a bad case with the same line.
#include "microimpact/io/case_file.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact {
namespace {

// A case file is a few hundred bytes; refusing anything huge keeps `run /dev/zero` from
// reading forever.
constexpr std::size_t max_case_file_bytes = 1 << 20;

// Store one value into its key's slot; case_settings checked that its type fits.
void assign(Case& c, std::optional<std::string>& law_text, const CaseSetting& s) {
    const CaseValue& v = s.entry.value;
    std::visit(
        [&](auto slot) {
            using T = std::remove_cvref_t<decltype(slot(c))>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
                slot(c) = v.real;  // an integer's text read as a double, as the Fortran reads it
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                slot(c) = v.integer;
            } else {
                static_assert(std::is_same_v<T, AdhesionLaw>);
                law_text = v.text;  // checked after the types of all keys, as the Fortran does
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

}  // namespace

Case case_from_settings(std::span<const CaseSetting> settings, const std::string& source) {
    Case c;
    std::optional<std::string> law_text;
    bool substrate_young_set = false, substrate_poisson_set = false;
    for (const CaseSetting& s : settings) {
        assign(c, law_text, s);
        substrate_young_set = substrate_young_set || s.key->name == "substrate_young";
        substrate_poisson_set = substrate_poisson_set || s.key->name == "substrate_poisson";
    }
    // The substrate defaults to the particle, also when the particle's values are overridden.
    if (!substrate_young_set) c.material.substrate_young = c.material.young;
    if (!substrate_poisson_set) c.material.substrate_poisson = c.material.poisson;
    if (law_text) c.material.adhesion_law = adhesion_law(*law_text, source);
    try {
        validate_case(c);
    } catch (const ParameterError& err) {
        throw CaseValueError(message(err, source));
    }
    return c;
}

Case parse_case(std::string_view text, const std::string& source) {
    return case_from_settings(case_settings(text, source), source);
}

std::string read_case_text(const std::string& path) {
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
    return text;
}

Case read_case_file(const std::string& path) { return parse_case(read_case_text(path), path); }

}  // namespace microimpact
