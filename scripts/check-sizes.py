#!/usr/bin/env python3
"""Functions that fit on a screen: report every C++ or Fortran function longer than
MAX_FUNCTION lines and every source file longer than MAX_FILE lines that does not say why.

A file says why with a comment line containing "Long file:"; a function with a comment line
containing "Long function:" in the comment block right above it. Exit status 1 if anything is
reported, 0 otherwise.

    scripts/check-sizes.py [ROOT]      (default: the repository this script is in)
"""
import os
import re
import sys

MAX_FUNCTION = 60
MAX_FILE = 400
SOURCE_DIRS = ["cpp", "legacy_fortran", "compare", "tests", "bench", "fuzz", "lammps", "python"]
CXX = (".cpp", ".hpp", ".h", ".cc")
FORTRAN = (".f90",)

CXX_NOT_FUNCTION = re.compile(r"^\s*(if|else|for|while|switch|do|try|catch|namespace|struct|class|"
                              r"enum|union|extern|return|case)\b|=\s*[\[{(]|^\s*[\[{]")


def strip_cxx_strings(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def comment_above(lines, i, marker):
    j = i - 1
    while j >= 0 and lines[j].strip().startswith(("//", "!", "#", "*", "/*")):
        if marker in lines[j]:
            return True
        j -= 1
    return False


def cxx_functions(lines):
    """(name, first line index, length) of every function definition whose body starts with
    a `{` at the end of its signature line; lambdas and classes count with their enclosing
    function."""
    out = []
    i = 0
    while i < len(lines):
        code = strip_cxx_strings(lines[i])
        # Allman style: the signature, then `{` alone on the next line.
        body = i
        if i + 1 < len(lines) and strip_cxx_strings(lines[i + 1]).strip() == "{" and code.rstrip().endswith(
                (")", "const", "noexcept", "override")):
            code = code.rstrip() + " {"
            body = i + 1
        stripped = code.strip()
        if stripped.endswith("{") and "(" in code and not CXX_NOT_FUNCTION.search(code) \
                and not stripped.startswith(("}", ")")) and re.search(r"[\w>&*~]\s*\(", code):
            # The signature may start on earlier lines (return type, long parameter lists).
            start = i
            while start > 0 and strip_cxx_strings(lines[start - 1]).strip().endswith((",", "(")):
                start -= 1
            depth = 0
            j = body
            while j < len(lines):
                c = strip_cxx_strings(lines[j])
                depth += c.count("{") - c.count("}")
                if depth <= 0:
                    break
                j += 1
            signature = " ".join(strip_cxx_strings(l) for l in lines[start:i]) + " " + code
            name = re.search(r"([\w:~]+)\s*\(", signature)
            out.append((name.group(1) if name else "?", start, j - start + 1))
            i = j + 1
            continue
        i += 1
    return out


FORTRAN_START = re.compile(r"^\s*(?:(?:pure|elemental|recursive|module)\s+)*(?:(?:real|integer|logical|"
                           r"character)(?:\([^)]*\))?\s+)?(subroutine|function|program)\s+(\w+)", re.I)
FORTRAN_END = re.compile(r"^\s*end\s+(subroutine|function|program)\b", re.I)


def fortran_functions(lines):
    """(name, first line index, own length) of every procedure; a host's own length leaves out
    the procedures it contains."""
    out, stack = [], []
    for i, line in enumerate(lines):
        code = line.split("!", 1)[0]
        if re.match(r"^\s*end\s+interface", code, re.I):
            continue
        m = FORTRAN_START.match(code)
        if m and not re.match(r"^\s*end\b", code, re.I) and "interface" not in code.lower():
            stack.append([m.group(2), i, 0])
            continue
        if FORTRAN_END.match(code) and stack:
            name, start, inner = stack.pop()
            length = i - start + 1
            out.append((name, start, length - inner))
            if stack:
                stack[-1][2] += length
    return out


def check(root):
    problems = []
    for top in SOURCE_DIRS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = [d for d in dirnames if not d.startswith((".", "build"))]
            for f in sorted(filenames):
                if not f.endswith(CXX + FORTRAN):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, root)
                with open(path, encoding="utf-8", errors="replace") as fh:
                    lines = fh.read().split("\n")
                if len(lines) > MAX_FILE and not any("Long file:" in l for l in lines):
                    problems.append(f"{rel}: {len(lines)} lines > {MAX_FILE} without a 'Long file:' reason")
                functions = fortran_functions(lines) if f.endswith(FORTRAN) else cxx_functions(lines)
                for name, start, length in functions:
                    if length > MAX_FUNCTION and not comment_above(lines, start, "Long function:"):
                        problems.append(f"{rel}:{start + 1}: {name}: {length} lines > {MAX_FUNCTION} "
                                        f"without a 'Long function:' reason")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    problems = check(root)
    for p in problems:
        print(p)
    print(f"check-sizes: {len(problems)} function(s) or file(s) too long without a reason "
          f"(limits: {MAX_FUNCTION} lines per function, {MAX_FILE} per file)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
