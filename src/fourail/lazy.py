"""Lazy (PEP 562) re-exports of the package ``__init__`` modules: a submodule is imported on first use of a name."""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Callable, Mapping, Sequence
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, exports: Mapping[str, str], namespace: dict[str, Any], public: Sequence[str] | None = None
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """Module ``__getattr__`` and ``__dir__`` serving `exports` lazily.

    Parameters
    ----------
    package : str (the package's ``__name__``)
    exports : mapping of str to str
        Public name -> module that defines it: relative to `package` (``"interaction"``) or absolute.
    namespace : dict
        The package's ``globals()``; a name is cached there on first access.
    public : sequence of str, optional
        What ``dir()`` lists (default: the package's ``__all__``, else `exports`).

    Returns
    -------
    __getattr__, __dir__ : callable
    """

    def __getattr__(name: str) -> Any:
        module = exports.get(name)
        if module is None:
            if not name.startswith("_") and importlib.util.find_spec(f"{package}.{name}") is not None:
                return importlib.import_module(f"{package}.{name}")  # a subpackage: fourail.roughness.Harmonic
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        target = module if module.startswith("fourail") else f"{package}.{module}"
        value = getattr(importlib.import_module(target), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        names = public if public is not None else namespace.get("__all__", exports)
        return sorted(set(names) | set(exports))

    return __getattr__, __dir__
