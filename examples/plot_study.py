"""
A parameter study: pad stiffness and speed
==========================================

``fourail.study`` runs a base case over any case keys, swept by their dotted
path, and returns one labelled ``xarray.Dataset`` (needs the extra
``pip install 'fourail[study]'``). Here: the embedded default case with the
ISO 3095 roughness, swept over the rail-pad stiffness and the speed, with the
force in 1/3-octave bands as output. Points with the same track, wheels and
speed share one solver; pass ``executor=`` (a process pool, Dask, MPI) to run
the points in parallel: the "Parameter studies at scale" page says how.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) uses 3 pad
stiffnesses instead of 7.
"""

import os
import warnings

import fourail
from fourail.errors import InputDroppedWarning
from fourail.plotting import pyplot, save

# The roughness is cut at 4 cm on purpose (K = 20 reaches 2.9 cm): do not
# repeat the note of the dropped short wavelengths for every point.
warnings.simplefilter("ignore", InputDroppedWarning)

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
base = {
    "title": "Pad stiffness study",
    "roughness": {"type": "spectrum", "preset": "iso3095", "period_bays": 2, "seed": 3,
                  "shortest_wavelength": 0.04},
    "solver": {"harmonics": 20},
}
sweep = {
    "track.pad.stiffness": {"start": 1e8, "stop": 1e9, "num": 3 if quick else 7, "scale": "log"},
    "motion.speed": [30.0, 60.0],
}
ds = fourail.study(base, sweep, outputs=["force_bands"])
print(ds)

# %%
# The force level in three 1/3-octave bands (125, 250, 500 Hz) against the pad stiffness, one
# line per speed, drawn with matplotlib from the labelled arrays. A band that
# holds no roughness line at a speed is NaN: the panel's title says which
# speed is not drawn and why (125 Hz at 60 m/s: no wavelength ``1.2 m / p`` of
# the 2-bay period falls in the band's 0.43-0.54 m).

import numpy as np

level = ds["force_band_level"].isel(wheel=0)
period = 2 * 0.6  # the roughness period [m]: 2 bays of the paper track
bands = (125.0, 250.0, 500.0)  # nominal centres; the coordinate holds the exact ones (10^(n/10))
fig, axes = pyplot().subplots(1, len(bands), figsize=(10, 4.2), sharey=True, constrained_layout=True)
for ax, band in zip(axes, bands):
    title = f"{band:g} Hz band"
    for speed, style in zip(ds["motion.speed"].values, ("o-", "s--")):
        y = level.sel({"frequency_band": band}, method="nearest").sel({"motion.speed": speed})
        if np.isfinite(y).any():
            ax.semilogx(ds["track.pad.stiffness"].values, y, style, label=f"{speed:g} m/s")
            continue
        # the wavelengths c/f of the band at this speed hold no line p of the period (lambda = period / p)
        short, long = speed / (band * 10**0.05), speed / (band / 10**0.05)
        title += (f"\n{speed:g} m/s not drawn: no roughness line\nof the {period:g} m period in "
                  f"{short:.2f}-{long:.2f} m")
    ax.set_title(title, fontsize=9.5)
    ax.set_xlabel("pad stiffness [N/m]")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_ylabel("force level [dB re 1 N, rms]")
entries = {}  # every speed once, from whichever panel drew it
for ax in axes:
    entries.update({lab: h for h, lab in zip(*ax.get_legend_handles_labels()) if lab not in entries})
axes[-1].legend(entries.values(), entries.keys(), loc="upper left", bbox_to_anchor=(1.02, 1.0))
fig.suptitle(f"{base['title']}: force in 1/3-octave bands, wheel 0")
save(fig, "study_pad_stiffness.png")
