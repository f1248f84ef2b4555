"""The README's library example runs as a script (it spawns sweep workers, so it needs its main guard)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_library_example_runs_as_a_script(tmp_path):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    code = re.search(r"## Library\n\n```python\n(.*?)```", text, re.S).group(1)
    script = tmp_path / "example.py"
    script.write_text(code, encoding="utf-8")
    env = dict(os.environ, MPLBACKEND="Agg")
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr[-2000:]
    assert "InteractionResult(" in run.stdout
    assert (tmp_path / "spectrum.csv").read_text().startswith("# ")


def test_readme_commands_name_the_test_and_run_commands():
    """The README starts with the two set-up commands (run the default case; run the tests)."""
    head = (ROOT / "README.md").read_text(encoding="utf-8").split("```", 2)[1]
    assert "fourail run" in head and "pytest" in head
