#!/usr/bin/env python3
# %% [markdown]
# # Fig. 3b from Python: COR against impact velocity, p_f = 500 MPa, three damping factors
#
# The paper's fig. 3b (docs/figures/fig3b.png, drawn by `microimpact reproduce`), made with
# the Python module instead: three COR curves of a silica sphere with micro-yield strength
# p_f = 500 MPa and Tsuji damping alpha_d = 0, 0.15 and 0.35, with their yield velocities
# (dotted lines) and critical sticking velocities (triangles). A notebook-style script: each
# `# %%` cell runs on its own in Jupyter or VS Code, or run the whole file:
#
#     PYTHONPATH=build/python python3 examples/fig3b.py [--out DIR]      (default: results/python)
#
# It writes DIR/fig3b.csv (the numbers plotted, the columns of docs/figures/fig3b.csv),
# DIR/fig3b.marks.csv (the marked velocities) and, where matplotlib is installed,
# DIR/fig3b.png; without matplotlib it prints the numbers instead. Every file appears whole or
# not at all. The numbers are those of `microimpact reproduce`, bit for bit
# (tests/python/test_example.py checks it against docs/figures/).

# %%
import argparse
import os
import pathlib
import sys
import tempfile

import microimpact

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The curves of fig. 3b (cpp/app/paper_figures.cpp): case file, legend, colour.
CURVES = [
    ("cor_pf500_d000", "p_f = 500 MPa, α_d = 0", "#1f77b4"),
    ("cor_pf500_d015", "p_f = 500 MPa, α_d = 0.15", "#d62728"),
    ("cor_pf500_d035", "p_f = 500 MPa, α_d = 0.35", "#2ca02c"),
]
TITLE = "Fig. 3b: COR against v_0, elastic-plastic (p_f = 500 MPa), three damping factors"


def subscripts(text):
    """v_0, p_f, α_d as matplotlib's mathtext subscripts (the gnuplot scripts' enhanced text)."""
    for plain, sub in (("v_0", r"v$_0$"), ("p_f", r"p$_\mathrm{f}$"), ("α_d", r"α$_\mathrm{d}$"),
                       ("v_Y", r"v$_\mathrm{Y}$"), ("v_c", r"v$_\mathrm{c}$")):
        text = text.replace(plain, sub)
    return text

# %% [markdown]
# ## The curves and their thresholds
# One sweep per case over its velocity grid (the case keys v_min, v_max, n_points) and the
# threshold search of each: the yield velocity v_Y and every critical sticking velocity v_c.

# %%
cases = {name: microimpact.Case.from_file(ROOT / "cases" / f"{name}.toml") for name, _, _ in CURVES}
curves = {name: case.sweep() for name, case in cases.items()}
marks = {name: case.thresholds() for name, case in cases.items()}
for name, found in marks.items():
    v_c = ", ".join(f"{s['v0']:.4g}" for s in found.sticking)
    print(f"{name}: v_Y = {found.yield_velocity:.4g} m/s, v_c = {v_c} m/s")

# %% [markdown]
# ## The numbers beside the figure
# The columns of docs/figures/fig3b.csv: v0 and one COR column per curve (0 = stick, empty =
# unfinished), and the marked velocities as in fig3b.marks.csv.


# %%
def number(x):
    """A real as the tables write it (18 significant digits), empty for null."""
    return "" if x is None or x != x else f"{x:.17e}"


def curve_table():
    v0 = curves[CURVES[0][0]]["v0"]
    assert all((curves[name]["v0"] == v0).all() for name in curves), "the curves share one grid"
    lines = [f"# {TITLE}", "# Written by examples/fig3b.py (the Python module); the numbers plotted in fig3b.png.",
             "# COR of each curve over its velocity grid: 0 = stick, empty = unfinished."]
    lines += [f"# curve {name}: cases/{name}.toml ({legend})" for name, legend, _ in CURVES]
    lines.append(",".join(["v0[m/s]"] + [f"{name}[-]" for name, _, _ in CURVES]))
    for i, v in enumerate(v0):
        lines.append(",".join([number(v)] + [number(curves[name]["cor"][i]) for name, _, _ in CURVES]))
    return "\n".join(lines) + "\n"


def marks_table():
    lines = [f"# {TITLE}", "# The velocities marked on the curves: the yield velocity v_Y and every critical",
             "# sticking velocity v_c (threshold search).", "case,kind,v0[m/s],coincides_with_yield,from,to"]
    for name, found in marks.items():
        lines.append(f"{name},yield,{number(found.yield_velocity)},0,elastic,yielded")
        lines += [f"{name},sticking,{number(s['v0'])},{int(s['coincides_with_yield'])},{s['below']},{s['above']}"
                  for s in found.sticking]
    return "\n".join(lines) + "\n"


def write_whole(path, write):
    """Write through a temporary file beside `path`, renamed over it only when complete."""
    fd, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        write(temporary)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # as a file opened for writing would be
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def write_text(path, text):
    def write(temporary):
        with open(temporary, "w") as f:
            f.write(text)
    write_whole(path, write)


# %% [markdown]
# ## The figure
# In the style of the paper's figures (docs/figures/fig3b.gp): COR against v0 on a log axis,
# the yield velocity of each curve dotted in its colour, the sticking velocities marked.


# %%
def draw(path):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot

    fig, ax = pyplot.subplots(figsize=(10, 7), dpi=100)
    for k, (name, legend, colour) in enumerate(CURVES):
        curve, found = curves[name], marks[name]
        ax.plot(curve["v0"], curve["cor"], "-o", color=colour, lw=1.2, ms=2.5, label=subscripts(legend))
        if found.yield_velocity:  # None: never yields on the grid; 0: at any velocity
            ax.axvline(found.yield_velocity, color=colour, ls=":", lw=1.5)
        v_c = [s["v0"] for s in found.sticking]  # larger marks first, so that coinciding ones show
        ax.plot(v_c, [0.0] * len(v_c), "^", color=colour, ms=11 - 2.5 * k, ls="none", zorder=3)
    ax.plot([], [], ":", color="#333333", lw=1.5, label=subscripts("v_Y: yield velocity (dotted line)"))
    ax.plot([], [], "^", color="#333333", ms=8, ls="none", label=subscripts("v_c: critical sticking velocity"))
    ax.set(xscale="log", xlim=(0.01, 50), ylim=(-0.05, 1.05), title=subscripts(TITLE),
           xlabel=subscripts("impact velocity v_0 [m/s]"), ylabel="coefficient of restitution e [-]")
    ax.set_yticks([0, 0.2, 0.4, 0.6, 0.8, 1.0])
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.grid(True, which="major", color="#e4e4e4", lw=1)
    ax.grid(True, which="minor", axis="x", color="#f0f0f0", lw=0.8)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, frameon=False)
    fig.tight_layout()
    write_whole(path, lambda temporary: fig.savefig(temporary, format="png"))
    pyplot.close(fig)


def have_matplotlib():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


# %%
def main(argv):
    parser = argparse.ArgumentParser(description="Fig. 3b of the paper with the Python module")
    parser.add_argument("--out", default="results/python", help="output folder (default: results/python)")
    out = pathlib.Path(parser.parse_args(argv).out)
    out.mkdir(parents=True, exist_ok=True)
    write_text(out / "fig3b.csv", curve_table())
    write_text(out / "fig3b.marks.csv", marks_table())
    if have_matplotlib():
        draw(out / "fig3b.png")
        print(f"wrote {out / 'fig3b.png'}, its numbers in {out / 'fig3b.csv'} and {out / 'fig3b.marks.csv'}")
    else:
        print("matplotlib is not installed (Debian: python3-matplotlib): the numbers instead of the figure")
        print(curve_table() + marks_table(), end="")
        print(f"wrote {out / 'fig3b.csv'} and {out / 'fig3b.marks.csv'}")


if __name__ == "__main__":
    main(sys.argv[1:])
