"""Roughness spectra take their line labels from ``label`` as well as from their ``source``."""

from __future__ import annotations

import pytest

from fourail.errors import InputError
from fourail.roughness import load_spectrum_preset


def test_label_replaces_the_source_as_the_legend_entry():
    iso = load_spectrum_preset("iso3095")
    ax = iso.plot(label="ISO 3095 limit")
    assert [ln.get_label() for ln in ax.get_lines()][:1] == ["ISO 3095 limit"]
    assert ax.get_legend().get_texts()[0].get_text() == "ISO 3095 limit"


def test_one_label_per_spectrum_or_a_clear_error():
    from fourail.plotting.roughness import plot_spectrum

    iso = load_spectrum_preset("iso3095")
    ax = plot_spectrum([iso, iso], label=["a", "b"])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["a", "b"]
    with pytest.raises(InputError, match="one label per spectrum"):
        plot_spectrum([iso, iso], label=["a"])
