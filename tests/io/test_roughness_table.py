"""Case-file roughness: spectrum realisations and the contact filter applied before solving."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fourail
from fourail import bands as fbands
from fourail.components.hertz import contact_semi_axes
from fourail.roughness.contact_filter import (
    contact_filter_1d,
    contact_filter_2d,
    contact_filter_transfer,
)
from fourail.roughness.periodic import Harmonic, HarmonicSum, Profile, Smooth
from fourail.io.roughness_table import (
    ContactFilter,
    case_roughness,
    contact_filter_from_mapping,
    roughness_realisations,
)
from fourail.roughness.spectrum import load_spectrum_preset
from fourail.errors import InputError

TRACK = fourail.paper_track()
L = TRACK.sleeper_spacing
W, R_W, R_R = 100e3, 0.575, 0.3  # paper wheel load and radius; a 300 mm rail crown
SPEC = {"type": "spectrum", "preset": "iso3095", "period_bays": 2, "seed": 3}


def _realise(spec=SPEC, filt=None, **kw):
    return roughness_realisations(spec, filt, speed=40.0, track=TRACK, wheel_load=W, wheel_radius=R_W, **kw)


def _line_bands(profile: Profile):
    """Band numbers and mean squares of the lines the solver takes from ``profile`` (after its 2 cm limit).

    Bands outside the spectrum hold FFT rounding noise (~1e-32 of the mean
    square); they are dropped as in `fourail.roughness.spectrum.analyse_profile`.
    """
    p, z = profile.line_coefficients()
    pos = p > 0
    lam = profile.period_bays_ * profile.sleeper_spacing / p[pos]
    b, e, n = fbands.band_energies(lam, 2 * np.abs(z[pos]) ** 2, "wavelength")
    keep = e > 1e-20 * e.sum()
    return b[keep], e[keep], n[keep]


# ---------------------------------------------------------------------------
# Contact filter through the case path
# ---------------------------------------------------------------------------


def test_hertz_half_length_of_the_case_wheel():
    """a follows from Hertz theory for W = 100 kN, R_w = 0.575 m, R_r = 0.3 m (7.98 mm)."""
    f = contact_filter_from_mapping({"rail_radius": R_R}, wheel_load=W, wheel_radius=R_W)
    a, _ = contact_semi_axes(W, R_W, R_R)
    assert f.half_length == a == pytest.approx(7.98e-3, abs=0.01e-3)
    assert f.model == "1d" and f.half_width is None
    # a larger load gives a longer patch, a ~ W^(1/3)
    f8 = contact_filter_from_mapping({"rail_radius": R_R, "load": 8 * W}, wheel_load=W, wheel_radius=R_W)
    assert f8.half_length == pytest.approx(2 * a, rel=1e-12)
    given = contact_filter_from_mapping({"half_length": 0.006})
    assert given.half_length == 0.006
    f2 = contact_filter_from_mapping({"model": "2d", "alpha": 0.5, "rail_radius": R_R}, wheel_load=W,
                                     wheel_radius=R_W)
    assert f2.half_width == pytest.approx(contact_semi_axes(W, R_W, R_R)[1], rel=1e-12)


def test_contact_filter_reduces_the_solver_roughness_by_the_band_attenuation():
    """Through [contact_filter] the band levels the solver sees drop by the filter's band attenuation.

    Exactly by the mean of |H(k)|^2 over the band's lines (each line carries
    the same share of the band energy); within 0.3 dB of the band attenuation
    `contact_filter_band_db`, which averages over ln k rather than over the
    lines uniform in k (the difference grows with the filter's slope within
    the band; 0.07 dB at 2 cm, below 0.03 dB from 5 cm up).
    """
    plain = _realise()[0]
    filt_spec = {"rail_radius": R_R}
    filtered = _realise(filt=filt_spec)[0]
    b0, e0, _ = _line_bands(plain)
    b1, e1, _ = _line_bands(filtered)
    assert b0.tolist() == b1.tolist()
    drop = 10 * np.log10(e1 / e0)
    f = contact_filter_from_mapping(filt_spec, wheel_load=W, wheel_radius=R_W)
    centres = 10.0 ** (b0 / 10.0)
    p, _ = plain.line_coefficients()
    p = p[p > 0]
    lam = 2 * L / p
    for n, d in zip(b0, drop):
        in_band = np.ceil(10 * np.log10(lam) - 0.5) == n
        exact = 10 * np.log10(np.mean(contact_filter_1d(2 * math.pi / lam[in_band], f.half_length)))
        assert d == pytest.approx(exact, abs=1e-9)
    complete = centres / 10**0.05 >= 0.02  # bands the 2 cm profile limit leaves whole
    assert np.allclose(drop[complete], f.band_db(centres[complete]), atol=0.3)
    # ~0 dB at 40 cm, a large cut at the short end
    assert -0.05 < drop[0] < 0 and drop[complete][-1] < -4.0


def test_contact_filter_acts_on_harmonics_profiles_and_smooth_rails():
    f = ContactFilter(half_length=0.008)
    h = Harmonic(amplitude=10e-6, wavelength=0.05)
    fh = f.apply(h)
    assert fh.amplitude == pytest.approx(10e-6 * contact_filter_transfer(2 * math.pi / 0.05, 0.008), rel=1e-14)
    assert fh.wavelength == h.wavelength
    s = f.apply(HarmonicSum((h, Harmonic(amplitude=1e-6, wavelength=0.3))))
    assert [c.amplitude for c in s.harmonics][0] == fh.amplitude
    assert f.apply(Smooth()) == Smooth()
    spec = {"type": "harmonic", "amplitude": 10e-6, "wavelength": 0.05}
    (r,) = _realise(spec, {"half_length": 0.008})
    assert r.amplitude == fh.amplitude
    # the 2-d filter is a power filter: each line scaled by sqrt(|H|^2)
    f2 = ContactFilter(half_length=0.008, model="2d", half_width=0.005, alpha=0.5)
    assert f2.apply(h).amplitude == pytest.approx(
        10e-6 * math.sqrt(contact_filter_2d(2 * math.pi / 0.05, 0.008, 0.005, 0.5)), rel=1e-12)
    # the lateral averaging fills the zeros of the 1-d filter: at 1 cm 2-d passes more
    lam = np.array([0.0126])
    assert f2.band_db(lam)[0] > f.band_db(lam)[0]


def test_profile_file_is_filtered_like_the_realised_spectrum(tmp_path):
    """A profile read from a file gets the same FFT filter as a spectrum realised in the case."""
    from fourail.io.csv import write_profile_csv
    from fourail.roughness.synthesis import realise_profile

    x, z = realise_profile(load_spectrum_preset("iso3095"), 2 * L, seed=3)
    write_profile_csv(tmp_path / "p.csv", x, z)
    spec = {"type": "profile", "file": "p.csv", "period_bays": 2}
    (from_file,) = _realise(spec, {"rail_radius": R_R}, folder=tmp_path)
    (realised,) = _realise(SPEC, {"rail_radius": R_R})
    assert np.allclose(from_file.z, realised.z, rtol=0, atol=1e-15)
    (unfiltered,) = _realise(spec, None, folder=tmp_path)
    assert np.array_equal(unfiltered.z, z)


# ---------------------------------------------------------------------------
# Realisations
# ---------------------------------------------------------------------------


def test_realisations_differ_between_seeds_and_reproduce_with_one_seed():
    a = _realise({**SPEC, "realisations": 3})
    b = _realise({**SPEC, "realisations": 3})
    c = _realise({**SPEC, "seed": 4, "realisations": 3})
    one = _realise(SPEC)
    assert len(a) == 3 and all(isinstance(r, Profile) for r in a)
    assert all(x.z == y.z for x, y in zip(a, b))  # same seed: same profiles
    assert a[0].z == one[0].z  # the first of R is the single realisation of that seed
    assert all(not np.allclose(x.z, y.z) for x, y in zip(a, c))  # another seed: other phases
    assert not np.allclose(a[0].z, a[1].z) and not np.allclose(a[1].z, a[2].z)
    # every realisation reproduces the band levels (only the phases are random)
    e = [_line_bands(r)[1] for r in a]
    assert np.allclose(10 * np.log10(e[1] / e[0]), 0, atol=1e-9)
    assert np.allclose(10 * np.log10(e[2] / e[0]), 0, atol=1e-9)
    iso = load_spectrum_preset("iso3095")
    assert 10 * np.log10(e[0][0] / 1e-12) == pytest.approx(iso.level_db[0], abs=1e-9)


def test_case_roughness_takes_the_hertz_inputs_from_the_case(tmp_path):
    wheels = [fourail.paper_wheel()]
    spec = {
        "roughness": {**SPEC, "realisations": 2},
        "contact_filter": {},  # Hertz with the preset wheel radius 0.575 m and the wheel's rail radius
        "wheels": [{"position": 0.0, "wheel_radius": R_W, "rail_radius": R_R}],
    }
    rs = case_roughness(spec, speed=40.0, track=TRACK, wheels=wheels, folder=tmp_path)
    ref = _realise({**SPEC, "realisations": 2}, {"rail_radius": R_R})
    assert len(rs) == 2 and all(x.z == y.z for x, y in zip(rs, ref))
    del spec["wheels"][0]["wheel_radius"]  # the preset's wheel radius is the same 0.575 m
    assert case_roughness(spec, speed=40.0, track=TRACK, wheels=wheels)[0].z == ref[0].z
    assert case_roughness({}, speed=40.0, track=TRACK, wheels=wheels) == [Smooth()]
    two = [fourail.paper_wheel(0.0), fourail.Wheel(position=-3.3, static_load=80e3)]
    with pytest.raises(InputError, match="different static loads"):
        case_roughness(spec, speed=40.0, track=TRACK, wheels=two)
    spec["contact_filter"] = {"half_length": 0.008}
    assert len(case_roughness(spec, speed=40.0, track=TRACK, wheels=two)) == 2
    # a spectrum file next to the case
    (tmp_path / "rail.csv").write_text("wavelength_m,level_db\n0.1,3.0\n0.05,0.0\n")
    rs = case_roughness({"roughness": {"type": "spectrum", "file": "rail.csv", "period_bays": 2}},
                        speed=40.0, track=TRACK, wheels=wheels, folder=tmp_path)
    _, e, _ = _line_bands(rs[0])
    assert np.allclose(10 * np.log10(e / 1e-12), [3.0, 0.0], atol=1e-9)


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "spec, filt, message",
    [
        ({**SPEC, "realisation": 2}, None, r"unknown key in \[roughness\]: realisation"),
        ({**SPEC, "realisations": 0}, None, "roughness.realisations must be an integer >= 1"),
        ({**SPEC, "realisations": 2.0}, None, "roughness.realisations must be an integer >= 1"),
        ({**SPEC, "realisations": True}, None, "roughness.realisations must be an integer >= 1"),
        ({"type": "harmonic", "amplitude": 1e-6, "wavelength": 0.1, "realisations": 2}, None,
         "realisations applies to type = 'spectrum' only"),
        ({**SPEC, "seed": -1}, None, "roughness.seed must be an integer >= 0"),
        ({**SPEC, "period_bays": 0}, None, "roughness.period_bays"),
        ({**SPEC, "file": "x.csv"}, None, "exactly one of file or preset"),
        ({**SPEC, "amplitude": 1e-6}, None, "does not take amplitude"),
        (SPEC, {"half_lenght": 0.008}, r"unknown key in \[contact_filter\]: half_lenght"),
        (SPEC, {"model": "3d", "half_length": 0.008}, "contact_filter.model must be '1d' or '2d'"),
        (SPEC, {"model": "2d", "half_length": 0.008, "half_width": 0.005}, "needs alpha"),
        (SPEC, {"model": "2d", "alpha": 0.5, "half_length": 0.008}, "needs half_width"),
        (SPEC, {"model": "2d", "alpha": 0.5, "weighting": "uniform", "rail_radius": R_R}, "weighting applies"),
        (SPEC, {"alpha": 0.5, "half_length": 0.008}, "alpha applies to model = '2d' only"),
        (SPEC, {"half_length": 0.008, "rail_radius": R_R}, "not both"),
        (SPEC, {"half_length": -0.008}, "contact_filter.half_length must be > 0"),
        (SPEC, {}, "needs half_length"),
        (SPEC, {"rail_radius": -0.3}, "contact_filter.rail_radius must be > 0"),
        (SPEC, {"weighting": "gauss", "rail_radius": R_R}, "weighting must be 'uniform' or 'pressure'"),
    ],
)
def test_bad_keys_and_values_are_named(spec, filt, message):
    with pytest.raises(InputError, match=message):
        _realise(spec, filt)
