// The fidelity report's page: one HTML file, inline CSS (a print stylesheet too), tables with
// header cells, alt texts; readable without JavaScript. Its one script only marks on <body>
// how many images loaded (data-images), for the browser test and a reader's warning.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "fidelity_report.hpp"
#include "paper_figures.hpp"

namespace microimpact {

std::string html_escape(std::string_view text) {
    std::string s;
    for (const char ch : text) {
        switch (ch) {
            case '&': s += "&amp;"; break;
            case '<': s += "&lt;"; break;
            case '>': s += "&gt;"; break;
            case '"': s += "&quot;"; break;
            case '\'': s += "&#39;"; break;
            default: s += ch;
        }
    }
    return s;
}

namespace {

constexpr const char* style = R"(<style>
body { font-family: "DejaVu Sans", sans-serif; color: #111; background: #fff; max-width: 72rem; margin: 1rem auto; padding: 0 1rem; line-height: 1.4; }
table { border-collapse: collapse; margin: 0.5rem 0 1rem; }
th, td { border: 1px solid #888; padding: 0.2rem 0.5rem; text-align: left; vertical-align: top; }
th { background: #e8e8e8; }
tr.agree td.verdict { background: #d7f5d7; color: #0b3d0b; }
tr.differ td.verdict { background: #f9d4d4; color: #5c0000; font-weight: bold; }
figure { margin: 1rem 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ccc; }
code, .cell { font-family: "DejaVu Sans Mono", monospace; font-size: 0.9em; }
.note { color: #333; font-style: italic; }
@media print {
  body { max-width: none; margin: 0; font-size: 10pt; }
  section { break-inside: avoid-page; }
  figure img { max-height: 40vh; }
  tr.agree td.verdict, tr.differ td.verdict { -webkit-print-color-adjust: exact; print-color-adjust: exact; }
}
</style>
)";

// Marks <body data-images="LOADED/TOTAL"> when the page has loaded.
constexpr const char* script = R"(<script>
window.addEventListener("load", function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; i++) if (images[i].complete && images[i].naturalWidth > 0) loaded++;
  document.body.setAttribute("data-images", loaded + "/" + images.length);
});
</script>
)";

using Comparisons = std::vector<Comparison>;

bool case_agrees(const Comparisons& all, const std::string& name) {
    bool any = false;
    for (const Comparison& c : all)
        if (c.case_name == name) {
            any = true;
            if (!c.agree) return false;
        }
    return any;
}

std::vector<std::string> case_names(const Comparisons& all) {
    std::vector<std::string> names;
    for (const Comparison& c : all)
        if (names.empty() || names.back() != c.case_name) names.push_back(c.case_name);
    return names;
}

// The case's tables and their verdicts, the ones that do not agree first, with their worst cell.
std::string verdicts_of(const Comparisons& all, const std::string& name) {
    std::string bad, good;
    for (const Comparison& c : all)
        if (c.case_name == name && c.agree) good += c.table + ": " + c.verdict + "; ";
        else if (c.case_name == name) bad += c.table + ": " + c.verdict + (c.worst.empty() ? "" : ", worst at " + c.worst) + "; ";
    const std::string text = bad + good;
    return text.substr(0, text.size() - 2);
}

void write_summary(std::ostream& out, const Comparisons& all) {
    const std::vector<std::string> names = case_names(all);
    std::size_t agreeing = 0;
    for (const std::string& n : names) agreeing += case_agrees(all, n);
    out << "<section id=\"summary\">\n<h2>Summary</h2>\n"
        << fmt::format("<p id=\"summary-count\">{} of {} cases of the paper: the C++ and the Fortran reference agree "
                       "to 0 ULP on every cell of every table.</p>\n",
                       agreeing, names.size())
        << "<table>\n<thead><tr><th scope=\"col\">case</th><th scope=\"col\">verdict</th>"
           "<th scope=\"col\">tables (microimpact-compare --max-ulp 0)</th></tr></thead>\n<tbody>\n";
    for (const std::string& n : names) {
        const bool agree = case_agrees(all, n);
        out << fmt::format("<tr class=\"{}\" data-case=\"{}\"><th scope=\"row\"><a href=\"#case-{}\">{}</a></th>"
                           "<td class=\"verdict\">{}</td><td>{}</td></tr>\n",
                           agree ? "agree" : "differ", html_escape(n), html_escape(n), html_escape(n),
                           agree ? "agrees" : "DIFFERS", html_escape(verdicts_of(all, n)));
    }
    out << "</tbody>\n</table>\n</section>\n";
}

void write_comparisons(std::ostream& out, const Comparisons& all, const std::set<std::string>& cases) {
    out << "<table>\n<thead><tr><th scope=\"col\">case</th><th scope=\"col\">table</th><th scope=\"col\">verdict</th>"
           "<th scope=\"col\">worst real (row, column: Fortran, C++, ULP)</th><th scope=\"col\">first mismatch</th>"
           "</tr></thead>\n<tbody>\n";
    for (const Comparison& c : all) {
        if (!cases.contains(c.case_name)) continue;
        out << fmt::format("<tr class=\"{}\" data-case=\"{}\" data-table=\"{}\"><th scope=\"row\">{}</th><td>{}</td>"
                           "<td class=\"verdict\">{}</td><td class=\"cell\">{}</td><td class=\"cell\">{}</td></tr>\n",
                           c.agree ? "agree" : "differ", html_escape(c.case_name), html_escape(c.table),
                           html_escape(c.case_name), html_escape(c.table), html_escape(c.verdict),
                           html_escape(c.worst), html_escape(c.mismatch.empty() ? "none" : c.mismatch));
    }
    out << "</tbody>\n</table>\n";
}

std::string alt_text(const FigureSpec& fig) {
    std::string alt = fig.title + ". Curves:";
    for (const FigureCurve& c : fig.curves) alt += " " + c.legend + " (" + c.case_name + ");";
    return alt;
}

void write_figure(std::ostream& out, const FigureSpec& fig, const ReportInputs& in, const Comparisons& all) {
    std::set<std::string> cases;
    out << fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n", html_escape(fig.name), html_escape(fig.title));
    if (std::filesystem::exists(in.set_dir / "report" / "figures" / (fig.name + ".svg")))
        out << fmt::format("<figure><img src=\"figures/{0}.svg\" alt=\"{1}\" width=\"800\">"
                           "<figcaption>{0}: regenerated by microimpact reproduce (gnuplot)</figcaption></figure>\n",
                           html_escape(fig.name), html_escape(alt_text(fig)));
    else
        out << "<p class=\"note\">Not drawn: a case of the figure is missing from the cases directory.</p>\n";
    out << "<p>What the paper shows (the figure table of cpp/app/paper_figures.cpp, docs/figures/README.md):</p>\n<ul>\n";
    for (const FigureCurve& c : fig.curves) {
        out << fmt::format("<li>{} (<code>cases/{}.toml</code>{})</li>\n", html_escape(c.legend), html_escape(c.case_name),
                           c.style == LineStyle::dashed ? ", dashed" : "");
        cases.insert(c.case_name);
    }
    if (fig.poppe_window) out << fmt::format("<li>shaded: {}</li>\n", html_escape(poppe_caption));
    out << "</ul>\n";
    write_comparisons(out, all, cases);
    out << "</section>\n";
}

std::string number(const std::optional<double>& x) { return x ? fmt::format("{:.6g}", *x) : "none"; }

void write_thresholds(std::ostream& out, const ReportInputs& in) {
    out << "<section id=\"thresholds\">\n<h2>Thresholds</h2>\n"
           "<p>v_Y: the yield velocity; v_c: the critical sticking velocities (the outcome changes there), "
           "located to 1e-6 relative (docs/model.md section 6.2); the COR of single impacts at 1, 10 and 50 m/s. "
           "The paper's own values: none of them is recorded with its citation in the project's docs "
           "(docs/validation.md, docs/figures/README.md), so none is shown here; the figures are the comparison "
           "with the paper.</p>\n<table>\n<thead><tr><th scope=\"col\">case</th><th scope=\"col\">v_Y [m/s]</th>"
           "<th scope=\"col\">v_c [m/s]</th>";
    for (const double v : table_velocities) out << fmt::format("<th scope=\"col\">COR at {:g} m/s</th>", v);
    out << "</tr></thead>\n<tbody>\n";
    for (const auto& [name, curve] : in.curves) {
        std::string vc;
        for (const StickingVelocity& s : curve.thresholds.sticking) vc += (vc.empty() ? "" : ", ") + number(s.v0);
        out << fmt::format("<tr id=\"case-{0}\"><th scope=\"row\">{0}</th><td>{1}</td><td>{2}</td>", html_escape(name),
                           number(curve.thresholds.yield_velocity), vc.empty() ? "none" : vc);
        for (const auto& r : curve.at_table_velocities)
            out << fmt::format("<td>{}</td>", r ? number(r->cor) : "outside the case's range");
        out << "</tr>\n";
    }
    out << "</tbody>\n</table>\n</section>\n";
}

void write_trajectories(std::ostream& out, const ReportInputs& in) {
    out << "<section id=\"trajectories\">\n<h2>Trajectories</h2>\n<table>\n<thead><tr><th scope=\"col\">case</th>"
           "<th scope=\"col\">v0 [m/s]</th><th scope=\"col\">outcome</th><th scope=\"col\">COR</th>"
           "<th scope=\"col\">steps</th></tr></thead>\n<tbody>\n";
    for (const auto& [name, t] : in.trajectories)
        out << fmt::format("<tr id=\"case-{0}\"><th scope=\"row\">{0}</th><td>{1}</td><td>{2}</td><td>{3}</td><td>{4}</td></tr>\n",
                           html_escape(name), number(t.lc.c.v0), html_escape(to_string(t.report.outcome)),
                           number(t.report.cor), t.report.steps);
    out << "</tbody>\n</table>\n<p>Figures 1 and 2 above show them; their reports and every step (the traces) are "
           "compared with the Fortran's in the tables of those figures.</p>\n</section>\n";
}

void write_provenance_table(std::ostream& out, const ReportProvenance& p) {
    const std::pair<const char*, const std::string*> rows[] = {
        {"version", &p.version},           {"commit", &p.commit},
        {"C++ compiler", &p.cpp_compiler}, {"C++ model flags", &p.cpp_flags},
        {"Fortran program", &p.fortran_program}, {"Fortran compiler and flags", &p.fortran_compiler},
        {"made", &p.date},                 {"machine", &p.machine}};
    out << "<section id=\"provenance\">\n<h2>Provenance</h2>\n<table>\n<tbody>\n";
    for (const auto& [key, value] : rows)
        out << fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n", key, html_escape(*value));
    out << "</tbody>\n</table>\n</section>\n";
}

}  // namespace

void write_report_html(std::ostream& out, const ReportInputs& in, const Comparisons& comparisons, const ReportProvenance& p) {
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
           "<title>microimpact: fidelity report</title>\n"
        << style << script << "</head>\n<body>\n<header>\n<h1>microimpact: the paper, the port and the reference</h1>\n"
        << "<p>The figures of Jasevičius, Tomas &amp; Kačianauskas (Mechanika, 2010) regenerated by the C++ port "
           "<code>microimpact</code>; every table of them compared, cell by cell, with the same table of the Fortran "
           "reference <code>microimpact_f90</code>, run on the decks of the same case files when this page was made.</p>\n"
        << "</header>\n<main>\n";
    write_summary(out, comparisons);
    for (const FigureSpec& fig : paper_figures()) write_figure(out, fig, in, comparisons);
    write_thresholds(out, in);
    write_trajectories(out, in);
    write_toolchain_matrix(out, MICROIMPACT_TOOLCHAINS_DOC);
    write_provenance_table(out, p);
    out << "</main>\n</body>\n</html>\n";
}

}  // namespace microimpact
