// The impact table's one column list (io impact_columns.hpp): the CSV header, the CSV row and
// the JSON members of a report are made from it, in its order, and every real field of a row
// reads back to the report's value.
#define BOOST_TEST_MODULE impact_columns
#include <boost/test/unit_test.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "microimpact/core/reference_integrator.hpp"
#include "microimpact/io/impact_columns.hpp"
#include "microimpact/io/tables.hpp"
#include "microimpact_test/support.hpp"
#include "microimpact_test/table_support.hpp"

using namespace microimpact;
using namespace microimpact::test;

namespace {

ImpactReport paper_impact() {
    const Case c = paper_case("traj_pf500_d000_v1");
    return simulate_impact(material_of(c), *c.v0, c.reference);
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_csv_header_is_the_column_list) {
    std::ostringstream out;
    write_impact_header(out);
    const std::vector<std::string> header = fields(out.str().substr(0, out.str().size() - 1));
    const auto& columns = impact_columns();
    BOOST_REQUIRE(header.size() == columns.size());
    const ImpactReport r = paper_impact();
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const std::string unit = columns[i].unit.empty() ? "" : "[" + std::string(columns[i].unit) + "]";
        BOOST_TEST(header[i] == std::string(columns[i].name) + unit);
        BOOST_TEST(!columns[i].meaning.empty());
        BOOST_TEST(columns[i].value(r).index() == static_cast<std::size_t>(columns[i].kind));
    }
}

BOOST_AUTO_TEST_CASE(a_row_reads_back_to_the_report) {
    const ImpactReport r = paper_impact();
    std::ostringstream out;
    write_impact_row(out, r);
    const std::vector<std::string> row = fields(out.str().substr(0, out.str().size() - 1));
    const auto& columns = impact_columns();
    BOOST_REQUIRE(row.size() == columns.size());
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (columns[i].kind != CellKind::real) continue;
        const std::optional<double> expected = std::get<std::optional<double>>(columns[i].value(r));
        BOOST_TEST_CONTEXT(columns[i].name) {
            BOOST_REQUIRE(expected.has_value() != row[i].empty());
            if (!expected) continue;
            BOOST_TEST(real_of(row[i]) == *expected);  // the shortest text that reads back the same
        }
    }
    BOOST_TEST(row[2] == "rebound");
}

BOOST_AUTO_TEST_CASE(the_json_members_are_the_columns_then_the_failure) {
    const auto members = report_members(paper_impact());
    const auto& columns = impact_columns();
    BOOST_REQUIRE(members.size() == columns.size() + 1);
    for (std::size_t i = 0; i < columns.size(); ++i) BOOST_TEST(members[i].first == columns[i].name);
    BOOST_TEST(members.back().first == "failure");
}
