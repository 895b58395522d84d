// What the fit reports about its optimum (docs/model.md sections 12.5 to 12.7): residuals
// and degrees of freedom, the covariance and the keys the data do not determine, standard
// errors, 95 % intervals and correlations, and the data points near the yield jump.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>

#include "fit_detail.hpp"

namespace microimpact::fit_detail {
namespace {

// A key this close to a bound (as a fraction of the range of s) is at the bound: the solver's
// tanh map only approaches it.
constexpr double bound_fraction = 1e-4;

void fill_points(const FitModel& model, const Evaluation& e, FitResult& r) {
    for (std::size_t i = 0; i < model.n(); ++i) {
        PointFit pt{};
        pt.v0 = model.data_v0(i);
        pt.cor = model.data_cor(i);
        pt.sigma = model.sigma(i);
        pt.model = e.cor[i];
        pt.residual = model.residual(e, i);
        pt.outcome = e.outcome[i];
        pt.yielded = e.yielded[i];
        pt.stuck_both = pt.cor == 0.0 && pt.outcome == Outcome::stick;
        r.chi2 += pt.residual * pt.residual;
        r.n_stuck_both += pt.stuck_both ? 1 : 0;
        r.points.push_back(pt);
    }
    r.dof = static_cast<long>(r.n) - static_cast<long>(r.n_stuck_both) - static_cast<long>(r.p);
    if (r.dof > 0) r.chi2_reduced = r.chi2 / static_cast<double>(r.dof);
}

// Standard errors and intervals from the covariance of s scaled by `scale`, with the quantile.
void fill_keys(const FitModel& model, const std::vector<double>& s, const Covariance& cov,
               std::optional<double> scale, FitResult& r) {
    const std::size_t p = model.p();
    r.covariance.assign(p, std::vector<double>(p, 0.0));
    r.correlation.assign(p, std::vector<std::optional<double>>(p));
    for (std::size_t j = 0; j < p; ++j) {
        const KeyMap& m = model.maps()[j];
        FittedKey k{};
        k.free = {std::string(m.key->name), m.x_lo, m.x_hi, m.scale};
        k.start = m.value(first_start(model.base(), m));
        k.value = m.value(s[j]);
        k.determined = cov.determined[j] != 0;
        const double z = (s[j] - m.s_lo) / (m.s_hi - m.s_lo);
        k.at_bound = z < bound_fraction || z > 1.0 - bound_fraction;
        if (!k.determined) r.undetermined.push_back(k.free.key);
        if (k.determined && scale && r.quantile) {
            const double sd = std::sqrt(cov.at(j, j) * *scale);
            k.stderr_value = m.scale == KeyScale::log ? k.value * sd : sd;
            k.ci95 = std::array<double, 2>{m.value(s[j] - *r.quantile * sd), m.value(s[j] + *r.quantile * sd)};
        }
        for (std::size_t l = 0; l < p && scale; ++l) r.covariance[j][l] = cov.at(j, l) * *scale;
        r.keys.push_back(k);
    }
    for (std::size_t j = 0; j < p; ++j)
        for (std::size_t l = 0; l < p; ++l)
            if (cov.determined[j] && cov.determined[l] && cov.at(j, j) > 0.0 && cov.at(l, l) > 0.0)
                r.correlation[j][l] = cov.at(j, l) / std::sqrt(cov.at(j, j) * cov.at(l, l));
    r.degenerate = !r.undetermined.empty();
    if (!scale) r.covariance.clear();
}

struct EigenDeleter {
    void operator()(gsl_eigen_symmv_workspace* w) const { gsl_eigen_symmv_free(w); }
};
struct MatrixDeleter {
    void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};

// The ends of the principal axes of the 95 % ellipsoid, s +- quantile sqrt(lambda) v, kept
// inside the bounds.
std::vector<std::vector<double>> ellipsoid_ends(const FitModel& model, const std::vector<double>& s,
                                                const FitResult& r) {
    const std::size_t p = model.p();
    std::unique_ptr<gsl_matrix, MatrixDeleter> C(gsl_matrix_alloc(p, p)), V(gsl_matrix_alloc(p, p));
    std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> lambda(gsl_vector_alloc(p), gsl_vector_free);
    std::unique_ptr<gsl_eigen_symmv_workspace, EigenDeleter> w(gsl_eigen_symmv_alloc(p));
    if (!C || !V || !lambda || !w) throw std::bad_alloc();
    for (std::size_t j = 0; j < p; ++j)
        for (std::size_t l = 0; l < p; ++l) gsl_matrix_set(C.get(), j, l, r.covariance[j][l]);
    if (gsl_eigen_symmv(C.get(), lambda.get(), V.get(), w.get()) != GSL_SUCCESS) return {};
    std::vector<std::vector<double>> ends;
    for (std::size_t k = 0; k < p; ++k) {
        const double l = gsl_vector_get(lambda.get(), k);
        if (!(l > 0.0)) continue;
        for (const double sign : {1.0, -1.0}) {
            std::vector<double> t = s;
            for (std::size_t j = 0; j < p; ++j) {
                const KeyMap& m = model.maps()[j];
                t[j] = std::clamp(s[j] + sign * *r.quantile * std::sqrt(l) * gsl_matrix_get(V.get(), j, k), m.s_lo, m.s_hi);
            }
            ends.push_back(t);
        }
    }
    return ends;
}

// A point is near the `tomas` yield jump when its yield state changes over a step of the
// Jacobian or between the optimum and an end of the ellipsoid's axes (section 12.5).
void mark_yield_jump(FitModel& model, const std::vector<double>& s, const Evaluation& e, const Jacobian& jac,
                     FitResult& r) {
    const MaterialParameters& mp = r.fitted.material;
    if (mp.adhesion_law != AdhesionLaw::tomas || !mp.yield_strength) return;
    for (std::size_t i = 0; i < model.n(); ++i)
        for (std::size_t j = 0; j < model.p(); ++j)
            if (jac.yield_changed[i * model.p() + j]) r.points[i].near_yield_jump = true;
    if (r.covariance.empty() || !r.quantile) return;
    for (const Evaluation& end : model.evaluate(ellipsoid_ends(model, s, r))) {
        if (!end.valid) continue;
        for (std::size_t i = 0; i < model.n(); ++i)
            if (end.yielded[i] != e.yielded[i]) r.points[i].near_yield_jump = true;
    }
}

// The decrease of chi2 that a Gauss-Newton step from s predicts, g^T (J^T J)^+ g with the
// gradient g = J^T r, over the determined keys (section 12.3).
double predicted_decrease(const FitModel& model, const Evaluation& e, const Jacobian& jac, const Covariance& cov) {
    const std::size_t p = model.p();
    std::vector<double> g(p, 0.0);
    for (std::size_t j = 0; j < p; ++j)
        for (std::size_t i = 0; i < model.n() && cov.determined[j]; ++i) g[j] += jac.at(i, j) * model.residual(e, i);
    double d = 0.0;
    for (std::size_t j = 0; j < p; ++j)
        for (std::size_t l = 0; l < p; ++l) d += g[j] * cov.at(j, l) * g[l];
    return d;
}

}  // namespace

FitResult analyse_optimum(FitModel& model, const FdSteps& steps, const std::vector<double>& s) {
    FitResult r;
    r.n = model.n();
    r.p = model.p();
    r.sigma_given = model.sigma_given();
    r.fitted = with_values(model.base(), model.maps(), s);
    const Evaluation e = model.evaluate(s);
    fill_points(model, e, r);
    Jacobian jac = jacobian(Space(model), s, e, steps.central, true);
    // No row for a stick met (a constraint, not a measurement with an error) and for a point
    // at a critical sticking velocity of the model, where the COR has a sqrt slope that no
    // linearisation follows (section 12.6).
    for (std::size_t i = 0; i < model.n(); ++i) {
        for (std::size_t j = 0; j < model.p(); ++j)
            r.points[i].at_sticking_threshold = r.points[i].at_sticking_threshold || jac.outcome_changed[i * model.p() + j];
        if (r.points[i].stuck_both || r.points[i].at_sticking_threshold)
            for (std::size_t j = 0; j < model.p(); ++j) jac.J[i * model.p() + j] = 0.0;
    }
    double sigma_min = model.sigma(0);
    for (std::size_t i = 0; i < model.n(); ++i) sigma_min = std::min(sigma_min, model.sigma(i));
    const Covariance cov = covariance(jac, steps.noise / steps.central / sigma_min);
    // Given sigma: the covariance as it is, normal quantile. Without: scaled by the residual
    // variance, Student's t with dof degrees of freedom.
    std::optional<double> scale;
    if (r.sigma_given) {
        scale = 1.0;
        r.quantile = gsl_cdf_ugaussian_Pinv(0.975);
    } else if (r.chi2_reduced) {
        scale = *r.chi2_reduced;
        r.quantile = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(r.dof));
    }
    fill_keys(model, s, cov, scale, r);
    r.predicted_decrease = predicted_decrease(model, e, jac, cov);
    mark_yield_jump(model, s, e, jac, r);
    return r;
}

}  // namespace microimpact::fit_detail
