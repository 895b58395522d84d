// simulate_adaptive_in_lanes: the adaptive impacts of a feed, several at a time on one thread.
// Each impact's integration is a coroutine (adaptive/task.hpp) that runs until its next trial
// step and leaves it in its lane's slot; then the lanes' trial steps run together, one stage
// of all lanes at a time (adaptive/rk8pd_lanes.hpp, GSL's rk8pd bit for bit), then their
// step-size controls side by side (adaptive/step_control.hpp, GSL's bits too), and each lane
// goes on to its next trial step. A lane whose impact ends hands its report on and takes the
// feed's next impact at once.
#include <array>
#include <optional>
#include <stdexcept>
#include <utility>

#include "adaptive/phase_integrator.hpp"
#include "microimpact/core/adaptive_integrator.hpp"

namespace microimpact {
namespace {

using adaptive::ImpactRun;

struct Lane {
    adaptive::TrialSlot slot;
    std::optional<ImpactRun> run;  // none: the lane is empty (in place: no allocation per impact)
    std::size_t index = 0;
};

// Starts the feed's next impacts in the lane until one waits for a trial step; the lane is
// empty when the feed has none left.
void start_next(Lane& lane, const Material& mat, const AdaptiveOptions& options, const ImpactFeed& feed) {
    for (;;) {
        lane.run.reset();
        const std::optional<std::size_t> i = feed.next();
        if (!i) return;
        lane.index = *i;
        lane.run.emplace(mat, feed.v0(*i), options, &lane.slot);
        lane.run->task.start();
        if (!lane.run->task.done()) return;
        feed.done(lane.index, lane.run->finish());  // ended before its first trial step
    }
}

}  // namespace

void simulate_adaptive_in_lanes(const Material& mat, const AdaptiveOptions& options, unsigned lanes,
                                const ImpactFeed& feed) {
    if (lanes < 1 || lanes > max_lanes)
        throw std::invalid_argument("simulate_adaptive_in_lanes: lanes must be from 1 to 4");
    std::array<Lane, max_lanes> lane;
    for (unsigned k = 0; k < lanes; ++k) start_next(lane[k], mat, options, feed);
    for (;;) {
        std::array<adaptive::StepLane*, max_lanes> steps{};
        std::array<adaptive::TrialSlot*, max_lanes> slots{};
        unsigned n = 0;
        for (unsigned k = 0; k < lanes; ++k)
            if (lane[k].run) {
                slots[n] = &lane[k].slot;
                steps[n++] = &lane[k].slot.step;
            }
        if (n == 0) return;
        adaptive::rk8pd_step({steps.data(), n});
        adaptive::hadjust_lanes({slots.data(), n});
        for (unsigned k = 0; k < lanes; ++k) {
            if (!lane[k].run) continue;
            std::exchange(lane[k].slot.waiting, {}).resume();  // on to its next trial step
            if (!lane[k].run->task.done()) continue;
            feed.done(lane[k].index, lane[k].run->finish());
            start_next(lane[k], mat, options, feed);
        }
    }
}

}  // namespace microimpact
