// The use case fit (docs/model.md section 12): the checks before the search and the search,
// with the refusals in the words of both front ends (`source`: the data file, or `data` for
// columns given in Python).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/fit/fit.hpp"
#include "microimpact/kernels/material.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::study {

// The search's counts: starts from 1 to 1000, max_iterations from 1 to 100000 per start (an
// InputError naming the argument otherwise: --starts, --max-iterations; starts, max_iterations).
int starts_argument(const GivenInteger& starts, const ArgumentNames& names);
int max_iterations_argument(const GivenInteger& max_iterations, const ArgumentNames& names);
// The seed of the start design and of the band's draws: 0 to max_fit_seed, a larger one
// refused, not clamped.
std::uint64_t fit_seed_argument(const GivenInteger& seed, const ArgumentNames& names);
// The sigma mode: empty (the data's sigma, else one pooled estimate) or "binned" (true); an
// InputError naming the argument otherwise.
bool binned_sigma_argument(const std::string& sigma, const ArgumentNames& names);

// A free key's bounds as given (--bounds KEY=LO:HI; Python's bounds={KEY: (LO, HI)}).
struct KeyBounds {
    std::string key;
    double lo, hi;
};

// The free keys with their bounds: the given ones, else the defaults (fit default_free_key),
// every rule of fit validate_free_keys; an InputError naming --free or --bounds (free, bounds)
// and the key otherwise.
std::vector<FreeKey> free_keys_argument(const Case& c, const std::vector<std::string>& free,
                                        const std::vector<KeyBounds>& bounds, const ArgumentNames& names);

// At least one more data point than free keys, and every data velocity one the case can run
// (the physical-range guard): InputErrors naming `source`.
void check_fit_data(const Material& mat, const CorData& data, std::size_t free_keys, const std::string& source);

// The search (fit fit_cor; options.progress may throw to stop it): no valid start, or data the
// options cannot use (sigma binned), is an InputError naming `source`.
FitResult fit_search(const Case& c, const CorData& data, const std::vector<FreeKey>& keys, const FitOptions& options,
                     const std::string& source);

// The fitted curve and its pointwise 95 % band (fit fit_band) on the fine grid of `fit --out`'s
// fit_curve.csv and of Python's FitResult.curve: from half the smallest data velocity to twice
// the largest, or the data's range when the fitted case refuses those ends.
FitBand fit_curve(const FitResult& fit, const CorData& data, const FitOptions& options);

}  // namespace microimpact::study
