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

== C.5.1 OpenGL raster widget
glRaster pathName ?-option value ...?
    An offscreen OpenGL raster (a window too when interactive with a display); the new one is active.
    -width n  width in pixels (default 256)
    -height n  height in pixels (default 256)
    -rgbmode bool  RGBA (1) or colour index (0) (default 1); also -rgb
    -doublebuffer bool  double buffering (default 0); also -db
    -buffersize n  bits of a colour-index buffer (default 8); also -bufferize, -bs
    -zbuffersize n  depth bits (default 24); also -zbufferize, -zbs
    -redbits n  bits of red (default 8); also -rb (-greenbits/-gb, -bluebits/-bb, -alphabits/-ab)
    -cursor name  the window's cursor (default none)
    Result: pathName
    Example: glRaster .r -width 512 -height 512
destroy ?pathName ...?
    Destroy rasters and release their GL objects (Tk's destroy).
    Result: empty
    Example: destroy .r
<raster> configure ?option? ?value ...?
    Query the options, or change -width, -height, -cursor (buffer options are fixed once mapped).
    Result: {{option value} ...}
    Example: .r configure -width 640
<raster> current
    Which buffer is active: 0 normal, 1 overlay, 2 underlay.
    Result: 0, 1 or 2
    Example: .r current
<raster> mapped
    Whether the widget is mapped (always 1).
    Result: 1
    Example: .r mapped
<raster> destroy
    As destroy pathName.
    Result: empty
    Example: .r destroy
<raster> normal exists|current|active|create|configure ?arg ...?
    The normal buffer: query it, make it active, or configure it.
    Result: 1/0 for exists and current, else empty
    Example: .r normal active
<raster> overlay exists|current|active|create|configure ?arg ...?
    The overlay buffer (8-bit colour index without depth by default).
    Result: 1/0 for exists and current, else empty
    Example: .r overlay create
<raster> underlay exists|current|active|create|configure ?arg ...?
    The underlay buffer.
    Result: 1/0 for exists and current, else empty
    Example: .r underlay create

== C.5.2 OpenGL rendering commands
glAddColor index red green blue
    Set one colormap entry of a colour-index buffer (components 0..255).
    Result: empty
    Example: glAddColor 1 255 0 0
glAddColors colormap
    Load a colormap {n {r g b} ...} into a colour-index buffer.
    Result: empty
    Example: glAddColors [colormap ramp.ppm]
glBegin primitive
    Start a primitive: points, lines, line_strip, line_loop, triangles, triangle_strip, triangle_fan, quads, quad_strip, polygon.
    Result: empty
    Example: glBegin triangles
glEnd
    End the primitive begun by glBegin.
    Result: empty
    Example: glEnd
glVertex position
    A vertex {x y ?z? ?w?} (or the numbers as separate words).
    Result: empty
    Example: glVertex {0 0 0}
glColor value
    The current colour: {r g b ?a?} (0..1) in RGBA mode, an index in colour-index mode.
    Result: empty
    Example: glColor {1 0.5 0}
glNormal {nx ny nz}
    The current normal (an addition to C.5.2).
    Result: empty
    Example: glNormal {0 0 1}
glRect x y width height
    A filled rectangle in the z = 0 plane.
    Result: empty
    Example: glRect 0 0 10 10
glClearColor ?-color colorSpec?
    Set the clear colour (if given) and clear the colour buffer.
    -color colorSpec  {r g b a} in RGBA mode, an index in colour-index mode (default: the last one set, at first black)
    Result: empty
    Example: glClearColor -color {0 0 0 1}
glClearDepth ?value?
    Set the clear depth (if given, 0..1) and clear the depth buffer.
    Result: empty
    Example: glClearDepth 1.0
glEnable cap
    Enable a capability: lighting, light0..light7, depth_test, cull_face, normalize, clip_plane0..5, color_material, fog, ...
    Result: empty
    Example: glEnable depth_test
glDisable cap
    Disable a capability.
    Result: empty
    Example: glDisable lighting
glCullFace mode
    Which faces cull_face removes: front, back or front_and_back.
    Result: empty
    Example: glCullFace back
glDepthFunc mode
    The depth test: never, less, equal, lequal, greater, notequal, gequal, always.
    Result: empty
    Example: glDepthFunc lequal
glFrontFace mode
    Which winding is front: cw or ccw.
    Result: empty
    Example: glFrontFace ccw
glShadeModel mode
    flat or smooth shading.
    Result: empty
    Example: glShadeModel flat
glPolygonMode face mode
    How faces (front, back, front_and_back) are drawn: point, line or fill.
    Result: empty
    Example: glPolygonMode front_and_back line
glPointSize value
    The point size in pixels.
    Result: empty
    Example: glPointSize 3
glLineWidth value
    The line width in pixels.
    Result: empty
    Example: glLineWidth 2
glClipPlane clipPlane plane
    Set a clip plane clip_plane0..5 to {a b c d} (kept in eye coordinates).
    Result: empty
    Example: glClipPlane clip_plane0 {0 0 1 0}
glViewport ?x y width height?
    The viewport (default: the whole raster).
    Result: empty
    Example: glViewport 0 0 256 256
glMatrixMode mode
    Which matrix stack later matrix commands change: modelview, projection or texture.
    Result: empty
    Example: glMatrixMode projection
glOrtho left right bottom top near far
    Multiply by an orthographic projection.
    Result: empty
    Example: glOrtho -1 1 -1 1 -5 5
glFrustum left right bottom top near far
    Multiply by a perspective projection.
    Result: empty
    Example: glFrustum -1 1 -1 1 1 10
glMultMatrix matrix
    Multiply by a 4 x 4 matrix given as 16 numbers, column-major.
    Result: empty
    Example: glMultMatrix {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}
glLoadMatrix matrix
    Replace the current matrix by 16 numbers, column-major.
    Result: empty
    Example: glLoadMatrix {1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1}
glLoadIdentity
    Replace the current matrix by the identity.
    Result: empty
    Example: glLoadIdentity
glRotate ?-angle a? ?-x x? ?-y y? ?-z z?
    Multiply by a rotation of a degrees about (x, y, z).
    -angle a  degrees (default 0)
    -x x  axis x (default 0)
    -y y  axis y (default 0)
    -z z  axis z (default 1)
    Result: empty
    Example: glRotate -angle 30 -x 1 -y 0 -z 0
glScale ?-x x? ?-y y? ?-z z?
    Multiply by a scaling.
    -x x  factor along x (default 1)
    -y y  factor along y (default 1)
    -z z  factor along z (default 1)
    Result: empty
    Example: glScale -x 2
glTranslate ?-x x? ?-y y? ?-z z?
    Multiply by a translation.
    -x x  offset along x (default 0)
    -y y  offset along y (default 0)
    -z z  offset along z (default 0)
    Result: empty
    Example: glTranslate -z -3
glPushMatrix
    Push a copy of the current matrix.
    Result: empty
    Example: glPushMatrix
glPopMatrix
    Pop the current matrix stack.
    Result: empty
    Example: glPopMatrix
glRasterPos x y ?z? ?w?
    The raster position for glImage put, transformed as a vertex.
    Result: empty
    Example: glRasterPos 0 0
glPixelZoom xfactor yfactor
    The zoom of glImage put.
    Result: empty
    Example: glPixelZoom 2 2
glPixelStore parameter value
    A pixel storage mode (unpack_alignment, unpack_row_length, ...).
    Result: empty
    Example: glPixelStore unpack_alignment 1
glLight light parameter value
    A parameter of light0..light7: ambient, diffuse, specular, position, spot_direction, spot_exponent, spot_cutoff, *_attenuation.
    Result: empty
    Example: glLight light0 position {1 1 2 0}
glLightModel parameter value
    light_model_ambient {r g b a}, light_model_local_viewer bool or light_model_two_side bool.
    Result: empty
    Example: glLightModel light_model_two_side 1
glMaterial face parameter value
    A material parameter of front, back or front_and_back: ambient, diffuse, ambient_and_diffuse, specular, emission, shininess, color_indexes.
    Result: empty
    Example: glMaterial front diffuse {0.8 0.6 0.3 1}
glColorMaterial face mode
    Which material parameter follows glColor when color_material is enabled.
    Result: empty
    Example: glColorMaterial front_and_back ambient_and_diffuse
glGetInteger parameter
    A property of the active buffer: red_bits, green_bits, blue_bits, alpha_bits, depth_bits, index_bits.
    Result: an integer
    Example: glGetInteger depth_bits
glFlush
    Show what was drawn (a window repaints).
    Result: empty
    Example: glFlush
glFinish
    As glFlush, waiting for the drawing to finish.
    Result: empty
    Example: glFinish
glSwap
    Swap the front and back buffers of a double-buffered raster.
    Result: empty
    Example: glSwap
glNewList listID mode
    Begin a display list; mode compile or compile_and_execute.
    Result: empty
    Example: glNewList 1 compile
glEndList
    End the display list.
    Result: empty
    Example: glEndList
glCallList listNumber
    Run a display list.
    Result: empty
    Example: glCallList 1
glIsList listID
    Whether a display list exists.
    Result: 1 or 0
    Example: glIsList 1
glDeleteLists start range
    Delete range display lists from start.
    Result: empty
    Example: glDeleteLists 1 1

== C.5.3 GLU rendering commands
gluNewQuadric
    A quadric id (the shape commands make their own; this one is for compatibility).
    Result: an integer id
    Example: gluNewQuadric
gluDeleteQuadric quadricID
    Forget a quadric id.
    Result: empty
    Example: gluDeleteQuadric 1
gluSphere ?-radius r? ?-slices n? ?-stacks n? ?-normals none|flat|smooth? ?-orientation outside|inside? ?-drawstyle fill|line|silhouette|point?
    Draw a sphere about the origin.
    -radius r  radius (default 1)
    -slices n  subdivisions about z (default 20)
    -stacks n  subdivisions along z (default 20)
    -normals none|flat|smooth  normals generated (default none)
    -orientation outside|inside  which way normals point (default outside)
    -drawstyle fill|line|silhouette|point  how it is drawn (default fill)
    Result: the quadric id
    Example: gluSphere -radius 0.8 -slices 32 -stacks 32 -normals smooth
gluCylinder ?-baseRadius r? ?-topRadius r? ?-height h? ?-slices n? ?-stacks n? ?-normals none|flat|smooth? ?-orientation outside|inside? ?-drawstyle fill|line|silhouette|point?
    Draw a cylinder (or cone) along z from 0 to height.
    -baseRadius r  radius at z = 0 (default 1)
    -topRadius r  radius at z = height (default 1)
    -height h  height (default 1)
    -slices n  subdivisions about z (default 5)
    -stacks n  subdivisions along z (default 5)
    -normals none|flat|smooth  normals generated (default none)
    -orientation outside|inside  which way normals point (default outside)
    -drawstyle fill|line|silhouette|point  how it is drawn (default fill)
    Result: the quadric id
    Example: gluCylinder -baseRadius 0.5 -topRadius 0 -height 1 -slices 24
gluDisk ?-innerRadius r? ?-outerRadius r? ?-slices n? ?-loops n? ?-normals none|flat|smooth? ?-orientation outside|inside? ?-drawstyle fill|line|silhouette|point?
    Draw a disk (or annulus) in the z = 0 plane.
    -innerRadius r  inner radius (default 0)
    -outerRadius r  outer radius (default 1)
    -slices n  subdivisions about z (default 5)
    -loops n  concentric rings (default 5)
    -normals none|flat|smooth  normals generated (default none)
    -orientation outside|inside  which way normals point (default outside)
    -drawstyle fill|line|silhouette|point  how it is drawn (default fill)
    Result: the quadric id
    Example: gluDisk -innerRadius 0.5 -outerRadius 1 -slices 32
gluLookAt ?-eye {x y z}? ?-lookat {x y z}? ?-up {x y z}?
    Multiply by a viewing transform from eye towards lookat.
    -eye {x y z}  the eye (default {0 0 0.5})
    -lookat {x y z}  the point looked at (default {0 0 0})
    -up {x y z}  the up direction (default {0 1 0})
    Result: empty
    Example: gluLookAt -eye {0 0 5} -lookat {0 0 0} -up {0 1 0}

== C.5.4 RQS rendering commands
glMesh meshName
    Draw a mesh surface with the current state (its normals when it has them).
    Result: empty
    Example: glMesh surf0
glMeshErrorImage meshName minVal maxVal ?-colormap colormap?
    Draw a mesh coloured by its per-vertex error (pdpImage, ivpImage) scaled from minVal..maxVal.
    -colormap colormap  rqs, viridis, cividis, coolwarm or a colormap list (default rqs; RGBA buffers)
    Result: empty
    Example: glMeshErrorImage surf0 {*}[pdpImage sph0 surf0] -colormap viridis
glColorBar minVal maxVal ?-colormap colormap? ?-label text? ?-x x? ?-y y? ?-width w? ?-height h?
    Draw a colour bar with the range's ends printed beside it, in window coordinates.
    -colormap colormap  as glMeshErrorImage's (default rqs)
    -label text  a title above the bar (default none)
    -x x  left edge in pixels (default: by the right edge)
    -y y  bottom edge in pixels (default: centred)
    -width w  width in pixels (default 16)
    -height h  height in pixels (default 60% of the raster)
    Result: empty
    Example: glColorBar 0 0.01 -label "pdp distance"
glContour volumeName ?options?
    Draw the contours of one slice of a volume.
    -help  print the options
    -low value  low end of the band (default 0.0)
    -high value  high end of the band (default 255.0)
    -slice value  the z slice (default 0)
    -npts value  resample each contour to value points (default 0: as found)
    -display polygon|spline|control  the contour, its fitted B-spline or its control polygon (default polygon)
    Result: empty (the options with -help)
    Example: glContour vol0 -slice 32 -low 218 -high 255 -display spline
glVolumeSlice volumeName slice ?-low value? ?-high value?
    Draw one slice of a volume as an image at the raster position (bytes as grey).
    -low value  low end of a band shown white on black (default: no band)
    -high value  high end of the band (default: no band)
    Result: empty
    Example: glVolumeSlice vol0 32
glImage get|put fileName ?options?
    Write the active buffer to an image file, or draw one at the raster position.
    Result: empty
    Example: glImage get out.png
+ glImage get fileName ?-x x? ?-y y? ?-width w? ?-height h? ?-composite?
    Write the buffer (or a part) as PPM/PGM, or PNG for a .png name.
    -x x  left edge (default 0)
    -y y  bottom edge (default 0)
    -width w  width (default: the raster's)
    -height h  height (default: the raster's)
    -composite  the picture as shown, all buffers composited
    Result: empty
    Example: glImage get out.png -composite
+ glImage put fileName
    Draw a PPM, PGM or PNG image at the raster position with the pixel zoom.
    Result: empty
    Example: glImage put picture.ppm
snapshot surfaceName ?surfaceName ...? fileName ?-error none|pdp|ivp? ?-reference functionName? ?-size WxH? ?-view {azimuth elevation}? ?-colormap colormap? ?-range {min max}? ?-labels list? ?-background colorSpec?
    A lit, framed picture of one or more surfaces side by side, written to fileName (offscreen).
    -error none|pdp|ivp  colour by the per-vertex error and add a colour bar (default none)
    -reference functionName  measure the error against this function or volume (default: the stored error)
    -size WxH  the picture's size (default 360 x 360 a panel, 130 more for the bar)
    -view {azimuth elevation}  degrees about the vertical axis, then of tilt (default {30 20})
    -colormap colormap  rqs, viridis, cividis, coolwarm or a colormap list (default rqs)
    -range {min max}  the colour bar's range (default: the error's over all panels)
    -labels list  a title for each panel (default: the handles)
    -background colorSpec  {r g b a} (default {0.08 0.08 0.1 1})
    Result: the error's range {min max} (%e) when coloured, else empty
    Example: snapshot surf0 sphere.png -error pdp -reference sph0

== Studies (Ch. 6)
sweep run|plot ?arg ...?
    Chapter 6's experiments (load_module sweep): run a study over parameter axes, or plot its table.
    Result: as the form's
    Example: sweep run out/grid -grid {16 32 64} -algorithm {march track}
+ sweep run OUTPUT ?option value ...?
    Every point of the product of the axes (each option a Tcl list of values), one row each,
    streamed to OUTPUT.csv and OUTPUT.jsonl; a study stopped part way resumes.
    -reference list  functions with options ({hyperboloid -radius 1 -height 1}) or {file PATH} (default sphere)
    -grid list  grid sizes n or {nx ny nz} (one of -grid and -resample; default none)
    -resample list  resampling factors of a file reference (default none)
    -dense n  also sample at n^3 for the ideal isosurface of a file (default: none)
    -datatype list  float and/or byte (default float)
    -tau list  thresholds in the reference's units (default 0)
    -band list  byte bands {low high} instead of -tau (default none)
    -inside below|above  which side of tau is inside (default below)
    -algorithm list  march, track, tricon, splcon, each with options ({tricon -npts 25}) (default march)
    -metric list  gsap, vp, pdp, ivp with options and -label (default gsap_abs, pdp, ivp)
    -seed S  the study's seed (default 0)
    -jobs n  worker processes (default: the cores)
    -scheduler address  a dask.distributed scheduler (default: a local pool)
    -status  a status line on stderr (default: when interactive)
    Result: a dict: points computed reused failed csv jsonl seconds
    Example: sweep run out/grid -grid {16 32 64} -metric {{gsap -abs} pdp}
+ sweep plot TABLE OUTPUT -x COLUMN -y COLUMN ?option value ...?
    Chapter 6's figure from a study's table: -y against -x, a line per series.
    -x column  the column along x (required)
    -y column  the column along y (required)
    -series column  one line per value (default algorithm)
    -where dict  keep only rows with these column values (default: all rows)
    -log auto|yes|no  logarithmic y (default auto)
    -title text  the figure's title (default none)
    Result: the files written (OUTPUT.png and OUTPUT.svg, or the one OUTPUT names)
    Example: sweep plot out/grid.csv out/grid -x grid -y pdp

== Modules (Sec. 5.2)
load_module fileName ?initFunction?
    Load a module: a built-in name (march, track, rawcon, tricon, splcon, gsap, vp, pdp, ivp), march.so InstallMarch, rqs.so InstallRQS, or a Python file.
    Result: a module handle module0, ...
    Example: load_module rqs.so InstallRQS
unload_module moduleHandle
    Remove the commands a module registered (its objects stay).
    Result: empty
    Example: unload_module module0
module_info
    The loaded modules and their commands.
    Result: {{handle {command ...}} ...}
    Example: module_info
help ?command?
    This help: the commands by group, or one command's synopsis, options, result and example.
    Result: the text
    Example: help march
"""
