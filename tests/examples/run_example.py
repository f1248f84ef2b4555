"""Run example scripts and record every figure they save (``python run_example.py REPORT SCRIPT...``).

Used by `test_examples` in one fresh interpreter for all examples
(``MPLBACKEND=Agg``; one import of numpy, scipy and matplotlib instead of one
per example). Each script runs as ``__main__`` in its own namespace, with its
own folder (a scratch copy of ``examples/``) as working folder, and with the
warning filters restored after it. `fourail.plotting.save` is wrapped by
`tests.figure_checks.recording_saves`, so every figure is checked for
unit-labelled axes, overlapping tick labels and clipped text just before it
is written (from the rendering the checks drew, `write_rendered`). The report (JSON) gives per script its PNG files with their
problems, the `FourailWarning` categories issued, the CPU seconds, and the
traceback if it failed.
"""

from __future__ import annotations

import json
import os
import runpy
import sys
import time
import traceback
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def write_rendered(fig, path, dpi: int = 150) -> Path:
    """Write the figure's last rendering (the one the checks drew) as PNG, and close it.

    Stands in for the drawing inside `fourail.plotting.save` during the runs,
    which would render every figure a second time; the library's own `save`
    is tested with the command line's figures.

    Parameters
    ----------
    fig : matplotlib Figure, Axes or array of Axes
        What to save (an Axes stands for its figure).
    path : str or Path
        The PNG file.
    dpi : int
        Unused (the rendering has the figure's own resolution).

    Returns
    -------
    Path
    """
    import matplotlib.image
    import matplotlib.pyplot as plt
    import numpy as np

    if isinstance(fig, (list, tuple, np.ndarray)):
        fig = np.ravel(fig)[0]
    fig = fig if hasattr(fig, "savefig") else fig.figure
    matplotlib.image.imsave(path, np.asarray(fig.canvas.buffer_rgba()))
    plt.close(fig)
    return Path(path)


def run_one(script: str) -> dict:
    """Run `script`; what it saved, warned and cost.

    Parameters
    ----------
    script : str
        The example (its folder becomes the working folder).

    Returns
    -------
    dict
        ``figures`` {PNG name: problems}, ``warnings``, ``cpu_s``, ``error``.
    """
    import matplotlib.pyplot as plt
    import pytest

    from fourail.errors import FourailWarning
    from fourail.plotting import _style
    from tests.figure_checks import recording_saves

    out: dict = {"error": None}
    cwd, argv, path = os.getcwd(), sys.argv, list(sys.path)
    t0 = time.process_time()
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(_style, "save", write_rendered)  # wrapped by the checks below: one rendering per figure
        with recording_saves(mp) as found, warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            os.chdir(Path(script).parent)
            sys.argv = [script]
            try:
                runpy.run_path(script, run_name="__main__")
            except BaseException:  # noqa: BLE001 - reported per script, the others still run
                out["error"] = traceback.format_exc()
            finally:
                os.chdir(cwd)
                sys.argv, sys.path[:] = argv, path
                plt.close("all")
    out["cpu_s"] = time.process_time() - t0
    out["figures"] = dict(found)
    out["warnings"] = sorted({w.category.__name__ for w in caught if issubclass(w.category, FourailWarning)})
    return out


def main(report: str, scripts: list[str]) -> int:
    """Run every script; write the report.

    Parameters
    ----------
    report : str
        The JSON file written: ``{script name: run_one(script)}``.
    scripts : list of str
        The examples.

    Returns
    -------
    int
        Exit status 0.
    """
    sys.path.insert(0, str(ROOT))
    results = {Path(s).name: run_one(s) for s in scripts}
    Path(report).write_text(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
