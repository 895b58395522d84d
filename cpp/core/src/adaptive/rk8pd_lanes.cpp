#include "rk8pd_lanes.hpp"

#include <algorithm>

namespace microimpact::adaptive {

namespace {

template <unsigned L>
void step_of(std::span<StepLane* const> lanes) {
    std::array<StepLane*, L> lane;
    std::copy_n(lanes.begin(), L, lane.begin());
    rk8pd_lanes<L>(lane);
}

}  // namespace

// The step of any number of lanes, up to 4 at a time.
void rk8pd_step(std::span<StepLane* const> lanes) {
    for (; lanes.size() >= 4; lanes = lanes.subspan(4)) step_of<4>(lanes);
    switch (lanes.size()) {
        case 3: step_of<3>(lanes); break;
        case 2: step_of<2>(lanes); break;
        case 1: step_of<1>(lanes); break;
        default: break;
    }
}

}  // namespace microimpact::adaptive
