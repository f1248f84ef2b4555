"""Parameter studies: any case key swept, labelled results (xarray), netCDF/zarr files, any executor.

`study` (``fourail.study``) runs a base case over swept dotted keys into an `xarray.Dataset`; `load_study`,
`run_study`, `write_study` and `open_study` are its parts. Needs ``fourail[study]``. Guide: ``docs/scaling.md``.
"""

from __future__ import annotations

from ..lazy import lazy_exports

#: Public name -> submodule that defines it (imported on first use).
_EXPORTS = {
    "study": "run",
    "run_study": "run",
    "IncompleteStudy": "run",
    "StudySpec": "spec",
    "load_study": "spec",
    "study_from_mapping": "spec",
    "sweep_values": "spec",
    "Output": "outputs",
    "Variable": "outputs",
    "register_output": "outputs",
    "available_outputs": "outputs",
    "build_dataset": "dataset",
    "write_study": "dataset",
    "open_study": "dataset",
}

__all__ = sorted(_EXPORTS)

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
