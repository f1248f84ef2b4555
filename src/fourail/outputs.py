"""The files of a result: one folder of files, or the one file its suffix names, written atomically.

``write(out)`` of every workflow result takes a folder for all its files or a file name whose suffix
(``.json``, ``.csv``, ``.png``, ...) picks one; each file carries the version, command and resolved case.
"""

from __future__ import annotations

import errno
import json
import os
import re
import shutil
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, ClassVar, Iterator

from .errors import InputError

__all__ = ["Inputs", "Outputs", "FILE_SUFFIXES", "check_out", "check_output_file", "names_a_file", "write_out",
           "with_inputs", "write_json", "atomic_file"]

#: Suffixes of the files fourail writes (``out`` ending in one names that file rather than a folder).
FILE_SUFFIXES = (".json", ".csv", ".png", ".nc", ".zarr")
#: What a file type's suffix looks like (``.txt``, ``.h5``, ``.xlsx``): a letter, then letters or digits.
_FILE_TYPE = re.compile(r"\.[a-z][a-z0-9]{0,7}")


def names_a_file(out: str | os.PathLike) -> bool:
    """Whether `out` names one file by its suffix rather than a folder.

    A name ending in one of `FILE_SUFFIXES` or in any file type's suffix (``.txt``, ``.h5``) names a file,
    unless a folder of that name exists; a name without a suffix, or whose suffix is not a file type
    (``results.2024``), names a folder.

    Parameters
    ----------
    out : path-like

    Returns
    -------
    bool
    """
    path = Path(out)
    suffix = path.suffix.lower()
    return not path.is_dir() and (suffix in FILE_SUFFIXES or _FILE_TYPE.fullmatch(suffix) is not None)


@dataclass(frozen=True)
class Inputs:
    """What a result was computed from, carried into its files.

    Parameters
    ----------
    case : dict
        The resolved case-file tables (`fourail.io.Case.spec`).
    title : str
    notes : tuple of WarningMessage
        Warnings issued while reading the case (listed with the result's own).
    """

    case: dict
    title: str = ""
    notes: tuple = ()

    @classmethod
    def of(cls, case: Any, **tables: Any) -> Inputs:
        """The inputs of a case.

        Parameters
        ----------
        case : fourail.io.Case
        **tables
            Tables of the resolved case as the computation used them (e.g. ``wear``, ``timedomain`` with
            every setting filled in), added to or replacing those of ``case.spec``; ignored for a case
            without tables.

        Returns
        -------
        Inputs
        """
        spec = dict(case.spec)
        if spec:
            spec.update({k: v for k, v in tables.items() if v is not None})
        return cls(spec, case.title, tuple(case.notes))


class Outputs:
    """What the result containers of the workflows share: their JSON document and their files.

    A container sets `FILES` (suffix -> the file ``write`` makes for ``out = FILE.<suffix>``), `COMMAND`,
    ``inputs`` (`Inputs` or None), ``to_dict()``, ``warnings()`` and ``_write_files(folder, wanted)``, which
    writes every file whose name ``wanted`` accepts.
    """

    FILES: ClassVar[dict[str, str]] = {}
    COMMAND: ClassVar[str] = ""

    def _write_files(self, folder: Path, wanted: Callable[[str], bool]) -> None:
        raise NotImplementedError

    def _all_warnings(self, extra: Any = ()) -> list:
        """The case's warnings, the result's own, then `extra` (e.g. those a command printed), each once."""
        from .errors import merged_warnings

        inputs = getattr(self, "inputs", None)
        read = [] if inputs is None else list(inputs.notes)
        return merged_warnings(read, self.warnings(), extra)  # type: ignore[attr-defined]

    def _document_dict(self) -> dict[str, Any]:
        """The JSON document without the version, command and case (``document_dict`` where defined)."""
        made = getattr(self, "document_dict", None)
        return made() if made is not None else self.to_dict()  # type: ignore[attr-defined]

    def document(self, command: str | None = None, *, warnings: Any = ()) -> dict[str, Any]:
        """The JSON document of the result: ``fourail_version``, ``command``, ``case``, then `to_dict`.

        Its ``warnings`` list the case's, the result's own and `warnings`, each once.

        Parameters
        ----------
        command : str, optional (the command line to record)
        warnings : iterable of str
            Further warnings to list (``fourail <command>`` gives every one it printed).

        Returns
        -------
        dict
        """
        from .export import with_warnings

        inputs = getattr(self, "inputs", None)
        doc = with_inputs(self._document_dict(), None if inputs is None else inputs.case, command)
        return with_warnings(doc, self._all_warnings(warnings))

    def write(self, out: str | os.PathLike, *, command: str | None = None, warnings: Any = ()) -> Path:
        """Write the result's files into the folder `out`, or only the file `out` names by its suffix.

        Every file lists the case's warnings, the result's own and `warnings` (JSON ``warnings``, CSV
        ``# warning:`` header lines).

        Parameters
        ----------
        out : path-like
            A folder (made if needed), or a file ending in one of `FILES` (any other suffix: `InputError`).
        command : str, optional (the command line recorded in the files)
        warnings : iterable of str
            Further warnings to list, read when the files are complete (``fourail <command>`` gives the
            list of every one it printed, those issued while writing included).

        Returns
        -------
        Path
        """
        inputs = getattr(self, "inputs", None)
        with write_out(out, self.FILES, self.COMMAND, case=None if inputs is None else (inputs.case or None),
                       command_line=command, notes=lambda: self._all_warnings(warnings)) as folder:
            self._write_files(folder, lambda name: _wanted(folder, name))
        return Path(out)


def write_json(path: Path, doc: Any) -> None:
    """`doc` as indented JSON (no NaN or infinity) in `path`.

    Parameters
    ----------
    path : Path
    doc : any (JSON-ready value)
    """
    path.write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n", encoding="utf-8")


def with_inputs(doc: dict[str, Any], case: dict | None = None, command_line: str | None = None) -> dict[str, Any]:
    """`doc` with ``fourail_version``, ``command`` and ``case`` first (those that are given).

    Parameters
    ----------
    doc : dict (a JSON document)
    case : dict, optional (the resolved case)
    command_line : str, optional (the command line)

    Returns
    -------
    dict
    """
    from . import __version__

    head = {"fourail_version": __version__, "command": command_line, "case": case}
    head = {k: v for k, v in head.items() if v is not None}
    return head | {k: v for k, v in doc.items() if k not in head}


def _cannot_write(option: str, path: Path, exc: OSError) -> InputError:
    return InputError(f"{option} {path}: cannot write there ({exc.strerror or exc}); choose a writable folder")


def check_output_file(option: str, path: str | os.PathLike) -> Path:
    """Check, before any computation, that a file can be written at `path` (an existing writable folder).

    Parameters
    ----------
    option : str
        The option naming the file (for the message), e.g. ``"--out"``.
    path : path-like (the file to be written)

    Returns
    -------
    Path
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
    """Yield a temporary file name that replaces `path` only if the block succeeds (same filesystem).

    Parameters
    ----------
    option, path : As `check_output_file`.

    Yields
    ------
    Path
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
def _atomic_folder(out: str | os.PathLike, option: str) -> Iterator[Path]:
    """A temporary folder (inside `out`, or next to it: same filesystem) whose files move into `out` on success."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{option} {out} exists and is not a folder")
    try:
        if out.is_dir():
            tmp = Path(tempfile.mkdtemp(prefix=".fourail-", dir=out))
        else:
            parent = out.resolve().parent
            parent.mkdir(parents=True, exist_ok=True)
            tmp = Path(tempfile.mkdtemp(prefix=".fourail-", dir=parent))
    except OSError as exc:
        raise _cannot_write(option, out, exc) from None
    try:
        yield tmp
        try:
            out.mkdir(parents=True, exist_ok=True)
            for f in tmp.iterdir():
                _move(f, out / f.name)
        except OSError as exc:
            raise _cannot_write(option, out, exc) from None
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _move(src: Path, dst: Path) -> None:
    """``os.replace``, copying when `src` and `dst` are on different filesystems (EXDEV)."""
    try:
        os.replace(src, dst)
    except OSError as exc:
        if exc.errno != errno.EXDEV:
            raise
        part = dst.with_name(f".{dst.name}.part")
        shutil.copy2(src, part)
        os.replace(part, dst)


#: Temporary folders of `write_out` for one file: folder -> the one file name wanted.
_ONE_FILE: dict[Path, str] = {}


def _wanted(folder: Path, name: str) -> bool:
    """Whether the file `name` is to be written into the `write_out` folder `folder`."""
    return _ONE_FILE.get(folder, name) == name


def check_out(out: str | os.PathLike | None, files: dict[str, str], command: str,
              option: str = "--out") -> tuple[str, Path] | None:
    """Where `out` writes, checked before any computation: ``("dir", folder)`` or ``("file", path)``.

    `out` ending in a file suffix (`names_a_file`: one of `FILE_SUFFIXES` or any other file type, and not an
    existing folder) names one file, whose suffix must be in `files`; anything else names a folder for all
    the files.

    Parameters
    ----------
    out : path-like or None
    files : dict of str to str (suffix to the file written for it)
    command, option : str
        The command and the option (for messages).

    Returns
    -------
    tuple or None
    """
    if not out:
        return None
    path = Path(out)
    suffix = path.suffix.lower()
    if not names_a_file(path):
        if path.exists() and not path.is_dir():
            raise InputError(f"{option} {path} exists and is not a folder")
        return "dir", path
    if suffix not in files:
        raise InputError(f"{option} {path}: fourail {command} writes no {suffix} file; give a folder or a file "
                         f"ending in {', '.join(files)}")
    return "file", check_output_file(option, path)


@contextmanager
def write_out(out: str | os.PathLike | None, files: dict[str, str], command: str, *,
              case: dict | None = None, command_line: str | None = None, notes: Any = (),
              option: str = "--out") -> Iterator[Path | None]:
    """Yield a temporary folder for all the files, then put them where `out` says (nothing if the block fails).

    After the block every file is stamped (`fourail.export.stamp_case`: `case`, version, `command_line`,
    `notes` as ``# warning:`` lines and in a JSON file's ``warnings``), then moves into the folder `out`, or
    the one file of its suffix becomes `out`. Yields None, writing nothing, without `out`.

    Parameters
    ----------
    out, files, command, option : As `check_out`.
    case : dict, optional (the resolved case-file tables)
    command_line : str, optional (the command line, recorded in the files)
    notes : iterable of str, or a callable returning one
        Warnings to state in every file (a callable is called after the block: the warnings issued while
        the files were made are in it too).

    Yields
    ------
    Path or None
    """
    from .export import stamp_case

    target = check_out(out, files, command, option)
    if target is None:
        yield None
        return
    kind, path = target

    def stamp(folder: Path) -> None:
        said = list(notes() if callable(notes) else notes)
        for f in sorted(folder.iterdir()):
            stamp_case(f, case, command_line, notes=said)

    if kind == "dir":
        with _atomic_folder(path, option) as tmp:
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
