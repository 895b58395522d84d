#include "microimpact/study/study.hpp"

#include <optional>

#include <fmt/format.h>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact::study {

void add_warnings(Diagnostics& to, const std::vector<ImpactWarning>& warnings) {
    for (const ImpactWarning& w : warnings) to.push_back({Diagnostic::Kind::warning, warning_text(w)});
}

long long integer_argument(const GivenInteger& n, long long lo, long long hi, const std::string& name,
                           std::string_view lo_note) {
    if (!n.value || *n.value < lo || *n.value > hi)
        throw InputError(fmt::format("{}: must be an integer from {}{} to {} (got {})", name, lo, lo_note, hi, n.text()));
    return *n.value;
}

unsigned jobs_argument(const GivenInteger& jobs, const ArgumentNames& names) {
    return static_cast<unsigned>(integer_argument(jobs, 0, max_jobs, names.name("jobs"), " (all cores)"));
}

Integrator integrator_argument(const std::string& name, const ArgumentNames& names) {
    const std::optional<Integrator> integrator = parse_integrator(name);
    if (!integrator)
        throw InputError(fmt::format("{}: \"{}\": expected reference or adaptive", names.name("integrator"), one_line(name)));
    return *integrator;
}

std::string one_line(std::string text) {
    for (char& ch : text)
        if (ch == '\n' || ch == '\r') ch = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

}  // namespace microimpact::study
