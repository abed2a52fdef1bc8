"""Files through the shell and the Volume class: `volume TYPE -file FILE`, raw files
with their sample type, byte order, offset, spacing and origin, `VOL write -file`,
`meshwrite` to .vtp/.vtk and PLY quality — each checked with the format's own library."""

import numpy as np
import pytest

from rqs.modules.registry import registry
from rqs.objects.volume import Volume
from rqs.tcl.errors import TclError

nib = pytest.importorskip('nibabel')
vtk = pytest.importorskip('vtk')
RNG = np.random.default_rng(20)


@pytest.fixture
def interp():
    from rqs.modules import base_commands
    from rqs.tcl.interp import Interp

    it = Interp()
    base_commands.install(it)
    return it


def error_of(interp, script):
    with pytest.raises(TclError) as err:
        interp.eval(script)
    return err.value.message


def _nifti(path, data_xyz, affine):
    nib.save(nib.Nifti1Image(data_xyz, affine), str(path))
    return str(path)


def _affine(spacing_xyz, origin_xyz):
    affine = np.diag(list(spacing_xyz) + [1.0])
    affine[:3, 3] = origin_xyz
    return affine


def test_volume_float_file_takes_size_and_world_from_the_header(interp, tmp_path):
    data = RNG.integers(-1000, 3000, (6, 5, 4)).astype(np.int16)     # [x][y][z]
    path = _nifti(tmp_path / 'ct.nii.gz', data, _affine((0.5, 1.0, 2.0), (-3, 4, 10)))
    vol = interp.eval(f'volume float -file {path}')
    assert [interp.eval(f'{vol} {q}') for q in ('width', 'height', 'depth')] == ['6', '5', '4']
    assert interp.eval(f'{vol} world') == '{-3.0 4.0 10.0} {-0.5 8.0 16.0}'
    volume = registry(interp).get(vol)
    np.testing.assert_array_equal(volume.data, data.transpose(2, 1, 0).astype(np.float32))
    assert float(interp.eval(f'{vol} value {{-2.5 5 12}}')) == data[1, 1, 1]


def test_volume_byte_file_quantizes_and_keeps_the_scale(interp, tmp_path):
    data = RNG.integers(-1000, 3000, (6, 5, 4)).astype(np.int16)
    path = _nifti(tmp_path / 'ct.nii', data, np.eye(4))
    vol = interp.eval(f'volume byte -file {path}')
    volume = registry(interp).get(vol)
    lo, hi = float(data.min()), float(data.max())
    expected = np.clip(np.floor((data.transpose(2, 1, 0) - lo) / (hi - lo) * 255), 0, 255)
    np.testing.assert_array_equal(volume.data, expected.astype(np.uint8))
    assert volume.scale == (lo, hi)
    assert volume.to_function_units(255) == pytest.approx(hi)


def test_four_d_oblique_and_dicom_options(interp, tmp_path):
    data = RNG.random((4, 5, 6, 3)).astype(np.float32)
    path = _nifti(tmp_path / 'f.nii.gz', data, np.eye(4))
    assert 'frame=N (-frame N)' in error_of(interp, f'volume float -file {path}')
    vol = interp.eval(f'volume float -file {path} -frame 2')
    np.testing.assert_array_equal(registry(interp).get(vol).data, data[..., 2].transpose(2, 1, 0))
    c, s = np.cos(0.4), np.sin(0.4)
    oblique = np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    path = _nifti(tmp_path / 'o.nii', data[..., 0], oblique)
    assert 'oblique' in error_of(interp, f'volume float -file {path}')
    vol = interp.eval(f'volume float -file {path} -resample')
    assert registry(interp).get(vol).data.ndim == 3


def test_bad_files_are_errors_naming_the_file_and_leave_objects_alone(interp, tmp_path):
    vol = interp.eval('volume float 2 2 2')
    (tmp_path / 'bad.nii').write_text('no header here')
    message = error_of(interp, f'{vol} read -file {tmp_path / "bad.nii"}')
    assert 'bad.nii' in message and 'wrong magic' in message
    assert interp.eval(f'{vol} width') == '2'
    assert 'no such file' in error_of(interp, f'volume float -file {tmp_path / "none.nii"}')
    assert 'no such file' in error_of(interp, f'volume float -file {tmp_path / "x.raw"}')
    (tmp_path / 'x.raw').write_bytes(bytes(8))
    assert 'raw files need' in error_of(interp, f'volume float -file {tmp_path / "x.raw"}')


def test_raw_sample_type_byte_order_offset_spacing_origin(interp, tmp_path):
    data = RNG.integers(-30000, 30000, (3, 4, 5)).astype('>i2')          # [z][y][x]
    (tmp_path / 'v.raw').write_bytes(b'\0' * 16 + data.tobytes())
    vol = interp.eval(f'volume float 5 4 3 -raw {tmp_path / "v.raw"} -type int16 -byteorder big '
                      f'-offset 16 -spacing {{0.5 1 2}} -origin {{1 2 3}}')
    np.testing.assert_array_equal(registry(interp).get(vol).data, data.astype(np.float32))
    assert interp.eval(f'{vol} world') == '{1.0 2.0 3.0} {3.0 5.0 7.0}'
    message = error_of(interp, f'volume float 5 4 4 -raw {tmp_path / "v.raw"} -type int16')
    assert 'v.raw' in message and 'need' in message


@pytest.mark.parametrize('name', ['out.nii.gz', 'out.nrrd'])
def test_volume_write_file_opens_at_the_same_place(interp, tmp_path, name):
    sphere = interp.eval('fsphere -radius 1 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}')
    vol = interp.eval(f'volume byte 9 8 7 -function {sphere}')
    interp.eval(f'{vol} write -file {tmp_path / name}')
    volume = registry(interp).get(vol)
    back = Volume.read(str(tmp_path / name))          # float: the file's units
    np.testing.assert_allclose(back.world, volume.world)
    # float32 samples and (NIfTI) float32 slope and intercept: 7 digits of the range
    np.testing.assert_allclose(back.data, volume.to_function_units(volume.data), atol=1e-5)


def test_meshwrite_vtp_vtk_and_ply_keep_the_error_image(interp, tmp_path):
    from plyfile import PlyData
    from vtk.util.numpy_support import vtk_to_numpy

    interp.eval('load_module march; load_module rqs.so InstallRQS')
    sphere = interp.eval('fsphere -radius 1 -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}')
    vol = interp.eval(f'volume float 12 12 12 -function {sphere}')
    surf = interp.eval(f'march {vol} -low [{vol} min] -high 0')
    interp.eval(f'pdpImage {sphere} {surf}')
    mesh = registry(interp).get(surf)
    error = mesh.vertex_data['error']
    for name, reader in (('e.vtp', vtk.vtkXMLPolyDataReader()), ('e.vtk', vtk.vtkPolyDataReader())):
        interp.eval(f'meshwrite {surf} {tmp_path / name}')
        reader.SetFileName(str(tmp_path / name))
        reader.Update()
        data = reader.GetOutput().GetPointData()
        np.testing.assert_array_equal(vtk_to_numpy(data.GetArray('error')), error)
        np.testing.assert_array_equal(vtk_to_numpy(data.GetArray('band')), mesh.vertex_band)
    interp.eval(f'meshwrite {surf} {tmp_path / "e.ply"}')
    vertex = PlyData.read(str(tmp_path / 'e.ply'))['vertex'].data
    np.testing.assert_allclose(vertex['quality'], error, rtol=1e-6)
    again = interp.eval(f'meshread {tmp_path / "e.ply"}')
    np.testing.assert_allclose(registry(interp).get(again).vertex_data['error'], error, rtol=1e-6)


def test_a_volume_says_its_files_frame_and_unit(interp, tmp_path):
    """`vol0 space` / `vol0 units` (QA B45): the frame each file's own library names --
    nibabel's axis codes for NIfTI, pynrrd's `space` field -- so that the mirrored worlds
    of one scan read from DICOM (LPS) and from NIfTI (RAS) can be told apart."""
    nrrd = pytest.importorskip('nrrd')
    data = np.zeros((4, 5, 6), np.int16)
    affine = np.diag([0.5, 0.5, 2.0, 1.0])
    image = nib.Nifti1Image(data, affine)
    image.header.set_xyzt_units('mm')
    nib.save(image, tmp_path / 'a.nii')
    nrrd.write(str(tmp_path / 'b.nrrd'), data, {'space': 'left-posterior-superior',
                                                'space directions': np.eye(3)})
    back = nib.load(tmp_path / 'a.nii')
    assert ''.join(nib.aff2axcodes(back.affine)) == 'RAS'
    assert back.header.get_xyzt_units()[0] == 'mm'
    assert nrrd.read_header(str(tmp_path / 'b.nrrd'))['space'] == 'left-posterior-superior'
    a = interp.eval(f'volume float -file {tmp_path / "a.nii"}')
    b = interp.eval(f'volume float -file {tmp_path / "b.nrrd"}')
    assert interp.eval(f'{a} space') == 'RAS' and interp.eval(f'{a} units') == 'mm'
    assert interp.eval(f'{b} space') == 'LPS'
    c = interp.eval('volume float 2 2 2')
    assert interp.eval(f'{c} space') == '' and interp.eval(f'{c} units') == ''
