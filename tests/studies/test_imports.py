"""The study dependencies stay out of ``import fourail`` and of the other commands."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

SRC = str(Path(__file__).resolve().parents[2] / "src")


def test_study_dependencies_are_not_imported_by_the_rest():
    code = (
        "import sys, fourail, fourail.cli, fourail.studies\n"
        "fourail.cli.build_parser(); fourail.load_case(); fourail.study\n"
        "from fourail.studies.spec import study_from_mapping\n"
        "study_from_mapping({'sweep': {'motion.speed': [40.0]}}).cases()\n"
        "bad = [m for m in ('xarray', 'dask', 'distributed', 'zarr', 'h5netcdf', 'h5py', 'threadpoolctl')"
        " if m in sys.modules]\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": SRC, "PATH": "/usr/bin:/bin"})
    assert out.stdout.strip() == ""
