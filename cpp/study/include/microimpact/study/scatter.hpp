// The use case scatter (docs/model.md section 11): the request checked argument by argument,
// the draws, the samples' curves and thresholds, and what they met as Diagnostics.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/scatter.hpp"
#include "microimpact/io/scatter_tables.hpp"
#include "microimpact/study/study.hpp"

namespace microimpact::study {

// Each "KEY=DIST" (core parse_variation), each key once; an InputError naming the argument
// and the text ("--vary TEXT: ...") otherwise.
std::vector<Variation> vary_argument(const std::vector<std::string>& texts, const ArgumentNames& names);
// samples from 1 to max_scatter_samples, seed from 1 to max_seed: InputErrors naming them.
std::int64_t samples_argument(const GivenInteger& samples, const ArgumentNames& names);
std::uint64_t seed_argument(const GivenInteger& seed, const ArgumentNames& names);

// The samples of the request, checked again with the case's grid; the messages name `source`
// (the case file, or nothing for a case made from keywords).
Draws draw(const Case& c, const ScatterRequest& req, const ArgumentNames& names, const std::string& source);

struct ScatterStudy {
    ScatterResult result;
    Diagnostics diagnostics;   // unfinished and failed impacts, samples without thresholds
};

// The samples of `draws` and the nominal case (core run_scatter); a failed impact makes a
// failure Diagnostic (the outputs count them).
ScatterStudy scatter(const Case& c, const ScatterRequest& req, const Draws& draws, const Work& work);

// What a scatter met that is not a result: each kind said once, the counts of the outputs.
Diagnostics scatter_diagnostics(const ScatterResult& r, const Case& c);

}  // namespace microimpact::study
