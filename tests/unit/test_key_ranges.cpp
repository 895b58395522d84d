// The key table's range texts (case_keys.cpp) are the rules the reader enforces: for every
// bound a range states, a case file with the key just inside it (x (1 -+ 1e-9), the bound
// itself where it is included) is read and derived, and one just outside is refused naming
// the key. So a range text cannot drift from validate_case and derive_material.
#define BOOST_TEST_MODULE key_ranges
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/parameter_error.hpp"

using namespace microimpact;

namespace {

// The other keys a key's range needs to be reachable (the clauses after ";" of its range, or a
// rule of another key that a bound would break first).
const std::map<std::string, std::string> contexts{
    {"radius", "density = 2000"},                  // the default mass is refused at R = 1e-9
    {"young", "adhesion_force = 0"},               // at 1e3 Pa adhesion presses in beyond R/2
    {"substrate_young", "adhesion_force = 0"},
    {"effective_modulus", "adhesion_force = 0"},
    {"yield_strength", "hamaker = 0"},             // kappa_p = 0: no limit of the law at small p_f
    {"density2", "radius2 = 1e-6"},
    {"mass2", "radius2 = 1e-6"},
    {"surface_energy", "pull_off = \"dmt\"\nhamaker = 3.216e-20"},  // the default given: 10 J/m^2 implies > 1e-17
    {"work_of_adhesion", "pull_off = \"dmt\"\nhamaker = 3.216e-20"},
    {"pull_off", "surface_energy = 0.1"},
    {"v_max", "v_min = 1e-100"},                   // v_max > v_min
    {"tangential_damping", "friction = 0.5"},
    {"friction_adhesion", "friction = 0.5"},
    {"twisting_marshall", "friction = 0.5"},
    {"rolling_friction", "rolling_stiffness = 1"},
    {"rolling_stiffness", "rolling_friction = 0.1"},
    {"rolling_damping", "rolling_friction = 0.1\nrolling_stiffness = 1"},
};

// The key a case file's text is refused for, "" when it is read and derived.
std::string refused_key(const std::string& text) {
    try {
        derive_material(parse_case(text, "").material);
        return "";
    } catch (const ParameterError& e) {
        return e.key;
    } catch (const CaseValueError& e) {
        const std::string what = e.what();
        return what.substr(0, what.find(':'));
    }
}

struct Checker {
    const CaseKey& key;
    std::string lines;  // the key's context
    bool integer = std::holds_alternative<IntegerSlot>(key.slot);

    std::string text(const std::string& value) const {
        return lines + "\n" + std::string(key.name) + " = " + value;
    }
    std::string value(double x) const { return integer ? std::to_string(static_cast<std::int64_t>(x)) : shortest(x); }
    void valid(double x) const {
        BOOST_TEST_INFO(key.name << " = " << value(x) << " (range " << key.range << ")");
        BOOST_TEST(refused_key(text(value(x))) == "");
    }
    void refused(double x) const {
        BOOST_TEST_INFO(key.name << " = " << value(x) << " (range " << key.range << ")");
        BOOST_TEST(refused_key(text(value(x))) == key.name);
    }
    // Beyond `bound` by a relative 1e-9 on the side `sign` (a zero bound: the nearest double;
    // an integer: the next integer).
    double nudge(double bound, int sign) const {
        if (integer) return bound + sign;
        if (bound == 0.0) return sign * std::numeric_limits<double>::denorm_min();
        return bound + sign * std::abs(bound) * 1e-9;
    }
    // A lower (side -1) or upper (side +1) bound, included or not.
    void bound(double b, int side, bool included) const {
        valid(nudge(b, -side));
        refused(nudge(b, side));
        if (included) valid(b);
        else refused(b);
    }
};

// The valid values a range states before its first ";", tested; returns how many bounds. The
// largest double is tested only for a range without other rules (`alone`: no overlap guard).
int check_range(const Checker& k, const std::string& range, bool alone) {
    static const std::regex interval(R"((integer in )?([\[(])(\S+), (\S+)([\])]))");
    static const std::regex lower(R"((finite, )?(>=?) (\S+))");
    static const std::regex words("\"([a-z-]+)\"");
    std::smatch m;
    if (std::regex_match(range, m, interval)) {
        k.bound(std::stod(m[3]), -1, m[2] == "[");
        k.bound(std::stod(m[4]), +1, m[5] == "]");
        return 2;
    }
    if (std::regex_match(range, m, lower)) {
        k.bound(std::stod(m[3]), -1, m[2] == ">=");
        if (alone) k.valid(std::numeric_limits<double>::max());
        BOOST_TEST(refused_key(k.text("inf")) == k.key.name);  // finite
        return 1;
    }
    if (range == "finite") {
        k.valid(-std::numeric_limits<double>::max());
        BOOST_TEST(refused_key(k.text("-inf")) == k.key.name);
        return 0;
    }
    if (range == "0 or 1") {
        for (const double x : {0.0, 1.0}) k.valid(x), k.refused(k.nudge(x, -1)), k.refused(k.nudge(x, +1));
        return 2;
    }
    if (range.starts_with("one of ")) {
        for (auto w = std::sregex_iterator(range.begin(), range.end(), words); w != std::sregex_iterator(); ++w)
            BOOST_TEST(refused_key(k.text("\"" + (*w)[1].str() + "\"")) == "");
        BOOST_TEST(refused_key(k.text("\"none-such\"")) == k.key.name);
        return 0;
    }
    BOOST_ERROR(k.key.name << ": a range the test cannot read: " << range);
    return 0;
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(' ');
    return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(' ') - first + 1);
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_stated_bound_is_the_rule) {
    int bounds = 0;
    for (const CaseKey& key : case_keys()) {
        BOOST_TEST_CONTEXT(key.name) {
            BOOST_TEST(!key.meaning.empty());
            const std::string range(key.range);
            const auto context = contexts.find(std::string(key.name));
            const Checker k{key, context == contexts.end() ? "" : context->second};
            if (key.name == "velocities") continue;  // a list: its count and items are unit.case_arrays'
            if (key.name == "mass" || key.name == "mass2") {
                // "> 0" is beyond reach where the density rule applies: the bounds are the density's.
                static const std::regex density(R"(in \[(\S+), (\S+)\] kg/m\^3)");
                std::smatch m;
                BOOST_TEST_REQUIRE(std::regex_search(range, m, density));
                const double volume = sphere_volume(key.name == "mass" ? MaterialParameters{}.radius : 1e-6);
                k.bound(std::stod(m[1]) * volume, -1, true);
                k.bound(std::stod(m[2]) * volume, +1, true);
                bounds += 2;
                continue;
            }
            const auto clause = range.find(';');
            bounds += check_range(k, range.substr(0, clause), clause == std::string::npos);
        }
    }
    BOOST_TEST_MESSAGE(bounds << " bounds checked");
    BOOST_TEST(bounds >= 50);
}

// A refusal that states a lower bound states the true one: the refused value is below it and
// the bound itself is taken (restitution's is computed, the COR of damping = 2; it once said
// 0.0018674427, which is refused; rolling_stiffness's once said "> 0" for a check >= 1e-300).
BOOST_AUTO_TEST_CASE(a_refusals_stated_bound_is_the_rule) {
    static const std::regex at_least(R"(: must be (a finite number )?>= ([^ ,]+))");
    for (const auto& [key, value] : {std::pair{"restitution", "0.001"}, {"rolling_stiffness", "1e-310"}}) {
        BOOST_TEST_CONTEXT(key << " = " << value) {
            const auto context = contexts.find(key);
            const std::string lines = context == contexts.end() ? "" : context->second;
            std::string message;
            try {
                derive_material(parse_case(lines + "\n" + key + " = " + value, "").material);
            } catch (const std::exception& e) {  // ParameterError, CaseValueError
                message = e.what();
            }
            std::smatch m;
            BOOST_TEST_INFO(message);
            BOOST_TEST_REQUIRE(std::regex_search(message, m, at_least));
            BOOST_TEST(std::strtod(value, nullptr) < std::strtod(m[2].str().c_str(), nullptr));  // 1e-310: subnormal
            BOOST_TEST(refused_key(lines + "\n" + key + " = " + m[2].str()) == "");
        }
    }
}

// Without radius2 a mass2 is a fixed plane's: only "> 0" holds.
BOOST_AUTO_TEST_CASE(mass2_of_a_plane_is_any_positive_mass) {
    const Checker k{*find_case_key("mass2"), ""};
    BOOST_TEST(std::string(k.key.range).starts_with("> 0"));
    k.bound(0.0, -1, false);
}

// docs/model.md's key tables (sections 1.1 and 13.3) give every key with the table's unit
// ("integer" and "word" for the keys without one) and its range in the same words, the key
// names and the words in backquotes.
BOOST_AUTO_TEST_CASE(docs_model_md_states_the_table) {
    std::ifstream in(MICROIMPACT_SOURCE_DIR "/docs/model.md");
    BOOST_TEST_REQUIRE(in.good());
    std::stringstream doc;
    doc << in.rdbuf();
    const std::string text = doc.str();
    for (const CaseKey& key : case_keys()) {
        BOOST_TEST_CONTEXT(key.name) {
            const std::string head = "\n| `" + std::string(key.name) + "` |";
            const auto at = text.find(head);
            BOOST_TEST_REQUIRE(at != std::string::npos);
            std::vector<std::string> cells;  // key, symbol, unit, default, range, meaning
            std::stringstream row(text.substr(at + 2, text.find('\n', at + 1) - at - 2));
            for (std::string cell; std::getline(row, cell, '|');)
                cells.push_back(trimmed(cell));
            BOOST_TEST_REQUIRE(cells.size() == 6u);
            const bool integer = std::holds_alternative<IntegerSlot>(key.slot);
            BOOST_TEST(cells[2] == (integer ? "integer" : key.unit.empty() ? "word" : std::string(key.unit)));
            std::erase(cells[4], '`');
            BOOST_TEST(cells[4] == key.range);
        }
    }
}
