// The fidelity report's toolchain section: the matrix scripts/toolchain-matrix.sh wrote into
// docs/toolchains.md (between its begin and end markers), its markdown tables as HTML tables.
#include <fmt/format.h>

#include <fstream>
#include <string>

#include "fidelity_report.hpp"

namespace microimpact {
namespace {

// Escaped text, `code` spans as <code>.
std::string inline_markdown(std::string_view text) {
    std::string html;
    bool code = false;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t tick = std::min(text.find('`', start), text.size());
        html += html_escape(text.substr(start, tick - start));
        if (tick < text.size()) html += (code = !code) ? "<code>" : "</code>";
        start = tick + 1;
    }
    return code ? html + "</code>" : html;
}

std::string_view trim(std::string_view s) {
    const std::size_t first = s.find_first_not_of(' ');
    return first == std::string_view::npos ? std::string_view() : s.substr(first, s.find_last_not_of(' ') - first + 1);
}

std::vector<std::string> table_cells(std::string_view row) {
    std::vector<std::string> cells;
    row.remove_prefix(1);
    for (std::size_t bar; (bar = row.find('|')) != std::string_view::npos; row.remove_prefix(bar + 1))
        cells.emplace_back(trim(row.substr(0, bar)));
    return cells;
}

// One line of the block: a table row (the first of a table is its header), a heading or text.
void write_line(std::ostream& out, const std::string& line, bool& in_table) {
    const bool row = line.starts_with('|');
    if (in_table && !row) out << "</tbody>\n</table>\n";
    if (row && line.starts_with("|---")) return;
    if (row) {
        const char* cell = in_table ? "<td>{}</td>" : "<th scope=\"col\">{}</th>";
        out << (in_table ? "<tr>" : "<table>\n<thead><tr>");
        for (const std::string& c : table_cells(line)) out << fmt::format(fmt::runtime(cell), inline_markdown(c));
        out << (in_table ? "</tr>\n" : "</tr></thead>\n<tbody>\n");
    } else if (line.starts_with("### ")) {
        out << fmt::format("<h3>{}</h3>\n", inline_markdown(line.substr(4)));
    } else if (!line.empty()) {
        out << fmt::format("<p>{}</p>\n", inline_markdown(line));
    }
    in_table = row;
}

}  // namespace

void write_toolchain_matrix(std::ostream& out, const std::filesystem::path& toolchains_md) {
    out << "<section id=\"toolchains\">\n<h2>Toolchains</h2>\n";
    std::ifstream in(toolchains_md);
    std::string line;
    while (std::getline(in, line) && !line.starts_with("<!-- toolchain-matrix: begin")) {}
    if (!in) {
        out << fmt::format("<p class=\"note\">The toolchain matrix has not been run: {} holds no matrix "
                           "(scripts/toolchain-matrix.sh writes it).</p>\n</section>\n",
                           html_escape(toolchains_md.string()));
        return;
    }
    out << fmt::format("<p class=\"note\">As scripts/toolchain-matrix.sh last measured it and wrote it into {}; "
                       "not measured when this page was made.</p>\n", html_escape(toolchains_md.string()));
    bool in_table = false;
    while (std::getline(in, line) && !line.starts_with("<!-- toolchain-matrix: end")) write_line(out, line, in_table);
    if (in_table) out << "</tbody>\n</table>\n";
    out << "</section>\n";
}

}  // namespace microimpact
