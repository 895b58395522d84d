#include "fidelity_report.hpp"

#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "microimpact/core/parallel.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_deck.hpp"
#include "microimpact/io/messages.hpp"
#include "subprocess.hpp"

namespace microimpact {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The rest of the first line of `text` that starts with `prefix`; empty if none.
std::string line_after(const std::string& text, std::string_view prefix) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.starts_with(prefix)) return line.substr(prefix.size());
    return "";
}

bool executable(const fs::path& p) { return !p.empty() && ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p); }

struct Tools {
    fs::path fortran, compare, work;   // work: OUT/report/fortran
};

// One table of both programs. `fortran_args` make the Fortran's table `fortran_out` (run
// once per case, by its first table); `cpp_table` is the C++ table of the set.
struct Job {
    std::string case_name, table;
    std::vector<std::string> fortran_args;
    fs::path fortran_out, cpp_table;
};

Comparison not_compared(const Job& job, std::string why) { return {job.case_name, job.table, false, std::move(why), "", ""}; }

Comparison compare_tables(const Job& job, const Tools& tools) {
    const fs::path out = tools.work / (job.fortran_out.filename().string() + ".compare.txt");
    const int status = run_program({tools.compare.string(), "--max-ulp", "0", "--quiet", job.fortran_out.string(),
                                    job.cpp_table.string()},
                                   job.case_name, out, out);
    const std::string text = read_text(out);
    Comparison c{job.case_name, job.table, failure_text(status).empty(), line_after(text, "verdict: "),
                 line_after(text, "worst real: "), line_after(text, "first exact mismatch: ")};
    if (c.verdict.empty()) c.verdict = fmt::format("microimpact-compare failed ({}): {}", failure_text(status), text);
    return c;
}

// Runs the Fortran when the job has its run, then compares.
Comparison measure(const Job& job, const Tools& tools) {
    if (!executable(tools.fortran))
        return not_compared(job, fmt::format("not compared: the Fortran reference {} was not found (build it, or pass --fortran)",
                                             tools.fortran.string()));
    if (!executable(tools.compare))
        return not_compared(job, fmt::format("not compared: {} was not found", tools.compare.string()));
    if (!job.fortran_args.empty()) {
        std::vector<std::string> argv{tools.fortran.string()};
        argv.insert(argv.end(), job.fortran_args.begin(), job.fortran_args.end());
        const fs::path log = tools.work / (job.fortran_out.filename().string() + ".stderr");
        const int status = run_program(argv, job.case_name, "/dev/null", log);
        if (!failure_text(status).empty()) {
            const std::string said = line_after(read_text(log), "");
            return not_compared(job, fmt::format("not compared: the Fortran failed ({}){}", failure_text(status),
                                                 said.empty() ? "" : ": " + said));
        }
    }
    return compare_tables(job, tools);
}

fs::path write_deck(const CaseFile& file, const fs::path& work) {
    const fs::path deck = work / (file.name + ".nml");
    const std::string text = case_to_deck(read_text(file.path), file.path.string());
    write_file_atomically(deck, [&](std::ostream& out) { out << text; });
    return deck;
}

// Every table of the set that the Fortran also makes, per case (in order: a trace comes
// from its report's run), in the page's order.
std::vector<std::vector<Job>> jobs_of(const ReportInputs& in, const fs::path& work) {
    std::vector<std::vector<Job>> jobs;
    for (const auto& [name, curve] : in.curves) {
        const std::string deck = write_deck(curve.file, work).string();
        const fs::path cor = work / (name + ".txt"), th = work / (name + ".thresholds.txt");
        jobs.push_back({{name, "COR curve", {"sweep", deck, cor.string()}, cor, in.set_dir / "curves" / (name + ".csv")},
                        {name, "thresholds", {"thresholds", deck, th.string()}, th,
                         in.set_dir / "curves" / (name + ".thresholds.csv")}});
    }
    for (const auto& [name, traj] : in.trajectories) {
        const std::string deck = write_deck(traj.file, work).string();
        const fs::path rep = work / (name + ".txt"), trace = work / (name + ".trace.txt");
        jobs.push_back({{name, "report", {"run", deck, "-", rep.string(), trace.string()}, rep,
                         in.set_dir / "trajectories" / (name + ".csv")},
                        {name, "trace", {}, trace, in.set_dir / "trajectories" / (name + ".trace.csv")}});
    }
    return jobs;
}

std::vector<Comparison> measure_all(const ReportInputs& in, const Tools& tools) {
    const std::vector<std::vector<Job>> jobs = jobs_of(in, tools.work);
    std::vector<std::vector<Comparison>> measured(jobs.size());
    parallel_for(jobs.size(), in.jobs, [&](std::size_t i) {
        for (const Job& job : jobs[i]) {
            // A trace whose run failed is not compared either.
            if (job.fortran_args.empty() && !measured[i].empty() && !measured[i].back().agree &&
                measured[i].back().worst.empty() && measured[i].back().mismatch.empty())
                measured[i].push_back(not_compared(job, measured[i].back().verdict));
            else
                measured[i].push_back(measure(job, tools));
        }
    });
    std::vector<Comparison> all;
    for (auto& group : measured) all.insert(all.end(), group.begin(), group.end());
    return all;
}

std::string machine() {
    utsname u{};
    if (::uname(&u) != 0) return "unknown";
    return fmt::format("{} ({} {} {})", u.nodename, u.sysname, u.release, u.machine);
}

ReportProvenance provenance_of(const Tools& tools) {
    ReportProvenance p{MICROIMPACT_VERSION, MICROIMPACT_COMMIT, MICROIMPACT_CXX_COMPILER, MICROIMPACT_CXX_FP_FLAGS,
                 tools.fortran.string(), "", "", machine()};
    // The Fortran says what compiled it in the header of each table it writes.
    for (const auto& entry : fs::directory_iterator(tools.work))
        if (entry.path().extension() == ".txt" && !entry.path().string().ends_with(".compare.txt")) {
            const std::string text = read_text(entry.path());
            p.fortran_compiler = line_after(text, "# compiler: ") + "; flags: " + line_after(text, "# flags: ");
            break;
        }
    if (p.fortran_compiler.empty()) p.fortran_compiler = "not run";
    p.date = fmt::format("{:%Y-%m-%d %H:%M:%S} UTC", fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
    return p;
}

// The page's pictures beside it: a copy of each SVG of OUT/figures.
void copy_figures(const fs::path& figures_dir, const fs::path& to) {
    make_output_directory(to);
    for (const auto& entry : fs::directory_iterator(figures_dir)) {
        if (entry.path().extension() != ".svg") continue;
        std::error_code ec;
        fs::copy_file(entry.path(), to / entry.path().filename(), fs::copy_options::overwrite_existing, ec);
        if (ec) throw OutputError(fmt::format("{}: cannot write: {}", (to / entry.path().filename()).string(), ec.message()));
    }
}

}  // namespace

void write_fidelity_report(const ReportInputs& in) {
    const fs::path dir = in.set_dir / "report";
    make_output_directory(dir);
    Tools tools{in.fortran.empty() ? own_directory() / "microimpact_f90" : in.fortran,
                own_directory() / "microimpact-compare", dir / "fortran"};
    make_output_directory(tools.work);
    const std::vector<Comparison> comparisons = measure_all(in, tools);
    if (in.figures) copy_figures(in.set_dir / "figures", dir / "figures");
    const ReportProvenance provenance = provenance_of(tools);
    write_file_atomically(dir / "index.html",
                          [&](std::ostream& out) { write_report_html(out, in, comparisons, provenance); });
}

}  // namespace microimpact
