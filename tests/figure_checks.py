"""Checks of a drawn figure, and a recorder of saves.

A figure passes when it has a title; every axis with tick labels has a label
with a [unit]; no two tick labels overlap; no title, axis label or legend is
cut off by the figure's edge; every series named in a legend has a point in
view; and no series is hidden under another (the same points to within a
pixel, covered by a later line at least as wide with the same or solid
dashes, its markers, if any, on the same points). `missing_series` says
which requested series a figure does not name.

`recording_saves` wraps `fourail.plotting.save` so that every figure a command
writes is checked (with the renderer's text bounding boxes) just before it is
saved and closed.
"""

from __future__ import annotations

import contextlib
import re
from pathlib import Path

import numpy as np

UNIT = re.compile(r"\[[^\]]+\]")


class Found(dict):
    """``{file name: problems}`` with ``texts``: ``{file name: titles and legend texts}``."""

    def __init__(self):
        super().__init__()
        self.texts: dict[str, list[str]] = {}


def _figure_of(obj):
    if isinstance(obj, (list, tuple, np.ndarray)):
        obj = np.ravel(obj)[0]
    return obj if hasattr(obj, "savefig") else obj.figure


def _all_axes(fig):
    seen, out = set(), []
    stack = list(fig.axes)
    while stack:
        ax = stack.pop(0)
        if id(ax) in seen:
            continue
        seen.add(id(ax))
        out.append(ax)
        stack.extend(getattr(ax, "child_axes", []))
    return out


def _shown_tick_labels(axis, renderer):
    labels = []
    for t in axis.get_ticklabels(which="both"):
        if t.get_visible() and t.get_text().strip():
            box = t.get_window_extent(renderer)
            if box.width > 0 and box.height > 0:
                labels.append((t.get_text(), box))
    return labels


def _clipped_texts(fig, renderer) -> list[str]:
    """Titles, axis labels and legends that reach outside the figure (cut off in the PNG)."""
    frame = fig.bbox
    items = [("suptitle", fig._suptitle)] if getattr(fig, "_suptitle", None) is not None else []
    for ax in fig.axes:
        items += [("title", ax.title), ("x label", ax.xaxis.label), ("y label", ax.yaxis.label)]
        if ax.get_legend() is not None:
            items.append(("legend", ax.get_legend()))
    out = []
    for what, artist in items:
        if not artist.get_visible() or (hasattr(artist, "get_text") and not artist.get_text()):
            continue
        box = artist.get_window_extent(renderer)
        if box.x0 < frame.x0 - 1 or box.x1 > frame.x1 + 1 or box.y0 < frame.y0 - 1 or box.y1 > frame.y1 + 1:
            out.append(f"{what} cut off by the figure's edge")
    return out


#: Distance [pixels] within which two series' points coincide.
COINCIDE_PX = 1.0
_NO_MARKER = {None, "", " ", "None", "none"}


def _display_points(line) -> np.ndarray:
    """The line's points in display coordinates (NaN where a coordinate is missing)."""
    x = np.asarray(line.get_xdata(orig=False), dtype=float).ravel()
    y = np.asarray(line.get_ydata(orig=False), dtype=float).ravel()
    if x.size != y.size:
        return np.zeros((0, 2))
    pts = np.column_stack([x, y])
    ok = np.all(np.isfinite(pts), axis=1)
    out = np.full(pts.shape, np.nan)
    with np.errstate(all="ignore"):
        if ok.any():
            out[ok] = line.get_transform().transform(pts[ok])
    return out


def _series(ax) -> list:
    """The data series of an Axes: its visible lines with a legend label or fourail's curve tag."""
    return [ln for ln in ax.get_lines() if ln.get_visible()
            and (not ln.get_label().startswith("_") or ln.get_gid() == "fourail-curve")]


def _in_view(ax, pts: np.ndarray) -> bool:
    box = ax.bbox
    ok = np.all(np.isfinite(pts), axis=1)
    p = pts[ok]
    return bool(np.any((p[:, 0] >= box.x0 - 1) & (p[:, 0] <= box.x1 + 1) & (p[:, 1] >= box.y0 - 1)
                       & (p[:, 1] <= box.y1 + 1)))


def _covers(top, under) -> bool:
    """Whether line `top`, drawn over `under` on the same points, hides it."""
    if top.get_alpha() not in (None, 1, 1.0):
        return False
    marker_under = under.get_marker() if under.get_marker() not in _NO_MARKER else None
    if marker_under is not None and (top.get_marker() != marker_under or top.get_markevery() != under.get_markevery()
                                     or top.get_markersize() < under.get_markersize()):
        return False  # the lower series' markers show
    ls_under = under.get_linestyle()
    if ls_under in ("None", "", " ", "none"):
        return marker_under is not None
    ls_top = top.get_linestyle()
    same_dashes = ls_top == ls_under and (getattr(top, "_unscaled_dash_pattern", None)
                                          == getattr(under, "_unscaled_dash_pattern", None))
    return (ls_top == "-" or same_dashes) and top.get_linewidth() >= under.get_linewidth() - 1e-9


def _hidden(ax) -> list[str]:
    """Series drawn under another one that covers them."""
    lines = _series(ax)
    order = sorted(range(len(lines)), key=lambda i: (lines[i].get_zorder(), i))  # drawing order
    points = {i: _display_points(lines[i]) for i in order}
    out = []
    for a_pos, i in enumerate(order):
        pa = points[i]
        if pa.shape[0] == 0 or not np.isfinite(pa).any():
            continue
        for j in order[a_pos + 1:]:
            pb = points[j]
            if pb.shape != pa.shape or not np.array_equal(np.isnan(pa), np.isnan(pb)):
                continue
            ok = np.isfinite(pa)
            if np.max(np.abs(pa[ok] - pb[ok])) <= COINCIDE_PX and _covers(lines[j], lines[i]):
                out.append(f"series {lines[i].get_label()!r} is hidden under {lines[j].get_label()!r}")
                break
    return out


def _has_title(fig) -> bool:
    titles = [fig.get_suptitle()] + [ax.get_title(loc=loc) for ax in fig.axes if ax.get_visible()
                                     for loc in ("center", "left", "right")]
    return any(t.strip() for t in titles if t)


def figure_problems(fig) -> list[str]:
    """What is wrong with a figure: no title, an axis with tick labels but no label with a [unit], overlapping
    tick labels, a title, axis label or legend cut off by the figure's edge, a series named in a legend with
    nothing in view, a series hidden under another.

    Parameters
    ----------
    fig : matplotlib Figure
        The figure (drawn here).

    Returns
    -------
    list of str
        Empty when the figure passes.
    """
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    problems = []
    fallback = {"x": fig.get_supxlabel(), "y": fig.get_supylabel()}
    problems.extend(_clipped_texts(fig, renderer))
    if not _has_title(fig):
        problems.append("the figure has no title")
    for ax in _all_axes(fig):
        if not ax.get_visible() or not ax.axison:
            continue
        name = (ax.get_title() if hasattr(ax, "get_title") else "") or type(ax).__name__
        for line in _series(ax):
            if not line.get_label().startswith("_") and not _in_view(ax, _display_points(line)):
                problems.append(f"{name!r}: series {line.get_label()!r} has nothing in view")
        problems.extend(f"{name!r}: {p}" for p in _hidden(ax))
        for which, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            if not axis.get_visible():
                continue
            labels = _shown_tick_labels(axis, renderer)
            if not labels:
                continue
            text = axis.get_label().get_text() if axis.get_label().get_visible() else ""
            text = text or fallback[which]
            if not text.strip() or not UNIT.search(text):
                problems.append(f"{name!r}: {which} axis label {text!r} has no unit in brackets")
            for i in range(len(labels)):
                for j in range(i + 1, len(labels)):
                    if labels[i][1].overlaps(labels[j][1]):
                        problems.append(f"{name!r}: {which} tick labels {labels[i][0]!r} and {labels[j][0]!r} "
                                        "overlap")
    return problems


def missing_series(texts: list[str], expected: list[str]) -> list[str]:
    """The expected series names (``"x = 0.3 m"``, ``"wheel 1"``) no title, legend entry or text names.

    Parameters
    ----------
    texts : list of str
        The figure's texts (`figure_texts`).
    expected : list of str
        What must be named somewhere.

    Returns
    -------
    list of str
        The missing ones.
    """
    flat = [" ".join(t.split()) for t in texts]  # a title wrapped over lines names it still
    return [e for e in expected if not any(e in t for t in flat)]


def figure_texts(fig) -> list[str]:
    """The titles of a figure: its suptitle, every panel's title and texts, every legend's title and entries.

    Parameters
    ----------
    fig : matplotlib Figure
        The figure.

    Returns
    -------
    list of str
    """
    texts = [fig.get_suptitle()]
    for ax in fig.axes:
        texts.append(ax.get_title())
        texts.extend(t.get_text() for t in ax.texts)
        leg = ax.get_legend()
        if leg is not None:
            texts.append(leg.get_title().get_text())
            texts.extend(t.get_text() for t in leg.get_texts())
    return [t for t in texts if t]


@contextlib.contextmanager
def recording_saves(monkeypatch_context):
    """Within the block, every `fourail.plotting.save` first checks its figure.

    Yields ``{file name: problems}``; the titles and legend texts of each
    figure (`figure_texts`) are in ``found.texts[file name]``.

    Parameters
    ----------
    monkeypatch_context : pytest.MonkeyPatch
        Used to replace ``save`` (undone by the caller's context).
    """
    import fourail.plotting as plotting
    from fourail.plotting import _style

    original = _style.save
    found = Found()

    def checking_save(fig, path, dpi: int = 150):
        figure = _figure_of(fig)
        found[Path(path).name] = figure_problems(figure)
        found.texts[Path(path).name] = figure_texts(figure)
        return original(fig, path, dpi=dpi)

    monkeypatch_context.setattr(_style, "save", checking_save)
    monkeypatch_context.setattr(plotting, "save", checking_save, raising=False)
    yield found
