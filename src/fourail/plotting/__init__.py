"""Every matplotlib call of fourail.

Plot functions take ``ax=None``, create a figure only when none is given and
return the Axes they drew on (`plot_receptance`: its two Axes); matplotlib is
imported lazily and the backend is never set here (the command line picks
``Agg``). They take arrays or result objects by their attributes, never
importing the packages that make them.
"""

from ._style import mark_sleepers, new_axes, pyplot, save
from .bands import plot_effective_roughness, plot_force_bands
from .interaction import plot_equivalent_roughness, plot_force_spectrum, plot_position_history
from .receptance import plot_receptance
from .roughness import plot_spectrum
from .sweep import plot_sweep

__all__ = [
    "pyplot",
    "save",
    "new_axes",
    "mark_sleepers",
    "plot_force_spectrum",
    "plot_position_history",
    "plot_equivalent_roughness",
    "plot_receptance",
    "plot_sweep",
    "plot_force_bands",
    "plot_effective_roughness",
    "plot_spectrum",
]
