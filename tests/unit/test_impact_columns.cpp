// The impact table's one column list (io impact_columns.hpp): the CSV header, the CSV row and
// the JSON members of a report are made from it, in its order, and every real field of a row
// reads back to the report's value; the same for the trace table and an oblique report's JSON.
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

namespace {

struct KeptRows : TraceSink {
    void record(const TraceRow& row) override { rows.push_back(row); }
    std::vector<TraceRow> rows;
};

}  // namespace

// docs/formats.md, "Trajectory": the header of run --trace, and every row's fields read back
// to the step's values (the CSV writer and Python's arrays are both made from trace_columns).
BOOST_AUTO_TEST_CASE(the_trace_csv_is_the_trace_column_list) {
    check_header(trace_columns(), {"step", "t[s]", "h[m]", "v[m/s]", "F[N]", "F_d[N]", "branch"});
    const Case c = paper_case("traj_pf500_d000_v1");
    KeptRows kept;
    simulate_impact(material_of(c), *c.v0, c.reference, &kept);
    std::ostringstream out;
    CsvTraceWriter writer(out);
    for (const TraceRow& r : kept.rows) writer.record(r);
    const auto lines = table_lines(out.str());
    BOOST_REQUIRE(lines.size() == kept.rows.size() + 1);
    BOOST_TEST(lines[0] == fields(csv_header(trace_columns()).substr(0, csv_header(trace_columns()).size() - 1)));
    for (std::size_t i = 0; i < kept.rows.size(); ++i) {
        const TraceRow& r = kept.rows[i];
        const std::vector<std::string>& row = lines[i + 1];
        BOOST_REQUIRE(row.size() == 7u);
        BOOST_TEST(row[0] == std::to_string(r.step));
        BOOST_TEST(real_of(row[1]) == r.t);
        BOOST_TEST(real_of(row[2]) == r.h);
        BOOST_TEST(real_of(row[3]) == r.v);
        BOOST_TEST(real_of(row[4]) == r.F);
        BOOST_TEST(real_of(row[5]) == r.F_d);
        BOOST_TEST(row[6] == std::string(to_string(r.branch)));
    }
}

// docs/model.md section 13.4: an oblique report's JSON is the impact's members, then the
// oblique columns (null where undefined), then the provenance.
BOOST_AUTO_TEST_CASE(the_oblique_json_is_the_impacts_members_then_the_oblique_columns) {
    ObliqueReport r;
    r.normal = paper_impact();
    r.v_t_in = 0.5;
    r.cor_t = 0.25;
    const Case c = paper_case("traj_pf500_d000_v1");
    const std::string text = oblique_json(r, {"run", "", c});
    std::vector<std::string> names;
    for (const auto& [name, value] : report_members(r.normal)) names.emplace_back(name);
    for (const auto& column : oblique_columns()) names.emplace_back(column.name);
    names.emplace_back("provenance");
    std::size_t at = 0;
    for (const std::string& name : names) {
        const std::size_t found = text.find("\n  \"" + name + "\": ", at);
        BOOST_TEST_REQUIRE(found != std::string::npos, name);
        at = found + 1;
    }
    BOOST_TEST(text.find("\n  \"v_t_in\": 0.5,\n") != std::string::npos);
    BOOST_TEST(text.find("\n  \"cor_t\": 0.25,\n") != std::string::npos);
    BOOST_TEST(text.find("\n  \"spin2_out\": null,\n") != std::string::npos);
    BOOST_TEST(text.starts_with("{\n"));
    BOOST_TEST(text.ends_with("\n}"));
}
