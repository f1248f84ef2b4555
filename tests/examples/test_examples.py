"""Every script in ``examples/`` runs and writes its figures, and the figures follow the project's figure style.

Each example runs in a fresh interpreter (``MPLBACKEND=Agg``) in a scratch
copy of ``examples/`` with ``FOURAIL_EXAMPLES_QUICK=1`` (the reduced settings
each long example describes), through `run_example`, which checks every
figure saved with `fourail.plotting.save` (`tests.figure_checks`: x and y
labels with a unit in brackets, no overlapping tick labels, no title, label
or legend cut off by the figure's edge) and writes the PNG from the rendering
the checks drew. The site build runs the same scripts
again for the gallery (sphinx-gallery).
"""

from __future__ import annotations

import ast
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
SCRIPTS = sorted(EXAMPLES.glob("plot_*.py"))
RUNNER = Path(__file__).with_name("run_example.py")

#: The tasks the gallery must cover: example -> the public names it must use for it.
TASKS = {
    "plot_default_case.py": ["load_case", "fourail.solve("],
    "plot_case_file.py": ["load_case", "soft_pad_track.toml"],
    "plot_measured_roughness.py": ["read_profile_csv", "Profile.from_samples"],
    "plot_speed_sweep.py": ["fourail.sweep(", "plot_sweep"],
    "plot_effective_roughness.py": ["fourail.compute_bands("],
    "plot_locomotive.py": ["paper_locomotive"],
    "plot_time_domain_hertz.py": ["fourail.simulate(", 'contact="hertz"', "fourail.cross_check("],
    "plot_decay_rate.py": ["fourail.compute_decay_rates("],
    "plot_passby.py": ["fourail.compute_passby("],
    "plot_study.py": ["fourail.study"],
    "plot_roughness_growth.py": ["fourail.compute_growth_rates(", "fourail.evolve_roughness("],
    "plot_rolling_noise.py": ["fourail.compute_noise(", "plot_transfer_functions"],
    "plot_hanging_sleeper.py": ["fourail.compute_decay_rates(", "fourail.simulate(", "supercell", "fourail.solve(",
                                "fourail.compute_passby("],
}


def test_the_gallery_covers_the_tasks():
    """At least eight examples; each task of the list has its script, using the library's names for it."""
    names = {p.name for p in SCRIPTS}
    assert len(names) >= 8
    assert set(TASKS) <= names, sorted(set(TASKS) - names)
    for name, needles in TASKS.items():
        text = (EXAMPLES / name).read_text(encoding="utf-8")
        for needle in needles:
            assert needle in text, f"{name} does not use {needle}"


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_example_has_a_gallery_header_and_uses_public_names(script):
    """A title in the module docstring (sphinx-gallery); no private name of fourail imported or used."""
    tree = ast.parse(script.read_text(encoding="utf-8"))
    doc = ast.get_docstring(tree)
    assert doc, f"{script.name}: no module docstring"
    lines = doc.strip().splitlines()
    assert len(lines) > 2 and set(lines[1]) == {"="} and len(lines[1]) >= len(lines[0]), \
        f"{script.name}: the docstring must start with a title underlined by '='"
    if "FOURAIL_EXAMPLES_QUICK" in script.read_text(encoding="utf-8"):
        assert "FOURAIL_EXAMPLES_QUICK=1" in doc, f"{script.name}: reduced settings not described in its text"
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("fourail"):
            parts = node.module.split(".") + [a.name for a in node.names]
            assert not any(p.startswith("_") for p in parts), f"{script.name}: imports a private name {parts}"
        if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
            pytest.fail(f"{script.name}: uses the private attribute {node.attr}")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every example run once, in one interpreter, in a scratch copy of ``examples/``: the runner's report."""
    work = tmp_path_factory.mktemp("gallery") / "examples"
    shutil.copytree(EXAMPLES, work, ignore=shutil.ignore_patterns("__pycache__"))
    report = work.parent / "report.json"
    env = dict(os.environ, MPLBACKEND="Agg", FOURAIL_EXAMPLES_QUICK="1", OMP_NUM_THREADS="1",
               OPENBLAS_NUM_THREADS="1")
    run = subprocess.run([sys.executable, str(RUNNER), str(report), *(str(work / p.name) for p in SCRIPTS)],
                         cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    return work, json.loads(report.read_text())


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_example_runs_and_writes_figures_in_the_project_style(script, runs):
    work, report = runs
    found = report[script.name]
    assert found["error"] is None, found["error"][-3000:]
    figures = found["figures"]
    assert figures, f"{script.name} saved no figure with fourail.plotting.save"
    for name, problems in figures.items():
        assert (work / name).stat().st_size > 2_000, f"{script.name}: {name} missing or empty"
        assert not problems, f"{script.name}: {name}: {problems}"
    if script.name == "plot_time_domain_hertz.py":  # the linear solution at 120 um says it is not valid
        assert "ContactLossWarning" in found["warnings"]


def test_examples_write_nothing_into_the_repository(runs):
    """The scripts write to their working folder only (the site build runs them in a copy as well)."""
    work, _ = runs
    written = {p.name for p in work.iterdir()} - {p.name for p in EXAMPLES.iterdir()}
    assert written, "the examples wrote no file into their working folder"
    assert not {p.name for p in EXAMPLES.iterdir() if p.suffix in (".png", ".csv", ".nc")}
