"""Helpers shared by the sub-commands: parsing lists, JSON output, status lines, atomic output folders."""

from __future__ import annotations

import json
import math
import os
import shutil
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from ..validation import InputError


def parse_floats(name: str, text: str) -> np.ndarray:
    """``"1,2.5,3"`` -> array; a clear error naming the option otherwise.

    Parameters
    ----------
    name : str
        The option (for the error message).
    text : str
        Comma-separated numbers.

    Returns
    -------
    numpy.ndarray
    """
    try:
        vals = np.array([float(v) for v in text.split(",") if v.strip() != ""])
    except ValueError:
        raise InputError(f"{name} must be comma-separated numbers, got {text!r}") from None
    if vals.size == 0:
        raise InputError(f"{name} needs at least one value")
    if not np.all(np.isfinite(vals)):
        raise InputError(f"{name} must be finite numbers, got {text!r}")
    return vals


def parse_orders(text: str) -> np.ndarray:
    """``"-3:3"`` (inclusive range) or ``"0,1,5"`` -> integer array.

    Parameters
    ----------
    text : str
        The ``--orders`` value.

    Returns
    -------
    numpy.ndarray
    """
    try:
        if ":" in text:
            a, b = text.split(":")
            lo, hi = int(a), int(b)
            if hi < lo:
                raise ValueError
            return np.arange(lo, hi + 1)
        return np.array([int(v) for v in text.split(",") if v.strip() != ""])
    except ValueError:
        raise InputError(f"--orders must be a range like -3:3 or integers like 0,1,2, got {text!r}") from None


def frequency_grid(args) -> np.ndarray:
    """Frequencies [Hz] from ``--frequencies`` or ``--fmin/--fmax/--points`` (log-spaced).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options.

    Returns
    -------
    numpy.ndarray
    """
    if args.frequencies is not None:
        return parse_floats("--frequencies", args.frequencies)
    fmin, fmax, n = args.fmin, args.fmax, args.points
    if not (math.isfinite(fmin) and math.isfinite(fmax) and 0 < fmin < fmax):
        raise InputError(f"--fmin/--fmax must satisfy 0 < fmin < fmax, got {fmin:g}, {fmax:g}")
    if n < 2:
        raise InputError(f"--points must be >= 2, got {n}")
    return np.geomspace(fmin, fmax, n)


def print_json(obj: Any) -> None:
    """Pure JSON on stdout at full double precision.

    Parameters
    ----------
    obj : any
        JSON-ready value (no NaN or infinity).
    """
    sys.stdout.write(json.dumps(obj, indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


def warn(message: str) -> None:
    """``fourail: warning: <message>`` on standard error.

    Parameters
    ----------
    message : str
        The warning.
    """
    print(f"fourail: warning: {message}", file=sys.stderr)


def progress(message: str) -> None:
    """A one-line status message on standard error (standard output may carry JSON).

    Progress bars of long library calls are `fourail.progress`; this is for
    the messages between the steps of a command.

    Parameters
    ----------
    message : str
        The message.
    """
    print(message, file=sys.stderr, flush=True)


def _cannot_write(option: str, path: Path, exc: OSError) -> InputError:
    """The one-line error of an output that cannot be written."""
    return InputError(f"{option} {path}: cannot write there ({exc.strerror or exc}); choose a writable folder")


def check_output_file(option: str, path: str | os.PathLike) -> Path:
    """Check, before any computation, that a file can be written at `path`.

    Parameters
    ----------
    option : str
        The option naming the file (for the message), e.g. ``"--plot"``.
    path : path-like
        The file to be written.

    Returns
    -------
    Path

    Raises
    ------
    InputError
        If its folder does not exist or is not writable, or `path` is a folder.
    """
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise InputError(f"{option} {path} is a folder; give a file name")
    if not folder.is_dir():
        raise InputError(f"{option} {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        raise InputError(f"{option} {path}: not writable; choose a writable folder")
    return path


@contextmanager
def atomic_file(option: str, path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary file name that replaces `path` only if the block succeeds.

    Parameters
    ----------
    option : str
        The option naming the file (for messages).
    path : path-like
        The file to be written (its folder must exist).

    Yields
    ------
    Path
        The temporary file: the name of `path` in a temporary folder next to
        it (same filesystem).
    """
    path = check_output_file(option, path)
    try:
        folder = Path(tempfile.mkdtemp(prefix=".fourail-", dir=path.parent))
    except OSError as exc:
        raise _cannot_write(option, path, exc) from None
    tmp = folder / path.name
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
        folder.rmdir()


@contextmanager
def atomic_output(out: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary folder whose files move into `out` only if the block succeeds.

    The temporary folder is made inside `out` when it exists (so on the same
    filesystem even when `out` is a mount point) and next to it otherwise;
    nothing is left in `out` when the block fails or is interrupted.

    Parameters
    ----------
    out : path-like
        The output folder (made if needed).

    Yields
    ------
    Path
        The temporary folder.

    Raises
    ------
    InputError
        If `out` is a file or cannot be written.
    """
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} exists and is not a folder")
    try:
        if out.is_dir():
            tmp = Path(tempfile.mkdtemp(prefix=".fourail-", dir=out))
        else:
            parent = out.resolve().parent
            parent.mkdir(parents=True, exist_ok=True)
            tmp = Path(tempfile.mkdtemp(prefix=".fourail-", dir=parent))
    except OSError as exc:
        raise _cannot_write("--out", out, exc) from None
    try:
        yield tmp
        try:
            out.mkdir(parents=True, exist_ok=True)
            for f in tmp.iterdir():
                _move(f, out / f.name)
        except OSError as exc:
            raise _cannot_write("--out", out, exc) from None
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _move(src: Path, dst: Path) -> None:
    """``os.replace``, copying when `src` and `dst` are on different filesystems (EXDEV)."""
    import errno

    try:
        os.replace(src, dst)
    except OSError as exc:
        if exc.errno != errno.EXDEV:
            raise
        part = dst.with_name(f".{dst.name}.part")
        shutil.copy2(src, part)
        os.replace(part, dst)


#: Help text of the case argument of the commands.
CASE_HELP = "TOML case file, or a .json/.csv output of fourail that carries one"
#: Suffixes that make ``--out`` one file rather than a folder (the rule of every command).
FILE_SUFFIXES = (".json", ".csv", ".png", ".nc", ".zarr")
#: Temporary folders of `write_out` for one file: folder -> the one file name wanted.
_ONE_FILE: dict[Path, str] = {}


def wanted(folder: Path, name: str) -> bool:
    """Whether the file `name` is to be written into the `write_out` folder `folder`.

    With ``--out FILE.<suffix>`` only the command's file of that suffix is
    kept, so the others (e.g. figures) need not be drawn.

    Parameters
    ----------
    folder : Path
        The folder `write_out` yielded.
    name : str
        A file name of the command.

    Returns
    -------
    bool
    """
    return _ONE_FILE.get(folder, name) == name


def out_help(files: dict[str, str]) -> str:
    """The ``--out`` help text of a command writing `files` (primary file name per suffix).

    Parameters
    ----------
    files : dict of str to str
        Suffix (``".json"``, ...) to the file the command writes for it.

    Returns
    -------
    str
    """
    names = ", ".join(files.values())
    return (f"a folder (made if needed) for all the files ({names}, ...), or one file by its suffix: "
            f"{' '.join('FILE' + s for s in files)}")


def out_target(out: str | os.PathLike | None, files: dict[str, str], command: str,
               option: str = "--out") -> tuple[str, Path] | None:
    """Where ``--out`` writes: ``("dir", folder)`` or ``("file", path)``; checked before any computation.

    ``--out`` ending in one of `FILE_SUFFIXES` (and not an existing folder)
    names one file, which must be a suffix the command writes; anything
    else names a folder for all the command's files.

    Parameters
    ----------
    out : path-like or None
        The ``--out`` value.
    files : dict of str to str
        Suffix to the file the command writes for it.
    command : str
        The command (for the message).
    option : str
        The option (for the message).

    Returns
    -------
    tuple or None
        None without ``--out``.

    Raises
    ------
    InputError
        If the suffix is not one the command writes, or the file cannot be written.
    """
    if not out:
        return None
    path = Path(out)
    suffix = path.suffix.lower()
    if path.is_dir() or suffix not in FILE_SUFFIXES:
        if path.exists() and not path.is_dir():
            raise InputError(f"{option} {path} exists and is not a folder")
        return "dir", path
    if suffix not in files:
        raise InputError(f"{option} {path}: fourail {command} writes no {suffix} file; give a folder or a file "
                         f"ending in {', '.join(files)}")
    return "file", check_output_file(option, path)


@contextmanager
def write_out(out: str | os.PathLike | None, files: dict[str, str], command: str, *,
              case: Any = None, command_line: str | None = None, notes: Any = (),
              option: str = "--out") -> Iterator[Path | None]:
    """Yield a temporary folder for all the command's files; then put them where ``--out`` says.

    After the block every CSV and JSON file gets the resolved case, the
    fourail version and the command line (`fourail.export.stamp_case`);
    then the folder's files move into ``--out`` (a folder), or the one file
    of its suffix becomes ``--out`` (a file). Nothing is written if the
    block fails. Yields None (and writes nothing) without ``--out``.

    Parameters
    ----------
    out : path-like or None
        The ``--out`` value (see `out_target`).
    files : dict of str to str
        Suffix to the file the command writes for it.
    command : str
        The command (for messages).
    case : fourail.io.Case, optional
        Its resolved tables (`Case.spec`) go into the files.
    command_line : str, optional
        The command line, recorded in the files.
    notes : iterable of str
        Warnings to state in every CSV header (``# warning: ...``), e.g. a
        damping conversion.
    option : str
        The option (for messages).

    Yields
    ------
    Path or None
    """
    from ..export import stamp_case

    target = out_target(out, files, command, option)
    if target is None:
        yield None
        return
    kind, path = target
    spec = None if case is None else case.spec

    def stamp(folder: Path) -> None:
        for f in sorted(folder.iterdir()):
            stamp_case(f, spec, command_line, notes=notes)

    if kind == "dir":
        with atomic_output(path) as tmp:
            yield tmp
            stamp(tmp)
        return
    name = files[path.suffix.lower()]
    with atomic_file(option, path) as final:
        folder = final.parent / ".all"
        folder.mkdir()
        _ONE_FILE[folder] = name
        try:
            yield folder
            stamp(folder)
            _move(folder / name, final)
        finally:
            _ONE_FILE.pop(folder, None)
            shutil.rmtree(folder, ignore_errors=True)


def with_inputs(doc: dict[str, Any], case: Any = None, command_line: str | None = None) -> dict[str, Any]:
    """`doc` (a command's JSON document) with ``fourail_version``, ``command`` and ``case`` first.

    Parameters
    ----------
    doc : dict
        The document.
    case : fourail.io.Case, optional
        Its resolved tables (`Case.spec`) become ``case``.
    command_line : str, optional
        Becomes ``command``.

    Returns
    -------
    dict
    """
    from .. import __version__

    head = {"fourail_version": __version__, "command": command_line,
            "case": None if case is None else case.spec}
    head = {k: v for k, v in head.items() if v is not None}
    return head | {k: v for k, v in doc.items() if k not in head}
