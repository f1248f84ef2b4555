"""The internal layering of `fourail.receptance`, read from the sources (function-level imports included).

The two moving-load methods are tested against each other, so they must be
independent: the reference quadrature (`_quadrature`) and the residue method
(`_residues`, `_residue_sums`, `_contour`, `_pole_search`, `_floquet`) do not import each other,
and share only `_kernel`, `_gauss_kronrod` and `_beam`. Private modules never
import a public module of the package (in particular not the dispatcher
`moving`), and the package's imports form no cycle.
"""

from __future__ import annotations

import ast
from pathlib import Path

import fourail.receptance

PACKAGE = Path(fourail.receptance.__file__).parent
NAME = "fourail.receptance"
REFERENCE = {"_quadrature"}
FAST = {"_residues", "_residue_sums", "_contour", "_pole_search", "_floquet"}


def _imports(path: Path) -> set[str]:
    """Modules of the package imported anywhere in `path` (relative or absolute, any nesting)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1:
                base = node.module
            elif node.level == 0 and node.module and node.module.startswith(NAME + "."):
                base = node.module[len(NAME) + 1:]
            elif node.level == 0 and node.module == NAME:
                base = None
            else:
                continue
            if base is None:  # from . import x / from fourail.receptance import x
                found |= {a.name for a in node.names if (PACKAGE / f"{a.name}.py").exists()}
            else:
                found.add(base.split(".")[0])
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith(NAME + "."):
                    found.add(a.name[len(NAME) + 1:].split(".")[0])
    return found


def _graph() -> dict[str, set[str]]:
    return {p.stem: _imports(p) - {p.stem} for p in PACKAGE.glob("*.py") if p.stem != "__init__"}


def test_reference_and_fast_methods_are_independent():
    graph = _graph()
    for mod in REFERENCE:
        assert not graph[mod] & FAST, f"{mod} imports {graph[mod] & FAST}"
    for mod in FAST:
        assert not graph[mod] & REFERENCE, f"{mod} imports {graph[mod] & REFERENCE}"


def test_private_modules_import_no_public_module():
    graph = _graph()
    public = {m for m in graph if not m.startswith("_")}
    assert "moving" in public
    for mod, deps in graph.items():
        if mod.startswith("_"):
            assert not deps & public, f"{mod} imports the public {deps & public}"


def test_no_import_cycle():
    graph = _graph()
    state: dict[str, int] = {}

    def visit(mod: str, path: list[str]) -> None:
        state[mod] = 1
        for dep in graph.get(mod, ()):
            assert state.get(dep) != 1, "import cycle: " + " -> ".join(path + [mod, dep])
            if dep not in state:
                visit(dep, path + [mod])
        state[mod] = 2

    for mod in graph:
        if mod not in state:
            visit(mod, [])


def test_the_scanner_sees_function_level_imports(tmp_path):
    src = tmp_path / "probe.py"
    src.write_text("def f():\n    from .moving import x\n    from fourail.receptance import _kernel\n")
    assert _imports(src) == {"moving", "_kernel"}
