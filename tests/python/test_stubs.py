"""The type stubs (PEP 561) say what the module is: every public name of microimpact and of
microimpact._core is in its .pyi and every name of a .pyi is in the module, and each function's
and method's parameters, with their defaults, are the runtime's. The stubs and py.typed are
beside the package, where the build and the wheel put them."""
import ast
import dataclasses
import inspect
import pathlib
import re

import pytest

import microimpact
from microimpact import _core

PACKAGE = pathlib.Path(microimpact.__file__).parent


def stub(name):
    return ast.parse((PACKAGE / name).read_text(encoding="utf-8"))


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_names(body):
    names = set()
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.Assign):
            names.update(t.id for t in node.targets)
    return names


def stub_parameters(function):
    """(name, default or None) of a stub's parameters, self and cls left out."""
    a = function.args
    positional = a.posonlyargs + a.args
    defaults = [None] * (len(positional) - len(a.defaults)) + [ast.literal_eval(d) for d in a.defaults]
    params = list(zip((p.arg for p in positional), defaults))
    params += [(p.arg, None if d is None else ast.literal_eval(d)) for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        params.append(("**" + a.kwarg.arg, None))
    return [p for p in params if p[0] not in ("self", "cls")]


def runtime_parameters(function):
    out = []
    for p in inspect.signature(function).parameters.values():
        name = "**" + p.name if p.kind is p.VAR_KEYWORD else p.name
        out.append((name, None if p.default is p.empty else p.default))
    return [p for p in out if p[0] not in ("self", "cls")]


def test_the_stubs_and_py_typed_are_beside_the_package():
    for name in ("py.typed", "__init__.pyi", "_core.pyi"):
        assert (PACKAGE / name).is_file(), f"{name} is not beside {microimpact.__file__}"


def test_the_package_stub_names_every_public_name_and_no_other():
    names = stub_names(stub("__init__.pyi").body)
    assert public(names) == set(microimpact.__all__)
    assert "__version__" in names


def stub_classes():
    return {node.name: node for node in stub("__init__.pyi").body if isinstance(node, ast.ClassDef)}


def test_every_public_method_and_property_of_the_classes_is_in_the_stub_with_its_parameters():
    classes = stub_classes()
    for cls in (microimpact.Case, microimpact.Sweep, microimpact.FitResult, microimpact.Correlation):
        node = classes[cls.__name__]
        functions = {}  # name -> its defs (an @overload has several)
        for f in node.body:
            if isinstance(f, ast.FunctionDef):
                functions.setdefault(f.name, []).append(f)
        own = public(vars(cls)) | ({"__init__"} if "__init__" in vars(cls) else set())
        assert own <= set(functions) | stub_names(node.body), f"{cls.__name__}: not in the stub"
        for name, defs in functions.items():
            runtime = vars(cls).get(name)
            if inspect.isfunction(runtime) and name != "__getattr__" or isinstance(runtime, classmethod):
                expected = runtime_parameters(getattr(cls, name))
                assert expected in [stub_parameters(f) for f in defs], f"{cls.__name__}.{name}"


RECORDS = ["Provenance", "ImpactWarning", "RunReport", "ObliqueReport", "Sticking", "Thresholds", "Percentiles", "Band",
           "ThresholdSpread", "Scatter", "Param", "FitResult", "Correlation"]


@pytest.mark.parametrize("name", RECORDS)
def test_every_field_of_a_result_is_in_the_stub(name):
    """The stub of a result names each of its fields (the members of its JSON and those beside)."""
    fields = [f.name for f in dataclasses.fields(getattr(microimpact, name))]
    classes = stub_classes()
    annotated, pending = [], [classes[name]]
    while pending:  # the class and the stub's classes it derives from (RunReport from _Impact)
        node = pending.pop()
        annotated += [n.target.id for n in node.body if isinstance(n, ast.AnnAssign)]
        pending += [classes[b.id] for b in node.bases if isinstance(b, ast.Name) and b.id in classes]
    assert sorted(fields) == sorted(annotated), name


def test_the_keywords_of_case_are_the_key_table():
    """Case(...) has one keyword per key of the key table, in its order (IDE completion), with
    the oblique keys beside them."""
    init = next(f for f in stub_classes()["Case"].body if isinstance(f, ast.FunctionDef) and f.name == "__init__")
    assert [p for p, _ in stub_parameters(init)] == list(microimpact.KEYS) + ["**oblique_keys"]
    assert [p for p, _ in runtime_parameters(microimpact.Case.__init__)] == list(microimpact.KEYS) + ["**oblique_keys"]


def test_the_stub_of_case_lists_every_key_as_help_does():
    """The stub's Case docstring (what an IDE shows) lists every key with its unit, default,
    valid range and meaning, in the words and order of help(Case), which the key table makes."""
    doc = ast.get_docstring(stub_classes()["Case"])
    assert doc, "the stub's Case has no docstring"
    lines = [line.strip() for line in doc.splitlines()]
    expected = [line.strip() for line in microimpact._keys.key_lines(microimpact.Case()).splitlines()]
    assert expected[0] in lines, "the stub's Case docstring does not list the keys"
    start = lines.index(expected[0])
    assert lines[start:start + len(expected)] == expected


def pybind_parameters(function):
    """The parameter names of a pybind11 function, from the signature line of its docstring
    (`name(a: T, b: Dict[K, V]) -> R`: commas inside brackets belong to a type)."""
    head = function.__doc__.splitlines()[0]
    names, depth, start = [], 0, True
    for token in re.findall(r"\w+|[\[\](),:]", head[head.index("(") + 1:head.rindex(") ->")]):
        depth += {"[": 1, "]": -1}.get(token, 0)
        if start and token not in ",":
            names.append(token)
        start = depth == 0 and token == ","
    return names


def test_the_extension_stub_names_every_public_name_with_its_parameters():
    body = stub("_core.pyi").body
    assert public(stub_names(body)) == public(n for n in dir(_core) if not n.startswith("__"))
    for node in body:
        if isinstance(node, ast.FunctionDef):
            assert [p for p, _ in stub_parameters(node)] == pybind_parameters(getattr(_core, node.name)), node.name


@pytest.mark.parametrize("name", ["__init__.pyi", "_core.pyi"])
def test_the_stubs_are_valid_python(name):
    compile((PACKAGE / name).read_text(encoding="utf-8"), name, "exec")
