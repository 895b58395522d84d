// The scatter's column tables (io scatter_tables.hpp): bands.csv and samples.csv have the
// documented header (docs/formats.md, "Scatter"), made from the column list, and every field
// of a row reads back to the band's or the sample's value; the bands of scatter.json are
// objects of the same columns.
#define BOOST_TEST_MODULE scatter_columns
#include <boost/test/unit_test.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "microimpact/io/scatter_tables.hpp"
#include "microimpact_test/table_support.hpp"

using namespace microimpact;
using namespace microimpact::test;

namespace {

// A band with every column set, and one where no sample was used (no COR, no p_stick).
ScatterResult two_bands() {
    ScatterResult r;
    CorBand b;
    b.v0 = 0.5;
    b.used = 4;
    b.unfinished = 1;
    b.failed = 2;
    b.sticks = 1;
    b.cor = Percentiles{0.0, 0.25, 0.5, 0.625, 0.75};
    b.p_stick = 0.25;
    b.p_stick_se = 0.125;
    b.nominal_cor = 0.375;
    r.bands.push_back(b);
    CorBand none;
    none.v0 = 2.0;
    none.unfinished = 7;
    r.bands.push_back(none);
    return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(bands_csv_has_the_documented_header_of_the_column_list) {
    std::ostringstream out;
    write_bands_csv(out, two_bands());
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == 3);
    const std::vector<std::string> documented = {"v0[m/s]",     "samples_used", "unfinished",  "failed",
                                                 "cor_p05[-]",  "cor_p25[-]",   "cor_p50[-]",  "cor_p75[-]",
                                                 "cor_p95[-]",  "p_stick[-]",   "p_stick_se[-]", "nominal_cor[-]"};
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    check_header(band_columns(), documented);
}

BOOST_AUTO_TEST_CASE(a_band_row_reads_back_to_the_band) {
    std::ostringstream out;
    write_bands_csv(out, two_bands());
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == 3);
    const std::vector<double> expected = {0.5, 4, 1, 2, 0.0, 0.25, 0.5, 0.625, 0.75, 0.25, 0.125, 0.375};
    BOOST_REQUIRE(lines[1].size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) BOOST_TEST(real_of(lines[1][i]) == expected[i], lines[0][i]);
    const std::vector<std::string> none = {lines[2][0], "0", "7", "0", "", "", "", "", "", "", "", ""};
    BOOST_TEST(lines[2] == none, boost::test_tools::per_element());
    BOOST_TEST(real_of(lines[2][0]) == 2.0);
}

BOOST_AUTO_TEST_CASE(the_bands_of_the_json_are_objects_of_the_columns) {
    const ScatterResult r = two_bands();
    BOOST_TEST(json_object(band_columns(), r.bands[0]) ==
               "{\"v0\": 0.5, \"samples_used\": 4, \"unfinished\": 1, \"failed\": 2, \"cor\": {\"p05\": 0, \"p25\": 0.25, "
               "\"p50\": 0.5, \"p75\": 0.625, \"p95\": 0.75}, \"p_stick\": 0.25, \"p_stick_se\": 0.125, "
               "\"nominal_cor\": 0.375}");
    BOOST_TEST(json_object(band_columns(), r.bands[1]) ==
               "{\"v0\": 2, \"samples_used\": 0, \"unfinished\": 7, \"failed\": 0, \"cor\": null, \"p_stick\": null, "
               "\"p_stick_se\": null, \"nominal_cor\": null}");
}

BOOST_AUTO_TEST_CASE(samples_csv_has_the_documented_header_and_rows_of_the_samples) {
    ScatterRequest request;
    request.vary = {{"damping", Distribution::uniform, 0.25, 0.45}, {"yield_strength", Distribution::lognormal, 5e8, 0.3}};
    Draws draws;
    draws.values = {{0.3, 4.5e8}, {0.4, 6e8}};
    ScatterResult r;
    SampleResult located;  // v_c located, v_Y at any velocity (0), one impact unfinished, two failed
    located.thresholds = {true, 0.125, false, 3, 0.0};
    located.impacts = {{0.5, Outcome::rebound}, {0.0, Outcome::unfinished}, {0.0, Outcome::failed}, {0.0, Outcome::failed}};
    SampleResult undetermined;  // the search did not end: no value, no transitions
    r.samples = {located, undetermined};
    std::ostringstream out;
    write_samples_csv(out, request, draws, r);
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == 3);
    const std::vector<std::string> documented = {"sample", "damping[-]", "yield_strength[Pa]", "v_c[m/s]",
                                                 "v_c_status", "transitions", "v_Y[m/s]", "v_Y_status",
                                                 "unfinished", "failed"};
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    check_header(sample_columns(request.vary), documented);
    BOOST_REQUIRE(lines[1].size() == documented.size());
    BOOST_TEST(real_of(lines[1][1]) == 0.3);
    BOOST_TEST(real_of(lines[1][2]) == 4.5e8);
    BOOST_TEST(real_of(lines[1][3]) == 0.125);
    BOOST_TEST(real_of(lines[1][6]) == 0.0);
    const std::vector<std::string> words = {"0", lines[1][1], lines[1][2], lines[1][3], "located", "3",
                                            lines[1][6], "below_grid", "1", "2"};
    BOOST_TEST(lines[1] == words, boost::test_tools::per_element());
    const std::vector<std::string> none = {"1", lines[2][1], lines[2][2], "", "undetermined", "", "", "undetermined",
                                           "0", "0"};
    BOOST_TEST(lines[2] == none, boost::test_tools::per_element());
    BOOST_TEST(real_of(lines[2][2]) == 6e8);
}

namespace {

// v_c located in 3 of 5 samples with 2 further transitions, the nominal's located; v_Y
// located in none (no percentiles), the nominal's below the grid (0).
ScatterResult two_thresholds() {
    ScatterResult r;
    r.samples.resize(5);
    r.rebound_onset = {3, 1, 1, 0, 2, Percentiles{0.125, 0.25, 0.5, 0.625, 0.75}};
    r.yield_velocity = {0, 0, 4, 1, 0, std::nullopt};
    r.nominal.thresholds.determined = true;
    r.nominal.thresholds.rebound_onset = 0.0625;
    r.nominal.thresholds.yield_velocity = 0.0;
    return r;
}

}  // namespace

// thresholds.csv and scatter.json's "thresholds" from one column table: the documented header,
// one row each for v_c and v_Y (further_transitions empty for v_Y), and the JSON objects of
// the same values under the JSON's names (no threshold or samples; v_Y without
// further_transitions).
BOOST_AUTO_TEST_CASE(thresholds_csv_and_json_are_made_from_one_column_table) {
    std::ostringstream out;
    write_scatter_thresholds_csv(out, two_thresholds());
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == 3);
    const std::vector<std::string> documented = {
        "threshold",   "samples",  "located",  "below_grid", "none_on_grid", "undetermined", "further_transitions",
        "p05[m/s]",    "p25[m/s]", "p50[m/s]", "p75[m/s]",   "p95[m/s]",     "nominal[m/s]", "nominal_status"};
    BOOST_TEST(lines[0] == documented, boost::test_tools::per_element());
    check_header(threshold_columns(true), documented);
    check_header(threshold_columns(false), documented);
    const std::vector<std::string> v_c = {"v_c", "5", "3", "1", "1", "0", "2"};
    BOOST_TEST(std::vector<std::string>(lines[1].begin(), lines[1].begin() + 7) == v_c, boost::test_tools::per_element());
    BOOST_TEST(real_of(lines[1][7]) == 0.125);
    BOOST_TEST(real_of(lines[1][12]) == 0.0625);
    BOOST_TEST(lines[1][13] == "located");
    const std::vector<std::string> v_Y = {"v_Y", "5", "0", "0", "4", "1", "", "", "", "", "", ""};
    BOOST_TEST(std::vector<std::string>(lines[2].begin(), lines[2].begin() + 12) == v_Y, boost::test_tools::per_element());
    BOOST_TEST(real_of(lines[2][12]) == 0.0);
    BOOST_TEST(lines[2][13] == "below_grid");
    const std::string json = scatter_json(two_thresholds(), Provenance{"scatter", "case.toml", Case{}});
    BOOST_TEST(json.find("\"v_c\": {\"located\": 3, \"below_grid\": 1, \"none_on_grid\": 1, \"undetermined\": 0, "
                         "\"further_transitions\": 2, \"percentiles\": {\"p05\": 0.125, \"p25\": 0.25, \"p50\": 0.5, "
                         "\"p75\": 0.625, \"p95\": 0.75}, \"nominal\": 0.0625, \"nominal_status\": \"located\"}") !=
               std::string::npos);
    BOOST_TEST(json.find("\"v_Y\": {\"located\": 0, \"below_grid\": 0, \"none_on_grid\": 4, \"undetermined\": 1, "
                         "\"percentiles\": null, \"nominal\": 0, \"nominal_status\": \"below_grid\"}") != std::string::npos);
}
