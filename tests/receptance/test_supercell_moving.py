"""Moving-load quasi-receptances of a super-cell track (wavenumber quadrature over the period S L)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import fourail
from fourail.components.supercell import RailDamper, Supercell, SupercellTrack
from fourail.errors import InputError
from fourail.receptance._beam import BeamProperties, lattice_sum_without_home, receptance
from fourail.receptance._phased_lattice import phased_lattice_sum
from fourail.receptance.moving import receptance_block, residue_block
from fourail.receptance.supercell import supercell_transfer_receptance
from fourail.receptance.supercell_moving import supercell_receptance_block

TRACK = fourail.paper_track()
OFFSETS = [0.0, 0.37, -1.1]


def _hanging(track=TRACK, ballast=5e3):
    return dataclasses.replace(track.support, ballast=fourail.Spring(stiffness=ballast, loss_factor=1.0))


def _damping(kind):
    return {"hysteretic": TRACK, "viscous": TRACK.with_damping("viscous", 100.0),
            "constant": TRACK.with_damping("constant")}[kind]


@pytest.mark.parametrize("theory", ["timoshenko", "euler-bernoulli"])
def test_phased_lattice_sum_equals_the_direct_sum(theory):
    """sum_{n != 0} H(q + n b) e^{i(q + n b) Delta} in closed form (and by the static route below 50 rad/s) equals
    400 000 terms summed directly (1e-10 of the largest), at separations in and beyond one period."""
    track = dataclasses.replace(TRACK, rail=dataclasses.replace(TRACK.rail, theory=theory))
    period = 3.0
    bs = 2 * np.pi / period
    om = np.array([3000.0, -800.0, 120.0, 49.0, 10.0, 0.3, -2e-3, 1e-6])
    q = np.array([0.31, -0.2, 0.45, -0.49, 0.05, 0.5, 1e-9, -0.12]) * bs
    deltas = np.array([0.7, 2.9, -1.3, 4.5])  # no multiple of the period: the direct sum converges as n^-2 or better
    bp = BeamProperties(track, om)
    got = phased_lattice_sum(bp, q, deltas, period)
    n = np.r_[-400_000:0, 1:400_001]
    for i in range(om.size):
        sub = bp.with_arrays(np.full(n.size, om[i]), np.full(n.size, bp.EI[i]), np.full(n.size, bp.GA[i]))
        beta = q[i] + n * bs
        ref = np.sum(receptance(sub, beta)[:, None] * np.exp(1j * beta[:, None] * deltas[None, :]), axis=0)
        assert np.max(np.abs(got[i] - ref)) <= 1e-10 * np.max(np.abs(ref)), (om[i], got[i], ref)


def test_phased_lattice_sum_without_phase_is_the_lattice_sum():
    """At Delta = 0 (and whole periods) the sum is the periodic lattice sum over the period (1e-11)."""
    om = np.array([3000.0, 120.0, 49.0, 0.3, -2e-3])
    q = np.array([0.31, 0.45, -0.49, 0.5, 1e-9]) * 2 * np.pi / 3.0
    bp = BeamProperties(TRACK, om)
    got = phased_lattice_sum(bp, q, np.array([0.0, 3.0, -6.0]), 3.0)
    bp.L = 3.0
    ref = lattice_sum_without_home(bp, q)
    for j, shift in enumerate([0.0, 3.0, -6.0]):
        assert np.allclose(got[:, j], ref * np.exp(1j * q * shift), rtol=1e-11, atol=0)


@pytest.mark.parametrize("kind", ["hysteretic", "viscous", "constant"])
def test_one_bay_super_cell_is_the_periodic_reference(kind):
    """S = 1 without dampers: the same block as the periodic quadrature (1e-9 of max|r|, two sigma, three
    offsets)."""
    track = _damping(kind)
    st = SupercellTrack(track=track, cell=Supercell(bays=1))
    idx = np.arange(-4, 5)
    for sigma in (0.0, 0.3):
        ref = receptance_block(track, 40.0, sigma, idx, offsets=OFFSETS)
        got = supercell_receptance_block(st, 40.0, sigma, idx, offsets=OFFSETS)
        assert np.max(np.abs(got - ref)) <= 1e-9 * np.max(np.abs(ref))


def _relabelled(S, sigma, idx):
    """Super-cell indices and fractional frequency of the periodic block (idx, sigma): m' + sigma' = S (m + sigma)."""
    base = int(np.floor(S * sigma))
    return S * idx + base, S * sigma - base


@pytest.mark.parametrize("bays", [2, 5])
@pytest.mark.parametrize("kind", ["hysteretic", "viscous"])
def test_identical_sleepers_give_the_periodic_track(bays, kind):
    """S identical bays: the orders that are multiples of S are the periodic track's (2e-8 of max|r|, the
    quadrature's tolerance, against the residue method), the others vanish (1e-14)."""
    track = _damping(kind)
    st = SupercellTrack(track=track, cell=Supercell(bays=bays))
    idx = np.arange(-3, 4)
    ref = residue_block(track, 40.0, 0.3, idx, offsets=OFFSETS)
    sel, sigma = _relabelled(bays, 0.3, idx)
    full = np.arange(sel.min(), sel.max() + 1)
    got = supercell_receptance_block(st, 40.0, sigma, full, offsets=OFFSETS)
    pos = np.searchsorted(full, sel)
    assert np.max(np.abs(got[:, pos][:, :, pos] - ref)) <= 2e-8 * np.max(np.abs(ref))
    other = np.setdiff1d(np.arange(full.size), pos)
    assert np.max(np.abs(got[:, other][:, :, pos])) <= 1e-14 * np.max(np.abs(ref))


@pytest.mark.slow
def test_identical_sleepers_with_a_long_wavenumber_range_agree_to_1e10():
    """With 200 S segments beyond the index range (the residue method's completeness) S = 5 identical bays give
    the residue method's hysteretic block within 1e-10 of max|r|."""
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=5))
    idx = np.arange(-3, 4)
    ref = residue_block(TRACK, 40.0, 0.3, idx, offsets=OFFSETS)
    sel, sigma = _relabelled(5, 0.3, idx)
    got = supercell_receptance_block(st, 40.0, sigma, sel, offsets=OFFSETS, extra_segments=1000, rtol=1e-10)
    assert np.max(np.abs(got - ref)) <= 1e-10 * np.max(np.abs(ref))


def test_slow_load_sees_the_stationary_receptance_of_the_super_cell():
    """c -> 0, viscous damping, a hanging sleeper every 5 bays and a damper: r_mu(Omega; d) tends to the Fourier
    coefficient (1/S_L) int H(xi + d, xi; Omega) e^{i mu b_S xi} dxi of the stationary transfer receptance (the
    independent chain method), with an error proportional to c (3.1e-4 of max|r| at 0.5 m/s)."""
    track = _damping("viscous")
    cell = Supercell(bays=5, supports=((0, _hanging(track)),),
                     dampers=(RailDamper.tuned(position=1.5, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),))
    st = SupercellTrack(track=track, cell=cell)
    Lam = st.length
    xi = np.arange(3000) * Lam / 3000
    idx = np.arange(-3, 4)
    errors = []
    for c in (0.5, 0.25):
        E = supercell_receptance_block(st, c, 0.25, idx, offsets=[0.0, 0.4], rtol=1e-7)
        Om = 0.25 * 2 * np.pi * c / Lam  # column m = 0
        err = 0.0
        for t, d in enumerate([0.0, 0.4]):
            H = supercell_transfer_receptance(st, [Om], xi + d, xi)[0]
            ref = np.array([np.mean(H * np.exp(-1j * k * 2 * np.pi / Lam * xi)) for k in idx])
            err = max(err, np.max(np.abs(E[t, :, 3] - ref)))
        errors.append(err / np.max(np.abs(E)))
    assert errors[0] < 5e-4
    assert 1.8 < errors[0] / errors[1] < 2.2  # first order in c


def test_bad_input_is_refused():
    st = SupercellTrack(track=TRACK, cell=Supercell(bays=5, supports=((0, _hanging()),)))
    with pytest.raises(InputError, match="critical speed"):
        supercell_receptance_block(st, 900.0, 0.0, [0])
    with pytest.raises(InputError, match="sigma"):
        supercell_receptance_block(st, 40.0, 1.0, [0])
    with pytest.raises(InputError, match="SupercellTrack"):
        supercell_receptance_block(TRACK, 40.0, 0.0, [0])


@pytest.mark.parametrize("kind", ["viscous", "causal"])
def test_real_time_mirror_of_the_rows_equals_the_rows_integrated(kind, monkeypatch):
    # sigma = 0, real time responses: row -k is the conjugate of row k with the columns mirrored, so only the
    # rows k >= 0 are integrated; integrating every row gives the same block (and the relation)
    import fourail.receptance.supercell_moving as supercell_moving

    cell = Supercell(bays=5, supports=((0, _hanging()),),
                     dampers=(RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35),))
    track = SupercellTrack(track=TRACK.with_damping(kind), cell=cell)
    idx = np.arange(-6, 7)
    mirrored = supercell_receptance_block(track, 40.0, 0.0, idx, offsets=OFFSETS)
    monkeypatch.setattr(supercell_moving, "_MIRROR", False)
    whole = supercell_receptance_block(track, 40.0, 0.0, idx, offsets=OFFSETS)
    scale = np.abs(whole).max()
    assert np.max(np.abs(mirrored - whole)) < 1e-12 * scale
    assert np.max(np.abs(whole[:, ::-1, ::-1] - np.conj(whole))) < 1e-12 * scale


def test_a_noisy_integrand_does_not_halve_its_panels_without_end():
    """Viscous, hanging sleeper and a damper, rtol = 1e-10, 60 extra segments: at a double Bragg degeneracy (the free
    rail's wavenumber b_S/2 at the zone edge) the integrand carries rounding noise of 1e-9 of itself, above the
    per-panel tolerance at any panel width; every panel of that interval was halved each round (4.8 million nodes,
    16 GB, then killed). Accepted once their summed error meets the range's (1.1 s), the block agrees with the
    rtol = 1e-9 one; a panel budget reached says so."""
    import warnings

    from fourail.errors import TruncationWarning

    track = fourail.paper_track("viscous")
    hanging = dataclasses.replace(track.support, ballast=fourail.Spring(stiffness=5e3, loss_factor=1.0))
    damper = fourail.RailDamper.tuned(position=0.3, mass=3.0, tuned_frequency=1000.0, loss_factor=0.35)
    cell = SupercellTrack(track=track, cell=Supercell(bays=5, supports=((0, hanging),), dampers=(damper,)))
    idx = np.arange(-6, 7)
    with warnings.catch_warnings():
        warnings.simplefilter("error", TruncationWarning)
        E, info = supercell_receptance_block(cell, 40.0, 0.3, idx, rtol=1e-10, extra_segments=60, return_info=True)
        ref = supercell_receptance_block(cell, 40.0, 0.3, idx, rtol=1e-9, extra_segments=60)
    assert info.converged and info.panels < 20_000
    assert np.max(np.abs(E - ref)) < 1e-9 * np.max(np.abs(ref))
    with pytest.warns(TruncationWarning, match="panel budget"):
        _, few = supercell_receptance_block(cell, 40.0, 0.3, idx, rtol=1e-10, extra_segments=60, max_panels=600,
                                            return_info=True)
    assert not few.converged
