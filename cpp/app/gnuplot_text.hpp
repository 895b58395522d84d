// Pieces of text every figure script and table uses: colours, gnuplot string literals,
// the script head, the PNG + SVG terminal loop and the tables' comment lines.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "paper_figures.hpp"

namespace microimpact::gnuplot_text {

inline constexpr int width_px = 1000, height_px = 700;

// Colours of the curves in table order (the first of matplotlib's "tab10").
std::string_view colour(std::size_t i);

// A gnuplot double-quoted string literal (a newline becomes \n: a line break in a title).
std::string quote(std::string_view s);

// A gnuplot single-quoted string literal (no escapes; a quote is doubled).
std::string single_quote(std::string_view s);

// Numbers in scripts: shortest text that reads back to the same double.
std::string num(double x);

// Our enhanced-text titles without the markup, for the comment lines of the tables.
std::string plain(std::string_view s);

// Text shown as written in an enhanced-text title (a file name: its _ is not a subscript).
std::string literal(std::string_view s);

// Head of every script: where it reads and writes, the CSV settings; fig.generator made it.
std::string script_head(const FigureSpec& fig, std::string_view what);

// The axes of a COR figure: v0 from v_min to v_max on a log scale (or a linear one), COR from
// 0 to 1 (with a margin), grid and legend below, as in the paper's figures.
std::string cor_axes(double v_min, double v_max, bool log_v = true);

// The file name of the figure's image of format f: <name>.png or <name>.svg.
std::string image_name(const FigureSpec& fig, ImageFormat f);

// The terminal loop that draws the same plot in each format of the figure (PNG and SVG for
// the paper's); the plot goes between it and terminal_loop_close.
std::string terminal_loop_open(const FigureSpec& fig, int font_size);
inline constexpr std::string_view terminal_loop_close = "  unset output\n}\n";

// `  plot A, \` ... one item per line, inside the terminal loop.
std::string plot_command(const std::vector<std::string>& items);

// Comment lines of a figure's table: the figure, and one per curve with its case file.
std::string table_comment(const FigureSpec& fig);
std::string curve_comment(const FigureCurve& c);

// A table's real, empty for null.
std::string optional_real(const std::optional<double>& x);

}  // namespace microimpact::gnuplot_text
