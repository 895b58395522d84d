"""The examples of docs/python.md run as written (each indented block that is Python, in one
namespace, in the order of the page, the paths of the source tree made absolute), so that the
page cannot describe an API the package does not have. The scatter's example runs with 4
samples instead of its 1000 (minutes on a paper curve)."""
import os
import re

import pytest

import microimpact
from conftest import SOURCE



def examples():
    text = (SOURCE / "docs" / "python.md").read_text(encoding="utf-8")
    for block in re.findall(r"(?:^    .*\n)+", text, flags=re.M):
        code = "\n".join(line[4:] for line in block.splitlines())
        try:
            compile(code, "docs/python.md", "exec")
        except SyntaxError:
            continue  # a shell command or a printed text
        if "microimpact" in code or re.search(r"\b(case|curve|found|fit|glass)\.", code):
            yield code


def test_the_examples_run(scratch, monkeypatch):
    monkeypatch.chdir(scratch)
    blocks = [code.replace("samples=1000", "samples=4") for code in examples()]
    assert len(blocks) >= 7
    namespace = {}
    for code in blocks:
        code = re.sub(r'"((?:cases|examples)/)', lambda m: '"' + os.fspath(SOURCE) + "/" + m.group(1), code)
        exec(compile(code, "docs/python.md", "exec"), namespace)  # noqa: S102 (the page's own examples)
    assert (scratch / "glass.toml").is_file() and (scratch / "fitted.toml").is_file()
    assert namespace["fit"].success and namespace["found"].v0 is not None
    assert namespace["scatter"].provenance.samples == 4
    assert isinstance(namespace["hit"], microimpact.ObliqueReport) and namespace["hit"].cor_t is not None
