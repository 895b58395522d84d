// The readable report of `microimpact fit` (the same numbers as fit.json, fewer digits): the
// command line prints it, Python's str(FitResult) is it.
#pragma once

#include <optional>
#include <string>

#include "microimpact/fit/fit.hpp"

namespace microimpact::study {

// The report: the keys with their values, standard errors and intervals, chi-square, the
// correlations, degeneracy, the thresholds of the fitted curve and the solver's counts.
std::string fit_text_report(const FitResult& fit, const FittedThresholds& thresholds, const std::string& case_path,
                            const std::string& data_path, Integrator integrator);

}  // namespace microimpact::study
