"""`RoughnessSpectrum` as a result container: one-line repr, to_dict, to_csv through the one writer, plot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fourail.roughness import RoughnessSpectrum, load_spectrum_preset


def test_repr_is_one_line_without_arrays():
    s = load_spectrum_preset("iso3095")
    text = repr(s)
    assert "\n" not in text and "22 bands" in text and "0.398107 .. 0.00316228 m" in text
    assert "level_db" not in text and "17.1" not in text and len(text) < 160


def test_to_csv_writes_the_self_describing_header_and_reads_back(tmp_path):
    s = RoughnessSpectrum((0.1, 0.05), (3.0, -1.5), "first line\nsecond line")
    path = s.to_csv(tmp_path / "s.csv")
    assert isinstance(path, Path) and path == tmp_path / "s.csv"
    text = path.read_text()
    assert "# source: first line\n# source: second line\n" in text
    assert "# column wavelength_m [m]" in text and "# column level_db [dB re 1 um]" in text
    assert RoughnessSpectrum.from_csv(path) == s
    assert s.to_dict() == {"bands": [{"wavelength_m": 0.1, "level_db": 3.0}, {"wavelength_m": 0.05, "level_db": -1.5}],
                           "source": "first line\nsecond line"}


def test_plot_delegates_to_the_plotting_package():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fourail.plotting.roughness import plot_spectrum

    s = load_spectrum_preset("iso3095")
    fig, ax = plt.subplots()
    assert s.plot(ax=ax) is ax
    assert np.asarray(ax.get_lines()[0].get_ydata()) == pytest.approx(s.level_db)
    ax2 = plot_spectrum((np.array(s.wavelength_m), np.array(s.level_db)))  # plain arrays
    assert np.asarray(ax2.get_lines()[0].get_xdata()) == pytest.approx(np.array(s.wavelength_m) * 100)
    plt.close("all")
