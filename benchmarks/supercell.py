"""Benchmark: EN 15461 decay rates of a super-cell track against the periodic track's.

A paper track with one hanging sleeper (ballast 5 kN/m) in five and a damper (3 kg,
1 kHz, loss factor 0.35) at mid-span of bay 0, accelerometer in bay 2, all bands
50 Hz - 5 kHz, 24 frequencies per band, 29 positions (target: <= 3 s); the
periodic paper track the same way; their ratio. Median of several runs, one BLAS
thread. Run from the repository root:

    python benchmarks/supercell.py [--repeat 5]
"""

from __future__ import annotations

from _timing import median_time, one_blas_thread  # noqa: E402

one_blas_thread()

import argparse  # noqa: E402
import dataclasses  # noqa: E402

import fourail  # noqa: E402
from fourail.track_response.decay import track_decay_rates  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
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


if __name__ == "__main__":
    main()
