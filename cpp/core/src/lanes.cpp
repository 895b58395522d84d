// simulate_in_lanes: the reference impacts of a feed, several at a time on one thread. Each
// step runs its three phases lane after lane (reference_step.hpp), so that the independent
// operations of the lanes stand side by side for the core to overlap, and each lane has
// branch sites of its own (its branches change rarely: A for many steps, then B, ...).
#include <array>
#include <stdexcept>
#include <utility>

#include "each_lane.hpp"
#include "microimpact/core/reference_integrator.hpp"
#include "reference_step.hpp"

namespace microimpact {
namespace {

using detail::ReferenceImpact;
using Lanes = std::array<ReferenceImpact, max_lanes>;

// Steps lanes 0 .. L-1 until at least one impact has ended; bit k of the result: lane k ended.
template <unsigned L>
unsigned step_until_one_ends(Lanes& lane, const Material& mat, const ReferenceOptions& options) {
    for (;;) {
        std::array<detail::Prediction, L> p;
        each_lane<L>([&](unsigned k) { p[k] = detail::predict(lane[k]); });
        each_lane<L>([&](unsigned k) { detail::evaluate(lane[k], mat, p[k]); });
        unsigned ended = 0;
        each_lane<L>([&](unsigned k) {
            const bool lane_ended = detail::correct(lane[k], mat, options, p[k].h_new);
            ended |= static_cast<unsigned>(lane_ended) << k;
        });
        if (ended != 0) return ended;
    }
}

unsigned step_running(unsigned running, Lanes& lane, const Material& mat, const ReferenceOptions& options) {
    switch (running) {
        case 1: return step_until_one_ends<1>(lane, mat, options);
        case 2: return step_until_one_ends<2>(lane, mat, options);
        case 3: return step_until_one_ends<3>(lane, mat, options);
        default: return step_until_one_ends<4>(lane, mat, options);
    }
}

}  // namespace

// Lanes 0 .. running-1 are under way; a lane that ends takes the feed's next impact, or, with
// none left, the last running lane's (so that the running lanes stay 0 .. running-1).
void simulate_in_lanes(const Material& mat, const ReferenceOptions& options, unsigned lanes, const ImpactFeed& feed) {
    if (lanes < 1 || lanes > max_lanes) throw std::invalid_argument("simulate_in_lanes: lanes must be from 1 to 4");
    Lanes lane;
    std::array<std::size_t, max_lanes> index{};
    const auto start = [&](unsigned k) {
        const std::optional<std::size_t> i = feed.next();
        if (i) {
            index[k] = *i;
            lane[k] = detail::start_impact(mat, feed.v0(*i), options);
        }
        return i.has_value();
    };
    unsigned running = 0;
    while (running < lanes && start(running)) ++running;
    while (running > 0) {
        const unsigned ended = step_running(running, lane, mat, options);
        // From the last lane down: a lane moved into k has been handled already.
        for (unsigned k = running; k-- > 0;) {
            if (!((ended >> k) & 1u)) continue;
            feed.done(index[k], detail::finish_impact(mat, lane[k]));
            if (start(k)) continue;
            --running;
            lane[k] = lane[running];
            index[k] = index[running];
        }
    }
}

}  // namespace microimpact
