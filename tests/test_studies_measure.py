"""Chapter 6's point function: sample, reconstruct, measure -- checked against geometry."""

import numpy as np
import pytest

from rqs.errors import InputError
from rqs.studies.measure import (
    CHAPTER6_WORLD,
    check_point,
    make_reference,
    make_volume,
    reconstruct_and_measure,
    reconstruction,
)

SPHERE = {"reference": "sphere", "radius": 1.0}
CONE = {"reference": "hyperboloid", "radius": 1.0, "height": 1.0}
FEW = {"ivp": {"metric": "ivp", "nsamples": 2000}}


@pytest.mark.parametrize("datatype", ["float", "byte"])
def test_the_sphere_at_tau_0_is_reconstructed_at_radius_1(datatype):
    _, surface, (low, high) = reconstruction(
        {**SPHERE, "grid": 32, "datatype": datatype, "algorithm": "march"})
    radius = np.linalg.norm(surface.vertices, axis=1)
    voxel = 3.0 / 31  # Chapter 6's box -1.5..1.5 on 32 nodes
    assert abs(radius.mean() - 1.0) < voxel / 4
    assert np.abs(radius - 1.0).max() < voxel
    assert low < high


def test_tau_moves_the_sphere_to_radius_sqrt_1_plus_tau():
    _, surface, _ = reconstruction({**SPHERE, "grid": 40, "tau": 0.44, "algorithm": "march"})
    assert np.linalg.norm(surface.vertices, axis=1).mean() == pytest.approx(1.2, abs=0.01)


def test_inside_above_gives_the_same_sphere_from_the_other_side():
    _, below, _ = reconstruction({**SPHERE, "grid": 24, "algorithm": "march"})
    _, above, _ = reconstruction({**SPHERE, "grid": 24, "algorithm": "march",
                                  "inside": "above"})
    assert np.linalg.norm(above.vertices, axis=1).mean() == pytest.approx(
        np.linalg.norm(below.vertices, axis=1).mean(), abs=1e-6)


def test_a_row_has_counts_metrics_and_stage_times():
    row = reconstruct_and_measure({**SPHERE, "grid": 16, "algorithm": "march"}, 7)
    assert row["components"] == 1 and row["polygons"] > 0
    for label in ("gsap_abs", "pdp", "ivp"):
        assert row[label] >= 0 and f"seconds_{label}" in row
    assert row["pdp_error"] > 0 and row["ivp_error"] > 0
    assert row["gsap_abs_exact"] == pytest.approx(4 * np.pi)  # the unit sphere's area
    assert row["gsap_abs"] == pytest.approx(
        abs(row["gsap_abs_estimate"] - 4 * np.pi) / (4 * np.pi))
    assert {"seconds_sample", "seconds_reconstruct"} <= set(row)


def test_the_seed_makes_the_monte_carlo_repeatable():
    params = {**SPHERE, "grid": 16, "algorithm": "march", "metrics": FEW}
    assert reconstruct_and_measure(params, 5)["ivp"] == reconstruct_and_measure(params, 5)["ivp"]
    assert reconstruct_and_measure(params, 5)["ivp"] != reconstruct_and_measure(params, 6)["ivp"]


def test_two_sheets_are_two_components():
    # x² + y² − z² = −0.25: two sheets, one above and one below the apex
    params = {**CONE, "grid": 32, "tau": -0.25, "metrics": FEW}
    assert reconstruct_and_measure({**params, "algorithm": "march"}, 1)["components"] == 2
    assert reconstruct_and_measure({**params, "algorithm": "track"}, 1)["components"] == 1


def test_a_spline_surface_counts_patches_and_a_metric_that_does_not_apply_is_a_note():
    row = reconstruct_and_measure({**SPHERE, "grid": 12, "algorithm": "splcon",
                                   "metrics": {"vp": {"metric": "vp"}, **FEW}}, 1)
    assert row["patches"] > 0 and "polygons" not in row
    assert row["vp"] is None and row["notes"].startswith("vp: ")
    assert row["ivp"] > 0


def test_dense_reference_is_a_volume_and_resample_scales_its_nodes():
    reference = make_reference({**SPHERE, "dense": 33})
    assert reference.kind == "volume" and reference.shape == (33, 33, 33)
    assert np.allclose(reference.world, CHAPTER6_WORLD)
    volume = make_volume(reference, {**SPHERE, "dense": 33, "resample": 0.5})
    assert volume.shape == (17, 17, 17)
    grid = make_volume(make_reference(SPHERE), {**SPHERE, "grid": [8, 12, 16]})
    assert grid.shape == (8, 12, 16)


def test_a_file_reference_is_padded_with_its_minimum(tmp_path):
    nibabel = pytest.importorskip("nibabel")
    data = np.zeros((6, 5, 4), dtype=np.float32)  # nibabel's x, y, z
    data[2:4, 1:4, 1:3] = 10.0
    path = str(tmp_path / "box.nii")
    nibabel.save(nibabel.Nifti1Image(data, np.diag([2.0, 2.0, 2.0, 1.0])), path)
    plain = make_reference({"reference": "file", "file": path})
    padded = make_reference({"reference": "file", "file": path, "pad": 2})
    assert plain.shape == (6, 5, 4) and padded.shape == (10, 9, 8)
    assert np.allclose(padded.world[0], plain.world[0] - 4.0)
    row = reconstruct_and_measure({"reference": "file", "file": path, "pad": 1,
                                   "resample": 1.0, "tau": 5.0, "inside": "above",
                                   "algorithm": "track", "metrics": FEW}, 3)
    assert row["components"] == 1 and row["polygons"] == 2 * (2 * 3 + 3 * 2 + 2 * 2)


@pytest.mark.parametrize("params, message", [
    ({"reference": "cube", "grid": 8, "algorithm": "march"}, 'unknown reference "cube"'),
    ({**SPHERE, "grid": 8, "algorithm": "cubes"}, 'unknown algorithm "cubes"'),
    ({**SPHERE, "grid": 8, "algorithm": "march", "npts": 8}, "march takes no npts"),
    ({**SPHERE, "algorithm": "march"}, "needs grid"),
    ({**SPHERE, "grid": 8, "resample": 0.5, "algorithm": "march"}, "one of them"),
    ({**SPHERE, "resample": 0.5, "algorithm": "march"}, "resample needs a volume reference"),
    ({**SPHERE, "grid": 1, "algorithm": "march"}, "grid must be a whole number"),
    ({**SPHERE, "grid": 8, "algorithm": "march", "height": 2}, "unknown parameter height"),
    ({**SPHERE, "grid": 8, "algorithm": "march", "datatype": "short"}, "datatype must be"),
    ({**SPHERE, "grid": 8, "algorithm": "march", "tau": 0, "band": [0, 1]}, "not both"),
    ({**SPHERE, "grid": 8, "algorithm": "march", "band": [0]}, "band must be"),
    ({**SPHERE, "grid": 8, "algorithm": "march", "metrics": {"x": {"metric": "area"}}},
     'unknown metric "area"'),
    ({**SPHERE, "grid": 8, "algorithm": "march",
      "metrics": {"pdp": {"metric": "pdp", "absolute": True}}}, "has no option absolute"),
    ({"reference": "file", "grid": 8, "algorithm": "march"}, 'needs the parameter "file"'),
    ({**SPHERE, "grid": 8, "algorithm": "march", "pad": 1}, "pad must be"),
])
def test_bad_points_are_refused_before_any_work(params, message):
    with pytest.raises(InputError, match=message):
        check_point(params)


def test_run_study_checks_every_point_before_any_work(tmp_path):
    # the library refuses what the shell's sweep refuses, with the function's own words
    from rqs.objects.functions import Sphere
    from rqs.studies import Study, run_study

    with pytest.raises(InputError) as own:
        Sphere(radius=-1)
    study = Study(reconstruct_and_measure, {"reference": [{"reference": "sphere"},
                                                          {"reference": "sphere", "radius": -1}],
                                            "grid": [8], "algorithm": ["march"]})
    with pytest.raises(InputError) as err:
        run_study(study, tmp_path / "s", jobs=1)
    assert str(err.value) == str(own.value)
    assert list(tmp_path.iterdir()) == []
