// What the C++ tests share: the paper's cases by name (read from cases/, the one list of the
// paper curves), the derived material of a case, errors in units of epsilon, and the worst
// case of a data set reported beside the verdict (as Boost.Math's tests do).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <boost/test/unit_test.hpp>

#include "microimpact/core/case.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/kernels/material.hpp"

#ifndef MICROIMPACT_CASES_DIR
#error "MICROIMPACT_CASES_DIR must name the cases/ directory (tests/CMakeLists.txt sets it)"
#endif

namespace microimpact::test {

inline constexpr double eps = std::numeric_limits<double>::epsilon();

inline std::filesystem::path cases_dir() { return MICROIMPACT_CASES_DIR; }

// The names (without .toml) of cases/<prefix>*.toml, sorted.
inline std::vector<std::string> case_names(std::string_view prefix) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(cases_dir())) {
        const std::string file = entry.path().filename().string();
        if (file.starts_with(prefix) && file.ends_with(".toml")) names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// The paper's COR curves (cases/cor_*.toml) and trajectories (cases/traj_*.toml).
inline std::vector<std::string> paper_curves() { return case_names("cor_"); }
inline std::vector<std::string> paper_trajectories() { return case_names("traj_"); }

// cases/<name>.toml, read and validated.
inline Case paper_case(const std::string& name) { return read_case_file((cases_dir() / (name + ".toml")).string()); }

inline Material material_of(const Case& c) { return derive_material(c.material); }

// The message of the InputError that parse_case throws for the case text `text`, or "" if it
// reads it.
inline std::string case_refusal(const std::string& text) {
    try {
        (void)parse_case(text, "x.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The silica sphere of the paper without adhesion and damping: pure Hertz (elastic).
inline Case hertz_case() {
    Case c;
    c.material.adhesion_force = 0.0;
    c.material.damping = 0.0;
    return c;
}

// |a - b| / |b|, 0 when both are 0.
inline long double relative_error(long double a, long double b) {
    if (a == b) return 0.0L;
    return std::fabs(a - b) / std::max(std::fabs(b), std::numeric_limits<long double>::min());
}

// The same in units of double epsilon.
inline long double error_in_eps(long double a, long double b) { return relative_error(a, b) / eps; }

// The largest error of a data set and where it happened, reported with BOOST_TEST_MESSAGE
// (visible in `ctest -V`), so that a passing test still shows its margin.
class WorstCase {
public:
    explicit WorstCase(std::string what) : what_(std::move(what)) {}
    void record(long double error, const std::string& where) {
        if (error > worst_ || where_.empty()) {
            worst_ = error;
            where_ = where;
        }
    }
    long double worst() const { return worst_; }
    void report() const { BOOST_TEST_MESSAGE(what_ << ": worst " << static_cast<double>(worst_) << " at " << where_); }

private:
    std::string what_;
    long double worst_ = 0.0L;
    std::string where_;
};

}  // namespace microimpact::test
