"""
The default case: one wheel on a smooth rail
============================================

The embedded default case is the paper's locomotive wheel (1350 kg, 100 kN,
linearised Hertz stiffness 1.4e9 N/m) rolling at 40 m/s on the reference track
(Table 1 of the paper) with a smooth railhead. The only excitation is the
moving axle load passing over the discrete sleepers: the contact force varies
at the sleeper-passing frequency ``c/L`` and its harmonics. This is what
``fourail run`` computes without arguments.
"""

import fourail
from fourail import plotting

case = fourail.load_case()  # the embedded default case (or load_case("case.toml"))
result = fourail.solve(case)  # the Fourier-series solution: an InteractionResult
print(result)
print(f"sleeper-passing frequency c/L = {result.sleeper_passing_frequency:.2f} Hz")

# %%
# The force components: single-sided amplitude ``2|P|`` of each harmonic of
# ``c/L`` (the static load, 100 kN, is the component at 0 Hz and is not drawn).

for c in result.components(0)[:6]:
    print(f"{c.frequency_hz:8.2f} Hz  {c.amplitude_n:10.2f} N  {c.phase_rad:+.3f} rad")
plotting.save(result.plot(kind="spectrum", title=case.title), "default_spectrum.png")

# %%
# The contact force against the wheel position over two sleeper bays, with the
# sleepers marked. The rail is stiffest over a sleeper and softest mid-bay; the
# force follows with the lag of the wheel mass on the contact spring, so its
# extremes are not at the sleepers.

import numpy as np

x = np.linspace(0.0, case.track.sleeper_spacing, 601)
p = result.position_history(x, 0)  # contact force [N] with the wheel at x
print(f"contact force between {p.min() / 1e3:.3f} kN (x = {x[p.argmin()]:.3f} m) "
      f"and {p.max() / 1e3:.3f} kN (x = {x[p.argmax()]:.3f} m)")
plotting.save(result.plot(kind="history", bays=2, title=case.title), "default_history.png")

# %%
# Equivalent roughness (paper Sec. 4.1): the roughness that, applied to a wheel
# on a rail with continuous support, would produce the same dynamic force as
# the moving axle load on discrete supports. It is the "parametric excitation"
# part of the total effective roughness (see the bands example).

plotting.save(result.plot(kind="equivalent_roughness", title=case.title), "default_equivalent_roughness.png")

# %%
# The files of ``fourail run --out``: ``result.write(folder)`` writes them
# all (``result.json``, the CSV tables, the figures), ``result.write(file)``
# only the one its suffix names. Each carries the fourail version and the
# resolved case, so ``fourail run default_result.json`` solves it again.

result.write("default_result.json")
print(result.text())  # what ``fourail run`` prints
