// The COR figure of any case (--plot): a FigureSpec of one curve for cor_figure_files, the
// files written atomically beside the image, gnuplot drawing it into place.
#include "case_figure.hpp"

#include <system_error>

#include <fmt/format.h>

#include "gnuplot.hpp"
#include "gnuplot_text.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/output_path.hpp"
#include "microimpact/io/staged_directory.hpp"
#include "paper_figures.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

constexpr const char* plot_way_out = "leave out --plot";

// A log velocity axis for a log grid and for a list spanning a decade or more.
bool log_axis(const VelocityGrid& g, double v_first, double v_last) {
    return g.spacing == GridSpacing::log || (g.spacing == GridSpacing::list && v_last >= 10.0 * v_first);
}

// The files the figure writes: the image, STEM.csv, STEM.gp and, with `marks`
// (thresholds), STEM.marks.csv.
std::vector<NamedFile> plot_outputs(const CasePlot& plot, bool marks) {
    const std::string flag = "--plot " + plot.image.string();
    const auto beside = [&](const std::string& ext, const std::string& what) {
        const fs::path file = plot.image.parent_path() / (plot.image.stem().string() + ext);
        return NamedFile{fmt::format("{} ({} of {})", file.string(), what, flag), file};
    };
    std::vector<NamedFile> files{{flag, plot.image}, beside(".csv", "the numbers"), beside(".gp", "the script")};
    if (marks) files.push_back(beside(".marks.csv", "the thresholds"));
    return files;
}

}  // namespace

CasePlot prepare_plot(const std::string& plot_path) {
    const fs::path image(plot_path);
    const std::string ext = image.extension().string();
    if (ext != ".png" && ext != ".svg")
        throw InputError(fmt::format("--plot: {}: the image must be a .png or .svg file", plot_path));
    const fs::path dir = image.parent_path().empty() ? fs::path(".") : image.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(fmt::format("--plot: {}: directory {} does not exist", plot_path, dir.string()));
    return {image, ext == ".png" ? ImageFormat::png : ImageFormat::svg, require_gnuplot(plot_way_out)};
}

std::vector<NamedFile> command_outputs(const std::string& out_path, const std::optional<CasePlot>& plot, bool marks) {
    std::vector<NamedFile> files;
    if (!out_path.empty()) files.push_back({"--out " + out_path, out_path});
    if (plot)
        for (NamedFile& f : plot_outputs(*plot, marks)) files.push_back(std::move(f));
    return files;
}

std::vector<NamedFile> command_inputs(const LoadedCase& lc) {
    std::vector<NamedFile> files = case_file_input(lc.file);
    if (!lc.v0_list.empty()) files.push_back({"the --v0-list file " + lc.v0_list, lc.v0_list});
    return files;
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
    // The figure's files are made beside the image, in a folder of their own, and moved into
    // place together once gnuplot has drawn it: never a new table beside an old image.
    const TemporaryDirectory stage(dir, fig.name);
    std::vector<std::string> names{plot.image.filename().string()};
    stage.within(dir, [&] {
        for (const FigureFile& f : cor_figure_files(fig, {data})) {
            write_file_atomically(stage.path() / f.name, [&](std::ostream& out) { out << f.text; });
            names.push_back(f.name);
        }
        GnuplotFigure figure{stage.path(), fig.name, {std::string(extension(plot.format))}, plot_way_out};
        for (const std::string& w : run_gnuplot(plot.gnuplot, figure)) warn(plot.image.string(), "gnuplot " + w);
    });
    for (const std::string& name : names) {
        std::error_code ec;
        fs::rename(stage.path() / name, output_target(dir / name).file, ec);  // a link is kept
        if (ec) throw OutputError(fmt::format("{}: cannot write: {}", (dir / name).string(), ec.message()));
    }
}

}  // namespace microimpact
