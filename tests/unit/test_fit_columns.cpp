// The fit's column tables (io fit_tables.hpp): fit.csv and fit_curve.csv have the documented
// header (docs/formats.md, "Fit outputs"), made from the column list, and every field of a
// row reads back to the point's or the curve's value; the points of fit.json are objects of
// the same columns.
#define BOOST_TEST_MODULE fit_columns
#include <boost/test/unit_test.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "microimpact/io/fit_tables.hpp"
#include "microimpact_test/table_support.hpp"

using namespace microimpact;
using namespace microimpact::test;

namespace {

FitResult two_points() {
    FitResult fit;
    fit.points.push_back({0.5, 0.25, 0.02, 0.3, 2.5, Outcome::rebound, true, false, true, false});
    fit.points.push_back({0.125, 0.0, 1.0, 0.0, 0.0, Outcome::stick, false, true, false, true});
    return fit;
}

}  // namespace

BOOST_AUTO_TEST_CASE(fit_csv_has_the_documented_header_and_rows_of_the_points) {
    std::ostringstream out;
    write_fit_csv(out, two_points());
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == 3);
    const std::vector<std::string> documented = {"v0[m/s]",  "cor[-]",  "sigma[-]",   "model[-]",
                                                 "residual[-]", "outcome", "yielded", "stuck_both",
                                                 "near_yield_jump", "at_sticking_threshold"};
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    check_header(fit_point_columns(), documented);
    const std::vector<double> reals = {0.5, 0.25, 0.02, 0.3, 2.5};
    for (std::size_t i = 0; i < reals.size(); ++i) BOOST_TEST(real_of(lines[1][i]) == reals[i], lines[0][i]);
    const std::vector<std::string> words = {"rebound", "1", "0", "1", "0"};
    BOOST_TEST(std::vector<std::string>(lines[1].begin() + 5, lines[1].end()) == words, boost::test_tools::per_element());
    const std::vector<std::string> stick = {"stick", "0", "1", "0", "1"};
    BOOST_TEST(std::vector<std::string>(lines[2].begin() + 5, lines[2].end()) == stick, boost::test_tools::per_element());
    BOOST_TEST(real_of(lines[2][0]) == 0.125);
}

BOOST_AUTO_TEST_CASE(the_points_of_the_json_are_objects_of_the_columns) {
    BOOST_TEST(json_object(fit_point_columns(), two_points().points[0]) ==
               "{\"v0\": 0.5, \"cor\": 0.25, \"sigma\": 0.02, \"model\": 0.3, \"residual\": 2.5, \"outcome\": \"rebound\", "
               "\"yielded\": true, \"stuck_both\": false, \"near_yield_jump\": true, \"at_sticking_threshold\": false}");
}

BOOST_AUTO_TEST_CASE(fit_curve_csv_has_the_documented_header_and_rows_of_the_band) {
    FitBand band{{0.25, 0.5, 1.0}, {0.0, 0.375, 0.5}, {0.0, 0.25, 0.4375}, {0.125, 0.5, 0.5625}, 200, 3};
    const auto lines = table_lines(fit_curve_csv(band));
    BOOST_REQUIRE(lines.size() == 4);
    const std::vector<std::string> documented = {"v0[m/s]", "cor[-]", "band_lo[-]", "band_hi[-]"};
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    check_header(fit_curve_columns(), documented);
    for (std::size_t k = 0; k < 3; ++k) {
        BOOST_REQUIRE(lines[k + 1].size() == 4);
        BOOST_TEST(real_of(lines[k + 1][0]) == band.v0[k]);
        BOOST_TEST(real_of(lines[k + 1][1]) == band.cor[k]);
        BOOST_TEST(real_of(lines[k + 1][2]) == band.lo[k]);
        BOOST_TEST(real_of(lines[k + 1][3]) == band.hi[k]);
    }
}

// fit_points.csv (the points fit.png draws): v0, cor and model as fit.csv's, the error bar the
// point's sigma where sigma is given, else sqrt(chi2_reduced), 0 without degrees of freedom.
BOOST_AUTO_TEST_CASE(fit_points_csv_has_the_documented_header_and_the_drawn_error_bars) {
    const std::vector<std::string> documented = {"v0[m/s]", "cor[-]", "error[-]", "model[-]"};
    check_header(fit_drawn_columns(), documented);
    FitResult fit = two_points();
    fit.sigma_given = true;
    auto lines = table_lines(fit_points_csv(fit));
    BOOST_REQUIRE(lines.size() == 3);
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    const std::vector<double> given = {0.5, 0.25, 0.02, 0.3};
    for (std::size_t i = 0; i < given.size(); ++i) BOOST_TEST(real_of(lines[1][i]) == given[i], lines[0][i]);
    fit.sigma_given = false;
    fit.chi2_reduced = 0.0625;
    lines = table_lines(fit_points_csv(fit));
    BOOST_TEST(real_of(lines[1][2]) == 0.25);
    BOOST_TEST(real_of(lines[2][2]) == 0.25);
    fit.chi2_reduced.reset();
    lines = table_lines(fit_points_csv(fit));
    BOOST_TEST(real_of(lines[2][2]) == 0.0);
    BOOST_TEST(real_of(lines[2][0]) == 0.125);
}
