#!/usr/bin/env python3
"""Chung & Ooi (2011), Test 4, with `microimpact run`: an elastic sphere hits a rigid plane at
3.9 m/s at incidence angles of 5 to 85 degrees; the tangential COR, the spin after impact and
the rebound angle of the contact patch, beside the theory (docs/oblique.md) and the paper's
curves as digitised by Kratos. Standard library only; gnuplot draws the figure.

    chung_ooi.py --mi build/bin/microimpact --out DIR [--check] [--set KEY=VALUE ...]

writes DIR/chung_ooi.csv, DIR/chung_ooi.gp and, with gnuplot, DIR/chung_ooi.png. `--set` goes
to every simulated impact only (the theory keeps the case files' values), so that a wrong
input shows. `--check` compares the simulation with the closed forms (docs/oblique.md,
"The test") and exits with status 1, naming each miss, if one fails.
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MATERIALS = ("alumina", "alloy")
ANGLES = range(5, 90, 5)  # Chung & Ooi's Test 4: 5 to 85 degrees
PAPER_RADIUS = 2.5e-3     # m, Chung & Ooi 2011, Test 4 (alumina.toml); the cases run at 1/10
K_SOLID = 0.4             # I = K m R^2 for a solid sphere
DELTA_E = 2e-4            # bound of the simulated normal COR's relative error (docs/oblique.md)
BAND = 2.0                # deg either side of the critical angle left unchecked: < half the grid's 5


def case_values(path):
    """The numbers of a case file (key = value lines), as the theory takes them."""
    values = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            text = line.split("#", 1)[0].strip()
            if "=" in text:
                key, value = (s.strip() for s in text.split("=", 1))
                values[key] = float(value)
    return values


def stiffness_ratio(c):
    """kappa = k_t/k_n = 4 G*/E_J: the Mindlin spring over the Hertz contact's incremental one."""
    e1, n1 = c["young"], c["poisson"]
    e2, n2 = c.get("substrate_young", e1), c.get("substrate_poisson", n1)
    g_star = 1 / ((2 - n1) / (e1 / (2 * (1 + n1))) + (2 - n2) / (e2 / (2 * (1 + n2))))
    e_johnson = 1 / ((1 - n1 * n1) / e1 + (1 - n2 * n2) / e2)
    return 4 * g_star / e_johnson


def sliding(theta, mu, e, radius, speed):
    """Gross sliding (rigid-body impulses, slip forward throughout): J_t = mu J_n."""
    vn, vt = speed * math.cos(theta), speed * math.sin(theta)
    jn = (1 + e) * vn                        # normal impulse per unit mass
    vt_out = vt - mu * jn
    spin = mu * jn / (K_SOLID * radius)      # I w = R J_t
    patch = vt_out - radius * spin           # = vt - (1 + 1/K) mu (1 + e) vn
    return vt_out / vt, math.degrees(math.atan2(patch, e * vn)), spin


def no_slip_ratio(kappa, alpha):
    """beta = u_out/u_in of the contact patch when it never slips (mu -> infinity), for the
    Hertz-Tsuji normal motion x'' = -x^1.5 - alpha x^0.25 x' and the Mindlin spring of
    docs/model.md 13.1 (displacement form, rescaled by a/a_old as the contact shrinks):
    u' = -(1 + 1/K) (3/2) kappa sqrt(x) xi, in the units of docs/model.md 1.5. Classical RK4;
    on unloading the state is eta = xi/sqrt(x), which the rescaling keeps constant."""
    c = (1 + 1 / K_SOLID) * 1.5 * kappa

    def rates(s, loading):
        x, y, q, u = s
        xp = max(x, 0.0)
        acc = -xp * math.sqrt(xp) - alpha * math.sqrt(math.sqrt(xp)) * y
        if loading:
            return (y, acc, u, -c * math.sqrt(xp) * q)
        return (y, acc, u / math.sqrt(max(xp, 1e-300)), -c * xp * q)

    s, dt, loading = (0.0, 1.0, 0.0, 1.0), 1e-4, True
    while True:
        if loading and s[1] < 0:
            loading, s = False, (s[0], s[1], s[2] / math.sqrt(s[0]), s[3])
        if not loading and s[0] + 2 * s[1] * dt <= 0:
            rest = -s[0] / s[1]              # the last stretch to x = 0, linear in x
            return s[3] - c * 0.5 * s[0] * s[2] * rest, -s[1]
        k1 = rates(s, loading)
        k2 = rates([a + 0.5 * dt * b for a, b in zip(s, k1)], loading)
        k3 = rates([a + 0.5 * dt * b for a, b in zip(s, k2)], loading)
        k4 = rates([a + dt * b for a, b in zip(s, k3)], loading)
        s = tuple(a + dt / 6 * (b + 2 * p + 2 * q + r) for a, b, p, q, r in zip(s, k1, k2, k3, k4))


def no_slip(theta, beta, e, radius, speed):
    """The contact patch's tangential velocity times beta, from the same impulse as the centre's."""
    vn, vt = speed * math.cos(theta), speed * math.sin(theta)
    vt_out = vt - (1 - beta) * vt / (1 + 1 / K_SOLID)
    spin = (vt_out - beta * vt) / radius
    return vt_out / vt, math.degrees(math.atan2(beta * vt, e * vn)), spin


def fail(message):
    """One line on stderr and exit status 2, as the program's bad inputs."""
    print(f"{os.path.basename(sys.argv[0])}: error: {message}", file=sys.stderr)
    sys.exit(2)


def program(cmd, what):
    """Run CMD; a program that cannot start or fails ends the script with one line."""
    try:
        out = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        fail(f"{what}: cannot run it: {e.strerror}")
    if out.returncode != 0:
        fail(f"{' '.join(cmd)}: exit status {out.returncode}: {out.stderr.strip()}")
    return out.stdout


def run_json(mi, case, sets):
    """`microimpact run CASE --json` with every --set of SETS, as a dict."""
    cmd = [mi, "run", case, "--json"]
    for s in sets:
        cmd += ["--set", s]
    return json.loads(program(cmd, f"--mi {mi}"))


def simulate(mi, case, angle, extra):
    """One impact at ANGLE: COR_n, COR_t, patch rebound angle, spin (rad/s)."""
    r = run_json(mi, case, [f"impact_angle={angle}"] + extra)
    radius = r["provenance"]["inputs"]["radius"]
    patch = r["v_t_out"] - radius * r["spin_out"]
    v_n_out = r["cor"] * r["v0"]
    return r["cor"], r["cor_t"], math.degrees(math.atan2(patch, v_n_out)), r["spin_out"]


def damping_of(mi, case):
    """The alpha_d that `restitution` sets, as `microimpact check` prints it."""
    out = program([mi, "check", case], f"--mi {mi}")
    for line in out.splitlines():
        words = line.replace("=", " ").split()
        if words and words[0] == "damping":
            return float(words[1])
    fail(f"{case}: `microimpact check` printed no damping")


def sweep(mi, material, extra):
    """The rows of one material: the simulation and both limits of the theory at each angle."""
    case = os.path.join(HERE, f"{material}.toml")
    c = case_values(case)
    mu, e, speed = c["friction"], c["restitution"], c["v0"]
    alpha = damping_of(mi, case)
    beta, e_ode = no_slip_ratio(stiffness_ratio(c), alpha)
    scale = c["radius"] / PAPER_RADIUS       # spins at the paper's radius (README.md)
    rows = []
    for angle in ANGLES:
        theta = math.radians(angle)
        cor_n, cor_t, patch, spin = simulate(mi, case, angle, extra)
        rows.append([material, angle, cor_n, cor_t, patch, spin * scale,
                     *sliding(theta, mu, e, PAPER_RADIUS, speed),
                     *no_slip(theta, beta, e, PAPER_RADIUS, speed)])
    critical = math.degrees(math.atan((1 + 1 / K_SOLID) * mu * (1 + e)))
    return rows, {"material": material, "beta": beta, "e_ode": e_ode, "critical": critical,
                  "mu": mu, "e": e, "speed": speed, "alpha": alpha, "kappa": stiffness_ratio(c)}


COLUMNS = ["material", "angle[deg]", "cor_n[-]", "cor_t[-]", "rebound_patch[deg]", "spin[rad/s]",
           "sliding_cor_t[-]", "sliding_rebound_patch[deg]", "sliding_spin[rad/s]",
           "no_slip_cor_t[-]", "no_slip_rebound_patch[deg]", "no_slip_spin[rad/s]"]


def write_table(path, rows, limits):
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write("# Chung & Ooi 2011, Test 4, by examples/oblique/chung_ooi.py (docs/oblique.md); spins\n"
                "# at the paper's radius 2.5 mm, > 0 rolling forward (the paper plots them < 0)\n")
        for lim in limits:
            f.write(f"# {lim['material']}: kappa = {lim['kappa']!r}, no-slip beta = {lim['beta']!r} "
                    f"(its e_n {lim['e_ode']!r}), sliding throughout above {lim['critical']!r} deg\n")
        f.write(",".join(COLUMNS) + "\n")
        for r in rows:
            f.write(",".join([r[0], str(r[1])] + [repr(v) for v in r[2:]]) + "\n")
    os.replace(path + ".tmp", path)


def sliding_bounds(theta, lim):
    """The closed form of gross sliding over what the model's scheme and law may differ by
    (docs/oblique.md, "The bound"): e_n within DELTA_E relative, and a friction impulse short
    of mu J_n by up to twice the tensile tail of the Tsuji contact, 0.4 alpha_d^2 e_n m v_n."""
    e, clip = lim["e"], 2 * 0.4 * lim["alpha"] ** 2 * lim["e"]
    corners = []
    for e_n in (e * (1 - DELTA_E), e * (1 + DELTA_E)):
        for short in (0.0, clip):
            mu = lim["mu"] * (1 + e_n - short) / (1 + e_n)
            corners.append(sliding(theta, mu, e_n, PAPER_RADIUS, lim["speed"]))
    return [(min(c[i] for c in corners), max(c[i] for c in corners)) for i in range(3)]


def check(rows, limits):
    """docs/oblique.md, "The test": the misses, as lines (none: it holds)."""
    misses = []
    for lim in limits:
        crit = lim["critical"]
        for r in (r for r in rows if r[0] == lim["material"]):
            bounds = sliding_bounds(math.radians(r[1]), lim)
            inside = [lo <= v <= hi for v, (lo, hi) in zip((r[3], r[4], r[5]), bounds)]
            where = f"{lim['material']} at {r[1]} deg"
            if r[1] >= crit + BAND and not all(inside):
                misses += [f"{where}: {n} = {v!r} outside the sliding closed form's [{lo!r}, {hi!r}]"
                           for n, v, (lo, hi), ok in zip(("cor_t", "rebound_patch", "spin"),
                                                         (r[3], r[4], r[5]), bounds, inside) if not ok]
            if r[1] <= crit - BAND and inside[0]:
                misses.append(f"{where}: cor_t = {r[3]!r} on the sliding line below the critical "
                              f"angle {crit:.2f} deg: the patch should stop slipping")
    return misses


PANELS = [  # column of the simulation, of the sliding limit, of the no-slip limit; label; sign of the paper's
    (4, 7, 10, "tangential COR v_{t,out} / v_{t,in}", "cor_t", 1),
    (6, 9, 12, "spin after impact ω [rad/s] (rolling forward > 0; R = 2.5 mm)", "spin", -1),
    (5, 8, 11, "rebound angle of the contact patch [deg]", "rebound_patch", 1),
]
COLOURS = {"alumina": "#1f77b4", "alloy": "#d62728"}


def panel(sim, slide, stick, quantity, sign):
    """The plot command of one panel: per material the simulation and both limits, and the
    paper's curves where Kratos digitised them."""
    plots = []
    for m, colour in COLOURS.items():
        pick = f'(strcol(1) eq "{m}" ? $2 : NaN)'
        plots += [f'data using {pick}:{sim} with points pt 7 ps 1.2 lc rgb "{colour}" title "{m}: microimpact run"',
                  f'data using {pick}:($8 >= 0 ? ${slide} : NaN) with lines lw 1.5 lc rgb "{colour}" '
                  f'title "{m}: gross sliding (rigid body)"',
                  f'data using ($2 <= 15 ? {pick} : NaN):{stick} with lines lw 2 dt 2 lc rgb "{colour}" '
                  f'title "{m}: no slip (μ → ∞)"']
        if quantity == "cor_t" or m == "alumina":
            grey = "#666666" if m == "alumina" else "#aaaaaa"
            plots.append(f'paper using (strcol(1) eq "{quantity}" && strcol(2) eq "{m}" ? $3 : NaN):'
                         f'({sign}*$4) with linespoints pt 6 ps 1.1 lw 1 lc rgb "{grey}" '
                         f'title "{m}: Chung and Ooi 2011 (digitised)"')
    return "plot " + ", \\\n     ".join(plots)


def gnuplot_script(limits):
    """Three panels against the incidence angle: simulation, both limits, the paper's curves."""
    crit = limits[0]["critical"]
    lines = ["# Chung & Ooi 2011, Test 4: generated by examples/oblique/chung_ooi.py; plots chung_ooi.csv",
             'if (!exists("outdir")) outdir = "."', 'if (!exists("datadir")) datadir = "."',
             'if (!exists("paper")) paper = "../../../examples/oblique/chung_ooi_2011_digitised.csv"',
             "set encoding utf8", "set datafile separator comma", "set datafile columnheaders",
             'set datafile commentschars "#"', 'data = datadir."/chung_ooi.csv"',
             'set terminal pngcairo size 1500,540 enhanced font "DejaVu Sans,11"',
             'set output outdir."/chung_ooi.png"', 'set grid lc rgb "#e4e4e4"',
             "set xrange [0:90]", "set xtics 10", 'set xlabel "incidence angle θ from the normal [deg]"',
             f'set arrow 1 from {crit!r}, graph 0 to {crit!r}, graph 1 nohead dt 3 lc rgb "#888888"',
             f'set label 1 "sliding throughout →" at {crit!r}, graph 0.04 offset 0.5,0 font ",9"',
             'set multiplot layout 1,3 title "Chung and Ooi (2011), Test 4: 3.9 m/s on a rigid plane, '
             'μ = 0.092, e_n = 0.98"']
    ranges = ["[0.4:1.05]", "[-50:800]", "[-75:90]"]
    for (sim, slide, stick, label, quantity, sign), yr in zip(PANELS, ranges):
        lines += [f"set yrange {yr}", f'set ylabel "{label}"']
        lines.append("set key bottom right box opaque font \",9\" spacing 0.9" if quantity == "rebound_patch"
                     else "unset key")
        lines.append(panel(sim, slide, stick, quantity, sign))
    lines += ["unset multiplot", "unset output"]
    return "\n".join(lines) + "\n"


def parse_options(doc, name):
    """The options of both Chung & Ooi scripts (the first paragraph of DOC their help); makes
    the output directory."""
    p = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    p.add_argument("--mi", required=True, help="the microimpact program")
    p.add_argument("--out", required=True, help=f"directory of {name}.csv, .gp, .png")
    p.add_argument("--set", action="append", default=[], help="KEY=VALUE for every simulated impact")
    p.add_argument("--check", action="store_true", help="compare with the closed forms")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    return a


def main():
    a = parse_options(__doc__, "chung_ooi")
    rows, limits = [], []
    for m in MATERIALS:
        r, lim = sweep(a.mi, m, a.set)
        rows += r
        limits.append(lim)
    write_table(os.path.join(a.out, "chung_ooi.csv"), rows, limits)
    return plot_or_check(a, "chung_ooi", gnuplot_script(limits), "chung_ooi_2011_digitised.csv",
                         lambda: check(rows, limits))


def plot_or_check(a, name, gnuplot_text, paper_csv, misses_of):
    """Writes NAME.gp into a.out; plots it beside the paper's digitised curve, or with --check
    prints the misses of the closed forms; the exit status."""
    script = os.path.join(a.out, name + ".gp")
    with open(script, "w", encoding="utf-8") as f:
        f.write(gnuplot_text)
    if not a.check:
        paper = os.path.join(HERE, paper_csv)
        program(["gnuplot", "-e", f'outdir="{a.out}"; datadir="{a.out}"; paper="{paper}"', script], "gnuplot")
        return 0
    misses = misses_of()
    for line in misses:
        print(f"{name}.py: {line}", file=sys.stderr)
    print(f"{name}.py: " + ("FAIL" if misses else "the closed forms hold"))
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
