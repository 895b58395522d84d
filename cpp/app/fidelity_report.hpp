// The fidelity report of `microimpact reproduce --report`: OUT/report/index.html, one static
// page with the paper's figures as regenerated, the C++ against the Fortran reference on
// every curve, threshold table and trajectory (measured when the page is made: the Fortran
// runs on the decks of the same case files, microimpact-compare compares), and provenance.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "paper_results.hpp"

namespace microimpact {

// One table of the C++ against the Fortran's, as microimpact-compare --max-ulp 0 judged it.
struct Comparison {
    std::string case_name;   // cases/<case_name>.toml
    std::string table;       // "COR curve", "thresholds", "report", "trace"
    bool agree = false;      // compared, and every cell identical
    std::string verdict;     // compare's verdict line, or why nothing was compared
    std::string worst;       // its worst real ("row 3, column cor[-]: ... 0 ulp"), if any
    std::string mismatch;    // its first exact mismatch, if any
};

struct ReportInputs {
    const std::map<std::string, Curve>& curves;
    const std::map<std::string, Trajectory>& trajectories;
    std::filesystem::path set_dir;    // the staged OUT: curves/, trajectories/, figures/
    std::filesystem::path fortran;    // microimpact_f90; empty = beside this program
    bool figures = true;              // figures/*.svg were drawn
    unsigned jobs = 0;
};

// Runs the Fortran and the comparisons into OUT/report/fortran/, copies the SVGs into
// OUT/report/figures/ and writes OUT/report/index.html. A missing Fortran program is a red
// verdict on every table, not an error.
void write_fidelity_report(const ReportInputs& in);

// What the page says beside the measurements.
struct ReportProvenance {
    std::string version, commit, cpp_compiler, cpp_flags, fortran_program, fortran_compiler, date, machine;
};

// The page itself (report_html.cpp).
void write_report_html(std::ostream& out, const ReportInputs& in, const std::vector<Comparison>& comparisons,
                       const ReportProvenance& provenance);

// The section of the toolchain matrix in docs/toolchains.md, or that it has not been run
// (report_toolchains.cpp).
void write_toolchain_matrix(std::ostream& out, const std::filesystem::path& toolchains_md);

// Text as HTML character data or attribute value: & < > " ' escaped.
std::string html_escape(std::string_view text);

}  // namespace microimpact
