"""Checks of a drawn figure: labelled axes with units, tick labels that do not overlap, and a recorder of saves.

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


def figure_problems(fig) -> list[str]:
    """What is wrong with a figure: an axis with tick labels but no label with a [unit], overlapping tick labels,
    a title, axis label or legend cut off by the figure's edge.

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
    for ax in _all_axes(fig):
        if not ax.get_visible() or not ax.axison:
            continue
        name = (ax.get_title() if hasattr(ax, "get_title") else "") or type(ax).__name__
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


def figure_texts(fig) -> list[str]:
    """The titles of a figure: its suptitle, every panel's title and every legend's title.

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
