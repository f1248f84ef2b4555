"""Plots of time-domain histories (matplotlib imported when a plot is made)."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

__all__ = ["plot_contact_force"]


def plot_contact_force(
    positions: Sequence[np.ndarray],
    forces: Sequence[np.ndarray],
    labels: Sequence[str] | None = None,
    ax: Any = None,
) -> Any:
    """Contact force [kN] against wheel position [m], one line per wheel.

    Parameters
    ----------
    positions : sequence of numpy.ndarray
        Wheel positions ``x`` [m], one array per wheel.
    forces : sequence of numpy.ndarray
        Compressive contact force ``P`` [N] at those positions, one array per wheel.
    labels : sequence of str, optional
        Legend entry of each wheel.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made when None.

    Returns
    -------
    matplotlib Axes
    """
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots()
    labels = list(labels) if labels is not None else [f"wheel {l + 1}" for l in range(len(positions))]
    for x, p, label in zip(positions, forces, labels):
        ax.plot(x, np.asarray(p) / 1e3, label=label)
    ax.set_xlabel("wheel position x [m]")
    ax.set_ylabel("contact force P [kN]")
    ax.legend()
    return ax
