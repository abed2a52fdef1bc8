"""rqs — the Reconstruction Quantification (sub)System, as a Python library and a Tcl shell.

A notebook session needs only ``import rqs``::

    s = rqs.sphere(radius=0.8)                          # F = |x|² − 0.8²
    vol = rqs.Volume.from_function(s, (32, 32, 32), "float")
    surf = rqs.march(vol, -1.0, 0.0)                     # a MeshSurface of F <= 0
    rqs.gsap(s, surf).value, rqs.pdp(s, surf, seed=1).value

Functions: sphere, cylinder, hyperboloid, torus, marschner_lobb.
Data: Volume (from_function, from_array, read, write_file, read_vdf, write_vdf), MeshSurface,
SplineSurface, read_mesh, write_mesh.
Reconstruction: march, track, rawcon, tricon, splcon (rqs.algorithms).
Metrics: gsap, vp, pdp, ivp, pdp_image, ivp_image and their result types
(rqs.metrics).  Errors: RQSError and its kinds (rqs.errors).
The shell: Interp (embed the Tcl interpreter), TclError.
docs/api.md shows a whole session.  Names load their modules on first use,
so ``import rqs`` (and the shell's start) imports no numpy.
"""

__version__ = "0.1.0"

# name -> the module that defines it
_EXPORTS = {
    **dict.fromkeys(("sphere", "cylinder", "hyperboloid", "torus", "marschner_lobb",
                     "Sphere", "Cylinder", "Hyperboloid", "Torus", "MarschnerLobb"),
                    "rqs.objects.functions"),
    "Volume": "rqs.objects.volume",
    **dict.fromkeys(("MeshSurface", "SplineSurface"), "rqs.objects.surface"),
    **dict.fromkeys(("read_mesh", "write_mesh"), "rqs.objects.meshio"),
    **dict.fromkeys(("march", "track", "rawcon", "tricon", "splcon"), "rqs.algorithms"),
    **dict.fromkeys(("gsap", "vp", "pdp", "ivp", "pdp_image", "ivp_image", "GsapResult",
                     "VpResult", "MonteCarloResult", "ErrorRange"), "rqs.metrics"),
    **dict.fromkeys(("RQSError", "InputError", "ParameterError", "CoverageError",
                     "FileFormatError", "FileAccessError", "MissingExtraError"), "rqs.errors"),
    "Interp": "rqs.tcl.interp",
    "TclError": "rqs.tcl.errors",
}

__all__ = sorted(_EXPORTS)

from rqs.lazy import lazy_exports  # noqa: E402  (after the table it serves)

__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
