#!/usr/bin/env python3
"""The fidelity report in a real browser (CTest label `report`).

    check_report.py MICROIMPACT CASES WORK [--corrupt CASE ROW COLUMN PERTURB | --no-fortran | --failing-fortran]
                    [--screenshot FILE]

Runs `microimpact reproduce --report` into WORK/set, opens WORK/set/report/index.html from disk
in headless Chromium and checks: the toolchain section shows docs/toolchains.md's matrix (the
docs beside CASES), every image loaded (the page's data-images="N/N"), the console
is silent, the screenshot is not blank, and the summary lists every case of CASES (cor_*.toml,
traj_*.toml) as agreeing. With --corrupt the Fortran program is a wrapper that moves one cell
(ROW, COLUMN) of CASE's COR curve by one ULP (microimpact-perturb PERTURB): then CASE must be red
in the summary, its COR curve's row must name that cell, and every other case must stay green.
With --no-fortran the Fortran program does not exist, with --failing-fortran it is /bin/false:
every case must be red, saying so.
Exit 77 (CTest's SKIP_RETURN_CODE) when chromium is not installed."""
import os, re, shutil, struct, subprocess, sys, zlib

def fail(message):
    print("FAIL: " + message)
    sys.exit(1)

def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    print("SKIP: chromium not found (Debian: chromium; scripts/install-deps.sh installs it)")
    sys.exit(77)

def browse(browser, page, work, *args):
    """Chromium's output and the console messages it logged on stderr."""
    run = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr",
                          "--v=0", "--virtual-time-budget=10000", "--user-data-dir=" + os.path.join(work, "profile"),
                          *args, "file://" + page], capture_output=True, text=True, timeout=300)
    console = [line for line in run.stderr.splitlines() if ":CONSOLE" in line]
    return run, console

def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit PNG, unfiltered."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path}: not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            channels = {2: 3, 6: 4}.get(color)
            if depth != 8 or channels is None:
                fail(f"{path}: not an 8-bit RGB(A) PNG")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, min((a, b, c), key=lambda q: (abs(p - q), [a, b, c].index(q)))][f]
            line[i] = (line[i] + pred) & 0xFF
        rows.append(line)
        prev = line
    return width, height, channels, rows

def check_screenshot(path):
    width, height, channels, rows = png_pixels(path)
    colors, dark = set(), 0
    for line in rows[::4]:
        for x in range(0, width * channels, channels * 4):
            px = bytes(line[x:x + 3])
            colors.add(px)
            dark += sum(px) < 384
    if len(colors) < 16 or dark < 100:
        fail(f"{path}: the screenshot looks blank ({len(colors)} colours, {dark} dark samples)")

def check_toolchains(dom, toolchains_md):
    section = re.search(r'<section id="toolchains">(.*?)</section>', dom, re.S)
    if not section:
        fail("the page has no toolchain section")
    text = open(toolchains_md).read()
    matrix = text[text.index("<!-- toolchain-matrix: begin"):] if "<!-- toolchain-matrix: begin" in text else ""
    first_row = re.search(r"^\| -O\S* [^|]*\| (\w[^|]*?) \|", matrix, re.M)
    if matrix and (not first_row or f"<td>{first_row.group(1)}</td>" not in section.group(1)):
        fail(f"the toolchain section does not show the matrix of {toolchains_md}")

def expected_cases(cases_dir):
    return sorted(f[:-5] for f in os.listdir(cases_dir) if f.endswith(".toml") and f.startswith(("cor_", "traj_")))

def summary_rows(dom):
    section = re.search(r'<section id="summary">(.*?)</section>', dom, re.S)
    if not section:
        fail("the page has no summary section")
    return dict((case, cls) for cls, case in re.findall(r'<tr class="(\w+)" data-case="([^"]+)">', section.group(1)))

def write_corrupting_fortran(work, fortran, perturb, case, row, column):
    wrapper = os.path.join(work, "corrupting_f90.sh")
    with open(wrapper, "w") as out:
        out.write(f"""#!/bin/sh
# The real Fortran, then one cell of {case}'s COR curve moved by one ULP.
"{fortran}" "$@" || exit $?
if [ "$1" = sweep ] && [ "$(basename "$2")" = "{case}.nml" ]; then
  "{perturb}" "$3" {row} '{column}' 1 "$3.moved" && mv "$3.moved" "$3"
fi
""")
    os.chmod(wrapper, 0o755)
    return wrapper

def main():
    args = sys.argv[1:]
    microimpact, cases_dir, work = args[:3]
    corrupt = args[args.index("--corrupt") + 1:args.index("--corrupt") + 5] if "--corrupt" in args else None
    screenshot = args[args.index("--screenshot") + 1] if "--screenshot" in args else os.path.join(work, "report.png")
    browser = chromium()
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    command = [microimpact, "reproduce", "--report", "--cases", cases_dir, "--out", os.path.join(work, "set")]
    if corrupt:
        bin_dir = os.path.dirname(microimpact)
        command += ["--fortran", write_corrupting_fortran(work, os.path.join(bin_dir, "microimpact_f90"), corrupt[3], *corrupt[:3])]
    no_fortran = {"--no-fortran": (os.path.join(work, "no_such_f90"), "no_such_f90 was not found"),
                  "--failing-fortran": ("/bin/false", "the Fortran failed (exit status 1)")}
    no_fortran = next((no_fortran[a] for a in args if a in no_fortran), None)
    if no_fortran:
        command += ["--fortran", no_fortran[0]]
    made = subprocess.run(command, capture_output=True, text=True)
    page = os.path.join(work, "set", "report", "index.html")
    if made.returncode != 0 or made.stdout.strip() != page:
        fail(f"reproduce --report: exit {made.returncode}, stdout {made.stdout!r}, stderr {made.stderr[-2000:]}")

    run, console = browse(browser, page, work, "--dump-dom")
    dom = run.stdout
    images = re.search(r'<body data-images="(\d+)/(\d+)"', dom)
    if not images or images.group(1) != images.group(2) or int(images.group(2)) == 0:
        fail(f"images loaded: {images.group(0) if images else 'not marked (the page script did not run)'}")
    if console:
        fail("console messages: " + " | ".join(console))
    shot, console = browse(browser, page, work, "--window-size=1200,2000", "--screenshot=" + screenshot)
    if console or not os.path.exists(screenshot):
        fail(f"screenshot: {shot.returncode}, console {console}")
    check_screenshot(screenshot)

    check_toolchains(dom, os.path.join(cases_dir, os.pardir, "docs", "toolchains.md"))
    rows = summary_rows(dom)
    for case in expected_cases(cases_dir):
        want = "differ" if no_fortran or (corrupt and case == corrupt[0]) else "agree"
        if rows.get(case) != want:
            fail(f"summary: {case} is {rows.get(case, 'missing')}, expected {want}")
    if corrupt:
        case, row, column = corrupt[:3]
        line = re.search(rf'<tr class="differ" data-case="{case}" data-table="COR curve">.*?</tr>', dom)
        if not line or f"row {row}, column {column}" not in line.group(0) or "1 ulp" not in line.group(0):
            fail(f"{case}'s COR curve row does not name row {row}, column {column}, 1 ulp: {line.group(0) if line else None}")
        summary = re.search(rf'<tr class="differ" data-case="{case}">.*?</tr>', dom).group(0)
        if f"worst at row {row}, column {column}" not in summary:
            fail(f"{case}'s summary line does not name row {row}, column {column}: {summary}")
    if no_fortran and dom.count(no_fortran[1]) < len(rows):
        fail(f"the page does not say on every case: {no_fortran[1]}")
    print(f"ok: {len(rows)} cases, images {images.group(0)}, screenshot {screenshot}")

main()
