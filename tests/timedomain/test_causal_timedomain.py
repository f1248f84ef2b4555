"""Causal damping in the time-domain model (Maxwell arms) against the Fourier series and the law itself."""

import math

import pytest

from fourail.components.presets import paper_track
from fourail.io.case import case_from_mapping
from fourail.timedomain.model import TrackModel
from fourail.workflows import cross_check


def test_maxwell_arms_give_the_causal_law_of_every_spring():
    # K + sum_j A_j i omega/(omega_j + i omega) is the frequency-domain stiffness of each spring: the law
    track = paper_track().with_damping("causal")
    model = TrackModel(track, first_sleeper=0, bays=4, elements_per_bay=2)
    sup, law = track.support, track.damping
    for f in (5.0, 66.7, 1000.0):
        om = 2 * math.pi * f
        K = model.K + sum(A * (1j * om / (w + 1j * om)) for w, A in zip(model.arms.omega, model.arms.matrices))
        rw, rs = model.w_dof[model.sleeper_node[1]], model.sleeper_dof[1]
        kp = sup.pad.stiffness * law.factor(sup.pad.loss_factor, om)
        kb = sup.ballast.stiffness * law.factor(sup.ballast.loss_factor, om)
        assert K[rw, rs] == pytest.approx(-kp, rel=1e-12)
        assert K[rs, rs] == pytest.approx(kp + kb, rel=1e-12)


@pytest.mark.parametrize("speed", [40.0, 80.0])
def test_causal_contact_force_agrees_with_the_time_domain_model(speed):
    # the law's contact force is far from the hysteretic one (Kramers-Kronig, docs/theory.md Section 8): the
    # second method says it is the law's, not the quadrature's
    case = case_from_mapping({"track": {"preset": "paper", "damping": "causal"}, "wheels": [{"position": 0.0}],
                              "motion": {"speed": speed}, "roughness": {"type": "smooth"},
                              "solver": {"harmonics": 30}})
    out = cross_check(case).to_dict()
    assert out["damping"] == "causal"
    comps = out["wheels"][0]["components"][:5]
    big = max(c["fourier_amplitude_n"] for c in comps)
    for c in comps:
        diff = c["relative_difference"] * c["fourier_amplitude_n"]
        assert diff < 2e-3 * big
    if speed == 40.0:
        # the value docs/theory.md records (hysteretic: 2283 N)
        assert comps[0]["fourier_amplitude_n"] == pytest.approx(13121.0, rel=1e-3)
