// The key table's part of reading a case file: every key of a case file is one of case_keys()
// and its value has the type the key's slot takes. Shared by the reader and the deck converter.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "microimpact/io/case_syntax.hpp"

namespace microimpact {
namespace {

std::string known_names() {
    std::string s;
    for (const CaseKey& k : case_keys()) s += (s.empty() ? "" : ", ") + std::string(k.name);
    return s;
}

char lower(char ch) { return ch >= 'A' && ch <= 'Z' ? static_cast<char>(ch - 'A' + 'a') : ch; }

// The known key that `name` spells in other case (a namelist would take it; a case file not).
const CaseKey* same_but_for_case(std::string_view name) {
    for (const CaseKey& k : case_keys())
        if (k.name.size() == name.size() &&
            std::equal(name.begin(), name.end(), k.name.begin(), [](char a, char b) { return lower(a) == b; }))
            return &k;
    return nullptr;
}

[[noreturn]] void refuse_unknown_key(const CaseEntry& e, const std::string& source) {
    const CaseKey* near = same_but_for_case(e.key);
    const std::string hint = near ? fmt::format("keys are lower case: {}", near->name)
                                  : fmt::format("expected one of: {}", known_names());
    throw InputError(fmt::format("{}:{}:{}: {}: unknown key ({})", source, e.line, e.key_column, e.key, hint));
}

std::string_view type_phrase(ValueType type) {
    switch (type) {
        case ValueType::integer: return "an integer";
        case ValueType::real: return "a floating-point number";
        case ValueType::string: return "a string";
        case ValueType::array: return "an array (only velocities takes one)";
    }
    return "nothing";
}

// What the slot takes, in the words of "expected ...", or "" when a value of `type` fits: a
// real key takes a real or an integer, an integer key an integer, a word key a string, the
// list an array (of numbers: the lexer allows nothing else in one).
std::string_view expected_type(const KeySlot& slot, ValueType type) {
    return std::visit(
        [type](auto get) -> std::string_view {
            using T = std::remove_cvref_t<decltype(get(std::declval<Case&>()))>;
            if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>) {
                return type == ValueType::real || type == ValueType::integer ? "" : "a number";
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                return type == ValueType::integer ? "" : "an integer";
            } else if constexpr (std::is_same_v<T, AdhesionLaw>) {
                return type == ValueType::string ? "" : "a string (\"tomas\" or \"plastic-core\")";
            } else if constexpr (std::is_same_v<T, GridSpacing>) {
                return type == ValueType::string ? "" : "a string (\"log\" or \"linear\")";
            } else if constexpr (std::is_same_v<T, PullOff>) {
                return type == ValueType::string ? "" : "a string (\"dmt\", \"jkr\" or \"tomas\")";
            } else {
                static_assert(std::is_same_v<T, std::vector<double>>);
                return type == ValueType::array ? "" : "an array of velocities (velocities = [0.1, 0.5, 2])";
            }
        },
        slot);
}

}  // namespace

std::vector<CaseSetting> case_settings(std::string_view text, const std::string& source) {
    std::vector<CaseEntry> entries = lex_case(text, source);
    confirm_with_toml(text, entries, source);
    std::vector<CaseSetting> settings;
    for (CaseEntry& e : entries) {
        const CaseKey* key = find_case_key(e.key);
        if (!key) refuse_unknown_key(e, source);
        const std::string_view expected = expected_type(key->slot, e.value.type);
        if (!expected.empty())
            throw InputError(fmt::format("{}:{}:{}: {}: expected {}, got {}", source, e.line, e.value_column, e.key,
                                         expected, type_phrase(e.value.type)));
        settings.push_back({key, std::move(e)});
    }
    return settings;
}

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

}  // namespace microimpact
