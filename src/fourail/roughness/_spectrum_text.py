"""Parsing of the spectrum CSV text ``wavelength_m,level_db`` (used by `fourail.roughness.spectrum`)."""

from __future__ import annotations

import csv

from ..errors import InputError

__all__ = ["parse_spectrum_text"]


def parse_spectrum_text(text: str, name: str) -> tuple[list[float], list[float], list[str], list[str]]:
    """Wavelengths [m], levels [dB], ``# source:`` and ``# name:`` comments of a spectrum CSV text."""
    comments, names, rows = [], [], []
    for line in text.splitlines():
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            c = s[1:].strip()
            if c.lower().startswith("source:"):
                comments.append(c[7:].strip())
            elif c.lower().startswith("name:"):
                names.append(c[5:].strip())
            continue
        rows.append(s)
    if not rows:
        raise InputError(f"{name}: no header 'wavelength_m,level_db' found")
    reader = csv.reader(rows)
    header = [h.strip() for h in next(reader)]
    if header[:2] != ["wavelength_m", "level_db"]:
        raise InputError(f"{name}: header must be 'wavelength_m,level_db', got {','.join(header)!r}")
    lam, lev = [], []
    for i, rec in enumerate(reader, start=2):
        try:
            lam.append(float(rec[0]))
            lev.append(float(rec[1]))
        except (ValueError, IndexError):
            raise InputError(f"{name}: data row {i} is not two numbers: {','.join(rec)!r}") from None
    if not lam:
        raise InputError(f"{name}: no data rows")
    return lam, lev, comments, names
