"""meshwrite's PLY carries the error image as MeshLab's quality and as vertex colours
through the colormap: the ends of the error range take the colormap's ends (matplotlib's
viridis is the independent truth for the named map)."""

import numpy as np
import pytest

from rqs.modules import base_commands
from rqs.tcl.interp import Interp

plyfile = pytest.importorskip("plyfile")
matplotlib = pytest.importorskip("matplotlib")


def _shell():
    interp = Interp()
    base_commands.install(interp)
    return interp


def _session(tmp_path, *options):
    interp = _shell()
    path = tmp_path / "error.ply"
    interp.eval("load_module march; load_module pdp; "
                "fsphere -radius 1 -point {0 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}; "
                "volume float 12 12 12 -function sph0; march vol0 -low -10 -high 0; "
                "pdpImage sph0 surf0")
    interp.eval(f"meshwrite surf0 {{{path}}} {' '.join(options)}")
    return plyfile.PlyData.read(str(path))["vertex"]


def test_viridis_colours_carry_the_error_range(tmp_path):
    vertex = _session(tmp_path, "-colormap viridis")
    error = np.asarray(vertex["quality"])
    rgb = np.stack([vertex["red"], vertex["green"], vertex["blue"]], 1)
    viridis = matplotlib.colormaps["viridis"]
    for i, t in ((int(np.argmin(error)), 0.0), (int(np.argmax(error)), 1.0)):
        expected = np.round(np.asarray(viridis(t)[:3]) * 255)
        assert np.abs(rgb[i].astype(int) - expected).max() <= 1
    # colours rise with the error: the mean green of viridis grows monotonically
    order = np.argsort(error)
    assert rgb[order[-10:], 1].mean() > rgb[order[:10], 1].mean()


def test_default_colormap_and_other_formats(tmp_path):
    vertex = _session(tmp_path)
    assert {"red", "green", "blue", "quality"} <= set(vertex.data.dtype.names)
    interp = _shell()
    with pytest.raises(Exception, match="bad colormap"):
        interp.eval("load_module march; volume float 4 4 4; "
                    f"meshread {{{tmp_path / 'error.ply'}}}; "
                    f"meshwrite surf0 {{{tmp_path / 'x.ply'}}} -colormap nosuch")
