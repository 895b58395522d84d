// The COR figure of any case (--plot): a FigureSpec of one curve for cor_figure_files, the
// files written atomically beside the image, gnuplot drawing it into place.
#include "case_figure.hpp"

#include <system_error>

#include <fmt/format.h>

#include "gnuplot.hpp"
#include "gnuplot_text.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "paper_figures.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

constexpr const char* plot_way_out = "leave out --plot";

// The same file, whether named relatively or not.
bool same_path(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// A log velocity axis for a log grid and for a list spanning a decade or more.
bool log_axis(const VelocityGrid& g, double v_first, double v_last) {
    return g.spacing == GridSpacing::log || (g.spacing == GridSpacing::list && v_last >= 10.0 * v_first);
}

}  // namespace

CasePlot prepare_plot(const std::string& plot_path, const std::string& out_path) {
    const fs::path image(plot_path);
    const std::string ext = image.extension().string();
    if (ext != ".png" && ext != ".svg")
        throw InputError(fmt::format("--plot: {}: the image must be a .png or .svg file", plot_path));
    const fs::path dir = image.parent_path().empty() ? fs::path(".") : image.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(fmt::format("--plot: {}: directory {} does not exist", plot_path, dir.string()));
    const fs::path stem = dir / image.stem();
    for (const char* beside : {".csv", ".marks.csv", ".gp"})
        if (!out_path.empty() && same_path(out_path, stem.string() + beside))
            throw InputError(fmt::format("--plot: {} writes its numbers to {}, the --out file: give one of them "
                                         "another name",
                                         plot_path, out_path));
    return {image, ext == ".png" ? ImageFormat::png : ImageFormat::svg, require_gnuplot(plot_way_out)};
}

void draw_case_figure(const CasePlot& plot, const LoadedCase& lc, const std::string& command,
                      const std::vector<CorPoint>& points, const Thresholds* thresholds) {
    const fs::path dir = plot.image.parent_path().empty() ? fs::path(".") : plot.image.parent_path();
    FigureSpec fig{plot.image.stem().string(), FigureKind::cor, "COR against v_0: " + gnuplot_text::literal(lc.path), {}};
    fig.generator = "microimpact " + command;
    fig.formats = {plot.format};
    fig.v_min = points.front().v0;
    fig.v_max = points.back().v0;
    fig.log_v = log_axis(lc.c.grid, fig.v_min, fig.v_max);
    const FigureCurve curve{case_name(lc.path), parameter_legend(lc.c), LineStyle::solid, lc.path};
    const CorCurveData data{curve, points, thresholds ? *thresholds : Thresholds{}, thresholds != nullptr};
    for (const FigureFile& f : cor_figure_files(fig, {data}))
        write_file_atomically(dir / f.name, [&](std::ostream& out) { out << f.text; });
    GnuplotFigure figure{dir, fig.name, {std::string(extension(plot.format))}, plot_way_out};
    for (const std::string& w : run_gnuplot(plot.gnuplot, figure))
        warn(plot.image.string(), "gnuplot " + w);
}

}  // namespace microimpact
