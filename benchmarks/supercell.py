"""Benchmark: a super-cell track against the periodic track: decay rates, the moving-wheel solve, pass energies.

A paper track with one hanging sleeper (ballast 5 kN/m) in five and a damper (3 kg,
1 kHz, loss factor 0.35) at mid-span of bay 0:

- EN 15461 decay rates, accelerometer in bay 2, all bands 50 Hz - 5 kHz, 24
  frequencies per band, 29 positions (target: <= 3 s), and the periodic track's;
- one paper wheel at 40 m/s, smooth rail: the super-cell's solve at K = 50 (50
  harmonics of c/S_L) against the periodic track's at K = 50 (target: within 10x),
  both by the residue method, in turn, the median of the pairs' CPU-time ratios;
- the same over the frequency range of the periodic solve of K harmonics of c/L
  (``K S`` harmonics of c/S_L): the super-cell by its residue method (default) and
  by its wavenumber quadrature, the periodic track by the residue method (default)
  and by the quadrature;
- the pass energies (rail, every sleeper, ballast) of that solve, 50 Hz - 1 kHz.

Median of several runs, one BLAS thread. Run from the repository root:

    python benchmarks/supercell.py [--repeat 3] [--K 10 50]
"""

from __future__ import annotations

from _timing import median_time, one_blas_thread, paired_ratio  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import warnings  # noqa: E402

import fourail  # noqa: E402
from fourail.receptance.passage import pass_energies  # noqa: E402
from fourail.track_response.decay import track_decay_rates  # noqa: E402


def _solve(track, K, settings=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return fourail.InteractionSolver(track, fourail.paper_wheel(), 40.0, K, settings=settings).solve()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--K", type=int, nargs="+", default=[10, 50])
    args = ap.parse_args()
    track = fourail.paper_track()
    hanging = dataclasses.replace(track.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
    damper = fourail.RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35)
    cell = fourail.SupercellTrack(track=track, cell=fourail.Supercell(bays=5, supports=((0, hanging),),
                                                                      dampers=(damper,)))
    t_cell = median_time(lambda: track_decay_rates(cell, bay=2), args.repeat)[0]
    t_plain = median_time(lambda: track_decay_rates(track), args.repeat)[0]
    print(f"decay rates, S = 5 super-cell with a damper: {t_cell:.3f} s (target 3 s: "
          f"{'met' if t_cell <= 3.0 else 'NOT met'})")
    print(f"decay rates, periodic paper track:          {t_plain:.3f} s")
    print(f"ratio super-cell / periodic:                {t_cell / t_plain:.2f}")
    t_sc, t_res, ratio = paired_ratio(lambda: _solve(cell, 50), lambda: _solve(track, 50), 4 * args.repeat + 1)
    print(f"solve, K = 50 both (super-cell: 50 harmonics of c/S_L): super-cell {t_sc:.3f} s, periodic {t_res:.4f} s "
          f"(CPU), ratio {ratio:.1f} (target 10: {'met' if ratio <= 10.0 else 'NOT met'})")
    quad = fourail.SolverSettings(method="quadrature", extra_segments=24)
    cell_quad = fourail.SolverSettings(method="quadrature")
    for K in args.K:
        t_res = median_time(lambda: _solve(track, K), args.repeat)[0]
        t_quad = median_time(lambda: _solve(track, K, quad), args.repeat)[0]
        t_sc = median_time(lambda: _solve(cell, 5 * K), args.repeat)[0]
        t_scq = median_time(lambda: _solve(cell, 5 * K, cell_quad), 1)[0]
        print(f"solve over the range of K = {K} (super-cell: {5 * K} harmonics of c/S_L): super-cell residues "
              f"{t_sc:.2f} s, its quadrature {t_scq:.2f} s (ratio {t_scq / t_sc:.1f}); periodic residues {t_res:.3f} s "
              f"(ratio {t_sc / t_res:.0f}), periodic quadrature {t_quad:.3f} s (ratio {t_sc / t_quad:.1f})")
    res = _solve(cell, 5 * args.K[0])
    bands = list(range(17, 31))
    t_pe = median_time(lambda: pass_energies(cell, res, bands), args.repeat)[0]
    plain = _solve(track, args.K[0])
    t_pp = median_time(lambda: pass_energies(track, plain, bands), args.repeat)[0]
    print(f"pass energies 50 Hz - 1 kHz, K = {args.K[0]}: super-cell {t_pe:.3f} s, periodic {t_pp:.3f} s")


if __name__ == "__main__":
    main()
