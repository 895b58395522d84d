#include "microimpact/study/scatter.hpp"

#include <fmt/format.h>

#include "microimpact/io/case_file.hpp"
#include "microimpact/io/messages.hpp"

namespace microimpact::study {
namespace {

// A ScatterError of the core as an InputError naming the argument.
template <typename F>
void as_argument_error(const std::string& name, F&& check) {
    try {
        check();
    } catch (const ScatterError& e) {
        throw InputError(fmt::format("{}: {}", name, e.what()));
    }
}

}  // namespace

std::vector<Variation> vary_argument(const std::vector<std::string>& texts, const ArgumentNames& names) {
    std::vector<Variation> vary;
    for (const std::string& text : texts) {
        const std::string name = names.name("vary") + " " + one_line(text);
        as_argument_error(name, [&] { vary.push_back(parse_variation(text)); });
        for (std::size_t j = 0; j + 1 < vary.size(); ++j)
            if (vary[j].key == vary.back().key)
                throw InputError(fmt::format("{}: {} is varied twice", name, vary.back().key));
    }
    return vary;
}

std::int64_t samples_argument(const GivenInteger& samples, const ArgumentNames& names) {
    return integer_argument(samples, 1, max_scatter_samples, names.name("samples"));
}

std::uint64_t seed_argument(const GivenInteger& seed, const ArgumentNames& names) {
    as_argument_error(names.name("seed"), [&] {
        if (!seed.value || *seed.value < 0) throw seed_error(seed.text());
        validate_seed(static_cast<std::uint64_t>(*seed.value));
    });
    return static_cast<std::uint64_t>(*seed.value);
}

Draws draw(const Case& c, const ScatterRequest& req, const ArgumentNames& names, const std::string& source) {
    as_argument_error(names.name("samples"), [&] { validate_samples(req.samples, c.grid.n_points); });
    try {
        return draw_samples(c, req.vary, req.samples, req.seed);
    } catch (const ScatterError& e) {
        const std::string text = fmt::format("{}: {}", names.name("vary"), e.what());
        throw InputError(with_source(source, text));
    }
}

ScatterStudy scatter(const Case& c, const ScatterRequest& req, const Draws& draws, const Work& work) {
    ScatterStudy s;
    try {
        s.result = run_scatter(c, req.vary, draws, {req.integrator, work.jobs, work.stop}, work.progress);
    } catch (const ScatterStopped&) {
        throw Stopped();
    }
    s.diagnostics = scatter_diagnostics(s.result, c);
    return s;
}

Diagnostics scatter_diagnostics(const ScatterResult& r, const Case& c) {
    std::int64_t unfinished = 0, failed = 0;
    for (const CorBand& b : r.bands) {
        unfinished += b.unfinished;
        failed += b.failed;
    }
    const std::int64_t nominal_unfinished = outcome_count(Outcome::unfinished, r.nominal);
    const std::int64_t nominal_failed = outcome_count(Outcome::failed, r.nominal);
    const std::size_t impacts = r.samples.size() * r.velocities.size();
    const std::string left_out = "left out of the bands at their velocities (counted there)";
    Diagnostics found;
    const auto warn = [&](std::string text) { found.push_back({Diagnostic::Kind::warning, std::move(text)}); };
    if (unfinished > 0)
        warn(fmt::format("{} of {} impacts of the samples unfinished within max_steps = {}: {}", unfinished, impacts,
                         c.reference.max_steps, left_out));
    if (failed > 0)
        warn(fmt::format("{} of {} impacts of the samples failed (numerical failures, docs/model.md section 4.3): {}",
                         failed, impacts, left_out));
    if (nominal_unfinished + nominal_failed > 0)
        warn(fmt::format("the nominal case: {} unfinished and {} failed impacts of {}, no nominal COR there",
                         nominal_unfinished, nominal_failed, r.velocities.size()));
    if (r.rebound_onset.undetermined > 0)
        warn(fmt::format("{} of {} samples without thresholds (an impact of the curve or of the search unfinished or "
                         "failed): counted as undetermined",
                         r.rebound_onset.undetermined, r.samples.size()));
    if (failed + nominal_failed > 0)
        found.push_back({Diagnostic::Kind::failure,
                         fmt::format("{} impacts failed (numerical failures, docs/model.md section 4.3; the outputs "
                                     "count them)",
                                     failed + nominal_failed)});
    return found;
}

}  // namespace microimpact::study
