"""The optional libraries load on first use; a missing one names its extra."""

import subprocess
import sys

import numpy as np
import pytest

from rqs.errors import MissingExtraError
from rqs.objects import formats


def test_importing_the_package_loads_no_optional_library_and_nothing_of_the_shell():
    code = ('import sys, rqs.objects.formats; '
            'print(sorted(m for m in sys.modules if m.split(".")[0] in '
            '("nibabel", "nrrd", "pydicom", "tifffile", "vtk", "trimesh", "pyvista", "scipy") '
            'or m.startswith(("rqs.tcl", "rqs.gl", "rqs.modules"))))')
    run = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True)
    assert run.stdout.strip() == '[]'


@pytest.mark.parametrize('module, extra, call', [
    ('nibabel', 'nifti', lambda: formats.read_nifti('x.nii')),
    ('nrrd', 'nrrd', lambda: formats.write_nrrd('x.nrrd', np.zeros((2, 2, 2)))),
    ('pydicom', 'dicom', lambda: formats.read_dicom('.')),
    ('tifffile', 'tiff', lambda: formats.read_tiff('x.tif')),
    ('trimesh', 'trimesh', lambda: formats.to_trimesh(np.zeros((3, 3)), [[0, 1, 2]])),
    ('pyvista', 'pyvista', lambda: formats.to_pyvista(np.zeros((3, 3)), [[0, 1, 2]]))])
def test_a_missing_library_names_the_extra(monkeypatch, module, extra, call):
    monkeypatch.setitem(sys.modules, module, None)          # makes `import module` fail
    with pytest.raises(MissingExtraError, match=rf'\[{extra}\]') as info:
        call()
    assert info.value.extra == extra


def test_sample_files_of_installed_packages(monkeypatch):
    from rqs.objects.formats.samples import sample_path

    assert sample_path('anatomical').endswith('anatomical.nii')
    monkeypatch.setattr('importlib.util.find_spec', lambda name: None)
    with pytest.raises(MissingExtraError, match=r'MNI152 T1 template needs the Python package '
                                                r'"nilearn".*\[demo\]'):
        sample_path('mni152')
