// each_lane<L>(f): f(0), ..., f(L - 1), unrolled at compile time, so that each lane has branch
// sites of its own and the lanes' independent operations stand side by side for the core to
// overlap (the reference scheme's lanes.cpp, the adaptive mode's rk8pd_lanes.hpp).
// Internal to the core library.
#pragma once

#include <utility>

namespace microimpact {

// f(k) for k = 0 .. L-1, unrolled: k is a constant in each call.
template <unsigned L, typename F>
void each_lane(F&& f) {
    [&]<unsigned... K>(std::integer_sequence<unsigned, K...>) {
        (f(K), ...);
    }(std::make_integer_sequence<unsigned, L>{});
}

}  // namespace microimpact
