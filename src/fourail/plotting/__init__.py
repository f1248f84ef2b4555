"""Every matplotlib call of fourail.

Plot functions take ``ax=None``, create a figure only when none is given and
return the Axes they drew on; matplotlib is imported lazily and the backend is
never set here (the command line picks ``Agg``).
"""

from .core import (
    mark_sleepers,
    plot_equivalent_roughness,
    plot_force_spectrum,
    plot_position_history,
    plot_receptance,
    plot_sweep,
    pyplot,
    save,
)

__all__ = [
    "pyplot",
    "save",
    "mark_sleepers",
    "plot_force_spectrum",
    "plot_position_history",
    "plot_equivalent_roughness",
    "plot_receptance",
    "plot_sweep",
]
