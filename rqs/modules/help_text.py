"""The help table: every RQS command and widget subcommand, grouped as Appendix C is.

Read by rqs.modules.help (the format is there); the commands' usage messages,
`help` and the shell's completion all come from these synopses.

    == GROUP                           a group of App. C
    NAME ARGS                          a command's synopsis, as `wrong # args` shows it
    + NAME SUB ARGS                    a subcommand form of NAME (glImage get ...)
    <KIND> SUB ARGS                    a widget subcommand (KIND: function, volume, ...)
        text                           description
        -opt arg  text (default D)     an option: spelling, two spaces, meaning
        Result: ...                    what it returns
        Example: ...                   one example
"""

from rqs.modules.help_text_gl import TEXT_GL

TEXT = r"""
== C.1 Data structures
colormap fileName
    Read an n x 1 PPM image as a colormap: {n {r g b} ...} (bytes 0..255).
    Result: the colormap list
    Example: glAddColors [colormap ramp.ppm]

== C.2 Objects
objDelete objectName ?objectName ...?
    Delete objects (functions, volumes, surfaces) and their widget commands; all must exist.
    Result: empty
    Example: objDelete surf0 vol0
objName objectName
    The kind of object a handle names (sphere, cylinder, volume, mesh, spline, ...).
    Result: the name
    Example: objName sph0
objIsFunction objectName
    Whether the handle is a function object.
    Result: 1 or 0
    Example: objIsFunction sph0
objIsVolume objectName
    Whether the handle is a volume object.
    Result: 1 or 0
    Example: objIsVolume vol0
objIsSurface objectName
    Whether the handle is a surface object.
    Result: 1 or 0
    Example: objIsSurface surf0

== C.2.1 Functions
fsphere ?-radius r? ?-point {x y z}? ?-world {x y z} {x y z}?
    The sphere F = |p - point|^2 - r^2 (App. A.1.1).
    -radius r  radius (default 1.0)
    -point {x y z}  centre (default {0 0 0})
    -world {x y z} {x y z}  the world box, min and max corners (default {-1 -1 -1} {1 1 1})
    Result: a function handle sph0, sph1, ...
    Example: fsphere -radius 1.0 -point {0 0 0} -world {-1.5 -1.5 -1.5} {1.5 1.5 1.5}
fcylinder ?-radius r? ?-point {x y z}? ?-world {x y z} {x y z}?
    The infinite cylinder along z, F = (x - a)^2 + (y - b)^2 - r^2 (App. A.1.2).
    -radius r  radius (default 1.0)
    -point {x y z}  a point of the axis (default {0 0 0})
    -world {x y z} {x y z}  the world box (default {-1 -1 -1} {1 1 1})
    Result: a function handle cyl0, ...
    Example: fcylinder -radius 0.5
hyperboloid ?-radius r? ?-height h? ?-point {x y z}? ?-world {x y z} {x y z}?
    The cone F = (x - a)^2 + (y - b)^2 - (r (z - c) / h)^2 (App. A.1.3).
    -radius r  radius at height h (default 1.0)
    -height h  the height where the radius is r (default 1.0)
    -point {x y z}  the apex (default {0 0 0})
    -world {x y z} {x y z}  the world box (default {-1 -1 -1} {1 1 1})
    Result: a function handle hyp0, ...
    Example: hyperboloid -radius 0.5 -height 1
ftorus ?-radius r? ?-tube t? ?-point {x y z}? ?-world {x y z} {x y z}?
    A torus about the z axis (an addition): ring radius r, tube radius t.
    -radius r  ring radius (default 0.6)
    -tube t  tube radius (default 0.3)
    -point {x y z}  centre (default {0 0 0})
    -world {x y z} {x y z}  the world box (default {-1 -1 -1} {1 1 1})
    Result: a function handle tor0, ...
    Example: ftorus -radius 0.6 -tube 0.2
fmarschnerlobb ?-alpha a? ?-fm f? ?-point {x y z}? ?-world {x y z} {x y z}?
    The Marschner-Lobb test signal (an addition), 0..1.
    -alpha a  alpha (default 0.25)
    -fm f  the modulation frequency (default 6.0)
    -point {x y z}  centre (default {0 0 0})
    -world {x y z} {x y z}  the world box (default {-1 -1 -1} {1 1 1})
    Result: a function handle ml0, ...
    Example: volume float 41 41 41 -function [fmarschnerlobb]
<function> name
    The function's kind: sphere, cylinder, hyperboloid, torus, marschner-lobb.
    Result: the name
    Example: sph0 name
<function> radius
    The radius (sphere, cylinder, hyperboloid, torus).
    Result: a number
    Example: sph0 radius
<function> height
    The hyperboloid's height (where its radius is reached).
    Result: a number
    Example: hyp0 height
<function> tube
    The torus's tube radius.
    Result: a number
    Example: tor0 tube
<function> alpha
    The Marschner-Lobb function's alpha.
    Result: a number
    Example: ml0 alpha
<function> fm
    The Marschner-Lobb function's modulation frequency.
    Result: a number
    Example: ml0 fm
<function> point
    The centre (or axis point, apex).
    Result: {x y z}
    Example: sph0 point
<function> world
    The world box.
    Result: {x y z} {x y z}
    Example: sph0 world
<function> min
    The least value of F over the world box.
    Result: a number
    Example: sph0 min
<function> max
    The greatest value of F over the world box.
    Result: a number
    Example: sph0 max
<function> range
    min and max together.
    Result: {min max}
    Example: sph0 range
<function> area
    The area of the surface F = 0 (App. A), where it has a closed form.
    Result: a number
    Example: sph0 area
<function> value point
    F at a point.
    Result: a number
    Example: sph0 value {0.5 0 0}
<function> distance point ?tau?
    The distance from a point to the surface F = tau (default 0), App. A's distance functions.
    Result: a number
    Example: sph0 distance {2 0 0}
<function> configure ?option? ?value ...?
    Query or change the options the function was made with (-radius, -point, -world, ...).
    Result: {{option value} ...}, one {option value}, or empty when changing
    Example: sph0 configure -radius 0.8

== C.2.2 Volumes
volume type width height depth ?options?
    A byte or float volume of width x height x depth grid points (node-centred, Sec. 2.2).
    type is byte or float.  Without a source the values are 0.  volume type -file fileName
    ?options? reads a NIfTI, NRRD, TIFF file or DICOM directory, its size and world from the header.
    -bad value  the value that marks bad voxels (default 0)
    -world {x y z} {x y z}  the world box (default: the function's world, else 0..n-1)
    -raw fileName  read the values from a raw file, x fastest (default: none, all 0)
    -vdf fileName  read a VDF file, App. A.3 (default: none)
    -function functionName  sample a function; bytes quantize as design note 6 (default: none)
    -byteorder big|little  byte order of a float -raw file (default little)
    -type uint8|int8|uint16|int16|uint32|int32|float32|float64  -raw samples (default the volume's)
    -offset bytes  header bytes before the -raw samples (default 0)
    -spacing {dx dy dz}  node spacing of a -raw file, instead of -world (default 1 1 1)
    -origin {x y z}  world position of a -raw file's first node (default 0 0 0)
    -file fileName  NIfTI, NRRD, TIFF or a DICOM directory; no width height depth (default: none)
    -format nifti|nrrd|dicom|tiff  the -file's format (default: from its name)
    -frame N  the frame of a 4-D -file (required for one; default: none)
    -resample  sample an oblique -file on the axis-aligned grid (default: refuse it)
    -series UID  the series of a DICOM directory holding several (default: its only one)
    -status  report the sampling's progress on stderr (default: at the prompt, from 256^3 nodes)
    -quantize down|up  bytes from -function: down runs 255..0 from the function's own min to max (design note 6), up is Sec. 2.2 as printed, from the samples (default down)
    Result: a volume handle vol0, vol1, ...
    Example: volume byte 64 64 64 -function sph0
<volume> name
    Always volume.
    Result: volume
    Example: vol0 name
<volume> width
    Grid points along x (height: y, depth: z).
    Result: an integer
    Example: vol0 width
<volume> height
    Grid points along y.
    Result: an integer
    Example: vol0 height
<volume> depth
    Grid points along z.
    Result: an integer
    Example: vol0 depth
<volume> voxelWidth
    The spacing along x, (max - min) / (width - 1) (voxelHeight: y, voxelDepth: z).
    Result: a number
    Example: vol0 voxelWidth
<volume> voxelHeight
    The spacing along y.
    Result: a number
    Example: vol0 voxelHeight
<volume> voxelDepth
    The spacing along z.
    Result: a number
    Example: vol0 voxelDepth
<volume> units
    The world box's length unit a file's header gave (mm, um, ...); empty otherwise.
    Result: a unit or empty
    Example: vol0 units
<volume> space
    The frame of a file's world coordinates: LPS (DICOM, most NRRD) or RAS (NIfTI),
    whose x and y run opposite ways; empty for a function's or a raw file's volume.
    Result: LPS, RAS or empty
    Example: vol0 space
<volume> world ?point point?
    Query or set the world box.
    Result: {x y z} {x y z}
    Example: vol0 world {-1 -1 -1} {1 1 1}
<volume> min
    The least value held.
    Result: a number
    Example: vol0 min
<volume> max
    The greatest value held.
    Result: a number
    Example: vol0 max
<volume> range
    min and max together.
    Result: {min max}
    Example: vol0 range
<volume> scale
    For a byte volume sampled from a function, the function values of bytes 0 and 255.
    Result: {v0 v255}, or empty
    Example: vol0 scale
<volume> bad ?value?
    Query or set the bad-voxel value.
    Result: a number
    Example: vol0 bad
<volume> value point
    The value at a grid point {i j k}.
    Result: a number
    Example: vol0 value {32 32 32}
<volume> create width height depth
    Give the volume a new size, its values all 0.
    Result: empty
    Example: vol0 create 32 32 32
<volume> clear
    Set every value to 0.
    Result: empty
    Example: vol0 clear
<volume> destroy
    Release the volume's values (the object stays).
    Result: empty
    Example: vol0 destroy
<volume> read -vdf|-raw fileName ?-byteorder big|little?
    Read values from a VDF or raw file of the volume's size.  read -file fileName ?-format F?
    ?-frame N? ?-resample? ?-series UID? takes a NIfTI/NRRD/TIFF/DICOM file's size and world.
    Result: empty
    Example: vol0 read -vdf head.vdf
<volume> write -vdf|-raw fileName ?-byteorder big|little?
    Write the values as VDF (big-endian) or raw.  write -file fileName ?-format nifti|nrrd?
    writes NIfTI (.nii, .nii.gz) or NRRD with the world box as spacing and origin.
    -byteorder big|little  byte order of a raw float file (default little)
    Result: empty
    Example: vol0 write -vdf sphere.vdf

== C.2.3 Surfaces
stype surfaceName
    The surface's type: mesh or spline.
    Result: mesh, spline, or "NAME is not a surface"
    Example: stype surf0
slow surfaceName ?value?
    Query or set the low end of the surface's threshold band.
    Result: a number, or empty when unknown
    Example: slow surf0
shigh surfaceName ?value?
    Query or set the high end of the band.
    Result: a number, or empty
    Example: shigh surf0
sthreshold surfaceName
    The band the surface was reconstructed for.
    Result: {low high}
    Example: sthreshold surf0
mstats meshName
    Statistics of a mesh surface.
    Result: {vertices N} {polygons N} {extents {min max}} ...
    Example: mstats surf0
spline splineName command
    Query a spline surface; command is npatches.
    Result: an integer
    Example: spline surf1 npatches
splmesh splineName patch# ?-ucurves n? ?-vcurves n?
    A mesh of one spline patch, sampled on a uniform (u, v) grid.
    -ucurves n  quads along u (default 10)
    -vcurves n  quads along v (default 10)
    Result: a new mesh handle
    Example: splmesh surf1 0 -ucurves 20 -vcurves 20
splcontrol splineName patch#
    The 4 x 4 control polygon of one patch as a mesh.
    Result: a new mesh handle
    Example: splcontrol surf1 0
meshread fileName ?-format ply|obj|stl|vtp|vtk?
    Read a mesh from a PLY, OBJ or STL file, or VTK PolyData (.vtp, .vtk: a Slicer or
    ParaView model, through PyVista); the format from the name unless given.
    Result: a new mesh handle
    Example: meshread bunny.ply
meshwrite meshName fileName ?-format ply|obj|stl|vtp|vtk? ?-colormap NAME?
    Write a mesh (PLY keeps normals and per-vertex data, the error as MeshLab's quality
    and, through the colormap, as vertex colours; .vtp and .vtk are VTK PolyData for
    ParaView, every per-vertex array as point data).
    -colormap NAME   rqs, viridis, cividis, coolwarm or a colormap list (default rqs)
    Result: empty
    Example: meshwrite surf0 sphere.ply
<surface> name
    mesh or spline.
    Result: the name
    Example: surf0 name
<surface> threshold
    The band {low high} the surface was made for.
    Result: {low high}
    Example: surf0 threshold
<surface> stats
    As mstats (meshes).
    Result: {vertices N} {polygons N} ...
    Example: surf0 stats
<surface> write fileName ?-format ply|obj|stl|vtp|vtk?
    As meshwrite (meshes).
    Result: empty
    Example: surf0 write sphere.obj
<surface> data ?name?
    The per-vertex data names (meshes), or one array's values (e.g. error after pdpImage).
    Result: a list
    Example: surf0 data error
<surface> npatches
    The number of patches (splines).
    Result: an integer
    Example: surf1 npatches

== C.3 Reconstruction algorithms
march volumeName ?-low value? ?-high value? ?-status? ?-close?
    Marching cubes (Sec. 3.1): the isosurface between inside (low <= v <= high) and outside.
    -low value  low end of the threshold band (default 0)
    -high value  high end of the band (default 255)
    -status  report progress on stderr
    -close  close the surface with the box's faces (default: it ends at the box)
    Result: a mesh handle surf0, surf1, ...
    Example: march vol0 -low 0 -high 212
track volumeName ?-low value? ?-high value? ?-status? ?-normals? ?-seed value? ?-all? ?-close?
    Surface tracking (Sec. 3.2): the boundary faces of the inside voxels, as quadrilaterals.
    -low value  low end of the band (default 0)
    -high value  high end of the band (default 255)
    -status  report progress on stderr
    -normals  accepted; every mesh has outward vertex normals
    -seed value  a voxel {x y z} whose piece is tracked (default: the largest piece)
    -all  keep every piece
    -close  keep the faces on the voxel box, closing each piece (default: dropped)
    Result: a mesh handle
    Example: track vol0 -low 218 -high 255 -normals
rawcon volumeName ?-low value? ?-high value? ?-npts value? ?-status?
    The contours of every slice as closed line loops (Sec. 3.3).
    -low value  low end of the band (default 0)
    -high value  high end of the band (default 255)
    -npts value  resample each contour to value points (default 0: as found)
    -status  report progress on stderr
    Result: a mesh handle of line loops
    Example: rawcon vol0 -low 218 -high 255
tricon volumeName ?-low value? ?-high value? ?-npts value? ?-status? ?-close?
    Contour triangulation (Sec. 3.3): the slices' contours tiled into triangles.
    -low value  low end of the band (default 0)
    -high value  high end of the band (default 255)
    -npts value  resample each contour to value points (default 0: as found)
    -status  report progress on stderr
    -close  close with the box's sides and end caps (default: open)
    Result: a mesh handle
    Example: tricon vol0 -low 218 -high 255
splcon volumeName ?-low value? ?-high value? ?-npts value? ?-status? ?-close?
    Contour lofting (Sec. 3.4): B-spline contours lofted into a bicubic spline surface.
    -low value  low end of the band (default 0)
    -high value  high end of the band (default 255)
    -npts value  points per contour before fitting (default 25)
    -status  report progress on stderr
    -close  close with the box's sides and end caps (default: open)
    Result: a spline handle
    Example: splcon vol0 -low 218 -high 255

== C.4 Metrics
gsap functionName surfaceName ?-relative? ?-abs? ?-tau band|value? ?-status?
    Global surface area preservation (Sec. 4.2.1): the area against the ideal surface's.
    functionName is a function (its own surface F = 0) or a volume (its isosurface at the band).
    -relative  (A_est - A_ideal) / A_ideal, Eq. 4.2 (default: A_est - A_ideal)
    -abs  the absolute value, Eq. 4.3
    -tau band|value  a function's ideal surface is F = tau of the band, or F = value (default: F = 0)
    -status  report progress on stderr
    Result: gsap VALUE (%e)
    Example: gsap sph0 surf0 -relative
vp functionName surfaceName ?-relative? ?-abs? ?-tau band|value? ?-status?
    Volume preservation (Sec. 4.2.2): the enclosed volume against the ideal one.
    -relative  relative difference (default: the difference)
    -abs  the absolute value
    -tau band|value  as gsap's (default: the band's side of F = 0)
    -status  report progress on stderr
    Result: vp VALUE (%e)
    Example: vp sph0 surf0 -relative
pdp functionName surfaceName ?-nsamples N? ?-seed S? ?-tau band|value? ?-status?
    Point distance preservation (Sec. 4.2.3): the mean distance to the ideal surface, Monte Carlo.
    -nsamples N  the number of samples (default 125000)
    -seed S  the random seed (default: a fresh one, reported)
    -tau band|value  as gsap's (default: distance to F = 0)
    -status  report progress on stderr
    Result: pdp {nsamples seed} {value error}; error is the 95% half-width
    Example: pdp sph0 surf0 -nsamples 20000 -seed 7
ivp functionName surfaceName ?-nsamples N? ?-seed S? ?-low v? ?-high v? ?-normalize tau|range|none? ?-status?
    Isovalue preservation (Sec. 4.2.4): the mean squared relative isovalue error, Monte Carlo.
    -nsamples N  the number of samples (default 125000)
    -seed S  the random seed (default: a fresh one, reported)
    -low v  low end of the band (default: the surface's)
    -high v  high end of the band (default: the surface's)
    -normalize tau|range|none  divide by tau, by the value range, or not (default tau; range at tau 0)
    -status  report progress on stderr
    Result: ivp {nsamples seed} {low high} {value error}
    Example: ivp sph0 surf0 -nsamples 20000 -seed 7
pdpImage functionName surfaceName
    Store each vertex's distance to the ideal surface on the mesh (for glMeshErrorImage, snapshot).
    Result: {min max} of the distances (%e)
    Example: glMeshErrorImage surf0 {*}[pdpImage sph0 surf0]
ivpImage functionName surfaceName ?-low v? ?-high v?
    Store each vertex's isovalue error on the mesh.
    -low v  low end of the band (default: the surface's)
    -high v  high end of the band (default: the surface's)
    Result: {min max} of the errors (%e)
    Example: ivpImage sph0 surf0
""" + TEXT_GL
