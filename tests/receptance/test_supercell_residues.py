"""The residue method on super-cell tracks: its poles, its guard and its blocks against the wavenumber quadrature."""

from __future__ import annotations

import dataclasses
import math
import warnings

import numpy as np
import pytest

import fourail
from fourail.components.supercell import RailDamper, Supercell, SupercellTrack
from fourail.receptance._pole_search import floquet_poles, unique_index
from fourail.receptance._supercell_floquet import CellBranch, CellProblem
from fourail.receptance._supercell_poles import cell_poles, zone_edges, zone_excess, zone_heights
from fourail.receptance._supercell_residues import _image, _leg_part, _mirrored_closure, _pole_part, residue_block
from fourail.receptance.supercell_moving import supercell_receptance_block

OFFSETS = [0.0, 0.2, -0.4, 1.5, -2.5]


def _hanging(damping: str) -> SupercellTrack:
    """A hanging sleeper (ballast 5 kN/m) in five and a tuned damper (3 kg, 1 kHz, loss factor 0.35) in bay 0."""
    track = fourail.paper_track(damping=damping)
    hang = dataclasses.replace(track.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
    damper = RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35)
    return SupercellTrack(track=track, cell=Supercell(bays=5, supports=((0, hang),), dampers=(damper,)))


@pytest.mark.parametrize("damping", ["constant", "viscous", "hysteretic", "causal"])
@pytest.mark.parametrize("sigma", [0.0, 0.3])
def test_a_one_bay_super_cell_has_the_periodic_poles(damping, sigma):
    """S = 1 without dampers: the zeros of the super-cell's determinant are the periodic track's Floquet poles
    (`_floquet`, a formulation of its own) to 1e-12, none missing, none extra (upper half plane, 20 zones each
    side; the hysteretic law on its branch for omega > 0)."""
    track = fourail.paper_track(damping=damping)
    cell = SupercellTrack(track=track)
    sign = 1 if damping == "hysteretic" else 0
    rng = (-20 * track.beta0, 20 * track.beta0)
    ref = floquet_poles(track, 40.0, sigma, rng, sign, 1)
    got = cell_poles(CellProblem(cell, 40.0, sigma), CellBranch(cell, sign), rng, 1)
    assert got.complete and got.zeros.size == ref.size
    assert np.max(np.abs(got.zeros - ref)) <= 1e-12 * np.max(np.abs(ref))


def _with_image(poles, shift):
    """`poles` and their images ``shift - conj(u)``, those on the mirror line once (the sum one by one)."""
    im = _image(poles, shift)
    z = np.concatenate([poles.zeros, im.zeros])
    z = np.sort_complex(z[unique_index(z, 1e-9 * (1.0 + np.max(np.abs(z), initial=0.0)))])
    c = np.concatenate([poles.centres, im.centres])
    keep = unique_index(c, 1e-9 * (1.0 + np.max(np.abs(c), initial=0.0)))
    return dataclasses.replace(poles, zeros=z, centres=c[keep],
                               counts=np.concatenate([poles.counts, im.counts])[keep],
                               radii=np.concatenate([poles.radii, im.radii])[keep])


@pytest.mark.parametrize("damping", ["viscous", "causal"])
@pytest.mark.parametrize("sigma", [0.0, 0.5])
def test_the_closure_over_mirrored_zeros_is_the_image_of_the_searched_ones(damping, sigma):
    """Real time responses, sigma = 0 and 1/2: the residues and circles over the zeros left of ``sigma b_S``
    and their images ``2 sigma b_S - conj(u)``, summed one by one, equal the left ones' sum and its reflection
    ``e^{i 2 sigma b_S d} conj(E[-k - 2 sigma, -m - 2 sigma](d))`` (`_mirrored_closure`) to 1e-10 of the block
    (each residue by its four-point rule on a near-singular matrix: 4e-12 at sigma = 0, 4e-11 at 1/2; a phase
    or index wrong is of order 1)."""
    cell = _hanging(damping)
    pr, br = CellProblem(cell, 40.0, sigma), CellBranch(cell, 0)
    index = np.arange(-8, 8 + (sigma == 0.0))  # closed under the reflection
    d = np.array([0.0, 0.7, 2.5])
    lo = -(int(index.max()) + 30) * pr.bs
    poles = cell_poles(pr, br, (lo, (sigma + 0.01) * pr.bs), 1)
    assert poles.complete and poles.zeros.size > 40
    shift = 2.0 * sigma * pr.bs
    both = _with_image(poles, shift)
    both = both.within(lo, shift - lo + 1e-9)
    want = _pole_part(pr, br, both.zeros, 1, index, d) + _leg_part(pr, br, *both.circle(1), 1, index, d)
    got = _mirrored_closure(pr, br, poles, None, 1, index, d, lo)
    assert np.max(np.abs(got - want)) <= 1e-10 * np.max(np.abs(want))


def test_the_guard_sees_a_zero_left_out():
    """With one zero of a zone removed, the zone's count (argument principle, the others divided out) is one
    above the zeros given, the other zones' zero; the moments of the one missing locate it."""
    cell = _hanging("hysteretic")
    pr, br = CellProblem(cell, 40.0, 0.3), CellBranch(cell, 1)
    lo, hi = -60 * pr.bs, -2 * pr.bs
    found = cell_poles(pr, br, (lo, hi), 1)
    assert found.complete
    z = found.zeros
    drop = int(np.argmin(np.abs(z - (-30 * pr.bs + 0.5j))))
    rest = np.delete(z, drop)
    edges = zone_edges(pr, lo, hi, rest)
    excess, s1, s2 = zone_excess(pr, br, edges, zone_heights(pr, edges, rest), 1, rest, moments=True)
    k = int(np.searchsorted(edges, z[drop].real)) - 1
    assert excess[k] == 1 and np.count_nonzero(excess) == 1
    # its moments (the repair's first seeds) locate it: 0.05 of a zone here
    assert abs(s1[k] - z[drop]) <= 0.2 * pr.bs
    assert abs(s2[k] - z[drop] ** 2) <= 0.2 * pr.bs * 2.0 * abs(z[drop])


def test_a_resonance_shared_by_identical_sleepers_is_summed_by_a_circle():
    """At 10 m/s the four ordinary sleepers' common resonance lies 27 rad/m below the axis, where the rail couples
    them by exp(-27 L): its four zeros are one near-quadruple zero, summed by one circle whose winding is 4."""
    cell = _hanging("hysteretic")
    pr, br = CellProblem(cell, 10.0, 0.3), CellBranch(cell, 1)
    poles = cell_poles(pr, br, (-300.0, 0.0), -1)
    assert poles.complete
    assert poles.counts.tolist() == [4]
    centre = pr.omega_to_u(br.resonances())
    assert np.min(np.abs(centre - poles.centres[0])) < 1e-9


@pytest.mark.parametrize("damping, speed, sigma", [
    ("hysteretic", 40.0, 0.3), ("causal", 40.0, 0.5),
    pytest.param("hysteretic", 10.0, 0.0, marks=pytest.mark.slow),
    pytest.param("hysteretic", 80.0, 0.5, marks=pytest.mark.slow),
    pytest.param("constant", 10.0, 0.3, marks=pytest.mark.slow),
    pytest.param("viscous", 80.0, 0.0, marks=pytest.mark.slow),
    pytest.param("viscous", 10.0, 0.5, marks=pytest.mark.slow),
    pytest.param("causal", 10.0, 0.0, marks=pytest.mark.slow),
    pytest.param("causal", 80.0, 0.3, marks=pytest.mark.slow),
])
def test_residue_blocks_agree_with_the_quadrature(damping, speed, sigma):
    """Hanging sleeper and damper, 13 harmonics, offsets on both sides of the load: residues (240 zones) and the
    quadrature (240 segments, rtol 1e-10: 2.3e-9 from its converged value) agree within 1e-8 of max|E| (measured
    1e-12 to 4e-9, the largest at d = 0, where both truncations are slowest)."""
    cell = _hanging(damping)
    rows = np.arange(-6, 7)
    ref = supercell_receptance_block(cell, speed, sigma, rows, offsets=OFFSETS, rtol=1e-10, extra_segments=240)
    got = residue_block(cell, speed, sigma, rows, offsets=OFFSETS, extra_zones=240)
    assert got is not None
    assert np.max(np.abs(got - ref)) <= 1e-8 * np.max(np.abs(ref))


def test_the_quasi_receptance_block_of_a_super_cell_is_the_residues_by_default():
    """`quasi_receptance_block` on a super-cell: "auto" and "residues" give the residue block, "quadrature" the
    quadrature's, within 1e-8 of each other at d = 0.2 m (40 m/s)."""
    from fourail.receptance import quasi_receptance_block
    from fourail.settings import SolverSettings

    cell = _hanging("hysteretic")
    rows = np.arange(-4, 5)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no fallback to the quadrature
        auto = quasi_receptance_block(cell, 40.0, 0.2, rows, offsets=[0.2])
    res = quasi_receptance_block(cell, 40.0, 0.2, rows, offsets=[0.2], settings=SolverSettings(method="residues"))
    quad = quasi_receptance_block(cell, 40.0, 0.2, rows, offsets=[0.2],
                                  settings=SolverSettings(method="quadrature", rtol=1e-10))
    assert np.array_equal(auto, res)
    assert np.max(np.abs(res - quad)) <= 1e-8 * np.max(np.abs(quad))


def _random_supercell(rng) -> SupercellTrack:
    """A random super-cell: damping law, rail theory, 2/3/5 bays, some sleepers with their own pad and ballast,
    uneven bays or not, up to two dampers anywhere in it."""
    base = fourail.paper_track(damping=str(rng.choice(["hysteretic", "constant", "viscous", "causal"])))
    if rng.random() < 0.5:
        base = dataclasses.replace(base, rail=dataclasses.replace(base.rail, theory="timoshenko"))
    S = int(rng.choice([2, 3, 5]))
    own = []
    for j in rng.choice(S, size=int(rng.integers(0, S)), replace=False):
        own.append((int(j), dataclasses.replace(
            base.support,
            pad=fourail.Spring(stiffness=float(10 ** rng.uniform(7.5, 9)), loss_factor=float(rng.uniform(0.05, 0.5))),
            ballast=fourail.Spring(stiffness=float(10 ** rng.uniform(3.5, 8.5)),
                                   loss_factor=float(rng.uniform(0.2, 1.0))))))
    spacings = tuple(float(v) for v in rng.uniform(0.5, 0.75, S)) if rng.random() < 0.4 else None
    length = sum(spacings) if spacings else 0.6 * S
    dampers = tuple(RailDamper.tuned(position=float(rng.uniform(0, length)), mass=float(rng.uniform(1, 8)),
                                     tuned_frequency=float(rng.uniform(200, 3000)),
                                     loss_factor=float(rng.uniform(0.05, 0.5))) for _ in range(int(rng.integers(0, 3))))
    return SupercellTrack(track=base, cell=Supercell(bays=S, spacings=spacings, supports=tuple(own), dampers=dampers))


@pytest.mark.slow
def test_random_super_cell_tracks_match_the_quadrature():
    """30 random super-cells (law, theory, bays, supports, spacings, dampers), 1-200 m/s below 0.8 of the critical
    speed, sigma 0, 1/2 or random: residues (240 zones, guarded) within 1e-8 of max|E| of the quadrature (240
    segments, rtol 1e-10), no block left to the quadrature by the guard (measured 7e-11 to 1.4e-9)."""
    from fourail.receptance.supercell_moving import supercell_critical_speed

    rng = np.random.default_rng(20261224)
    for _ in range(30):
        cell = _random_supercell(rng)
        c = float(min(10 ** rng.uniform(0, 2.3), 0.8 * supercell_critical_speed(cell)))
        sigma = float(rng.choice([0.0, 0.5, rng.uniform(0, 1)]))
        rows, offs = np.arange(-4, 5), [0.0, 0.3, -0.5]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the quadrature's budget on a few hard ones
            got = residue_block(cell, c, sigma, rows, offsets=offs, extra_zones=240)
            ref = supercell_receptance_block(cell, c, sigma, rows, offsets=offs, rtol=1e-10, extra_segments=240)
        assert got is not None, (cell, c, sigma)
        assert np.max(np.abs(got - ref)) <= 1e-8 * np.max(np.abs(ref)), (cell, c, sigma)


def test_lattice_sums_on_a_grid_of_separations_equal_the_exponentials():
    """The hanging-sleeper cell's separations lie on 0.3 m (S_L/10): its gauged lattice sums by powers of one step's
    exponential equal those by one exponential per separation to 1e-11, near the axis and far from it; a cell
    whose damper is off every grid of S_L/64 takes the exponentials."""
    cell = _hanging("hysteretic")
    pr, br = CellProblem(cell, 40.0, 0.3), CellBranch(cell, 1)
    assert pr._grid is not None and pr._grid[1] == 10
    rng = np.random.default_rng(3)
    for height in (0.5, 5.0, 500.0):
        u = (rng.uniform(-80.0, 80.0, 400) + 1j * rng.uniform(-height, height, 400)) * pr.bs
        with np.errstate(all="ignore"):
            grid, _ = pr.lattice(br, u)
            pr._grid, kept = None, pr._grid
            direct, _ = pr.lattice(br, u)
            pr._grid = kept
        scale = np.max(np.abs(direct), axis=(1, 2))
        ok = scale > 0
        assert np.max(np.max(np.abs(grid - direct), axis=(1, 2))[ok] / scale[ok]) <= 1e-11
    off = dataclasses.replace(cell, cell=dataclasses.replace(
        cell.cell, dampers=(RailDamper.tuned(position=0.3 + math.sqrt(2) * 1e-3, mass=3.0, tuned_frequency=1000.0,
                                             loss_factor=0.35),)))
    assert CellProblem(off, 40.0, 0.3)._grid is None
