"""The causal damping law (generalised Maxwell, loss factor held over a band): its physics and its inputs."""

import math

import numpy as np
import pytest

from fourail.components import Damping
from fourail.components.presets import paper_track
from fourail.components.supercell import SupercellTrack
from fourail.errors import InputError
from fourail.io.case import load_case
from fourail.receptance.moving import receptance_block
from fourail.receptance.supercell_moving import supercell_receptance_block

LAW = Damping(kind="causal")


@pytest.mark.parametrize("eta", [0.01, 0.25, 1.0])
def test_causal_law_holds_the_loss_factor_across_its_band(eta):
    f = np.logspace(math.log10(20.0), math.log10(5000.0), 301)  # not the fit's frequencies
    k = LAW.factor(eta, 2 * math.pi * f)
    assert np.max(np.abs(k.imag / k.real / eta - 1.0)) < 0.01
    # outside the band the loss factor falls away (no loss at the static end)
    lo = LAW.factor(eta, 2 * math.pi * np.array([0.01, 0.1]))
    assert np.all(lo.imag / lo.real < np.array([0.01, 0.1]) * eta)


def test_causal_law_static_limit_is_the_given_real_stiffness_and_time_responses_are_real():
    assert LAW.factor(1.0, 0.0) == 1.0
    om = 2 * math.pi * np.array([0.3, 7.0, 66.7, 1000.0, 2e4])
    np.testing.assert_allclose(LAW.factor(0.25, -om), np.conj(LAW.factor(0.25, om)), rtol=1e-15)


@pytest.mark.parametrize("eta", [0.25, 1.0])
def test_causal_law_obeys_kramers_kronig_constant_q_slope(eta):
    # a loss angle phi = arctan(eta) held over a band makes d ln|k| / d ln omega = (2/pi) phi (constant-Q law,
    # Kjartansson 1979) at mid-band: the storage stiffness the law must pay for its loss factor
    law = LAW.ladder(eta)
    assert np.all(law.omega_j > 0) and np.all(law.a_j >= 0)  # poles at i omega_j: upper half plane, causal
    f = np.array([200.0, 400.0])
    k = np.abs(LAW.factor(eta, 2 * math.pi * f))
    slope = math.log(k[1] / k[0]) / math.log(2.0)
    assert slope == pytest.approx(2 / math.pi * math.atan(eta), rel=0.03)


def test_causal_law_anchored_at_a_frequency_has_its_storage_stiffness_there():
    law = Damping(kind="causal", stiffness_at=100.0)
    assert law.factor(1.0, 2 * math.pi * 100.0).real == pytest.approx(1.0, rel=1e-12)
    assert 0.1 < law.factor(1.0, 0.0) < 0.5  # the static stiffness follows from the law (ballast, eta = 1)


@pytest.mark.parametrize("kw, key", [({"band": (50.0, 20.0)}, "damping_band"), ({"band": (0.0, 10.0)}, "damping_band"),
                                     ({"stiffness_at": "dynamic"}, "damping_stiffness_at"),
                                     ({"stiffness_at": -5.0}, "damping_stiffness_at")])
def test_causal_law_bad_settings_name_the_key(kw, key):
    with pytest.raises(InputError, match=key):
        Damping(kind="causal", **kw)


def test_causal_law_refuses_a_loss_factor_it_cannot_hold():
    with pytest.raises(InputError, match="loss factor = 3 with damping"):
        LAW.factor(3.0, 100.0)
    # a case names the key, before anything is solved
    with pytest.raises(InputError, match=r"^track.ballast.loss_factor = 2 with damping = \"causal\""):
        load_case(overrides={"track": {"damping": "causal", "ballast": {"loss_factor": 2.0}}})
    with pytest.raises(InputError, match=r"sleepers \(index 1\) ballast.loss_factor = 2"):
        load_case(overrides={"track": {"damping": "causal", "supercell": {
            "bays": 2, "sleepers": [{"index": 1, "ballast": {"loss_factor": 2.0}}]}}})


def test_causal_receptances_periodic_quadrature_and_one_bay_supercell_agree():
    # two quadratures built differently (one bay's lattice sums; the super-cell's phased sums, home wave split)
    track = paper_track().with_damping("causal")
    rows = np.arange(-4, 5)
    for sigma in (0.0, 0.3):
        a = receptance_block(track, 40.0, sigma, rows, offsets=(0.0, 0.2), rtol=1e-10, extra_segments=24)
        b = supercell_receptance_block(SupercellTrack(track=track), 40.0, sigma, rows, offsets=(0.0, 0.2),
                                       rtol=1e-10, extra_segments=24)
        assert np.max(np.abs(a - b)) < 1e-8 * np.abs(a).max()


def test_causal_case_keys_read_and_repeat(tmp_path):
    case = load_case(overrides={"track": {"damping": "causal", "damping_band": [10, 2000],
                                          "damping_stiffness_at": 50.0}})
    d = case.track.damping
    assert (d.kind, d.band, d.stiffness_at) == ("causal", (10.0, 2000.0), 50.0)
    assert case.spec["track"]["damping_band"] == [10.0, 2000.0]
    again = load_case(overrides={"track": case.spec["track"]})
    assert again.track.damping == d
    with pytest.raises(InputError, match="damping_band"):
        load_case(overrides={"track": {"damping": "causal", "damping_band": [10]}})


def test_causal_keys_with_another_damping_say_they_are_unused():
    from fourail.errors import InputDroppedWarning

    with pytest.warns(InputDroppedWarning, match="damping_band used by damping = \"causal\" only"):
        load_case(overrides={"track": {"damping": "viscous", "damping_band": [10, 100]}})
