// The lane-wise Runge-Kutta step of the adaptive mode: one rk8pd step of L impacts at once,
// each with its own phase, clock and material, one stage of all lanes at a time, so that the
// lanes' force evaluations (each a chain of dependent operations) stand side by side for the
// core to overlap (docs/performance.md, "The adaptive integrator in lanes").
//
// The method: the embedded 8(7) pair RK8(7)13M of P. J. Prince and J. R. Dormand, "High order
// embedded Runge-Kutta formulae", J. Comput. Appl. Math. 7(1) (1981) 67-75: 13 stages, the
// solution advanced with the 8th-order weights, the error estimated by the 7th-order ones;
// the coefficients are the paper's rational numbers. It is the method of GSL's
// gsl_odeiv2_step_rk8pd, which the one-impact path calls, and each lane gives its bits: the
// same operations in the same order (tests/unit/test_rk8pd_lanes.cpp checks it against GSL):
//   stage 2:       y + (a21 h) k1;
//   stages 3..13:  y + h (a_s1 k1 + ... ), the nonzero terms left to right;
//   solution:      y + h (b_1 k1 + ... + b_13 k13), the nonzero 8th-order terms in order;
//   error:         h (bhat-sum - b-sum), both sums as for the solution;
// the first stage is the derivative at the start (GSL's dydt_in), the derivative at the end
// is evaluated after the solution (dydt_out). A lane whose evaluation fails stops there (its
// evaluations counted up to the failure, as GSL's step does).
// Internal to the core library.
#pragma once

#include <array>
#include <span>
#include <utility>

#include "../each_lane.hpp"
#include "phase_rhs.hpp"

namespace microimpact::adaptive {

namespace rk8pd {

constexpr unsigned stages = 13;
constexpr unsigned order = 8;  // of the solution: the step-size control's q (GSL's rk8pd order)
using Row = std::array<double, stages>;

// Nodes c_s.
constexpr Row c = {0.0, 1.0 / 18.0, 1.0 / 12.0, 1.0 / 8.0, 5.0 / 16.0, 3.0 / 8.0, 59.0 / 400.0, 93.0 / 200.0,
                   5490023248.0 / 9719169821.0, 13.0 / 20.0, 1201146811.0 / 1299019798.0, 1.0, 1.0};

// Coupling coefficients a_sj (row s, columns j < s).
constexpr std::array<Row, stages> a = {{
    {},
    {1.0 / 18.0},
    {1.0 / 48.0, 1.0 / 16.0},
    {1.0 / 32.0, 0.0, 3.0 / 32.0},
    {5.0 / 16.0, 0.0, -75.0 / 64.0, 75.0 / 64.0},
    {3.0 / 80.0, 0.0, 0.0, 3.0 / 16.0, 3.0 / 20.0},
    {29443841.0 / 614563906.0, 0.0, 0.0, 77736538.0 / 692538347.0, -28693883.0 / 1125000000.0,
     23124283.0 / 1800000000.0},
    {16016141.0 / 946692911.0, 0.0, 0.0, 61564180.0 / 158732637.0, 22789713.0 / 633445777.0,
     545815736.0 / 2771057229.0, -180193667.0 / 1043307555.0},
    {39632708.0 / 573591083.0, 0.0, 0.0, -433636366.0 / 683701615.0, -421739975.0 / 2616292301.0,
     100302831.0 / 723423059.0, 790204164.0 / 839813087.0, 800635310.0 / 3783071287.0},
    {246121993.0 / 1340847787.0, 0.0, 0.0, -37695042795.0 / 15268766246.0, -309121744.0 / 1061227803.0,
     -12992083.0 / 490766935.0, 6005943493.0 / 2108947869.0, 393006217.0 / 1396673457.0,
     123872331.0 / 1001029789.0},
    {-1028468189.0 / 846180014.0, 0.0, 0.0, 8478235783.0 / 508512852.0, 1311729495.0 / 1432422823.0,
     -10304129995.0 / 1701304382.0, -48777925059.0 / 3047939560.0, 15336726248.0 / 1032824649.0,
     -45442868181.0 / 3398467696.0, 3065993473.0 / 597172653.0},
    {185892177.0 / 718116043.0, 0.0, 0.0, -3185094517.0 / 667107341.0, -477755414.0 / 1098053517.0,
     -703635378.0 / 230739211.0, 5731566787.0 / 1027545527.0, 5232866602.0 / 850066563.0,
     -4093664535.0 / 808688257.0, 3962137247.0 / 1805957418.0, 65686358.0 / 487910083.0},
    {403863854.0 / 491063109.0, 0.0, 0.0, -5068492393.0 / 434740067.0, -411421997.0 / 543043805.0,
     652783627.0 / 914296604.0, 11173962825.0 / 925320556.0, -13158990841.0 / 6184727034.0,
     3936647629.0 / 1978049680.0, -160528059.0 / 685178525.0, 248638103.0 / 1413531060.0, 0.0},
}};

// Weights of the 8th-order solution b_s and of the embedded 7th-order one bhat_s.
constexpr Row b = {14005451.0 / 335480064.0, 0.0, 0.0, 0.0, 0.0, -59238493.0 / 1068277825.0,
                   181606767.0 / 758867731.0, 561292985.0 / 797845732.0, -1041891430.0 / 1371343529.0,
                   760417239.0 / 1151165299.0, 118820643.0 / 751138087.0, -528747749.0 / 2220607170.0, 1.0 / 4.0};
constexpr Row bhat = {13451932.0 / 455176623.0, 0.0, 0.0, 0.0, 0.0, -808719846.0 / 976000145.0,
                      1757004468.0 / 5645159321.0, 656045339.0 / 265891186.0, -3867574721.0 / 1518517206.0,
                      465885868.0 / 322736535.0, 53011238.0 / 667516719.0, 2.0 / 45.0, 0.0};

// A row's nonzero terms in column order: the terms of its sum.
struct Terms {
    unsigned n = 0;
    std::array<unsigned, stages> j{};
    Row w{};
};

constexpr Terms nonzero(const Row& row) {
    Terms t;
    for (unsigned j = 0; j < stages; ++j)
        if (row[j] != 0.0) {
            t.j[t.n] = j;
            t.w[t.n++] = row[j];
        }
    return t;
}

// Row r's terms: r < 13 the coupling coefficients of stage r, 13 the solution's, 14 the error's.
constexpr unsigned solution = stages, embedded = stages + 1;
template <unsigned R>
constexpr Terms terms_of = nonzero(R < stages ? a[R] : R == solution ? b : bhat);

using Stages = std::array<Vec, stages>;

template <unsigned R, unsigned... M>
inline double sum_of(const Stages& k, std::size_t i, std::integer_sequence<unsigned, M...>) {
    constexpr const Terms& t = terms_of<R>;
    double sum = t.w[0] * k[t.j[0]][i];
    ((sum += t.w[M + 1] * k[t.j[M + 1]][i]), ...);
    return sum;
}

// sum_j w_j k_j[i] over the terms of row R, left to right, unrolled (constant coefficients).
template <unsigned R>
inline double weighted_sum(const Stages& k, std::size_t i) {
    return sum_of<R>(k, i, std::make_integer_sequence<unsigned, terms_of<R>.n - 1>{});
}

// The argument y of stage S (S >= 1) from the start Y, the step H and the stages before.
template <unsigned S>
void stage_argument(const Vec& Y, double H, const Stages& k, Vec& y) {
    for (std::size_t i = 0; i < dim; ++i) {
        if constexpr (S == 1)
            y[i] = Y[i] + a[1][0] * H * k[0][i];
        else
            y[i] = Y[i] + H * weighted_sum<S>(k, i);
    }
}

using StageArgument = void (*)(const Vec&, double, const Stages&, Vec&);
constexpr std::array<StageArgument, stages> stage_arguments = [] {
    return [&]<unsigned... S>(std::integer_sequence<unsigned, S...>) {
        return std::array<StageArgument, stages>{nullptr, &stage_argument<S + 1>...};
    }(std::make_integer_sequence<unsigned, stages - 1>{});
}();

}  // namespace rk8pd

// One lane of a step. In: the phase's system, the point (x, Y) and G = dY/dx there, the step
// H. Out (if ok): Y and G at x + H, err the error estimate.
struct StepLane {
    PhaseSystem* sys;
    double x, H;
    Vec Y, G, err;
    bool ok;
};

// One rk8pd step of each of the L lanes.
template <unsigned L>
void rk8pd_lanes(const std::array<StepLane*, L>& lane) {
    using namespace rk8pd;
    std::array<Stages, L> k;
    std::array<Vec, L> y;  // the stage's argument
    each_lane<L>([&](unsigned l) {
        k[l][0] = lane[l]->G;
        lane[l]->ok = true;
    });
    for (unsigned s = 1; s < stages; ++s) {
        each_lane<L>([&](unsigned l) {
            const StepLane& q = *lane[l];
            if (q.ok) stage_arguments[s](q.Y, q.H, k[l], y[l]);
        });
        each_lane<L>([&](unsigned l) {
            StepLane& q = *lane[l];
            if (q.ok) q.ok = rhs(q.x + c[s] * q.H, y[l].data(), k[l][s].data(), q.sys) == GSL_SUCCESS;
        });
    }
    each_lane<L>([&](unsigned l) {
        StepLane& q = *lane[l];
        if (!q.ok) return;
        for (std::size_t i = 0; i < dim; ++i) {
            const double sum = weighted_sum<solution>(k[l], i);
            q.Y[i] += q.H * sum;
            q.err[i] = q.H * (weighted_sum<embedded>(k[l], i) - sum);
        }
        q.ok = rhs(q.x + q.H, q.Y.data(), q.G.data(), q.sys) == GSL_SUCCESS;
    });
}

// The step of any number of lanes, up to 4 at a time.
void rk8pd_step(std::span<StepLane* const> lanes);

}  // namespace microimpact::adaptive
