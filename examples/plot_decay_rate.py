"""
Track decay rate (EN 15461)
===========================

The track decay rate says how fast rail vibration dies away along the track,
in dB/m per 1/3-octave band; it sets how much of the rail radiates rolling
noise. EN 15461 defines it from the point and transfer receptances measured
at a set of positions along the rail. fourail computes those receptances on
the periodic track and applies the standard's formula; it also gives the
decay of the propagating (Floquet) wave, which the standard's value
approaches at high frequency. ``fourail.compute_decay_rates(case)`` is
``fourail decay``: ``fourail.track_response.track_decay_rates`` of the
case's track, each band marked against the ISO 3095 minimum.

``FOURAIL_EXAMPLES_QUICK=1`` (the test suite and the site build) uses 4
frequencies per band instead of the default 24.
"""

import os

import fourail
from fourail.plotting import save

quick = os.environ.get("FOURAIL_EXAMPLES_QUICK") == "1"
per_band = 4 if quick else 24
case = fourail.load_case()  # the default case: the paper track (Table 1)
rates = fourail.compute_decay_rates(case, fmin=50.0, fmax=5000.0, per_band=per_band)
print(rates)
for band in rates.to_dict()["bands"][::3]:
    print(f"{band['frequency_hz']:6g} Hz  {band['decay_rate_db_per_m']:6.2f} dB/m  "
          f"(Floquet wave {band['floquet_decay_db_per_m']:.2f} dB/m)")

ax = rates.plot()
ax.set_title("Paper track (pads 3.5e8 N/m)")
save(ax, "decay_rates_paper.png")

# %%
# The stop band of the rail on its pads (250-400 Hz) decays fastest; near the
# pinned-pinned frequency (about 1 kHz) the rate has a local minimum. Softer
# pads (1.2e8 N/m instead of 3.5e8 N/m) couple the rail less to the sleepers:
# the stop band moves down and above it the vibration travels further. The
# soft pads are one case-file key changed, ``[track.pad] stiffness``.

soft_pads = fourail.load_case(overrides={"track": {"pad": {"stiffness": 1.2e8}}})  # N/m; the loss factor stays the paper's
soft = fourail.compute_decay_rates(soft_pads, fmin=50.0, fmax=5000.0, per_band=per_band)
print(f"{'band [Hz]':>9} {'paper pads':>11} {'soft pads':>10}  [dB/m]")
for f, a, b in zip(rates.nominal_hz, rates.decay_rate_db_per_m, soft.decay_rate_db_per_m):
    print(f"{f:9g} {a:11.2f} {b:10.2f}")
ax = rates.plot(label="paper pads (3.5e8 N/m)", floquet=False)
soft.plot(ax=ax, label="soft pads (1.2e8 N/m)", floquet=False)  # next colour; the limits are drawn once
ax.set_title("Paper pads and soft pads")
save(ax, "decay_rates_soft_pads.png")
