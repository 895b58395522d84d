// The tables of docs/formats.md (the columns of legacy_fortran/io/report_io.f90, as CSV) and
// the JSON reports.
#include "microimpact/io/tables.hpp"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "microimpact/io/number_text.hpp"

namespace microimpact {
namespace {

std::string field(const std::optional<double>& x) { return x ? format_real(*x) : std::string(); }

// JSON numbers: the shortest text that reads back as the same double; JSON has no NaN or
// infinity, so those (and a missing value) are null.
std::string json_number(const std::optional<double>& x) {
    if (!x || !std::isfinite(*x)) return "null";
    return fmt::format("{}", *x);
}

std::string json_string(std::string_view s) { return fmt::format("\"{}\"", s); }

std::string_view json_bool(bool b) { return b ? "true" : "false"; }

// Values that are null by the model: h_Y, F_Y and kappa_p of an elastic case.
std::optional<double> unless_elastic(const Material& mat, double x) {
    return mat.elastic ? std::nullopt : std::optional<double>(x);
}

}  // namespace

void write_provenance(std::ostream& out, std::string_view heading, const std::string& case_path,
                      const Material& mat) {
    out << "# microimpact " << heading << '\n' << "# case: " << case_path << '\n';
    write_material_comments(out, mat);
}

void write_material_comments(std::ostream& out, const Material& mat) {
    const auto line = [&](std::string_view name, const std::optional<double>& x) {
        out << "# " << name << " = " << field(x) << '\n';
    };
    line("E_star[Pa]", mat.E_star);
    line("k_H[N/m^1.5]", mat.k_H);
    line("h_Y[m]", unless_elastic(mat, mat.h_Y));
    line("F_Y[N]", unless_elastic(mat, mat.F_Y));
    line("kappa_p[-]", unless_elastic(mat, mat.kappa_p));
    line("p_vdW[Pa]", mat.p_vdW);
    line("gamma[J/m^2]", mat.gamma);
    line("s_c[m]", mat.s_c);
}

void write_impact_header(std::ostream& out) {
    out << "v0[m/s],cor[-],outcome,yielded,h_U[m],F_U[N],F_HA[N],h_A[m],contact_time[s],steps,"
           "E_in[J],E_out[J],W_damping[J],W_contact[J],W_contact_closed_form[J],W_plastic[J],"
           "W_adhesion[J]\n";
}

void write_impact_row(std::ostream& out, const ImpactReport& r) {
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", format_real(r.v0), field(r.cor),
                       to_string(r.outcome), r.hist.yielded ? 1 : 0, format_real(r.hist.h_U),
                       format_real(r.hist.F_U), format_real(r.hist.F_HA), format_real(r.hist.h_A),
                       field(r.contact_time), r.steps, format_real(r.E_in), field(r.E_out),
                       format_real(r.W_damping), field(r.W_contact), field(r.W_contact_closed_form),
                       field(r.W_plastic), field(r.W_adhesion));
}

void write_impact_csv(std::ostream& out, const std::vector<ImpactReport>& reports) {
    write_impact_header(out);
    for (const ImpactReport& r : reports) write_impact_row(out, r);
}

void write_thresholds_csv(std::ostream& out, const Thresholds& th) {
    out << "kind,v0[m/s],coincides_with_yield,from,to\n";
    out << "yield," << field(th.yield_velocity) << ",0,elastic,yielded\n";
    for (const StickingVelocity& s : th.sticking)
        out << fmt::format("sticking,{},{},{},{}\n", format_real(s.v0), s.coincides_with_yield ? 1 : 0,
                           to_string(s.below), to_string(s.above));
}

CsvTraceWriter::CsvTraceWriter(std::ostream& out) : out_(out) {
    out_ << "step,t[s],h[m],v[m/s],F[N],F_d[N],branch\n";
}

void CsvTraceWriter::record(const TraceRow& row) {
    out_ << fmt::format("{},{:.17e},{:.17e},{:.17e},{:.17e},{:.17e},{}\n", row.step, row.t, row.h, row.v,
                        row.F, row.F_d, to_string(row.branch));
}

std::string report_json(const ImpactReport& rep) {
    const std::pair<std::string_view, std::string> members[] = {
        {"v0", json_number(rep.v0)},
        {"cor", json_number(rep.cor)},
        {"outcome", json_string(to_string(rep.outcome))},
        {"yielded", std::string(json_bool(rep.hist.yielded))},
        {"h_U", json_number(rep.hist.h_U)},
        {"F_U", json_number(rep.hist.F_U)},
        {"F_HA", json_number(rep.hist.F_HA)},
        {"h_A", json_number(rep.hist.h_A)},
        {"contact_time", json_number(rep.contact_time)},
        {"steps", fmt::format("{}", rep.steps)},
        {"E_in", json_number(rep.E_in)},
        {"E_out", json_number(rep.E_out)},
        {"W_damping", json_number(rep.W_damping)},
        {"W_contact", json_number(rep.W_contact)},
        {"W_contact_closed_form", json_number(rep.W_contact_closed_form)},
        {"W_plastic", json_number(rep.W_plastic)},
        {"W_adhesion", json_number(rep.W_adhesion)},
    };
    std::string s = "{\n";
    for (std::size_t i = 0; i < std::size(members); ++i)
        s += fmt::format("  \"{}\": {}{}\n", members[i].first, members[i].second,
                         i + 1 < std::size(members) ? "," : "");
    return s + "}";
}

std::string thresholds_json(const Thresholds& th) {
    std::string velocities, sticking;
    for (const StickingVelocity& s : th.sticking) {
        const std::string_view sep = velocities.empty() ? "" : ", ";
        velocities += fmt::format("{}{}", sep, json_number(s.v0));
        sticking +=
            fmt::format("{}\n    {{\"v0\": {}, \"below\": {}, \"above\": {}, \"coincides_with_yield\": {}}}",
                        sticking.empty() ? "" : ",", json_number(s.v0), json_string(to_string(s.below)),
                        json_string(to_string(s.above)), json_bool(s.coincides_with_yield));
    }
    return fmt::format(
        "{{\n  \"sticking_velocities\": [{}],\n  \"yield_velocity\": {},\n  \"sticking\": [{}{}]\n}}",
        velocities, json_number(th.yield_velocity), sticking, sticking.empty() ? "" : "\n  ");
}

}  // namespace microimpact
