"""Markdown of the toolchain matrix (scripts/toolchain_matrix.py) for docs/toolchains.md."""

SHORT = {"gfortran": "gfortran", "flang": "flang", "g++": "g++", "clang++": "clang++"}


def fmt_rel(x):
    return "0" if x == 0 else "%.1e" % x


def worst(columns, field, skip=()):
    """(value, column) of the largest FIELD over the columns."""
    best = (0, "")
    for name, c in columns.items():
        if name in skip:
            continue
        if c[field] > best[0]:
            best = (c[field], name)
    return best


def verdicts(s):
    if "skipped" in s:
        return "n/a", "n/a"
    return "%d/%d" % (s["strict"], s["n"]), "%d/%d" % (s["physical"], s["n"])


def worst_cells(s):
    """The report columns of one summary: v0 and cor ULP, worst ULP, rel and physical err."""
    if "skipped" in s:
        return ["n/a: " + s["skipped"]] + [""] * 4
    c = s["columns"]
    ulp, ulp_col = worst(c, "ulp")
    rel, rel_col = worst(c, "rel")
    err, err_col = worst(c, "err")
    exact = sum(x["exact"] for x in c.values())
    return ["%d / %d" % (c.get("v0[m/s]", {}).get("ulp", 0), c.get("cor[-]", {}).get("ulp", 0)),
            "%d (%s)" % (ulp, ulp_col) if ulp else "0",
            "%s (%s)" % (fmt_rel(rel), rel_col) if rel else "0",
            "%s (%s)" % (fmt_rel(err), err_col) if err else "0",
            str(exact + s["exempt"]) + (("; " + "; ".join(s["errors"])) if s["errors"] else "")]


def pair_table(results, flag_sets):
    out = ["| flags | Fortran + C++ | strict | physical | ULP v0 / cor | worst ULP (column) | "
           "worst relative error (column) | worst physical error (column) | cells not identical "
           "(outcome, integer, null) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for fs in flag_sets:
        for key, s in results["pairs"].items():
            if key.split("/")[0] != fs[0]:
                continue
            fc, cxx = key.split("/")[1].split("+", 1)
            out.append("| %s | %s + %s | %s | %s | %s |" % (
                fs[1], fc, cxx, *verdicts(s), " | ".join(worst_cells(s))))
    return "\n".join(out)


def default_table(results, flag_sets, cells):
    out = ["| flags | program | flags given | strict | physical | ULP v0 / cor | worst ULP (column) | "
           "worst relative error (column) | worst physical error (column) | cells not identical |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for fs in flag_sets:
        for key, s in results["vs_default"].items():
            if key.split("/")[0] != fs[0]:
                continue
            out.append("| %s | %s | `%s` | %s | %s | %s |" % (
                fs[1], key.split("/")[1], cells[key]["flags"], *verdicts(s), " | ".join(worst_cells(s))))
    return "\n".join(out)


def column_table(summaries, title):
    """Worst ULP and relative error per column for the summaries that are not all 0."""
    shown = [(k, s) for k, s in summaries if "skipped" not in s and any(
        c["ulp"] or c["exact"] for c in s["columns"].values())]
    if not shown:
        return title + ": every column 0 ULP in every cell.\n"
    columns = []
    for _, s in shown:
        columns += [c for c in s["columns"] if c not in columns and s["columns"][c]["ulp"] is not None]
    out = [title + " (ULP / relative error; columns with no difference anywhere left out):", "",
           "| column | " + " | ".join(k for k, _ in shown) + " |", "|---" * (len(shown) + 1) + "|"]
    for col in columns:
        cells = []
        for _, s in shown:
            c = s["columns"].get(col)
            cells.append("-" if c is None else ("%d / %s" % (c["ulp"], fmt_rel(c["rel"])) if c["ulp"] else
                                               ("%d differ" % c["exact"] if c["exact"] else "0")))
        if any(x not in ("0", "-") for x in cells):
            out.append("| %s | %s |" % (col, " | ".join(cells)))
    return "\n".join(out) + "\n"


def wrong_port_text(results):
    if "wrong_port" not in results:
        return "Not run in this matrix.\n"
    s = results["wrong_port"]
    failing = [n for n, v in s["outputs"].items() if not v["physical"]]
    passing = [n for n, v in s["outputs"].items() if v["physical"]]
    return ("The wrong port (C++ damping d^0.5 instead of d^0.25, g++ at the default flags) against the "
            "default Fortran: strict tier %d of %d pass, physical tier %d of %d pass. Failing the "
            "physical tier: %s. Passing (no damping, so the wrong exponent is multiplied by 0): %s. "
            "Worst physical error %s (%s).\n" % (
                s["strict"], s["n"], s["physical"], s["n"], ", ".join("`%s`" % n for n in failing) or "none",
                ", ".join("`%s`" % n for n in passing) or "none", *(
                    lambda w: (fmt_rel(w[0]), w[1]))(worst(s["columns"], "err"))))


def time_table(cells, results):
    out = ["| program | flags | build wall [s] | build CPU [s] | runs wall [s] | runs CPU [s] |",
           "|---|---|---:|---:|---:|---:|"]
    for key, c in cells.items():
        if "build_wall" in c:
            out.append("| %s | `%s` | %s |" % (key, c.get("flags"), " | ".join(
                "-" if c.get(f) is None else "%.0f" % c[f] for f in ("build_wall", "build_cpu", "run_wall", "run_cpu"))))
    t = results["time"]
    out.append("")
    if t["wall"] is None:
        out.append("Tables remade from the outputs of an earlier run (`--report-only`): no whole-matrix time.")
        return "\n".join(out)
    out.append("Whole matrix: %.1f min wall, %.1f min CPU (user + sys) on %d cores, load average %.1f at "
               "the end (a shared machine: the wall time is inflated, the CPU time is not)." % (
                   t["wall"] / 60, t["cpu"] / 60, t["cores"], t["load"]))
    return "\n".join(out)


def markdown(results, cells, flag_sets):
    pairs = [(k.replace("/", " "), s) for k, s in results["pairs"].items()]
    defaults = [(k.replace("/", " "), s) for k, s in results["vs_default"].items()]
    return "\n".join([
        "### Fortran against C++, each pair at each flag set", "",
        "Strict: comparisons within 2 ULP with identical outcomes, integers and nulls; physical: within the "
        "physical tier of docs/validation.md (near-threshold rows given --thresholds of the default "
        "build). Worst values over all %d comparisons (every curve, its thresholds, every trajectory "
        "and its trace, cases/ and cases/spheres/)." % next(
            (s["n"] for s in results["pairs"].values() if "n" in s), 0), "",
        pair_table(results, flag_sets), "",
        "### Each program against the default build (gfortran + g++, `-O2 -ffp-contract=off -fno-fast-math`)",
        "", default_table(results, flag_sets, cells), "",
        "### Per column", "",
        column_table(pairs, "Fortran against C++"),
        column_table(defaults, "Against the default build"),
        "### The wrong port", "", wrong_port_text(results),
        "### Time", "", time_table(cells, results)])
