// The tables of docs/formats.md (the columns of legacy_fortran/io/report_io.f90, as CSV) and
// the JSON reports.
#include "microimpact/io/tables.hpp"

#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "microimpact/core/case_keys.hpp"
#include "microimpact/io/impact_columns.hpp"
#include "microimpact/io/number_text.hpp"

namespace microimpact {

// JSON has no NaN or infinity, so those (and a missing value) are null.
std::string json_number(const std::optional<double>& x) {
    if (!x || !std::isfinite(*x)) return "null";
    return fmt::format("{}", *x);
}

// A path may hold quotes, backslashes or control characters: escaped, so that the JSON parses
// and reads back as the same bytes (other bytes are passed through as they are).
std::string json_string(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') out += {'\\', c};
        else if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else out += c;
    }
    return out + '"';
}

std::string_view json_bool(bool b) { return b ? "true" : "false"; }

namespace {

// Values that are null by the model: h_Y, F_Y and kappa_p of an elastic case.
std::optional<double> unless_elastic(const Material& mat, double x) {
    return mat.elastic ? std::nullopt : std::optional<double>(x);
}

// The list key's value: [v1, v2, ...], or nothing for a grid that is not a list.
std::optional<std::string> list_value(const std::vector<double>& v, bool json) {
    if (v.empty()) return std::nullopt;
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + (json ? json_number(v[i]) : format_real(v[i]));
    return s + "]";
}

}  // namespace

std::optional<std::string> key_value(const Case& c, const CaseKey& key, bool json) {
    Case& slots = const_cast<Case&>(c);  // the slots are only read
    return std::visit(
        [&](auto get) -> std::optional<std::string> {
            using T = std::remove_cvref_t<decltype(get(slots))>;
            if constexpr (std::is_same_v<T, PullOff>) {
                if (get(slots) == PullOff::none) return std::nullopt;
                return json ? json_string(to_string(get(slots))) : std::string(to_string(get(slots)));
            } else if constexpr (std::is_same_v<T, AdhesionLaw> || std::is_same_v<T, GridSpacing>) {
                return json ? json_string(to_string(get(slots))) : std::string(to_string(get(slots)));
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                return std::to_string(get(slots));
            } else if constexpr (std::is_same_v<T, std::vector<double>>) {
                return list_value(get(slots), json);
            } else {
                const std::optional<double> x = get(slots);
                if (!x) return std::nullopt;
                return json ? json_number(*x) : format_real(*x);
            }
        },
        key.slot);
}

namespace {

std::string unit_suffix(const CaseKey& key) { return key.unit.empty() ? "" : "[" + std::string(key.unit) + "]"; }

// An input's value in the provenance: null where a literature key sets it instead.
std::string input_value(const Case& c, const CaseKey& key, bool json) {
    if (set_by_literature_key(c.material, key.name)) return "null";
    return key_value(c, key, json).value_or("null");
}

std::string_view pull_off_formula(PullOff rule) {
    switch (rule) {
        case PullOff::dmt: return "pull_off \"dmt\": 2 pi R w";
        case PullOff::jkr: return "pull_off \"jkr\": (3/2) pi R w";
        case PullOff::tomas: return "pull_off \"tomas\": C_H R / (6 a0^2), C_H = 24 pi a0^2 gamma";
        case PullOff::none: break;
    }
    return "adhesion_force";
}

}  // namespace

std::vector<DerivedInput> derived_inputs(const MaterialParameters& p, const Material& mat) {
    std::vector<DerivedInput> d;
    if (p.effective_modulus) d.push_back({"E_star", "Pa", mat.E_star, "2 effective_modulus"});
    if (p.restitution) d.push_back({"damping", "-", mat.alpha_d, "the alpha_d whose Hertz-Tsuji COR is restitution"});
    if (!p.surface_energy && !p.work_of_adhesion) return d;
    d.push_back({"adhesion_force", "N", mat.F_H0, pull_off_formula(p.pull_off)});
    if (!p.hamaker_given)
        d.push_back({"hamaker", "J", hamaker_of_surface_energy(surface_energy_of(p), p.a0), "24 pi a0^2 gamma"});
    d.push_back({"gamma", "J/m^2", mat.gamma, "hamaker / (24 pi a0^2)"});
    if (!mat.elastic) d.push_back({"kappa_p", "-", mat.kappa_p, "p_vdW / p_f"});
    return d;
}

void write_provenance(std::ostream& out, const Provenance& p, const Material& mat) {
    out << "# microimpact " << p.command << '\n'
        << "# program: microimpact " << MICROIMPACT_VERSION << ", C++ port, " << p.integrator << " integrator\n"
        << "# case: " << p.case_path << '\n';
    for (const ProvenanceItem& item : p.extra) out << "# " << item.name << ": " << item.text << '\n';
    for (const CaseKey& key : case_keys())
        if (listed_in_outputs(p.c, key)) out << "# input: " << key.name << unit_suffix(key) << " = " << input_value(p.c, key, false) << '\n';
    for (const DerivedInput& d : derived_inputs(p.c.material, mat))
        out << "# derived: " << d.name << "[" << d.unit << "] = " << format_real(d.value) << " (" << d.how << ")\n";
    write_material_comments(out, mat);
}

std::string provenance_json(const Provenance& p) {
    std::string inputs, extra, derived;
    for (const ProvenanceItem& item : p.extra) extra += fmt::format("    \"{}\": {},\n", item.name, item.json);
    for (const CaseKey& key : case_keys())
        if (listed_in_outputs(p.c, key))
            inputs += fmt::format("{}\n      \"{}\": {}", inputs.empty() ? "" : ",", key.name, input_value(p.c, key, true));
    // Only a case with literature keys has the member: the others' documents keep their bytes.
    for (const DerivedInput& d : derived_inputs(p.c.material, derive_material(p.c.material)))
        derived += fmt::format("{}\n      \"{}\": {}", derived.empty() ? "" : ",", d.name, json_number(d.value));
    if (!derived.empty()) derived = fmt::format(",\n    \"derived\": {{{}\n    }}", derived);
    return fmt::format("{{\n    \"program\": \"microimpact\",\n    \"version\": \"{}\",\n"
                       "    \"implementation\": \"C++ port\",\n    \"command\": {},\n    \"case\": {},\n"
                       "    \"integrator\": {},\n{}    \"inputs\": {{{}\n    }}{}\n  }}",
                       MICROIMPACT_VERSION, json_string(p.command), json_string(p.case_path),
                       json_string(p.integrator), extra, inputs, derived);
}

void write_material_comments(std::ostream& out, const Material& mat) {
    const auto line = [&](std::string_view name, const std::optional<double>& x) {
        out << "# " << name << " = " << csv_real(x) << '\n';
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

void write_impact_header(std::ostream& out) { out << csv_header(impact_columns()); }

void write_impact_row(std::ostream& out, const ImpactReport& r) { out << csv_row(impact_columns(), r); }

void write_impact_csv(std::ostream& out, const std::vector<ImpactReport>& reports) {
    write_impact_header(out);
    for (const ImpactReport& r : reports) write_impact_row(out, r);
}

void write_thresholds_csv(std::ostream& out, const Thresholds& th) {
    out << "kind,v0[m/s],coincides_with_yield,from,to\n";
    out << "yield," << csv_real(th.yield_velocity) << ",0,elastic,yielded\n";
    for (const StickingVelocity& s : th.sticking)
        out << fmt::format("sticking,{},{},{},{}\n", format_real(s.v0), s.coincides_with_yield ? 1 : 0,
                           to_string(s.below), to_string(s.above));
}

CsvTraceWriter::CsvTraceWriter(std::ostream& out) : out_(out) {
    out_ << "step,t[s],h[m],v[m/s],F[N],F_d[N],branch\n";
}

void CsvTraceWriter::record(const TraceRow& row) {
    out_ << fmt::format("{},{},{},{},{},{},{}\n", row.step, csv_real(row.t), csv_real(row.h), csv_real(row.v), csv_real(row.F),
                        csv_real(row.F_d), to_string(row.branch));
}

std::vector<std::pair<std::string_view, std::string>> report_members(const ImpactReport& rep) {
    auto members = json_members(impact_columns(), rep);
    members.emplace_back("failure", rep.failure == Failure::none ? "null" : json_string(to_string(rep.failure)));
    return members;
}

std::string report_json(const ImpactReport& rep, const Provenance* p) {
    const auto members = report_members(rep);
    std::string s = "{\n";
    for (std::size_t i = 0; i < members.size(); ++i)
        s += fmt::format("  \"{}\": {}{}\n", members[i].first, members[i].second,
                         i + 1 < members.size() || p ? "," : "");
    if (p) s += "  \"provenance\": " + provenance_json(*p) + "\n";
    return s + "}";
}

namespace {

// The member "warnings": [...] of a top-level object, one warning an object on a line.
std::string warnings_member(const std::vector<ImpactWarning>& warnings) {
    std::string s = "\"warnings\": [";
    for (std::size_t i = 0; i < warnings.size(); ++i) {
        const ImpactWarning& w = warnings[i];
        s += fmt::format("{}{{\"kind\": {}, \"v0\": {}, \"value\": {}, \"limit\": {}}}", i == 0 ? "\n    " : ",\n    ",
                         json_string(w.kind == WarningKind::large_overlap ? "large_overlap" : "many_steps"),
                         json_number(w.v0), json_number(w.value), json_number(w.limit));
    }
    return s + (warnings.empty() ? "]" : "\n  ]");
}

}  // namespace

void write_sweep_json_head(std::ostream& out, const Provenance& p, const std::vector<ImpactWarning>& warnings) {
    out << "{\n  \"provenance\": " << provenance_json(p) << ",\n  " << warnings_member(warnings) << ",\n  \"reports\": [";
}

void write_sweep_json_report(std::ostream& out, const ImpactReport& rep, std::size_t i) {
    std::string s;
    for (const auto& [name, value] : report_members(rep))
        s += fmt::format("{}\"{}\": {}", s.empty() ? "" : ", ", name, value);
    out << (i == 0 ? "\n    {" : ",\n    {") << s << '}';
}

void write_sweep_json_tail(std::ostream& out, std::size_t reports) { out << (reports ? "\n  ]\n}\n" : "]\n}\n"); }

std::string thresholds_json(const Thresholds& th, const std::vector<ImpactWarning>& warnings, const Provenance* p) {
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
        "{{\n  \"sticking_velocities\": [{}],\n  \"yield_velocity\": {},\n  \"sticking\": [{}{}],\n  \"impacts\": {},\n  {}{}\n}}",
        velocities, json_number(th.yield_velocity), sticking, sticking.empty() ? "" : "\n  ", th.impacts,
        warnings_member(warnings),
        p ? ",\n  \"provenance\": " + provenance_json(*p) : "");
}

}  // namespace microimpact
