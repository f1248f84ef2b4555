"""Every public name of fourail has its page in the API reference, and every page of ``docs/`` is in the site.

The API pages (``docs/api/*.rst``) list names in ``autosummary`` directives;
those with ``:toctree:`` get a generated page. Checked here, without building
the site (the site build itself runs with warnings as errors in CI):

- each package or module the reference covers lists exactly its ``__all__``
  (a new public name without a page fails, so does a page of a removed name);
- every name ``import fourail`` exports is in the table of top-level names,
  as the very object documented in its package;
- every public package or module directly below ``fourail`` has a page, or is
  one of the few named here with the reason it has none;
- every Markdown page in ``docs/`` is named in a toctree of ``docs/index.md``;
- the site build command of the README is the one CI runs;
- the code of the quickstart page runs as written.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import re
import subprocess
import sys
from pathlib import Path

import pytest

import fourail

ROOT = Path(__file__).resolve().parents[1]
API = ROOT / "docs" / "api"

#: Public modules directly below fourail without an API page, and why.
NO_PAGE = {
    "fourail.cli": "the command line, documented in docs/guide/commands.md and by --help",
    "fourail.arrays": "small array functions of the solver and receptances, no __all__",
    "fourail.lazy": "the lazy-export machinery of the package __init__ modules",
}


def _autosummaries(path: Path) -> list[tuple[str, bool, str]]:
    """``(current module, has toctree, name)`` of every entry of every autosummary in an rst file."""
    out = []
    module = ""
    lines = path.read_text(encoding="utf-8").splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        m = re.match(r"\.\. currentmodule:: (\S+)", line)
        if m:
            module = m.group(1)
        if line.startswith(".. autosummary::"):
            toctree = False
            i += 1
            while i < len(lines) and (not lines[i].strip() or lines[i].startswith("   ")):
                entry = lines[i].strip()
                if entry.startswith(":toctree:"):
                    toctree = True
                elif entry and not entry.startswith(":"):
                    out.append((module, toctree, entry.lstrip("~")))
                i += 1
            continue
        i += 1
    return out


def _package_pages() -> list[str]:
    """The modules with a page: the toctree of ``docs/api/index.rst``."""
    text = (API / "index.rst").read_text(encoding="utf-8")
    block = text.split(".. toctree::", 1)[1]
    return [f"fourail.{ln.strip()}" for ln in block.splitlines()[1:]
            if ln.startswith("   ") and ln.strip() and not ln.strip().startswith(":")]


PAGES = _package_pages()


@pytest.mark.parametrize("module", PAGES)
def test_each_package_page_lists_exactly_its_public_names(module):
    page = API / f"{module.split('.', 1)[1]}.rst"
    entries = _autosummaries(page)
    listed = [name for mod, toctree, name in entries if toctree and mod == module]
    assert all(mod == module and toctree for mod, toctree, _ in entries), f"{page.name}: entries outside {module}"
    exported = list(importlib.import_module(module).__all__)
    missing = sorted(set(exported) - set(listed))
    stale = sorted(set(listed) - set(exported))
    assert not missing, f"{module}: public names without a page in {page.name}: {missing}"
    assert not stale, f"{page.name} lists names {module} does not export: {stale}"
    assert len(listed) == len(set(listed)), f"{page.name}: a name listed twice"


def test_every_top_level_name_is_in_the_table_as_the_documented_object():
    entries = _autosummaries(API / "index.rst")
    by_name = {name.rsplit(".", 1)[1]: name for _, _, name in entries}
    documented = {f"{mod}.{name}" for page in PAGES for mod, toc, name in _autosummaries(
        API / f"{page.split('.', 1)[1]}.rst") if toc}
    names = [n for n in fourail.__all__ if n != "__version__"]
    assert sorted(by_name) == sorted(names), "the table of top-level names differs from fourail.__all__"
    for name in names:
        full = by_name[name]
        assert full in documented, f"fourail.{name} is listed as {full}, which has no page"
        module, attr = full.rsplit(".", 1)
        assert getattr(importlib.import_module(module), attr) is getattr(fourail, name), \
            f"fourail.{name} is not the object documented as {full}"


def test_every_public_module_below_fourail_has_a_page_or_a_reason():
    public = {f"fourail.{m.name}" for m in pkgutil.iter_modules(fourail.__path__) if not m.name.startswith("_")}
    without = public - set(PAGES) - set(NO_PAGE)
    assert not without, f"public modules without an API page: {sorted(without)}"
    assert set(NO_PAGE) <= public and not set(NO_PAGE) & set(PAGES)


def test_every_markdown_page_is_in_the_site():
    """A page in no toctree would fail the site build; say so here first, by name."""
    index = (ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    listed = set()
    for block in re.findall(r"```\{toctree\}\n(.*?)```", index, re.S):
        listed |= {ln.strip() for ln in block.splitlines() if ln.strip() and not ln.startswith(":")}
    pages = {p.relative_to(ROOT / "docs").with_suffix("").as_posix()
             for p in (ROOT / "docs").rglob("*.md") if "_build" not in p.parts and p.name != "index.md"}
    assert pages <= listed, f"pages in no toctree of docs/index.md: {sorted(pages - listed)}"


def test_ci_builds_the_site_with_the_readme_command():
    """The README's one build command (warnings as errors) is what CI runs after the tests."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Documentation", 1)[1]
    command = re.search(r"```sh\n(.*?)\n```", section, re.S).group(1).strip()
    assert "sphinx-build -W" in command and "docs docs/_build/html" in command
    assert command in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "/docs/_build/" in (ROOT / ".gitignore").read_text(encoding="utf-8")


def test_the_quickstart_code_runs_on_its_case_file(tmp_path):
    """The first case in five minutes: its case file and its two Python blocks, as written on the page."""
    text = (ROOT / "docs" / "guide" / "quickstart.md").read_text(encoding="utf-8")
    (tmp_path / "case.toml").write_text(re.search(r"```toml\n(.*?)```", text, re.S).group(1), encoding="utf-8")
    code = "\n".join(re.findall(r"```python\n(.*?)```", text, re.S)) + "\nprint(rough)\n"
    env = dict(os.environ, MPLBACKEND="Agg", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.count("InteractionResult(1 wheel(s), 40 m/s, N = 2, K = 50") == 2  # L/lambda = 7.5: N = 2
    assert "frequency_hz=500.0" in run.stdout and (tmp_path / "history.png").stat().st_size > 10_000
    assert (tmp_path / "spectrum.csv").read_text(encoding="utf-8").startswith("# ")


def test_the_library_guide_snippets_run(tmp_path):
    """Every Python block of the library guide runs as written, each in a fresh interpreter."""
    text = (ROOT / "docs" / "guide" / "library.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 8
    env = dict(os.environ, MPLBACKEND="Agg", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
    for i, code in enumerate(blocks):
        run = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                             timeout=300)
        assert run.returncode == 0, f"block {i}:\n{code}\n{run.stderr[-2000:]}"
