"""
The four-wheel locomotive
=========================

Wheels on one rail interact through the track: the rail deflection under one
wheel is felt by the others. The paper's locomotive (Sec. 4.4) has four wheels
on one rail, at ``a = 0, -3.3, -10, -13.3`` m (two bogies of 3.3 m wheelbase).
This example solves it on a 10 um harmonic roughness at 500 Hz, 40 m/s, and
compares each wheel's force at 500 Hz with that of a single wheel.
"""

import fourail
from fourail import plotting
from fourail.roughness import Harmonic

track = fourail.paper_track()
wheels = fourail.paper_locomotive()
print("wheel positions [m]:", [w.position for w in wheels])
roughness = Harmonic(amplitude=10e-6, wavelength=40.0 / 500.0)  # 500 Hz at 40 m/s
settings = fourail.SolverSettings(harmonics=40)  # truncation K = 40
four = fourail.solve(fourail.Case(track, wheels, 40.0, roughness, solver=settings))
one = fourail.solve(fourail.Case(track, wheels[0], 40.0, roughness, solver=settings))
print(four)

# %%
# The force at the roughness frequency. The roughness reaches each wheel with
# its own phase ``2 pi a_l / lambda``, and each wheel's force includes the rail
# response to the other three. At 500 Hz the rail vibration decays within a
# few metres, so the neighbours change each force by under 2 %.

single = one.component_at(500.0).amplitude_n
for l, w in enumerate(wheels):
    c = four.component_at(500.0, wheel=l)
    print(f"wheel {l + 1} (a = {w.position:6.1f} m): {c.amplitude_n:7.0f} N at 500 Hz "
          f"({c.amplitude_n / single:.3f} of the single wheel's {single:.0f} N)")
labels = [f"wheel {l + 1} (a = {w.position:g} m)" for l, w in enumerate(wheels)]
plotting.save(four.plot(kind="spectrum", labels=labels, fmax=1200.0, title="Paper locomotive, 500 Hz roughness"),
              "locomotive_spectrum.png")

# %%
# The contact force of each wheel against its own position over one roughness
# period: ``L/lambda = 7.5 = 7 + 1/2`` gives a period of ``N = 2`` bays.

plotting.save(four.plot(kind="history", bays=four.period_bays, labels=labels,
                        title="Paper locomotive, 500 Hz roughness"), "locomotive_history.png")
