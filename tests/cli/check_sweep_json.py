#!/usr/bin/env python3
"""`microimpact sweep CASE --json` is one JSON document, to a file or to standard output alike:
{"provenance": {...}, "warnings": [...], "reports": [...]}, one report per row of the CSV table with the members
of `run --json` (its provenance aside), every number the same double as in the table, and
null (never NaN or Infinity) for a missing or non-finite number.

    check_sweep_json.py MICROIMPACT CASE WORKDIR EXIT_STATUS
"""
import csv
import json
import os
import subprocess
import sys


def no_constants(name):
    raise ValueError(f"{name} is not JSON")


def run(mi, args, status):
    p = subprocess.run([mi, *args], capture_output=True, text=True)
    if p.returncode != status:
        sys.exit(f"{' '.join(args)}: exit status {p.returncode}, expected {status}\n{p.stderr}")
    return p.stdout


def table_rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def same_cell(text, value, column):
    if column == "outcome":
        return text == value
    if column == "yielded":
        return value is (text == "1")
    if text == "":
        return value is None
    return value is not None and float(text) == value


def check_warnings(warnings, v0s):
    """The warning of every impact, in grid order: a velocity of the grid, a value above its limit."""
    assert [w["v0"] for w in warnings] == sorted((w["v0"] for w in warnings), key=v0s.index), warnings
    for w in warnings:
        assert list(w) == ["kind", "v0", "value", "limit"] and w["kind"] in ("large_overlap", "many_steps"), w
        assert w["value"] > w["limit"] > 0, w


def main():
    mi, case, work, status = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    stem = os.path.join(work, os.path.splitext(os.path.basename(case))[0])
    run(mi, ["sweep", case, "--json", "--out", stem + ".sweep.json"], status)
    run(mi, ["sweep", case, "--out", stem + ".sweep.csv"], status)
    streamed = run(mi, ["sweep", case, "--json"], status)
    with open(stem + ".sweep.json") as f:
        text = f.read()
    assert text == streamed, "the document on standard output differs from the file"
    doc = json.loads(text, parse_constant=no_constants)
    assert list(doc) == ["provenance", "warnings", "reports"], list(doc)
    check_warnings(doc["warnings"], [r["v0"] for r in doc["reports"]])
    assert doc["provenance"]["command"] == "sweep"
    assert doc["provenance"]["case"] == case
    one = json.loads(run(mi, ["run", case, "--v0", "1", "--json"], 0), parse_constant=no_constants)
    members = [k for k in one if k != "provenance"]
    rows = table_rows(stem + ".sweep.csv")
    assert len(rows) == len(doc["reports"]), (len(rows), len(doc["reports"]))
    nulls = 0
    for i, (row, report) in enumerate(zip(rows, doc["reports"])):
        assert list(report) == members, f"report {i}: {list(report)}"
        for column, cell in row.items():
            key = column.split("[")[0]
            assert same_cell(cell, report[key], key), f"report {i}, {key}: table {cell!r}, JSON {report[key]!r}"
            nulls += report[key] is None
        assert (report["failure"] is None) == (report["outcome"] != "failed"), f"report {i}"
    print(f"{len(rows)} reports, the table's numbers, {nulls} nulls")


main()
