"""The help table's second half: App. C.5's rendering commands, the studies and the
modules (the format is rqs.modules.help_text's, which appends this text)."""

TEXT_GL = r"""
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

