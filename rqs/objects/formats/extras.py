"""Optional dependencies, imported on first use with an error that names the extra."""

import importlib

from rqs.errors import MissingExtraError

# module -> (package on PyPI, rqs extra)
_EXTRAS = {
    'nibabel': ('nibabel', 'nifti'),
    'nrrd': ('pynrrd', 'nrrd'),
    'pydicom': ('pydicom', 'dicom'),
    'tifffile': ('tifffile', 'tiff'),
    'trimesh': ('trimesh', 'trimesh'),
    'pyvista': ('pyvista', 'pyvista'),
}


def require(module, what):
    """Import `module`, or raise MissingExtraError saying `what` needs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        package, extra = _EXTRAS[module]
        raise MissingExtraError(package, extra, what) from None
