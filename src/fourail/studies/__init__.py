"""Parameter studies: any case key swept, labelled results (xarray), netCDF/zarr files, any executor.

`study` (also ``fourail.study``) runs a base case over swept dotted case keys into an `xarray.Dataset`;
`load_study` reads a study file, `run_study` runs a checked `StudySpec` (resumable with ``checkpoint=``),
`write_study` / `open_study` write and read ``.nc`` and ``.zarr`` files; outputs are a registry
(`available_outputs`, `register_output`). The extra ``fourail[study]`` (xarray, h5netcdf, zarr, dask,
threadpoolctl) is imported only when a study runs. Guide: ``docs/scaling.md``.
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
