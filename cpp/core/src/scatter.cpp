// A scatter's curves and their statistics (docs/model.md section 11): one COR curve and one
// threshold search per sample, on all cores, then the percentiles per grid velocity and the
// distributions of the thresholds, in sample order.
#include "microimpact/core/scatter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "microimpact/core/parallel.hpp"
#include "microimpact/core/thresholds.hpp"

namespace microimpact {
namespace {

bool unknown(Outcome o) { return o == Outcome::unfinished || o == Outcome::failed; }

SampleThresholds summarise(const Thresholds& th, const std::vector<GridPoint>& points) {
    SampleThresholds s;
    s.determined = true;
    s.transitions = th.sticking.size();
    for (const StickingVelocity& sv : th.sticking)
        if (sv.below == Outcome::stick && sv.above == Outcome::rebound) {
            s.rebound_onset = sv.v0;
            break;
        }
    s.rebounds_everywhere =
        std::all_of(points.begin(), points.end(), [](const GridPoint& p) { return p.outcome == Outcome::rebound; });
    s.yield_velocity = th.yield_velocity;
    return s;
}

}  // namespace

SampleResult simulate_sample(const Case& c, const std::vector<double>& velocities, Integrator integrator) {
    const Material mat = derive_material(c.material);
    SampleResult r;
    r.impacts.reserve(velocities.size());
    std::vector<GridPoint> points;
    points.reserve(velocities.size());
    bool all_known = true;
    // One thread: the samples are what runs on all cores.
    for (const ImpactReport& rep : simulate_all(integrator, mat, velocities, c.reference, 1)) {
        r.impacts.push_back({rep.cor.value_or(std::numeric_limits<double>::quiet_NaN()), rep.outcome});
        points.push_back(grid_point(mat, rep));
        all_known = all_known && !unknown(rep.outcome);
    }
    // A threshold never rests on an impact whose outcome is unknown: the search would skip
    // that grid interval, and a search that meets one stops.
    if (!all_known) return r;
    try {
        r.thresholds = summarise(find_thresholds(mat, impact_function(integrator, mat, c.reference), points), points);
    } catch (const ThresholdSearchError&) {
        r.thresholds = {};
    }
    return r;
}

double quantile_from_sorted(const std::vector<double>& x, double f) {
    const double index = f * static_cast<double>(x.size() - 1);
    const auto i = static_cast<std::size_t>(index);
    const double delta = index - static_cast<double>(i);
    if (i + 1 >= x.size()) return x[i];
    return x[i] + delta * (x[i + 1] - x[i]);
}

std::optional<Percentiles> percentiles(std::vector<double>& values) {
    if (values.empty()) return std::nullopt;
    std::sort(values.begin(), values.end());
    Percentiles p{};
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = quantile_from_sorted(values, percentile_levels[i]);
    return p;
}

std::vector<CorBand> cor_bands(const std::vector<double>& velocities, const std::vector<SampleResult>& samples,
                               const SampleResult& nominal) {
    std::vector<CorBand> bands(velocities.size());
    std::vector<double> cors;
    for (std::size_t j = 0; j < velocities.size(); ++j) {
        CorBand& b = bands[j];
        b.v0 = velocities[j];
        cors.clear();
        for (const SampleResult& s : samples) {
            const SampleImpact& imp = s.impacts[j];
            if (imp.outcome == Outcome::unfinished) ++b.unfinished;
            if (imp.outcome == Outcome::failed) ++b.failed;
            if (unknown(imp.outcome)) continue;
            if (imp.outcome == Outcome::stick) ++b.sticks;
            cors.push_back(imp.cor);
        }
        b.used = static_cast<std::int64_t>(cors.size());
        b.cor = percentiles(cors);
        if (b.used > 0) {
            const double n = static_cast<double>(b.used), p = static_cast<double>(b.sticks) / n;
            b.p_stick = p;
            b.p_stick_se = std::sqrt(p * (1.0 - p) / n);
        }
        if (j < nominal.impacts.size() && !unknown(nominal.impacts[j].outcome)) b.nominal_cor = nominal.impacts[j].cor;
    }
    return bands;
}

ThresholdClass classify_rebound_onset(const SampleThresholds& t) {
    if (!t.determined) return ThresholdClass::undetermined;
    if (t.rebound_onset) return ThresholdClass::located;
    return t.rebounds_everywhere ? ThresholdClass::below_grid : ThresholdClass::none_on_grid;
}

std::int64_t outcome_count(Outcome o, const SampleResult& s) {
    std::int64_t n = 0;
    for (const SampleImpact& imp : s.impacts) n += imp.outcome == o;
    return n;
}

ThresholdClass classify_yield_velocity(const SampleThresholds& t) {
    if (!t.determined) return ThresholdClass::undetermined;
    if (!t.yield_velocity) return ThresholdClass::none_on_grid;
    return *t.yield_velocity == 0.0 ? ThresholdClass::below_grid : ThresholdClass::located;
}

std::string_view to_string(ThresholdClass c) {
    switch (c) {
        case ThresholdClass::located: return "located";
        case ThresholdClass::below_grid: return "below_grid";
        case ThresholdClass::none_on_grid: return "none_on_grid";
        case ThresholdClass::undetermined: break;
    }
    return "undetermined";
}

namespace {

ThresholdDistribution distribution(const std::vector<SampleResult>& samples,
                                   ThresholdClass (*classify)(const SampleThresholds&),
                                   std::optional<double> (*value)(const SampleThresholds&)) {
    ThresholdDistribution d;
    std::vector<double> located;
    for (const SampleResult& s : samples) {
        switch (classify(s.thresholds)) {
            case ThresholdClass::located: located.push_back(*value(s.thresholds)); break;
            case ThresholdClass::below_grid: ++d.below_grid; break;
            case ThresholdClass::none_on_grid: ++d.none_on_grid; break;
            case ThresholdClass::undetermined: ++d.undetermined; break;
        }
    }
    d.located = static_cast<std::int64_t>(located.size());
    d.percentiles = percentiles(located);
    return d;
}

}  // namespace

ThresholdDistribution rebound_onset_distribution(const std::vector<SampleResult>& samples) {
    ThresholdDistribution d = distribution(samples, &classify_rebound_onset,
                                           [](const SampleThresholds& t) { return t.rebound_onset; });
    for (const SampleResult& s : samples)
        if (s.thresholds.determined && s.thresholds.transitions > 1) ++d.further_transitions;
    return d;
}

ThresholdDistribution yield_velocity_distribution(const std::vector<SampleResult>& samples) {
    return distribution(samples, &classify_yield_velocity, [](const SampleThresholds& t) { return t.yield_velocity; });
}

ScatterResult run_scatter(const Case& nominal, const std::vector<Variation>& vary, const Draws& draws,
                          const ScatterOptions& options, const Progress& progress) {
    ScatterResult r;
    r.velocities = velocity_grid(nominal.grid);
    const std::size_t n = draws.values.size();
    r.samples.resize(n);
    std::size_t done = 0;
    std::mutex progress_mutex;
    // Task 0 is the nominal case, task k the sample k - 1; each writes its own slot, so the
    // order is the samples' whatever the threads.
    const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
    parallel_for(n + 1, options.jobs, [&](std::size_t k) {
        if (stopped()) return;
        if (k == 0) {
            r.nominal = simulate_sample(nominal, r.velocities, options.integrator);
            return;
        }
        r.samples[k - 1] = simulate_sample(sample_case(nominal, vary, draws.values[k - 1]), r.velocities,
                                           options.integrator);
        const std::lock_guard lock(progress_mutex);
        ++done;
        if (progress) progress(done, n);
    });
    if (stopped()) throw ScatterStopped();
    r.bands = cor_bands(r.velocities, r.samples, r.nominal);
    r.rebound_onset = rebound_onset_distribution(r.samples);
    r.yield_velocity = yield_velocity_distribution(r.samples);
    return r;
}

}  // namespace microimpact
