"""Every public function, method and class of fourail documents every parameter (numpydoc).

Public means: a function or class without a leading underscore defined in a
public module (no leading underscore anywhere in its dotted name), or listed
in such a module's ``__all__``, and, for classes, their public methods
defined in fourail. The command modules (``fourail.cli.*``) are not library
API: their ``add_parser`` and ``main`` are documented by the commands'
``--help``. A parameter is documented when it
appears in the docstring's ``Parameters`` section (classes: ``Parameters``,
``Attributes`` or ``Other Parameters``; several names may share one entry, as
in ``a, b : float``).
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil

import pytest

numpydoc = pytest.importorskip("numpydoc.docscrape")

import fourail  # noqa: E402

SKIP_PARAMETERS = {"self", "cls"}


def _public_modules() -> list[str]:
    names = ["fourail"]
    for info in pkgutil.walk_packages(fourail.__path__, "fourail."):
        if any(part.startswith("_") for part in info.name.split(".")) or info.name.startswith("fourail.cli"):
            continue
        names.append(info.name)
    return sorted(names)


def _documented(doc: str, sections: tuple[str, ...]) -> set[str]:
    parsed = numpydoc.NumpyDocString(doc)
    out: set[str] = set()
    for section in sections:
        for p in parsed[section]:
            for name in p.name.replace("*", "").split(","):
                out.add(name.strip())
    return out


def _missing(obj, sections=("Parameters", "Other Parameters")) -> list[str]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    params = [
        p.name
        for p in sig.parameters.values()
        if p.name not in SKIP_PARAMETERS
        and not p.name.startswith("_")  # private dataclass fields (caches)
        and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]
    doc = inspect.getdoc(obj) or ""
    if not params:
        return [] if doc else ["(no docstring)"]
    documented = _documented(doc, sections)
    return [p for p in params if p not in documented]


def _members():
    seen = set()
    for modname in _public_modules():
        mod = importlib.import_module(modname)
        own = [n for n, o in vars(mod).items() if not n.startswith("_") and getattr(o, "__module__", None) == modname]
        for name in list(getattr(mod, "__all__", ())) + own:
            obj = getattr(mod, name, None)
            if obj is None or id(obj) in seen or not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            if not getattr(obj, "__module__", "").startswith("fourail"):
                continue
            seen.add(id(obj))
            yield f"{obj.__module__}.{obj.__qualname__}", obj


def _cases():
    for qual, obj in _members():
        if inspect.isfunction(obj):
            yield qual, obj, ("Parameters", "Other Parameters")
            continue
        if issubclass(obj, BaseException):
            continue
        yield qual, obj, ("Parameters", "Attributes", "Other Parameters")
        for mname, member in vars(obj).items():
            if mname.startswith("_"):
                continue
            if isinstance(member, (staticmethod, classmethod)):
                member = member.__func__
            if inspect.isfunction(member):
                yield f"{qual}.{mname}", member, ("Parameters", "Other Parameters")


CASES = sorted(_cases(), key=lambda c: c[0])


@pytest.mark.parametrize("qualname,obj,sections", CASES, ids=[c[0] for c in CASES])
def test_every_parameter_is_documented(qualname, obj, sections):
    missing = _missing(obj, sections)
    assert not missing, f"{qualname}: undocumented parameter(s) {missing}"
