"""RQS objects: the library's data — analytic functions, volumes, surfaces and their files.

    functions   Sphere, Cylinder, Hyperboloid, Torus, MarschnerLobb (App. A.1)
    volume      Volume: a node-centred grid, data[z, y, x] (Sec. 2.2, App. C.2.2)
    surface     MeshSurface, SplineSurface (App. C.2.3)
    vdf         VDF volume files (App. A.3)
    meshio      PLY, OBJ and STL mesh files
    formats/    standard volume formats (NIfTI, NRRD, DICOM, TIFF, raw, ...) and
                mesh exports (PLY, VTK)

Nothing here knows Tcl: errors are rqs.errors' exceptions, and the shell's
commands and widget subcommands over these classes live in rqs.modules.
"""

from rqs.lazy import lazy_exports  # noqa: E402

__getattr__, __dir__ = lazy_exports(__name__, {})   # rqs.objects.formats etc. on first use
