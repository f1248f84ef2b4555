"""Resolution settings of a reproduction and the reference paper's published numbers.

The published numbers are comparison targets only: nothing in the computation reads them.
"""

from __future__ import annotations

from ..settings import SolverSettings

from dataclasses import dataclass

from .paper_tables import paper_table2, paper_table3

__all__ = [
    "ReproductionSettings",
    "SINGLE_SPEEDS",
    "TABLE2_SPEEDS",
    "TABLE3_SPEEDS",
    "TABLE3_FREQUENCIES",
    "PAPER_TABLE2",
    "PAPER_TABLE3",
    "ROUGHNESS_AMPLITUDE",
    "FOUR_WHEEL_SPEED",
]

#: Speeds [m/s] of the single-wheel figures (Figs. 2, 4-7, 10).
SINGLE_SPEEDS = (20.0, 40.0, 80.0)
#: Speeds [m/s] of Table 2.
TABLE2_SPEEDS = (20.0, 40.0, 60.0, 80.0)
#: Speeds [m/s] and excitation frequencies [Hz] of Table 3.
TABLE3_SPEEDS = (20.0, 40.0, 80.0)
TABLE3_FREQUENCIES = (500.0, 1000.0, 2000.0)
#: Speed [m/s] of the four-wheel figures (Figs. 12-16) and of Fig. 3's moving load is 80 m/s.
FOUR_WHEEL_SPEED = 40.0
MOVING_LOAD_SPEED = 80.0
#: Amplitude [m] of the harmonic roughness of Figs. 6-11 and 13-16 (10 um = 17 dB re 1 um).
ROUGHNESS_AMPLITUDE = 10e-6

#: The paper's Tables 2 and 3 (comparison targets, from ``data/paper_tables.toml``).
PAPER_TABLE2 = paper_table2()
PAPER_TABLE3 = paper_table3()


@dataclass(frozen=True, kw_only=True)
class ReproductionSettings:
    """Resolution of a reproduction run.

    Attributes
    ----------
    quick : bool
        Reduced resolution for a quick look or a test.
    harmonics : int
        Truncation ``K`` of the Fourier series (the paper uses 50).
    rtol, extra_segments : float, int
        Quadrature tolerance and Brillouin-zone segments beyond ``+-K`` of the moving-load receptances.
    sweep_bays, four_wheel_bays, receptance_bays : int
        ``N`` of the frequency grids ``(k + n/N) c/L`` of Fig. 9, Figs. 13-16 (1 in the paper) and Fig. 3's
        moving-load curves: all frequencies with the same ``n/N`` share one factorised block.
    sweep_max_frequency : float
        Highest excitation frequency [Hz] of the sweeps.
    sweep_order_margin : int
        The sweeps stop this many orders below ``K`` (harmonics at the truncation edge are not converged).
    existence_points : int
        Values of ``sigma`` sampled in the Eq. (32) check of cases whose blocks are not all factorised.
    """

    quick: bool = False
    harmonics: int = 50
    rtol: float = 1e-8
    extra_segments: int = 24
    sweep_bays: int = 8
    four_wheel_bays: int = 1
    receptance_bays: int = 24
    sweep_max_frequency: float = 3000.0
    sweep_order_margin: int = 5
    existence_points: int = 2

    @classmethod
    def full(cls) -> "ReproductionSettings":
        """The resolution of the committed validation report."""
        return cls()

    @classmethod
    def reduced(cls) -> "ReproductionSettings":
        """``--quick``: fewer harmonics, looser quadrature, coarse sweeps."""
        return cls(quick=True, harmonics=40, rtol=1e-6, extra_segments=12, sweep_bays=4,
                   receptance_bays=4, existence_points=1)

    @property
    def solver(self) -> SolverSettings:
        """The solver settings of this resolution."""
        return SolverSettings(harmonics=self.harmonics, rtol=self.rtol, extra_segments=self.extra_segments)

    def describe(self) -> str:
        """One line for reports and progress output."""
        return (
            f"{'quick' if self.quick else 'full'} resolution: K = {self.harmonics}, quadrature rtol = {self.rtol:g}, "
            f"{self.extra_segments} extra segments, Fig. 9 grid N = {self.sweep_bays}, "
            f"Figs. 13-16 grid N = {self.four_wheel_bays}, Fig. 3 grid N = {self.receptance_bays}"
        )
