"""Gallery image scraper: the PNG files an example wrote with `fourail.plotting.save`.

The examples save their figures themselves (as the command line does), which
closes them, so sphinx-gallery's matplotlib scraper finds none. This scraper
moves every PNG file that appeared in the example's folder (a scratch copy of
``examples/`` under ``docs/_build``) into the gallery's image folder, in the
order written, after each code block.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from sphinx_gallery.scrapers import figure_rst


def png_scraper(block, block_vars, gallery_conf) -> str:
    """The reST of the PNG files the code block just wrote.

    Parameters
    ----------
    block : tuple
        The code block (unused).
    block_vars : dict
        sphinx-gallery's block variables (``src_file``, ``image_path_iterator``).
    gallery_conf : dict
        The gallery configuration (``src_dir``).

    Returns
    -------
    str
        The reST that shows the images.
    """
    folder = Path(block_vars["src_file"]).parent
    written = sorted(folder.glob("*.png"), key=lambda p: p.stat().st_mtime_ns)
    names = []
    for png in written:
        target = next(block_vars["image_path_iterator"])
        shutil.move(str(png), target)
        names.append(target)
    return figure_rst(names, gallery_conf["src_dir"])
