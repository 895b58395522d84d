#!/usr/bin/env python3
"""The toolchain matrix of docs/toolchains.md: every pair of a Fortran compiler (gfortran,
flang-new-19) and a C++ compiler (g++, clang++-19) at every flag set below, cross-validated.

Factored so that it fits a CI job on 2 cores: per flag set the C++ program is built once per
C++ compiler and the Fortran once per Fortran compiler (only those targets), each runs every
case of cases/ once, and the four pairs are compared from those outputs with one
microimpact-compare built with the default flags (compare/ must never be built with the
cell's flags). Each output is also compared with the default build's (gfortran + g++ at the
default flags). A last cell builds a deliberately wrong port (the Tsuji damping exponent
d^0.25 -> d^0.5 in a copy of the sources), which the physical tier must reject.

    scripts/toolchain-matrix.sh [--work DIR] [--sets O0,O2,...] [--no-docs] [--jobs N]

Writes DIR/matrix.json and the tables between the markers of docs/toolchains.md.
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import toolchain_report  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIT_CLOSE = "-ffp-contract=off -fno-fast-math"

# name, label, flags by compiler ("*": every compiler; None: the compiler cannot do it),
# and whether the flags are refused by default (MICROIMPACT_ALLOW_UNSAFE_MATH).
FLAG_SETS = [
    ("O0", "-O0", {"*": "-O0 " + BIT_CLOSE}, False),
    ("O2", "-O2 (default)", {"*": "-O2 " + BIT_CLOSE}, False),
    ("O3", "-O3", {"*": "-O3 " + BIT_CLOSE}, False),
    ("O3n", "-O3 -march=native", {"*": "-O3 -march=native " + BIT_CLOSE}, False),
    ("fma", "FMA", {"*": "-O2 -march=native -ffp-contract=fast"}, False),
    # clang 19 deprecates -Ofast in favour of what it means, -O3 -ffast-math.
    ("ofast", "-Ofast", {"*": "-Ofast", "clang++": "-O3 -ffast-math"}, True),
    # x87 exists for GCC only: clang++ on x86-64 and flang reject -mfpmath=387.
    ("x87", "x87", {"g++": "-O2 -mfpmath=387 " + BIT_CLOSE, "gfortran": "-O2 -mfpmath=387 " + BIT_CLOSE,
                    "*": None}, False),
]
CXX_COMPILERS = [("g++", "g++", "gcc"), ("clang++", "clang++-19", "clang-19")]
FORTRAN_COMPILERS = [("gfortran", "gfortran"), ("flang", "flang-new-19")]
RUN_TIMEOUT = 120  # s per program run; clang's finite-math once made elastic impacts never end


def flags_for(flag_set, compiler):
    by_compiler = flag_set[2]
    return by_compiler.get(compiler, by_compiler.get("*"))


def cases():
    """(name, kind, case file) of every case the cross-validation runs (tests/xval)."""
    out = []
    for folder in ("cases", os.path.join("cases", "spheres")):
        for f in sorted(os.listdir(os.path.join(ROOT, folder))):
            if f.endswith(".toml") and f.startswith(("cor_", "traj_")):
                out.append((f[:-5], "cor" if f.startswith("cor_") else "traj", os.path.join(ROOT, folder, f)))
    return out


class Timer:
    """Wall and CPU time (user + sys of the children) of a block."""

    def __enter__(self):
        self.wall = time.time()
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        self.cpu = r.ru_utime + r.ru_stime
        return self

    def __exit__(self, *exc):
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        self.cpu = r.ru_utime + r.ru_stime - self.cpu
        self.wall = time.time() - self.wall


def build(work, name, lang, compiler, flags, unsafe, targets, log):
    """Configures and builds TARGETS in WORK/build/NAME; the bin dir, or None and why."""
    bdir = os.path.join(work, "build", name)
    args = ["cmake", "-S", ROOT if lang != "wrong" else os.path.join(work, "wrong-port-src"), "-B", bdir,
            "-DCMAKE_BUILD_TYPE="]
    if lang in ("cxx", "wrong"):
        args += ["-DMICROIMPACT_WITH_FORTRAN=OFF", "-DCMAKE_CXX_COMPILER=" + compiler[1],
                 "-DCMAKE_C_COMPILER=" + compiler[2], "-DMICROIMPACT_FP_FLAGS=" + flags]
    elif lang == "fortran":
        args += ["-DCMAKE_Fortran_COMPILER=" + compiler[1], "-DMICROIMPACT_Fortran_FP_FLAGS=" + flags]
    else:  # the default build: both languages, the comparison tool and the decks
        args += ["-DCMAKE_Fortran_COMPILER=gfortran", "-DCMAKE_CXX_COMPILER=g++", "-DCMAKE_C_COMPILER=gcc"]
    if unsafe:
        args.append("-DMICROIMPACT_ALLOW_UNSAFE_MATH=ON")
    with open(log, "w") as out:
        if subprocess.run(args, stdout=out, stderr=subprocess.STDOUT).returncode != 0:
            return None, "configure failed (" + os.path.relpath(log, work) + ")"
        done = subprocess.run(["cmake", "--build", bdir, "-j", str(os.cpu_count() or 2), "--target"] + targets,
                              stdout=out, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        return None, "build failed (" + os.path.relpath(log, work) + ")"
    return os.path.join(bdir, "bin"), ""


def run_commands(program, lang, out_dir, decks):
    """The runs of one program over every case, as (output names, argv) pairs."""
    runs = []
    for name, kind, case in cases():
        if lang == "fortran":
            deck = os.path.join(decks, name + ".nml")
            ext = ".txt"
            if kind == "cor":
                runs.append(([name], [program, "sweep", deck, os.path.join(out_dir, name + ext)]))
                runs.append(([name + ".thresholds"],
                             [program, "thresholds", deck, os.path.join(out_dir, name + ".thresholds" + ext)]))
            else:
                runs.append(([name, name + ".trace"], [program, "run", deck, "-", os.path.join(out_dir, name + ext),
                                                       os.path.join(out_dir, name + ".trace" + ext)]))
        else:
            ext = ".csv"
            if kind == "cor":
                runs.append(([name], [program, "sweep", case, "--jobs", "1", "--out",
                                      os.path.join(out_dir, name + ext)]))
                runs.append(([name + ".thresholds"], [program, "thresholds", case, "--jobs", "1", "--out",
                                                      os.path.join(out_dir, name + ".thresholds" + ext)]))
            else:
                runs.append(([name, name + ".trace"], [program, "run", case, "--out",
                                                       os.path.join(out_dir, name + ext), "--trace",
                                                       os.path.join(out_dir, name + ".trace" + ext)]))
    return runs


def run_all(runs, jobs):
    """Runs every command (JOBS at a time); the output names whose run failed, with why."""
    def one(run):
        names, argv = run
        try:
            p = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=RUN_TIMEOUT)
        except subprocess.TimeoutExpired:
            return names, "timed out after %d s" % RUN_TIMEOUT
        return names, "" if p.returncode == 0 else "exit %d: %s" % (p.returncode, p.stderr.decode()[-200:])
    failed = {}
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        for names, why in pool.map(one, runs):
            if why:
                for n in names:
                    failed[n] = why
    return failed


def program_outputs(work, label, lang, bindir, decks, jobs):
    """Runs one program over every case into WORK/out/LABEL; (dir, failed runs, wall, cpu)."""
    out_dir = os.path.join(work, "out", label)
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    program = os.path.join(bindir, "microimpact_f90" if lang == "fortran" else "microimpact")
    with Timer() as t:
        failed = run_all(run_commands(program, lang, out_dir, decks), jobs)
    return {"dir": out_dir, "ext": ".txt" if lang == "fortran" else ".csv", "failed": failed,
            "run_wall": t.wall, "run_cpu": t.cpu}


def wrong_port_sources(work):
    """A copy of the sources with the damping exponent d^0.25 changed to d^0.5."""
    src = os.path.join(work, "wrong-port-src")
    shutil.rmtree(src, ignore_errors=True)
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(".git", "build", "build-*", "results"))
    header = os.path.join(src, "cpp", "kernels", "include", "microimpact", "kernels", "tsuji_damping.hpp")
    text = open(header).read()
    right = "std::sqrt(std::sqrt(d))"
    if text.count(right) != 1:
        sys.exit("toolchain-matrix: cannot make the wrong port: '%s' not found once in %s" % (right, header))
    open(header, "w").write(text.replace(right, "std::sqrt(d)"))


def build_and_run(work, key, lang, compiler, flags, unsafe, decks, jobs, cells):
    """One program of one flag set: built, run over every case; recorded in CELLS[KEY]."""
    if flags is None:
        cells[key] = {"skipped": compiler[0] + " has no such flags"}
        return
    targets = ["microimpact_f90"] if lang == "fortran" else ["microimpact"]
    slug = key.replace("/", "-")
    log = os.path.join(work, "logs", slug + ".log")
    with Timer() as t:
        bindir, why = build(work, slug, lang, compiler, flags, unsafe, targets, log)
    entry = {"compiler": compiler[0], "flags": flags, "build_wall": t.wall, "build_cpu": t.cpu}
    if bindir is None:
        entry["skipped"] = why
    else:
        entry.update(program_outputs(work, slug, "fortran" if lang == "fortran" else "cxx", bindir, decks, jobs))
    cells[key] = entry
    save_cells(work, cells)
    print("toolchain-matrix: %-22s build %5.0f s wall %5.0f s cpu; runs %5.0f s wall%s" % (
        key, t.wall, t.cpu, entry.get("run_wall", 0), "; " + entry["skipped"] if "skipped" in entry else ""),
        flush=True)


def save_cells(work, cells):
    """WORK/cells.json after every build, so that --report-only can remake the tables."""
    with open(os.path.join(work, "cells.json"), "w") as f:
        json.dump(cells, f, indent=1)


def cells_from_outputs(work):
    """The cells of an earlier run: WORK/cells.json, else the output dirs WORK/out/SET-PROGRAM
    (without times; an output that is missing shows as an error)."""
    path = os.path.join(work, "cells.json")
    cells = json.load(open(path)) if os.path.exists(path) else {}
    for slug in sorted(os.listdir(os.path.join(work, "out"))):
        key = "/".join(slug.rsplit("-", 1))
        if key not in cells:
            program = key.split("/")[1]
            cells[key] = {"compiler": program, "flags": "(not recorded)", "failed": {},
                          "dir": os.path.join(work, "out", slug),
                          "ext": ".txt" if program in ("gfortran", "flang") else ".csv"}
    return cells


def reference(work, jobs, cells):
    """The default build (gfortran + g++, default flags): the comparison tool, the decks and
    the outputs every cell is compared with; it is also the O2 cell of g++ and gfortran."""
    log = os.path.join(work, "logs", "reference.log")
    with Timer() as t:
        bindir, why = build(work, "reference", "both", None, None, False,
                            ["microimpact", "microimpact_f90", "microimpact-compare", "fortran_decks"], log)
    if bindir is None:
        sys.exit("toolchain-matrix: the default build: " + why)
    decks = os.path.join(work, "build", "reference", "decks")
    base = {"flags": flags_for(FLAG_SETS[1], "*"), "build_wall": t.wall, "build_cpu": t.cpu}
    cells["O2/g++"] = dict(base, compiler="g++", **program_outputs(work, "O2-g++", "cxx", bindir, decks, jobs))
    cells["O2/gfortran"] = dict(base, compiler="gfortran",
                                **program_outputs(work, "O2-gfortran", "fortran", bindir, decks, jobs))
    save_cells(work, cells)
    print("toolchain-matrix: reference (default build) %.0f s wall %.0f s cpu" % (t.wall, t.cpu), flush=True)
    return os.path.join(bindir, "microimpact-compare"), decks


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--work", default=os.path.join(ROOT, "build-matrix"))
    parser.add_argument("--sets", default=",".join(s[0] for s in FLAG_SETS))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    parser.add_argument("--no-docs", action="store_true", help="do not rewrite docs/toolchains.md")
    parser.add_argument("--report-only", action="store_true",
                        help="no builds or runs: compare the outputs of an earlier run in --work again")
    args = parser.parse_args()
    if args.report_only:
        return report(args, cells_from_outputs(args.work), None)
    for d in ("logs", "build", "out"):
        os.makedirs(os.path.join(args.work, d), exist_ok=True)
    cells = {}
    with Timer() as total:
        compare, decks = reference(args.work, args.jobs, cells)
        # In the order asked for, so that the rows that matter most can come first.
        by_name = {s[0]: s for s in FLAG_SETS}
        unknown = [n for n in args.sets.split(",") if n not in by_name]
        if unknown:
            sys.exit("toolchain-matrix: --sets: unknown flag set %s (%s)" % (unknown[0], ", ".join(by_name)))
        for flag_set in [by_name[n] for n in args.sets.split(",")]:
            for lang, compilers in (("cxx", CXX_COMPILERS), ("fortran", [(n, c, None) for n, c in FORTRAN_COMPILERS])):
                for compiler in compilers:
                    key = flag_set[0] + "/" + compiler[0]
                    if key not in cells:
                        build_and_run(args.work, key, lang, compiler,
                                      flags_for(flag_set, compiler[0]), flag_set[3], decks, args.jobs, cells)
        wrong_port_sources(args.work)
        build_and_run(args.work, "wrong-port/g++", "wrong", CXX_COMPILERS[0], flags_for(FLAG_SETS[1], "*"), False,
                      decks, args.jobs, cells)
    return report(args, cells, total)


def report(args, cells, total):
    """The comparisons of CELLS; WORK/matrix.json and the tables of docs/toolchains.md."""
    compare = os.path.join(args.work, "build", "reference", "bin", "microimpact-compare")
    results = toolchain_report.compare_cells(compare, cells, FLAG_SETS, args.sets.split(","))
    results["time"] = {"wall": total.wall if total else None, "cpu": total.cpu if total else None,
                       "load": os.getloadavg()[0], "cores": os.cpu_count()}
    with open(os.path.join(args.work, "matrix.json"), "w") as f:
        json.dump({"cells": cells, "results": results}, f, indent=1)
    if total:
        print("toolchain-matrix: %.0f s wall, %.0f s cpu" % (total.wall, total.cpu))
    print("toolchain-matrix: " + os.path.join(args.work, "matrix.json"))
    if not args.no_docs:
        toolchain_report.write_docs(os.path.join(ROOT, "docs", "toolchains.md"), results, cells, FLAG_SETS)
    return 0 if results["verdict_ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
