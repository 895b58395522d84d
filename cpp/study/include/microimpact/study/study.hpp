// The application layer under both front ends (docs/building.md): what the command line and the
// Python module share of every use case. A call takes the case, its options, a progress callback
// and a stop flag, and returns its result with what it met as data: warnings and numerical
// failures as Diagnostics, refusals as the existing exceptions (ParameterError about the case,
// InputError about an argument). How they are shown is the front end's.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/integrator.hpp"

namespace microimpact::study {

// A warning, or a numerical failure (docs/model.md section 4.3: the command line's exit 3), in
// the words of the command line's message after "PATH: ".
struct Diagnostic {
    enum class Kind { warning, failure };
    Kind kind;
    std::string text;
};
using Diagnostics = std::vector<Diagnostic>;

// Each core warning as a Diagnostic (its text from io's messages).
void add_warnings(Diagnostics& to, const std::vector<ImpactWarning>& warnings);

// (done, total) after each finished impact or sample; may be empty.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

// Raised by another thread (Python's Ctrl-C, a signal handler) to stop a call early: no new
// impact starts, and the call throws Stopped once those under way have finished. May be null.
using StopFlag = const std::atomic<bool>*;
class Stopped : public std::runtime_error {
public:
    Stopped() : std::runtime_error("stopped") {}
};

// How a call runs: on `jobs` worker threads (0 = all cores), reporting to `progress`,
// stopping when `stop` is raised.
struct Work {
    unsigned jobs = 0;
    ProgressCallback progress = {};
    StopFlag stop = nullptr;
};

// How a front end names its arguments: the flag --max-iterations on the command line, the
// argument max_iterations in Python ("--" or "" before the name; a flag has dashes).
struct ArgumentNames {
    std::string_view prefix;
    std::string name(std::string_view argument) const {
        std::string s = std::string(prefix) + std::string(argument);
        if (!prefix.empty()) std::replace(s.begin(), s.end(), '_', '-');
        return s;
    }
};

// An integer argument as given: its value, or none when it is no integer of 64 bits (the
// command line's text, Python's 10**30), and then how it was given, for the message.
struct GivenInteger {
    GivenInteger(long long v) : value(v) {}
    GivenInteger(std::optional<long long> v, std::string text) : value(v), shown(std::move(text)) {}
    std::optional<long long> value;
    std::string shown;
    std::string text() const { return value ? std::to_string(*value) : shown; }
};

// From lo to hi, or an InputError "NAME: must be an integer from LO to HI (got X)" (`lo_note`
// after LO: " (all cores)").
long long integer_argument(const GivenInteger& n, long long lo, long long hi, const std::string& name,
                           std::string_view lo_note = {});

// Worker threads: 0 = all cores, at most max_jobs (a bound keeps a typo from starting a million
// threads). An InputError naming the argument otherwise.
inline constexpr long long max_jobs = 1024;
unsigned jobs_argument(const GivenInteger& jobs, const ArgumentNames& names);

// "reference" or "adaptive" (core parse_integrator); an InputError naming the argument otherwise.
Integrator integrator_argument(const std::string& name, const ArgumentNames& names);

// A message on one line (newlines become blanks, trailing blanks go).
std::string one_line(std::string text);

}  // namespace microimpact::study
