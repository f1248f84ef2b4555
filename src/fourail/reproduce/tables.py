"""The paper's Tables 2 and 3 computed by fourail, next to the published values."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..export import Column, write_csv
from ..roughness.periodic import decompose_wavelength
from .figure_data import unit_of
from .paper_tables import PAPER_TABLES_SOURCE
from .cases import Cases
from .settings import PAPER_TABLE2, PAPER_TABLE3, TABLE2_SPEEDS, TABLE3_FREQUENCIES, TABLE3_SPEEDS
from .verdicts import AGREES, DIFFERS, PARTLY, Check, join_values as _fmt

__all__ = ["TableData", "table2", "table3", "TABLES", "first_components", "checks_table2", "table3_check"]


@dataclass
class TableData:
    """A table: CSV columns and rows, and a Markdown rendering.

    Attributes
    ----------
    name, title : str
        File stem (``"table2"``) and heading of the Markdown table.
    header, rows : list
        CSV column names (SI units in the names) and rows.
    notes : list of str
        Lines written under the Markdown table.
    labels : list of str
        Markdown column titles (the CSV header when empty).
    """

    name: str
    title: str
    header: list
    rows: list = field(default_factory=list)
    notes: list = field(default_factory=list)
    labels: list = field(default_factory=list)  # Markdown column titles (default: the CSV header)

    def write(self, folder: Path) -> list[Path]:
        """Write ``<name>.csv`` and ``<name>.md`` into ``folder``.

        Parameters
        ----------
        folder : Path

        Returns
        -------
        list of Path
        """
        folder = Path(folder)
        rows = list(self.rows)
        columns = [Column(name, [r[i] for r in rows], unit_of(name)) for i, name in enumerate(self.header)]
        csv_path = write_csv(folder / f"{self.name}.csv", columns, title=self.title,
                             source=f"fourail reproduce; {PAPER_TABLES_SOURCE}", notes=self.notes, float_format=".12g")
        md_path = folder / f"{self.name}.md"
        md_path.write_text(self.markdown() + "\n")
        return [csv_path, md_path]

    def markdown(self) -> str:
        """The table as Markdown (title, header, rows, notes)."""
        def cell(v):
            if isinstance(v, float):
                return f"{v:#.3g}" if abs(v) < 100 else f"{v:.0f}"
            return str(v)

        labels = self.labels or self.header
        lines = [f"**{self.title}**", "", "| " + " | ".join(labels) + " |",
                 "|" + "|".join("---" for _ in self.header) + "|"]
        lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in self.rows]
        if self.notes:
            lines.append("")
            lines += [f"{n}" for n in self.notes]
        lines.append("")
        return "\n".join(lines)


def first_components(result, count: int = 3) -> list:
    """The first ``count`` dynamic components of wheel 0 (multiples of c/L).

    Parameters
    ----------
    result : InteractionResult
    count : int
        Number of components.

    Returns
    -------
    list of (float, float)
        ``(frequency [Hz], single-sided amplitude [% of the static load])``.
    """
    W = result.wheels[0].static_load
    comps = [c for c in result.components(0) if c.block == 0][:count]
    return [(c.frequency_hz, 100.0 * c.amplitude_n / W) for c in comps]


def table2(cases: Cases) -> TableData:
    """Table 2: the first three smooth-rail force components [% of W] at 20-80 m/s, next to the paper's.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    TableData
    """
    t = TableData("table2", "Table 2. First three components of the smooth-rail wheel/rail force, % of the static load",
                  ["speed_m_s", "component", "frequency_hz", "fourail_percent", "paper_percent",
                   "relative_difference_percent"],
                  labels=["Speed [m/s]", "Component", "Frequency [Hz]", "fourail [%]", "Paper [%]",
                          "Relative difference [%]"])
    for c in TABLE2_SPEEDS:
        for i, (f, ours) in enumerate(first_components(cases.smooth(c)), start=1):
            paper = PAPER_TABLE2[c][i - 1]
            rel = 100.0 * (ours - paper) / paper if paper else "n/a (paper 0.0)"
            t.rows.append([c, i, f, ours, f"{paper:.1f}", rel])  # the paper's value as printed
    t.notes.append("Component i is at i times the sleeper-passing frequency c/L; amplitude 2|P| of the single-sided "
                   "series P(t) = W + sum A_f cos(2 pi f t + phase). Paper values as printed (one decimal).")
    return t


def table3(cases: Cases) -> TableData:
    """Table 3: wavelength and (k, N, n) of Eq. (8) for the excitation frequencies and speeds.

    Parameters
    ----------
    cases : Cases

    Returns
    -------
    TableData
    """
    K = cases.settings.harmonics
    L = cases.sleeper_spacing
    t = TableData("table3", "Table 3. Wavelength and (k, N, n) of Eq. (8), L/lambda = k + n/N",
                  ["frequency_hz", "speed_m_s", "wavelength_m", "fourail_k_N_n", "paper_k_N_n", "agree"],
                  labels=["Frequency [Hz]", "Speed [m/s]", "Wavelength [m]", "fourail (k, N, n)",
                          "Paper (k, N, n)", "Agree"])
    for f in TABLE3_FREQUENCIES:
        for c in TABLE3_SPEEDS:
            lam = c / f
            k, N, n = decompose_wavelength(lam, L)
            feasible = k + (1 if n else 0) <= K
            ours = f"({k}, {N}, {n})" if feasible else f"— (k = {k} > K = {K})"
            ref = PAPER_TABLE3[(f, c)]
            paper = f"({ref[1]}, {ref[2]}, {ref[3]})" if ref else "—"
            agree = (ref is None and not feasible) or (ref is not None and feasible and (k, N, n) == tuple(ref[1:]))
            t.rows.append([f, c, lam, ours, paper, "yes" if agree else "no"])
    t.notes.append(f"'—': the order k exceeds the truncation K = {K} (the paper's K = 50).")
    return t


TABLES = {"table2": table2, "table3": table3}


# -- the checks of the tables -----------------------------------------------------------
def checks_table2(cases: Cases, tables: dict) -> list[Check]:
    """The paper's Table 2 and its statements on the smooth-rail components.

    Parameters
    ----------
    cases, tables : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
    out = []
    t2: TableData = tables["table2"]
    for col in (1, 2, 3):
        ours = [r[3] for r in t2.rows if r[1] == col]
        paper = [PAPER_TABLE2[c][col - 1] for c in TABLE2_SPEEDS]
        if col < 3:
            ok = [abs(o - p) <= 0.15 * p + 0.05 for o, p in zip(ours, paper)]
            rel = [100 * (o - p) / p for o, p in zip(ours, paper)]
            out.append(Check("Table 2", f"Component {col} (at {col} c/L) of the smooth-rail force, % of the static "
                             "load, 20 / 40 / 60 / 80 m/s", _fmt(paper), _fmt(ours, "{:.2f}") + " (relative "
                             + _fmt(rel, "{:+.0f}") + " %)", AGREES if all(ok) else (PARTLY if any(ok) else DIFFERS),
                             "|ours - paper| <= 15 % of the paper's value + 0.05 (half its last printed digit)",
                             (f"Ours are higher at every speed ({min(rel):+.0f} to {max(rel):+.0f} %). "
                              if all(r > 0 for r in rel) else "")
                             + ("The static-deflection variant is compared in the alternative section."
                                if col == 1 else "")))
        else:
            ok = [abs(o - p) <= 0.15 * p + 0.05 for o, p in zip(ours, paper)]
            out.append(Check("Table 2", "Component 3 (at 3 c/L), % of the static load, 20 / 40 / 60 / 80 m/s",
                             _fmt(paper), _fmt(ours, "{:.2f}"), AGREES if all(ok) else DIFFERS,
                             "same tolerance",
                             "The paper's identical 0.4 % at 200, 300 and 400 Hz is flagged in the errata. Our third "
                             f"component is largest at {TABLE2_SPEEDS[int(np.argmax(ours))]:g} m/s "
                             f"({3 * TABLE2_SPEEDS[int(np.argmax(ours))] / cases.sleeper_spacing:.0f} Hz)."))
    comps = {c: first_components(cases.smooth(c)) for c in TABLE2_SPEEDS}
    dom = {c: comps[c][0][1] / max(comps[c][1][1], comps[c][2][1]) for c in TABLE2_SPEEDS}
    r21 = {c: comps[c][1][1] / comps[c][0][1] for c in TABLE2_SPEEDS}
    ok = dom[20.0] > 1.5 and r21[60.0] >= 0.8
    out.append(Check("Table 2", "Below 40 m/s the component at the sleeper-passing frequency is dominant; at higher "
                     "speeds the second can be as strong as the first (its frequency lies in the receptance "
                     "minimum B, 200-300 Hz)", "",
                     "first / largest other: " + _fmt(dom.values(), "{:.1f}") + "; second / first: "
                     + _fmt(r21.values(), "{:.2f}") + " (20 / 40 / 60 / 80 m/s); second component at "
                     + _fmt([comps[c][1][0] for c in TABLE2_SPEEDS], "{:.0f}") + " Hz",
                     AGREES if ok else DIFFERS,
                     "first > 1.5 x the others at 20 m/s and second >= 0.8 x first at 60 m/s",
                     f"At 40 m/s the largest other component is {100 / dom[40.0]:.0f} % of the first."))
    return out



def table3_check(tables: dict) -> list[Check]:
    """Table 3: every (k, N, n) of Eq. (8) against the paper's.

    Parameters
    ----------
    tables : As `checks.run_checks`.

    Returns
    -------
    list of Check
    """
    t3: TableData = tables["table3"]
    agree = [r for r in t3.rows if r[5] == "yes"]
    return [Check("Table 3", "Wavelengths and (k, N, n) of Eq. (8) for 500 / 1000 / 2000 Hz at 20 / 40 / 80 m/s "
                  "('—' for 2000 Hz at 20 m/s: k = 60 > K)", "9 entries",
                  f"{len(agree)} of {len(t3.rows)} entries identical", AGREES if len(agree) == len(t3.rows) else DIFFERS,
                  "exact (k, N, n) from fourail.roughness.periodic.decompose_wavelength")]
