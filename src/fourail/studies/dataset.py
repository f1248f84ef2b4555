"""The study's `xarray.Dataset` and its netCDF (h5netcdf) and zarr files.

One dimension per swept key (``"zip"``: one ``point``), then the outputs' own; ``status`` 1 solved, -1 failed.
netCDF stores complex ``x`` as ``x_real``, ``x_imag``; files appear only when complete. Layout: ``docs/scaling.md``.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from ..errors import InputError
from .outputs import StudyShape, get_output, variables_of
from .spec import KEY_UNITS, StudySpec, label

__all__ = ["build_dataset", "write_study", "open_study", "study_format", "CONVENTIONS"]

CONVENTIONS = ("SI units; time factor exp(+i omega t); wheel/rail force positive downwards (compressive), "
               "roughness positive upwards; x = 0 on a sleeper; harmonic amplitudes single-sided 2|P|; "
               "levels dB of the rms (force re 1 N, roughness re 1 um)")


def _coord_values(values: Sequence[Any]) -> np.ndarray:
    labels = [label(v) for v in values]
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in labels):
        return np.asarray(labels, dtype=float if any(isinstance(v, float) for v in labels) else np.int64)
    return np.asarray([str(v) for v in labels], dtype=str)


def _sweep_coords(spec: StudySpec) -> tuple[tuple[str, ...], dict[str, Any]]:
    from xarray import Variable

    coords = {}
    if not spec.sweep:
        return ("point",), {"point": Variable(("point",), np.array([0]), {"long_name": "the base case"})}
    if spec.mode == "zip":
        dims = ("point",)
        coords["point"] = Variable(dims, np.arange(spec.shape[0]), {"long_name": "point of the zipped sweep"})
        for key, vals in spec.sweep:
            coords[key] = Variable(dims, _coord_values(vals), {"units": KEY_UNITS.get(key, ""), "case_key": key})
        return dims, coords
    dims = spec.keys
    for key, vals in spec.sweep:
        coords[key] = Variable((key,), _coord_values(vals), {"units": KEY_UNITS.get(key, ""), "case_key": key})
    return dims, coords


def build_dataset(spec: StudySpec, shape: StudyShape, values: Mapping[str, np.ndarray], status: np.ndarray,
                  errors: Sequence[str], warnings: Sequence[str] | None = None, *,
                  case: Mapping[str, Any] | None = None, issued: Sequence[str] = ()) -> Any:
    """Assemble the Dataset from flat per-point arrays.

    Its attributes: ``title``, ``fourail_version``, ``conventions``, ``study`` (the study as JSON), ``base_case``
    (its base tables as given), ``case`` (`case`, JSON), ``warnings`` (`issued` as a JSON list of
    ``{"category", "message"}``), ``sweep_mode``, ``outputs``, ``source``.

    Parameters
    ----------
    spec : StudySpec
    shape : StudyShape (output dimension sizes)
    values : mapping
        Variable name -> array ``(points, *own dims)``, points in flat C order of ``spec.shape``.
    status : numpy.ndarray
        ``(points,)``: 1 solved, -1 failed.
    errors, warnings : sequence of str
        Per point the error message and the fourail warnings (``Category: message`` lines); ``""``: none.
    case : mapping, optional
        The resolved case of the first point (`fourail.io.Case.spec`; the others differ by their swept keys).
    issued : sequence of str
        The warnings of the study as a whole (`fourail.errors.WarningMessage` or plain strings).

    Returns
    -------
    xarray.Dataset
    """
    import xarray as xr

    from .. import __version__

    dims, coords = _sweep_coords(spec)
    grid = spec.shape
    for name in spec.outputs:
        for dim, (vals, attrs) in get_output(name).coords(shape).items():
            coords[dim] = xr.Variable((dim,), np.asarray(vals), dict(attrs))
    data = {}
    for name, var in variables_of(spec.outputs, shape).items():
        arr = np.asarray(values[name]).reshape(grid + np.asarray(values[name]).shape[1:])
        data[name] = xr.Variable(dims + var.dims, arr.astype(var.dtype),
                                 {"units": var.units, "long_name": var.description})
    data["status"] = xr.Variable(dims, np.asarray(status, dtype=np.int8).reshape(grid),
                                 {"units": "1", "long_name": "1: solved, -1: failed (see error), 0: not computed"})
    data["error"] = xr.Variable(dims, np.asarray(list(errors), dtype=object).reshape(grid),
                                {"long_name": "error message of a failed point"})
    noted = [""] * len(errors) if warnings is None else list(warnings)
    data["warnings"] = xr.Variable(dims, np.asarray(noted, dtype=object).reshape(grid),
                                   {"long_name": "fourail warnings of the point (Category: message, one per line)"})
    attrs = {"title": spec.title, "fourail_version": __version__, "conventions": CONVENTIONS,
             "study": json.dumps(spec.to_dict(), sort_keys=True), "base_case": json.dumps(spec.base, sort_keys=True),
             "sweep_mode": spec.mode, "outputs": ",".join(spec.outputs), "source": "fourail study"}
    if case is not None:
        from ..export import jsonable

        attrs["case"] = json.dumps(jsonable(case), allow_nan=False)
    attrs["warnings"] = _warnings_attr([], issued)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def _warnings_attr(text: Any, more: Sequence[str]) -> str:
    """The ``warnings`` attribute: the JSON list `text` (or list) with `more` added, each message once."""
    from ..errors import merged_warnings, warnings_json

    old = json.loads(text) if isinstance(text, str) and text else list(text or [])
    return json.dumps(warnings_json(merged_warnings(old, more)))


def study_format(path: str | os.PathLike) -> str:
    """``"netcdf"`` for ``.nc``, ``"zarr"`` for ``.zarr`` (`InputError` for any other suffix).

    Parameters
    ----------
    path : path-like (output file name)

    Returns
    -------
    str
    """
    suffix = Path(path).suffix.lower()
    if suffix in (".nc", ".nc4", ".netcdf"):
        return "netcdf"
    if suffix == ".zarr":
        return "zarr"
    raise InputError(f"--out must end in .nc (netCDF) or .zarr, got {str(path)!r}")


def _split_complex(ds: Any) -> Any:
    out = ds.copy()
    for name in list(ds.data_vars):
        if np.iscomplexobj(ds[name].values):
            v = ds[name]
            for part, arr in (("real", v.real), ("imag", v.imag)):
                out[f"{name}_{part}"] = arr.assign_attrs({**v.attrs, "complex_part": part, "complex_of": name})
            out = out.drop_vars(name)
    return out


def _join_complex(ds: Any) -> Any:
    import xarray as xr

    out = ds
    for name in list(ds.data_vars):
        if ds[name].attrs.get("complex_part") == "real":
            base = ds[name].attrs["complex_of"]
            attrs = {k: v for k, v in ds[name].attrs.items() if k not in ("complex_part", "complex_of")}
            data = ds[name].values + 1j * ds[f"{base}_imag"].values
            joined = xr.Variable(ds[name].dims, data, attrs)
            out = out.drop_vars([name, f"{base}_imag"]).assign({base: joined})
    return out


def _replace(tmp: Path, path: Path) -> None:
    """Move a finished temporary file or folder onto `path`, the old one removed only after."""
    if path.is_dir() and not path.is_symlink():
        old = path.with_name(path.name + ".old")
        shutil.rmtree(old, ignore_errors=True)
        os.replace(path, old)
        os.replace(tmp, path)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(tmp, path)


def write_study(ds: Any, path: str | os.PathLike, *, command: str | None = None, warnings: Sequence[str] = ()) -> Path:
    """Write a study Dataset to netCDF (``.nc``, h5netcdf) or zarr (``.zarr``, consolidated), atomically.

    The file's attributes are the Dataset's, with the ``command`` line and `warnings` added to its
    ``warnings`` (JSON list of ``{"category", "message"}``).

    Parameters
    ----------
    ds : xarray.Dataset (from `build_dataset` or `fourail.study`)
    path : path-like
        Target file (``.nc``) or folder (``.zarr``).
    command : str, optional (the command line, recorded as the ``command`` attribute)
    warnings : sequence of str
        Further warnings to record (``fourail study`` gives every one it printed).

    Returns
    -------
    Path
    """
    path = Path(path)
    fmt = study_format(path)
    attrs = dict(ds.attrs)
    if command:
        attrs["command"] = " ".join(str(command).splitlines())
    attrs["warnings"] = _warnings_attr(attrs.get("warnings", ""), warnings)
    ds = ds.assign_attrs(attrs)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.writing")
    shutil.rmtree(tmp, ignore_errors=True) if tmp.is_dir() else tmp.unlink(missing_ok=True)
    try:
        if fmt == "netcdf":
            _split_complex(ds).to_netcdf(tmp, engine="h5netcdf")
        else:
            import warnings as _warnings

            with _warnings.catch_warnings():
                # zarr's note that consolidated metadata is an extension of format 3; xarray reads it
                _warnings.filterwarnings("ignore", message="Consolidated metadata", category=UserWarning)
                ds.to_zarr(tmp, mode="w", consolidated=True, zarr_format=3)
        _replace(tmp, path)
    finally:
        if tmp.is_dir():
            shutil.rmtree(tmp, ignore_errors=True)
        elif tmp.exists():
            tmp.unlink()
    return path


def open_study(path: str | os.PathLike) -> Any:
    """Read a study file written by `write_study` into memory (complex variables rejoined).

    Parameters
    ----------
    path : path-like (a ``.nc`` file or ``.zarr`` folder)

    Returns
    -------
    xarray.Dataset
    """
    import xarray as xr

    path = Path(path)
    if not path.exists():
        raise InputError(f"study file not found: {path}")
    if study_format(path) == "netcdf":
        with xr.open_dataset(path, engine="h5netcdf") as ds:
            return _join_complex(ds.load())
    with xr.open_zarr(path) as ds:  # consolidated metadata (a store without it is read with a warning)
        return ds.load()
