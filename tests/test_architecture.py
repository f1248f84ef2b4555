"""The package layout: layers follow the data flow, private names stay inside their package.

The layers (highest first) are declared once, in ``pyproject.toml``
(``[tool.importlinter]``), and checked here with import-linter, function-level
(lazy) imports included.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "fourail"

def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(SRC.rglob("*.py")):
        parts = list(p.relative_to(SRC.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


MODULES = _modules()


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _package_of(name: str) -> str:
    """``fourail.receptance`` for ``fourail.receptance._floquet``; ``fourail`` for top-level modules."""
    parts = name.split(".")
    if _is_package(name):
        return ".".join(parts[:2]) if len(parts) > 1 else parts[0]
    return ".".join(parts[:2]) if len(parts) > 2 else parts[0]


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    """ids of the import nodes under ``if TYPE_CHECKING:`` (annotations only, never executed)."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            out.update(id(n) for stmt in node.body for n in ast.walk(stmt))
    return out


def _imports(name: str, runtime_only: bool = False):
    """``(line, imported module, imported name or None)`` of every import in module ``name``.

    ``runtime_only`` leaves out the imports under ``if TYPE_CHECKING:``.
    """
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    here = name.split(".") if _is_package(name) else name.split(".")[:-1]
    skip = _type_checking_nodes(tree) if runtime_only else set()
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[: len(here) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if not target.startswith("fourail"):
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in MODULES:
                    yield node.lineno, sub, None
                else:
                    yield node.lineno, target, alias.name
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("fourail"):
                    yield node.lineno, alias.name, None


def test_layers_contract_is_kept():
    """No import (lazy ones included) goes from a lower layer to a higher one or between siblings."""
    pytest.importorskip("importlinter")
    from importlinter.cli import lint_imports

    assert lint_imports(config_filename=str(ROOT / "pyproject.toml")) == 0


def _private_parts(module: str) -> list[str]:
    return [p for p in module.split(".") if p.startswith("_")]


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_private_name_crosses_a_package_boundary(name):
    """A ``_module`` or ``_name`` is used only inside the package that defines it."""
    pkg = _package_of(name)
    bad = []
    for line, target, imported in _imports(name):
        if target not in MODULES:
            continue
        if _package_of(target) == pkg:
            continue
        dunder = imported is not None and imported.startswith("__") and imported.endswith("__")
        if _private_parts(target) or (imported is not None and imported.startswith("_") and not dunder):
            bad.append(f"line {line}: {target}{'.' + imported if imported else ''}")
    assert not bad, f"{name} uses private names of another package: {bad}"


@pytest.mark.parametrize("name", sorted(n for n in MODULES if n.rsplit(".", 1)[-1].startswith("_") and not _is_package(n)))
def test_private_modules_do_not_import_public_ones_of_their_package(name):
    """Inside a package, public modules import private ones, never the reverse."""
    pkg = _package_of(name)
    bad = [
        f"line {line}: {target}"
        for line, target, _ in _imports(name, runtime_only=True)
        if target in MODULES
        and _package_of(target) == pkg
        and target != pkg
        and not _private_parts(target[len(pkg):])
    ]
    assert not bad, f"private module {name} imports public modules of {pkg}: {bad}"


@pytest.mark.parametrize("package", sorted(n for n in MODULES if _is_package(n)))
def test_no_exported_name_is_also_a_submodule(package):
    """A lazily exported name never equals a submodule's name (importing the submodule would shadow it)."""
    import importlib
    import pkgutil

    mod = importlib.import_module(package)
    subs = {info.name for info in pkgutil.iter_modules(mod.__path__)}
    clash = subs & set(getattr(mod, "__all__", ()))
    assert not clash, f"{package} exports {sorted(clash)}, which are also submodules"


def test_no_import_circle():
    """No module imports (at module level or inside functions, ``TYPE_CHECKING`` ones included) form a circle."""
    graph = {name: {t for _, t, _ in _imports(name) if t in MODULES and t != name
                    and not name.startswith(t + ".")}  # a package's own parents are imported anyway
             for name in MODULES}
    state: dict[str, int] = {}
    circles: list[list[str]] = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                circles.append(path[path.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for name in sorted(MODULES):
        if name not in state:
            visit(name, [name])
    assert not circles, f"import circles: {[' -> '.join(c) for c in circles[:5]]}"


def test_no_type_checking_imports():
    """Annotations name real imports: no ``if TYPE_CHECKING:`` block hides an import circle."""
    users = [name for name, path in MODULES.items() if "TYPE_CHECKING" in path.read_text(encoding="utf-8")]
    assert not users, f"modules with TYPE_CHECKING imports: {users}"
