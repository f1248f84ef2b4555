"""Pass-by with the causal damping law, the pass-by's default: slow passes are the static influence line."""

import warnings

import numpy as np
import pytest

from fourail.io.case import load_case
from fourail.receptance.transfer import transfer_receptance
from fourail.workflows import compute_passby


def _slow(speed):
    case = load_case(overrides={"motion": {"speed": speed}, "solver": {"harmonics": 20}})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # K is not converged for a dynamic force of 0.006 % of the load
        pb = compute_passby(case, positions=(0.3,), sleepers=(0,))
    # causal with k the static stiffness: the static track is that of the given stiffnesses
    alpha = np.real(transfer_receptance(case.track.with_damping("hysteretic"), np.array([0.0]),
                                        np.full(pb.time_s.size, 0.3), pb.wheel_positions_m[0] + speed * pb.time_s))
    return pb, pb.static_loads_n[0] * alpha.ravel()


@pytest.fixture(scope="module")
def slow_passes():
    return {c: _slow(c) for c in (0.5, 1.0)}


def test_causal_passby_at_1_m_s_is_the_static_influence_line(slow_passes):
    pb, ws = slow_passes[1.0]
    assert pb.damping.startswith("causal damping")  # the pass-by's default law, said in the result
    w = pb.rail_displacement[0]
    assert w.max() == pytest.approx(ws.max(), rel=1e-2)
    assert pb.ballast_force[0].max() == pytest.approx(pb.static_ballast_force[0], rel=1e-2)
    # no uplift beyond the static line's (hysteretic damping lifts the rail by a third of the peak here)
    assert w.min() > ws.min() - 5e-3 * ws.max()
    assert np.max(np.abs(w - ws)) < 0.015 * ws.max()


def test_causal_passby_departs_from_the_static_line_in_proportion_to_speed(slow_passes):
    # the viscoelastic lag is first order in c: halving the speed halves the departure
    dev = {c: np.max(np.abs(pb.rail_displacement[0] - ws)) / ws.max() for c, (pb, ws) in slow_passes.items()}
    assert dev[0.5] / dev[1.0] == pytest.approx(0.5, abs=0.05)


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
def test_passby_keeps_the_damping_a_case_names_and_takes_one_asked_for():
    case = load_case(overrides={"track": {"damping": "viscous"}, "solver": {"harmonics": 10}})
    assert compute_passby(case, positions=(0.3,), sleepers=()).damping.startswith("viscous damping")
    pb = compute_passby(load_case(overrides={"solver": {"harmonics": 10}}), positions=(0.3,), sleepers=(),
                        damping="hysteretic")
    assert pb.damping.startswith("hysteretic damping")
    assert pb.to_dict()["damping"] == pb.damping
    assert pb.text().splitlines()[1] == f"damping: {pb.damping}"


@pytest.mark.filterwarnings("ignore::fourail.errors.TruncationWarning")
@pytest.mark.parametrize("speed", [1.0, 40.0])
def test_causal_passby_by_residue_fields_equals_the_one_bay_supercell_synthesis(speed):
    """Two syntheses of the same pass-by: the residue fields of the periodic track (both closures, the lower one
    beside the Maxwell arms) and the fixed-frame spectra of a one-bay super-cell (any k(omega), Section 11)."""
    from fourail.components.supercell import SupercellTrack
    from fourail.solver.interaction import InteractionSolver
    from fourail.track_response.supercell import supercell_passby

    case = load_case(overrides={"motion": {"speed": speed}, "solver": {"harmonics": 20 if speed < 5 else 30}})
    pb = compute_passby(case, positions=(0.3, 0.0), sleepers=(0, 1))
    track = case.track.with_damping("causal")
    result = InteractionSolver(track, case.wheels, case.speed, settings=case.solver).solve(case.roughness)
    ref = supercell_passby(SupercellTrack(track=track), result, (0.3, 0.0), (0, 1))
    for name in ("rail_displacement", "pad_force", "ballast_force"):
        a, b = getattr(pb, name), getattr(ref, name)
        assert np.max(np.abs(a - b)) < 1e-3 * np.max(np.abs(b)), name
