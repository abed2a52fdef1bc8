"""scripts/brain.rqs end to end on a real MR image (nibabel's anatomical.nii, padded so
the head lies inside the box), and what it says when the template's package is missing."""

import os
import subprocess
import sys

import numpy as np
import pytest

nib = pytest.importorskip('nibabel')
vtk = pytest.importorskip('vtk')
SCRIPT = os.path.join(os.path.dirname(__file__), '..', 'scripts', 'brain.rqs')


def _run(*args, env=None):
    return subprocess.run([sys.executable, '-m', 'rqs', SCRIPT, *args], capture_output=True,
                          text=True, timeout=600, env=env)


def test_brain_demo_reconstructs_measures_and_writes_files(tmp_path):
    from plyfile import PlyData
    from vtk.util.numpy_support import vtk_to_numpy

    from rqs.objects.formats.samples import sample_path

    image = nib.load(sample_path('anatomical'))
    data = np.asanyarray(image.dataobj)
    padded = np.pad(data, 3, constant_values=data.min())
    affine = image.affine.copy()
    affine[:3, 3] -= affine[:3, :3] @ [3, 3, 3]           # the same world for the old voxels
    nib.save(nib.Nifti1Image(padded, affine), str(tmp_path / 'head.nii.gz'))
    run = _run(str(tmp_path / 'head.nii.gz'), str(tmp_path / 'out'), '9000')
    assert run.returncode == 0, run.stderr
    rows = [line.split() for line in run.stdout.splitlines()
            if line.split()[1:2] in (['march'], ['track'], ['tricon'], ['splcon'])]
    assert [row[1] for row in rows] == ['march', 'track', 'tricon', 'splcon'] * 2
    assert all(float(row[3]) > 0 for row in rows)            # every ivp measured
    assert 'volume head.nii.gz: 39 x 47 x 31, voxel 2 x 2 x 2' in run.stdout
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(tmp_path / 'out' / 'brain.vtp'))
    reader.Update()
    error = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray('error'))
    assert len(error) == reader.GetOutput().GetNumberOfPoints() > 100 and error.min() >= 0
    quality = PlyData.read(str(tmp_path / 'out' / 'brain.ply'))['vertex'].data['quality']
    np.testing.assert_allclose(quality, error, rtol=1e-6)
    assert (tmp_path / 'out' / 'brain.png').read_bytes()[:4] == b'\x89PNG'


def test_without_the_template_it_says_what_to_install(tmp_path):
    (tmp_path / 'stub' / 'nilearn').mkdir(parents=True)      # a nilearn without its data
    (tmp_path / 'stub' / 'nilearn' / '__init__.py').write_text('')
    env = {**os.environ, 'PYTHONPATH': os.pathsep.join([str(tmp_path / 'stub'),
                                                         os.environ.get('PYTHONPATH', '')])}
    run = _run(env=env)
    assert run.returncode == 1
    assert 'MNI152 T1 template needs the Python package "nilearn"' in run.stderr
    assert '[demo]' in run.stderr and 'python3 -m rqs scripts/brain.rqs FILE' in run.stderr
