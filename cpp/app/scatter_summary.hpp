// The readable summary of `microimpact scatter` (stdout without --json).
#pragma once

#include <string>

#include "cli_support.hpp"
#include "microimpact/io/scatter_tables.hpp"

namespace microimpact {

std::string human_summary(const LoadedCase& lc, const ScatterRequest& req, const Draws& draws, const ScatterResult& r);

}  // namespace microimpact
