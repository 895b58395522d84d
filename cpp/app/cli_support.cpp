#include "cli_support.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "microimpact/core/impact_checks.hpp"
#include "microimpact/core/sweep.hpp"
#include "microimpact/io/atomic_file.hpp"
#include "microimpact/io/case_file.hpp"
#include "microimpact/io/case_syntax.hpp"
#include "microimpact/io/messages.hpp"
#include "microimpact/io/output_path.hpp"
#include "microimpact/io/velocity_list.hpp"
#include "microimpact/study/check.hpp"

namespace microimpact {
namespace {

// A ParameterError about the case as an InputError naming the file, or the --set that gave the key.
InputError case_input_error(const LoadedCase& lc, const ParameterError& e) {
    return input_error(e, error_source(e, lc.sets, lc.path));
}

// A check of study on the case, its refusal named as case_input_error names it.
template <typename F>
auto checked(const LoadedCase& lc, F&& check) {
    try {
        return check();
    } catch (const ParameterError& e) {
        throw case_input_error(lc, e);
    }
}

void warn_each(const std::string& path, const std::vector<ImpactWarning>& warnings) {
    for (const ImpactWarning& w : warnings) microimpact::warn(path, warning_text(w));
}

}  // namespace

void warn(const std::string& path, const std::string& text) {
    std::cerr << "microimpact: warning: " << path << ": " << text << '\n' << std::flush;
}

void note(const std::string& path, const std::string& text) {
    std::cerr << "microimpact: note: " << path << ": " << text << '\n' << std::flush;
}

void add_case_arguments(CLI::App* cmd, CaseArguments& args, const std::string& what) {
    cmd->add_option("CASE", args.path, what + " (- reads it from standard input)")->required()->type_name("FILE");
    cmd->add_option("--set", args.sets,
                    "the case's KEY set to VALUE, read as a line of the case file (a\n"
                    "number; a string in quotes, or bare: adhesion_law=plastic-core),\n"
                    "in place of the file's value of KEY; once per key, repeatable")
        ->allow_extra_args(false)
        ->type_name("KEY=VALUE");
}

LoadedCase load_case(const CaseArguments& args) {
    const std::string source = case_source(args.path);
    std::vector<CaseSetting> settings = case_settings(read_case_text(args.path), source, args.sets);
    LoadedCase lc{source, case_from_settings(settings, source), {}};
    for (const CaseSetting& s : settings)
        if (!s.origin.empty()) lc.sets.push_back(s);
    lc.settings = std::move(settings);
    lc.file = args.path;
    try {
        lc.mat = derive_material(lc.c.material);
    } catch (const ParameterError& e) {
        throw case_input_error(lc, e);
    }
    if (const auto text = default_mass_note(lc.c.material)) note(source, *text);
    return lc;
}

void refuse_oblique_case(const LoadedCase& lc) {
    try {
        refuse_oblique(lc.c.oblique);
    } catch (const ParameterError& e) {
        throw case_input_error(lc, e);
    }
}

study::RunResult run_impact(const LoadedCase& lc, const study::RunRequest& req,
                            const std::function<void()>& simulating) {
    return checked(lc, [&] { return study::run(lc.c, lc.mat, req, {}, simulating); });
}

void check_case(const LoadedCase& lc) {
    study::Diagnostics found;
    try {
        study::check_case(lc.c, lc.mat, found);
    } catch (const ParameterError& e) {
        warn(lc.path, found);  // what was found before the refusal
        throw case_input_error(lc, e);
    }
    warn(lc.path, found);
}

void use_velocity_list(LoadedCase& lc, const std::string& path) {
    VelocityList list = read_velocity_list(path);
    if (list.duplicates > 0)
        note(path, fmt::format("{} duplicate velocit{} dropped (a sweep computes each velocity once)", list.duplicates,
                               list.duplicates == 1 ? "y" : "ies"));
    // The guard at the largest velocity, the last (docs/model.md section 1.4).
    try {
        check_velocity(lc.mat, list.velocities.back(), "v0");
    } catch (const ParameterError& e) {
        throw input_error(e, fmt::format("{}:{}", path, list.lines.back()));
    }
    lc.c.grid = list_grid(std::move(list.velocities));
    lc.v0_list = path;
}

std::vector<ProvenanceItem> case_provenance(const LoadedCase& lc, std::vector<ProvenanceItem> more) {
    std::vector<ProvenanceItem> items;
    if (!lc.sets.empty()) {
        std::string text, json;
        for (const CaseSetting& s : lc.sets) {
            const CaseValue& v = s.entry.value;
            const std::string set = s.entry.key + "=" + (v.type == ValueType::string ? "\"" + v.text + "\"" : v.text);
            text += (text.empty() ? "--set " : " --set ") + set;
            json += (json.empty() ? "" : ", ") + json_string(set);
        }
        items.push_back({"set", text, "[" + json + "]"});
    }
    if (!lc.v0_list.empty()) items.push_back({"v0_list", lc.v0_list, json_string(lc.v0_list)});
    items.insert(items.end(), more.begin(), more.end());
    return items;
}

std::vector<double> prepare_sweep(const LoadedCase& lc) {
    std::vector<double> v0s;
    warn_each(lc.path, checked(lc, [&] { return study::check_sweep(lc.c, lc.mat, &v0s); }));
    return v0s;
}

void warn(const std::string& path, const study::Diagnostics& found) {
    for (const study::Diagnostic& d : found) warn(path, d.text);
}

study::SweepTally sweep_with_progress(const LoadedCase& lc, unsigned jobs, ProgressDisplay& progress,
                                      const std::string& label, const ReportSink& sink) {
    const auto bar = [&](std::size_t done, std::size_t total) { progress.bar(label, done, total); };
    const study::SweepResult r = study::sweep(lc.c, lc.mat, lc.c.grid, sink, {jobs, bar});
    progress.finish();
    warn(lc.path, r.diagnostics);
    return r.tally;
}

void fail_on_search_stop(const LoadedCase& lc, const std::optional<ImpactReport>& stopped_by) {
    if (!stopped_by) return;
    const std::string text = lc.path + ": " + study::search_stopped_text(*stopped_by, lc.c);
    if (stopped_by->outcome == Outcome::failed) throw NumericalFailure(text);
    throw std::runtime_error(text);
}

void fail_on_numerical_failures(const LoadedCase& lc, const std::vector<ImpactReport>& reports) {
    for (const ImpactReport& r : reports)
        if (r.outcome == Outcome::failed)
            throw NumericalFailure(lc.path + ": " + failure_text(r));
}

void warn_diagnostics(const LoadedCase& lc, const study::Diagnostics& found) {
    for (const study::Diagnostic& d : found)
        if (d.kind == study::Diagnostic::Kind::warning) warn(lc.path, d.text);
}

void fail_on_failure(const LoadedCase& lc, const study::Diagnostics& found) {
    for (const study::Diagnostic& d : found)
        if (d.kind == study::Diagnostic::Kind::failure) throw NumericalFailure(lc.path + ": " + d.text);
}

void report_diagnostics(const LoadedCase& lc, const study::Diagnostics& found) {
    warn_diagnostics(lc, found);
    fail_on_failure(lc, found);
}

void fail_on_numerical_failures(const LoadedCase& lc, const study::SweepTally& tally) {
    if (tally.first_failed) throw NumericalFailure(lc.path + ": " + failure_text(*tally.first_failed));
}

double parse_v0(const std::string& text) {
    const std::optional<double> v = number_value(text);
    if (!v) throw InputError(fmt::format("--v0: not a number: \"{}\"", printable(text)));
    return *v;
}

study::GivenInteger integer_text(const std::string& text) {
    std::string_view digits = text;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    long long n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (!digits.empty() && ec == std::errc() && end == digits.data() + digits.size()) return n;
    const bool integer = ec == std::errc::result_out_of_range && end == digits.data() + digits.size();
    return {std::nullopt, integer ? std::string(digits) : "\"" + one_line(text) + "\""};
}

unsigned parse_jobs(const std::string& jobs) { return study::jobs_argument(integer_text(jobs), flag_names); }

void make_output_directory(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw OutputError(fmt::format("{}: cannot create the directory: {}", dir.string(),
                                      ec ? ec.message() : "a file of that name exists"));
}

void check_distinct_files(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (written_in_place(outputs[i].path)) continue;
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(outputs[i].path, outputs[j].path))
                throw InputError(fmt::format("{} and {} are the same file: give one of them another name",
                                             outputs[j].what, outputs[i].what));
        for (const NamedFile& in : inputs)
            if (same_file(outputs[i].path, in.path))
                throw InputError(fmt::format("{} is {}: an output never replaces an input", outputs[i].what, in.what));
    }
}

std::vector<NamedFile> case_file_input(const std::string& path) {
    if (path == "-") return {};
    return {{"the case file " + path, path}};
}

std::vector<NamedFile> directory_outputs(const std::string& dir, const std::vector<std::string>& names) {
    std::vector<NamedFile> files;
    for (const std::string& name : names) {
        const std::filesystem::path file = std::filesystem::path(dir) / name;
        files.push_back({fmt::format("--out {} ({})", dir, file.string()), file});
    }
    return files;
}

void write_stdout(const std::string& text) {
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout)
        throw OutputError(
            fmt::format("standard output: cannot write: {}", errno != 0 ? std::strerror(errno) : "write failed"));
}

std::string case_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string help_footer(std::string_view details) {
    std::string s(details);
    if (!s.empty()) s += "\n\n";
    return s +
           "Units: SI throughout (m, kg, s, N, Pa, J; velocities in m/s).\n"
           "Exit status: 0 success; 2 bad input or unwritable output (one line on stderr);\n"
           "3 a numerical failure: a result that broke a validity check (docs/model.md\n"
           "section 4.3), marked `failed` in the outputs and never given as a COR; 1 any other\n"
           "failure.\n"
           "Documentation: docs/ in the source tree; docs/model.md lists every case key with its\n"
           "unit, default and valid range, docs/formats.md the output tables.";
}

}  // namespace microimpact
