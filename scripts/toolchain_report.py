"""The comparisons and the tables of the toolchain matrix (scripts/toolchain_matrix.py):
microimpact-compare at the strict and the physical tier on every pair of outputs, its report
read back column by column, and the markdown written into docs/toolchains.md."""
import os
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

BEGIN = "<!-- toolchain-matrix: begin (written by scripts/toolchain-matrix.sh, do not edit) -->"
END = "<!-- toolchain-matrix: end -->"
COLUMN_LINE = re.compile(r"^  (\S+)\s+(real|integer|word)\s+(ok|FAIL)\s+(.*)$")
PAIR_NAMES = {"gfortran": "gf", "flang": "fl", "g++": "g++", "clang++": "clang++"}


def parse_report(text):
    """Columns of a microimpact-compare report: {name: {ulp, rel, err, exact}}, exempt rows."""
    columns = {}
    for line in text.splitlines():
        m = COLUMN_LINE.match(line)
        if not m:
            continue
        name, kind, summary = m.group(1), m.group(2), m.group(4)
        c = {"kind": kind, "ulp": 0, "rel": 0.0, "err": 0.0, "exact": 0}
        u = re.search(r"max (\d+) ulp at row \d+ \(rel ([^)]+)\)", summary)
        if u:
            c["ulp"], c["rel"] = int(u.group(1)), float(u.group(2))
        r = re.search(r"max rel ([0-9.e+-]+) at row", summary)
        if r:
            c["rel"] = max(c["rel"], float(r.group(1)))
        e = re.search(r": err ([0-9.e+-]+|inf) at row", summary)
        if e:
            c["err"] = float(e.group(1))
        x = re.search(r"(\d+) (?:null/NaN/inf mismatch|of \d+ differ)", summary)
        if x:
            c["exact"] = int(x.group(1))
        columns[name] = c
    exempt = re.search(r"near a threshold: (\d+) of", text)
    return columns, int(exempt.group(1)) if exempt else 0


def compare(tool, a, b, thresholds=None):
    """One comparison at both tiers: {strict, physical, columns, exempt} or {error}."""
    strict = subprocess.run([tool, "--quiet", a, b], capture_output=True, text=True)
    args = [tool, "--physical"] + (["--thresholds", thresholds] if thresholds else []) + [a, b]
    physical = subprocess.run(args, capture_output=True, text=True)
    if strict.returncode == 2 or physical.returncode == 2:
        return {"error": (strict.stderr or physical.stderr).strip()}
    columns, exempt = parse_report(physical.stdout)
    return {"strict": strict.returncode == 0, "physical": physical.returncode == 0, "columns": columns,
            "exempt": exempt}


def column_key(output, column):
    if output.endswith(".thresholds"):
        return "thresholds " + column
    if output.endswith(".trace"):
        return "trace " + column
    return column


def summarise(outputs):
    """Totals of one cell's comparisons (output name -> compare() result)."""
    s = {"n": len(outputs), "strict": 0, "physical": 0, "exempt": 0, "errors": [], "columns": {}, "outputs": {}}
    for output, r in sorted(outputs.items()):
        s["outputs"][output] = {"strict": r.get("strict", False), "physical": r.get("physical", False)}
        if "error" in r:
            s["errors"].append(output + ": " + r["error"])
            continue
        s["strict"] += r["strict"]
        s["physical"] += r["physical"]
        s["exempt"] += r["exempt"]
        for column, c in r["columns"].items():
            k = column_key(output, column)
            m = s["columns"].setdefault(k, {"ulp": 0, "rel": 0.0, "err": 0.0, "exact": 0})
            m["ulp"], m["rel"] = max(m["ulp"], c["ulp"]), max(m["rel"], c["rel"])
            m["err"], m["exact"] = max(m["err"], c["err"]), m["exact"] + c["exact"]
    return s


def comparisons(tool, a, b, ref_fortran, names, jobs=2):
    """Every output NAME of program cell A against B (dicts with dir, ext, failed)."""
    def one(name):
        if name in a.get("failed", {}) or name in b.get("failed", {}):
            return name, {"error": "run failed: " + a.get("failed", {}).get(name, b.get("failed", {}).get(name, ""))}
        th = os.path.join(ref_fortran["dir"], name + ".thresholds.txt")
        return name, compare(tool, os.path.join(a["dir"], name + a["ext"]), os.path.join(b["dir"], name + b["ext"]),
                             th if os.path.exists(th) else None)
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return summarise(dict(pool.map(one, names)))


def compare_cells(tool, cells, flag_sets, selected):
    """The pairs of every flag set, every program against the default, and the wrong port."""
    ref_f, ref_c = cells["O2/gfortran"], cells["O2/g++"]
    names = sorted(f[:-4] for f in os.listdir(ref_f["dir"]) if f.endswith(".txt"))
    results = {"pairs": {}, "vs_default": {}, "verdict_ok": True}
    for fs in [f for f in flag_sets if f[0] in selected]:
        for fc in ("gfortran", "flang"):
            for cxx in ("g++", "clang++"):
                f, c = cells.get(fs[0] + "/" + fc, {}), cells.get(fs[0] + "/" + cxx, {})
                key = fs[0] + "/" + fc + "+" + cxx
                if "skipped" in f or "skipped" in c or not f or not c:
                    results["pairs"][key] = {"skipped": f.get("skipped") or c.get("skipped") or "not built"}
                    continue
                results["pairs"][key] = comparisons(tool, f, c, ref_f, names)
        for prog in ("gfortran", "flang", "g++", "clang++"):
            p = cells.get(fs[0] + "/" + prog, {})
            if p and "skipped" not in p:
                ref = ref_f if prog in ("gfortran", "flang") else ref_c
                results["vs_default"][fs[0] + "/" + prog] = comparisons(tool, p, ref, ref_f, names)
    wrong = cells.get("wrong-port/g++", {})
    if wrong and "skipped" not in wrong:
        results["wrong_port"] = comparisons(tool, ref_f, wrong, ref_f, names)
    ieee = [k for k, v in results["pairs"].items() if not k.startswith("ofast/") and "skipped" not in v]
    caught = "wrong_port" not in results or results["wrong_port"]["physical"] < results["wrong_port"]["n"]
    results["verdict_ok"] = all(results["pairs"][k]["physical"] == results["pairs"][k]["n"] for k in ieee) and caught
    return results


def write_docs(path, results, cells, flag_sets):
    """Replaces the text between the markers of PATH by the tables."""
    text = open(path).read()
    if BEGIN not in text or END not in text:
        raise SystemExit("toolchain-matrix: %s has no %s ... %s markers" % (path, BEGIN, END))
    import toolchain_tables
    body = toolchain_tables.markdown(results, cells, flag_sets)
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    open(path, "w").write(head + BEGIN + "\n" + body + "\n" + END + tail)
