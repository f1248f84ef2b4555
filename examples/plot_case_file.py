"""
Your own track and wheel from a case file
=========================================

A case file (TOML) holds everything a solve needs: the track (any key not
given keeps the value of the ``paper`` preset), the wheels, the speed, the
roughness and the truncation. ``data/soft_pad_track.toml`` describes soft
pads on concrete sleepers, a 920 mm wheel whose contact stiffness follows from
Hertz theory, and a 3 um harmonic roughness of 5 cm wavelength at 30 m/s.
Every key is described in the "Case files" page; ``fourail run
data/soft_pad_track.toml`` gives the same result at the command line.
"""

from pathlib import Path

import numpy as np

import fourail
from fourail import plotting

here = Path(__file__).parent if "__file__" in globals() else Path.cwd()
case = fourail.load_case(here / "data" / "soft_pad_track.toml")
wheel = case.wheels[0]
print(case.title)
print(f"pad {case.track.support.pad.stiffness:.3g} N/m, sleeper {case.track.support.sleeper_mass:g} kg, "
      f"ballast {case.track.support.ballast.stiffness:.3g} N/m")
print(f"wheel {wheel.mass:g} kg, {wheel.static_load / 1e3:g} kN, Hertz k_H = {wheel.contact_stiffness:.3g} N/m")

# %%
# Solve. The roughness at 600 Hz excites the wheel/rail resonance region; the
# component at the roughness frequency dominates the spectrum, the moving
# axle load adds the sleeper-passing harmonics ``k c/L`` (50 Hz steps here).

result = fourail.solve(case)
print(result)
top = max(result.components(0), key=lambda c: c.amplitude_n)
print(f"largest dynamic component: {top.amplitude_n:.0f} N at {top.frequency_hz:.1f} Hz")
for w in result.warnings():
    print("warning:", w)
plotting.save(result.plot(kind="spectrum", title=case.title), "case_file_spectrum.png")

# %%
# The same wheel, speed, roughness and truncation on the paper's track (pads
# of 3.5e8 N/m, its own rail and sleepers), a case built from components:
# the contact force against the wheel position over two bays, drawn on the
# library's axes with the sleepers marked.

paper_case = fourail.Case(fourail.paper_track(), case.wheels, case.speed, case.roughness, solver=case.solver,
                          title="paper track")
paper = fourail.solve(paper_case)
print(f"force at 600 Hz: soft pads {result.component_at(600.0).amplitude_n:.0f} N, "
      f"paper track {paper.component_at(600.0).amplitude_n:.0f} N")
L = case.track.sleeper_spacing
x = np.linspace(0.0, 2 * L, 801)  # wheel positions over two bays [m]
ax = plotting.new_axes()
for res, label, style in ((result, "soft pads (this case)", "-"), (paper, "paper track", "--")):
    ax.plot(x, res.position_history(x, 0) / 1e3, style, label=label)
plotting.mark_sleepers(ax, 0.0, 2 * L, L)
ax.set_xlabel("wheel position x [m]")
ax.set_ylabel("contact force P [kN]")
ax.set_title(case.title)
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
plotting.save(ax, "case_file_history.png")
