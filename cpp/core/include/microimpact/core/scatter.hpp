// Material scatter (docs/model.md section 11): real keys of a case drawn from distributions,
// one COR curve and one threshold search per sample, and the bands over the samples. Plain
// values in and out, no files: the command line (microimpact scatter) and the Python module
// call the same functions.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "microimpact/core/case.hpp"
#include "microimpact/core/integrator.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/kernels/parameter_error.hpp"

namespace microimpact {

// normal:MEAN:SD, lognormal:MEDIAN:SIGMA (SIGMA of ln x), uniform:LO:HI.
enum class Distribution { normal, lognormal, uniform };

struct Variation {
    std::string key;             // a real case key, not v_min, v_max or v0
    Distribution distribution;
    double a, b;                 // (MEAN, SD), (MEDIAN, SIGMA) or (LO, HI)
};

// A variation or a scatter request that cannot be run; the message names what is wrong
// without the flag (the command line puts "--vary TEXT: " in front).
class ScatterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// "KEY=normal:MEAN:SD" and so on; numbers as std::from_chars reads them (a leading + too).
// Throws ScatterError.
Variation parse_variation(std::string_view text);
// The same text with the numbers written shortest (reads back to the same variation).
std::string to_string(const Variation& v);
std::string_view to_string(Distribution d);

// The key is a real key that a scatter may vary, the parameters are finite, SD >= 0,
// MEDIAN > 0, SIGMA >= 0, LO < HI. Throws ScatterError.
void validate_variation(const Variation& v);

// The generator: GSL's gsl_rng_mt19937, seeded with gsl_rng_set(seed). It uses 32 bits of
// the seed and maps 0 to its default 4357, so seeds are 1 to 2^32 - 1.
inline constexpr std::string_view scatter_generator = "mt19937";
inline constexpr std::uint64_t max_seed = 4294967295u;
inline constexpr std::int64_t max_scatter_samples = 1000000;
// Samples x grid velocities: the impacts kept for the percentiles (16 bytes each).
inline constexpr std::int64_t max_scatter_impacts = 100000000;

// ScatterError unless 1 <= seed <= max_seed; unless 1 <= samples <= max_scatter_samples and
// samples x grid_points <= max_scatter_impacts. The messages name no flag.
void validate_seed(std::uint64_t seed);
// validate_seed's refusal of a seed given as `got` (a negative one, one beyond 64 bits).
ScatterError seed_error(const std::string& got);
void validate_samples(std::int64_t samples, std::int64_t grid_points);

// Truncation: a draw whose case is not valid is rejected and drawn again. At least
// rejection_pilot_draws draws are made (the rejected fraction is estimated on them), and the
// run is refused when more than max_rejected_fraction of all draws are rejected: beyond that
// the truncated distribution would differ noticeably from the one asked for.
inline constexpr double max_rejected_fraction = 0.01;
inline constexpr std::int64_t rejection_pilot_draws = 10000;

struct Draws {
    std::vector<std::vector<double>> values;  // [sample][variation], in sample order
    std::int64_t draws = 0;                   // made, including the pilot beyond the samples
    std::int64_t rejected = 0;                // of them, outside the valid range
};

// Too many draws outside the valid range: the counts, and the first one's refusal as it was
// thrown (a ParameterError of the kernels or a RunParameterError of the core: never sliced).
class RejectedDrawsError : public ScatterError {
public:
    RejectedDrawsError(std::int64_t rejected, std::int64_t draws, std::exception_ptr first);
    std::int64_t rejected, draws;
    std::exception_ptr first;
};

// The nominal case with the sample's values set (a varied key becomes present).
Case sample_case(const Case& nominal, const std::vector<Variation>& vary, const std::vector<double>& values);

// Why a sample's case cannot run (the ParameterError, as thrown, of validate_case,
// derive_material and the sweep's pre-run checks at `velocities`, as for `microimpact sweep`),
// or null.
std::exception_ptr sample_problem(const Case& c, const std::vector<double>& velocities);

// All samples, serially, from one generator: sample k's values depend only on the seed and k,
// never on how the impacts are later spread over threads. Each draw takes one value per
// variation, in order (gsl_ran_gaussian, gsl_ran_lognormal, gsl_ran_flat). Throws
// ScatterError for a bad request, RejectedDrawsError for too many invalid draws.
Draws draw_samples(const Case& nominal, const std::vector<Variation>& vary, std::int64_t samples,
                   std::uint64_t seed);

// One impact of a sample's curve: the COR (0 for stick, NaN for unfinished or failed).
struct SampleImpact {
    double cor;
    Outcome outcome;
};

// A sample's thresholds, summarised. Undetermined when an impact of its curve or of a
// search ended unfinished or failed.
struct SampleThresholds {
    bool determined = false;
    std::optional<double> rebound_onset;   // v_c: the lowest stick -> rebound transition
    bool rebounds_everywhere = false;      // no stick on the grid (v_c below v_min, if any)
    std::size_t transitions = 0;           // stick/rebound transitions on the grid
    std::optional<double> yield_velocity;  // as Thresholds: 0 = at any velocity, none = never on the grid
};

struct SampleResult {
    std::vector<SampleImpact> impacts;  // one per grid velocity
    SampleThresholds thresholds;
};

// Where a sample's threshold stands: located on the grid (the percentiles are over these),
// below it (v_c: rebounds at every grid velocity; v_Y: yields at any velocity, v_Y = 0), none
// on it (v_c: no stick -> rebound transition; v_Y: never yields on the grid, or elastic), or
// undetermined (an impact of its curve or search unfinished or failed).
enum class ThresholdClass { located, below_grid, none_on_grid, undetermined };
ThresholdClass classify_rebound_onset(const SampleThresholds& t);
ThresholdClass classify_yield_velocity(const SampleThresholds& t);
std::string_view to_string(ThresholdClass c);

// How many impacts of a sample's curve ended with outcome o.
std::int64_t outcome_count(Outcome o, const SampleResult& s);

// The curve and the thresholds of one case with `integrator` (the impacts of the threshold
// search too: impact_function).
SampleResult simulate_sample(const Case& c, const std::vector<double>& velocities, Integrator integrator);

inline constexpr std::array<double, 5> percentile_levels{0.05, 0.25, 0.50, 0.75, 0.95};
using Percentiles = std::array<double, 5>;

// The definition of gsl_stats_quantile_from_sorted_data (Hyndman and Fan's type 7): for n
// sorted values x_0 .. x_{n-1} and level f, i = floor(f (n - 1)), delta = f (n - 1) - i, the
// value x_i + delta (x_{i+1} - x_i) (x_{n-1} for i = n - 1). Evaluated in this form, equal
// neighbours give their value exactly, where GSL's (1 - delta) x_i + delta x_{i+1} can be an
// ulp off. x must be sorted and not empty.
double quantile_from_sorted(const std::vector<double>& x, double f);
// The percentile_levels of `values`, which are sorted here; nothing for no values.
std::optional<Percentiles> percentiles(std::vector<double>& values);

// The COR over the samples at one grid velocity: sticks count as COR 0, unfinished and
// failed impacts are left out and counted.
struct CorBand {
    double v0 = 0.0;
    std::int64_t used = 0, unfinished = 0, failed = 0, sticks = 0;
    std::optional<Percentiles> cor;       // none when no sample is used
    std::optional<double> p_stick;        // sticks / used
    std::optional<double> p_stick_se;     // sqrt(p (1 - p) / used), the binomial standard error
    std::optional<double> nominal_cor;    // the nominal case's COR at v0
};

// One threshold over the samples: percentiles of the samples where it was located, the others
// counted by ThresholdClass.
struct ThresholdDistribution {
    std::int64_t located = 0, below_grid = 0, none_on_grid = 0, undetermined = 0;
    std::int64_t further_transitions = 0;   // v_c only: samples with more than one transition
    std::optional<Percentiles> percentiles;
};

std::vector<CorBand> cor_bands(const std::vector<double>& velocities, const std::vector<SampleResult>& samples,
                               const SampleResult& nominal);
ThresholdDistribution rebound_onset_distribution(const std::vector<SampleResult>& samples);
ThresholdDistribution yield_velocity_distribution(const std::vector<SampleResult>& samples);

struct ScatterOptions {
    Integrator integrator = Integrator::adaptive;
    unsigned jobs = 0;   // 0: all cores
    // Raised by another thread to stop early (the Python module's Ctrl-C): no new sample
    // starts, and run_scatter throws ScatterStopped once the samples under way have finished.
    const std::atomic<bool>* stop = nullptr;
};

// A scatter stopped through ScatterOptions::stop: it has no result.
class ScatterStopped : public std::runtime_error {
public:
    ScatterStopped() : std::runtime_error("scatter stopped") {}
};

struct ScatterResult {
    std::vector<double> velocities;       // the case's grid
    std::vector<SampleResult> samples;    // in sample order
    SampleResult nominal;                 // the case as given
    std::vector<CorBand> bands;
    ThresholdDistribution rebound_onset, yield_velocity;
};

// The samples of `draws` (from draw_samples with the same nominal and vary) and the nominal
// case, on `options.jobs` threads; the result is the same for any jobs. `progress` is called
// with (samples done, samples) one call at a time.
ScatterResult run_scatter(const Case& nominal, const std::vector<Variation>& vary, const Draws& draws,
                          const ScatterOptions& options, const Progress& progress = {});

}  // namespace microimpact
