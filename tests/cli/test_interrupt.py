"""Ctrl-C: one line saying what was kept and how to continue, exit status 130, no traceback."""

from __future__ import annotations

import pytest

import fourail.reproduce
import fourail.studies.run
from fourail.cli import main

STUDY = """outputs = ["force_bands"]
[base.solver]
harmonics = 6
[sweep]
"motion.speed" = [30.0, 40.0]
"""


def _interrupt(*args, **kwargs):
    raise KeyboardInterrupt


def _one_line(err: str) -> str:
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


@pytest.mark.parametrize("suffix", [".nc", ".zarr"])
def test_interrupted_study_names_its_checkpoint_and_the_resume_command(tmp_path, capsys, monkeypatch, suffix):
    pytest.importorskip("xarray")
    monkeypatch.setattr(fourail.studies.run, "run_study", _interrupt)
    (tmp_path / "study.toml").write_text(STUDY, encoding="utf-8")
    out = tmp_path / f"s{suffix}"
    argv = ["study", str(tmp_path / "study.toml"), "--jobs", "1", "--no-progress", "--out", str(out)]
    assert main(argv) == 130
    cap = capsys.readouterr()
    line = _one_line(cap.err.replace(cap.err.splitlines()[0] + "\n", "", 1))  # after the study's status line
    assert line == (f"fourail: interrupted; the finished points are kept in {out}.partial; continue with: "
                    f"fourail {' '.join(argv)} --resume")
    # interrupted again while resuming: the same command continues
    assert main([*argv, "--resume"]) == 130
    assert capsys.readouterr().err.rstrip().endswith(f"continue with: fourail {' '.join(argv)} --resume")


def test_interrupted_study_without_out_says_how_to_keep_points(tmp_path, capsys, monkeypatch):
    pytest.importorskip("xarray")
    monkeypatch.setattr(fourail.studies.run, "run_study", _interrupt)
    (tmp_path / "study.toml").write_text(STUDY, encoding="utf-8")
    assert main(["study", str(tmp_path / "study.toml"), "--jobs", "1", "--no-progress"]) == 130
    line = capsys.readouterr().err.splitlines()[-1]
    assert line.startswith("fourail: interrupted; no point was kept") and "--out FILE.nc" in line
    assert "--resume" in line


def test_interrupted_reproduce_names_the_targets_written_and_the_rest(tmp_path, capsys, monkeypatch):
    out = tmp_path / "r"

    def two_then_interrupt(folder, targets, settings, **kwargs):
        folder.mkdir(parents=True, exist_ok=True)
        for name in targets[:2]:
            (folder / f"{name}.csv").write_text("")
            (folder / f"{name}.png").write_bytes(b"")
        (folder / f"{targets[2]}.csv").write_text("")  # its figure not yet drawn: not finished
        raise KeyboardInterrupt

    monkeypatch.setattr(fourail.reproduce, "reproduce", two_then_interrupt)
    assert main(["reproduce", "--quick", "--only", "fig2,fig3,fig4,table2", "--out", str(out)]) == 130
    line = _one_line(capsys.readouterr().err)
    assert line == (f"fourail: interrupted; fig02, fig03 written to {out}; the rest with: "
                    f"fourail reproduce --quick --out {out} --only fig04,table2")
    assert main(["reproduce", "--quick", "--out", str(out)]) == 130
    line = _one_line(capsys.readouterr().err)
    assert line.startswith("fourail: interrupted; fig02, fig03 written") and "--only fig04,fig05," in line
    assert line.endswith(",validation (validation computes every figure's numbers again)")


def test_other_commands_say_interrupted(tmp_path, capsys, monkeypatch):
    import fourail.workflows

    monkeypatch.setattr(fourail.workflows, "solve", _interrupt)
    assert main(["run"]) == 130
    assert _one_line(capsys.readouterr().err) == "fourail: interrupted"
