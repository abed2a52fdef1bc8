/* Python bindings of the compiled kernels (rqs.algorithms.native._native).
 *
 * Arrays cross as buffers (no numpy C API, so nothing but a C compiler is
 * needed to build this); outputs of unknown size come back as Block objects,
 * malloc'd memory exposed through the buffer protocol for np.frombuffer.
 * Every kernel runs with the GIL released. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdlib.h>

#include "kernels.h"

typedef struct {
    PyObject_HEAD
    char *p;
    Py_ssize_t n;
} Block;

static void block_dealloc(Block *self)
{
    free(self->p);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static int block_getbuffer(Block *self, Py_buffer *view, int flags)
{
    return PyBuffer_FillInfo(view, (PyObject *)self, self->p, self->n, 0, flags);
}

static PyBufferProcs block_as_buffer = {(getbufferproc)block_getbuffer, NULL};

static PyTypeObject BlockType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "rqs.algorithms.native._native.Block",
    .tp_basicsize = sizeof(Block),
    .tp_dealloc = (destructor)block_dealloc,
    .tp_as_buffer = &block_as_buffer,
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Memory a kernel allocated, readable as a buffer.",
};

/* A Block owning buf's memory (buf is emptied). */
static PyObject *block_from(Buf *buf)
{
    Block *b = PyObject_New(Block, &BlockType);
    if (!b)
        return NULL;
    if (!buf->p)
        buf->p = malloc(1);
    b->p = buf->p;
    b->n = (Py_ssize_t)buf->n;
    buf->p = NULL;
    buf->n = buf->cap = 0;
    return (PyObject *)b;
}

static int parse_volume(Py_buffer *data, int dtype, Py_ssize_t nz, Py_ssize_t ny,
                        Py_ssize_t nx, double lo, double hi, Volume *v)
{
    static const Py_ssize_t itemsize[T_COUNT] = {1, 1, 2, 2, 4, 4, 4, 8};
    if (dtype < 0 || dtype >= T_COUNT || nz < 1 || ny < 1 || nx < 1
        || data->len != nz * ny * nx * itemsize[dtype]) {
        PyErr_SetString(PyExc_ValueError, "volume buffer does not match its shape and dtype");
        return -1;
    }
    v->data = data->buf;
    v->dtype = dtype;
    v->nz = nz, v->ny = ny, v->nx = nx;
    v->lo = lo, v->hi = hi;
    return 0;
}

static PyObject *py_march(PyObject *self, PyObject *args)
{
    Py_buffer data, ntri, tri, estart, eaxis;
    int dtype, normals;
    Py_ssize_t nz, ny, nx, z_begin, z_end, depth;
    double lo, hi;
    MarchParams p;
    MarchOut out;
    memset(&out, 0, sizeof out);
    if (!PyArg_ParseTuple(args, "y*innndd" "nnndd(ddd)(ddd)p" "y*y*y*y*",
                          &data, &dtype, &nz, &ny, &nx, &lo, &hi,
                          &z_begin, &z_end, &depth, &p.low, &p.high,
                          &p.spacing[0], &p.spacing[1], &p.spacing[2],
                          &p.origin[0], &p.origin[1], &p.origin[2], &normals,
                          &ntri, &tri, &estart, &eaxis))
        return NULL;
    PyObject *result = NULL;
    if (parse_volume(&data, dtype, nz, ny, nx, lo, hi, &p.vol) == 0) {
        p.z_begin = z_begin, p.z_end = z_end, p.depth = depth > 0 ? depth : 1;
        p.normals = normals;
        p.ntri = ntri.buf, p.tri = tri.buf, p.edge_start = estart.buf, p.edge_axis = eaxis.buf;
        int rc;
        Py_BEGIN_ALLOW_THREADS
        rc = march_slabs(&p, &out);
        Py_END_ALLOW_THREADS
        if (rc)
            PyErr_NoMemory();
        else
            result = Py_BuildValue("NNNNLLL", block_from(&out.vertices),
                                   normals ? block_from(&out.normals) : Py_NewRef(Py_None),
                                   block_from(&out.band), block_from(&out.faces),
                                   (long long)out.nvert, (long long)out.top_first[0],
                                   (long long)out.top_first[1]);
    }
    free(out.vertices.p), free(out.normals.p), free(out.band.p), free(out.faces.p);
    PyBuffer_Release(&data), PyBuffer_Release(&ntri), PyBuffer_Release(&tri);
    PyBuffer_Release(&estart), PyBuffer_Release(&eaxis);
    return result;
}

static PyObject *py_classify_padded(PyObject *self, PyObject *args)
{
    Py_buffer data, out;
    int dtype;
    Py_ssize_t nz, ny, nx;
    double lo, hi;
    Volume v;
    if (!PyArg_ParseTuple(args, "y*innnddw*", &data, &dtype, &nz, &ny, &nx, &lo, &hi, &out))
        return NULL;
    int ok = parse_volume(&data, dtype, nz, ny, nx, lo, hi, &v) == 0;
    if (ok && out.len != (nz + 2) * (ny + 2) * (nx + 2)) {
        PyErr_SetString(PyExc_ValueError, "padded buffer does not match the volume");
        ok = 0;
    }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        classify_padded(&v, out.buf);
        Py_END_ALLOW_THREADS
    }
    PyBuffer_Release(&data), PyBuffer_Release(&out);
    return ok ? Py_NewRef(Py_None) : NULL;
}

static int check_padded(Py_buffer *padded, Py_ssize_t pz, Py_ssize_t py, Py_ssize_t px)
{
    if (pz < 3 || py < 3 || px < 3 || padded->len != pz * py * px) {
        PyErr_SetString(PyExc_ValueError, "padded buffer does not match its shape");
        return -1;
    }
    return 0;
}

static PyObject *py_boundary_faces(PyObject *self, PyObject *args)
{
    Py_buffer padded;
    Py_ssize_t pz, py, px;
    int wide, rc = -1;
    Buf keys = {0};
    if (!PyArg_ParseTuple(args, "y*nnnp", &padded, &pz, &py, &px, &wide))
        return NULL;
    if (check_padded(&padded, pz, py, px) == 0) {
        Py_BEGIN_ALLOW_THREADS
        rc = boundary_faces(padded.buf, pz, py, px, wide, &keys);
        Py_END_ALLOW_THREADS
        if (rc)
            PyErr_NoMemory();
    }
    PyBuffer_Release(&padded);
    PyObject *result = rc ? NULL : block_from(&keys);
    free(keys.p);
    return result;
}

static PyObject *py_face_neighbours(PyObject *self, PyObject *args)
{
    Py_buffer keys, padded, out;
    Py_ssize_t pz, py, px;
    int wide;
    if (!PyArg_ParseTuple(args, "y*py*nnnw*", &keys, &wide, &padded, &pz, &py, &px, &out))
        return NULL;
    Py_ssize_t item = wide ? 8 : 4, nkeys = keys.len / item;
    int ok = check_padded(&padded, pz, py, px) == 0;
    if (ok && out.len != 4 * nkeys * item) {
        PyErr_SetString(PyExc_ValueError, "output buffer does not match the keys");
        ok = 0;
    }
    if (ok) {
        int rc;
        Py_BEGIN_ALLOW_THREADS
        rc = face_neighbours(keys.buf, wide, nkeys, padded.buf, pz, py, px, out.buf);
        Py_END_ALLOW_THREADS
        if (rc) {
            PyErr_NoMemory();
            ok = 0;
        }
    }
    PyBuffer_Release(&keys), PyBuffer_Release(&padded), PyBuffer_Release(&out);
    return ok ? Py_NewRef(Py_None) : NULL;
}

static PyObject *py_surface_component(PyObject *self, PyObject *args)
{
    Py_buffer neighbours, mask;
    Py_ssize_t seed;
    int wide, rc = -1;
    if (!PyArg_ParseTuple(args, "y*pnw*", &neighbours, &wide, &seed, &mask))
        return NULL;
    Py_ssize_t nkeys = mask.len;
    if (neighbours.len != 4 * nkeys * (wide ? 8 : 4) || seed < 0 || seed >= nkeys)
        PyErr_SetString(PyExc_ValueError, "neighbours, mask and seed do not agree");
    else {
        Py_BEGIN_ALLOW_THREADS
        rc = surface_component(neighbours.buf, wide, nkeys, seed, mask.buf);
        Py_END_ALLOW_THREADS
        if (rc == -2)
            PyErr_SetString(PyExc_ValueError, "a neighbour index is not a face");
        else if (rc)
            PyErr_NoMemory();
    }
    PyBuffer_Release(&neighbours), PyBuffer_Release(&mask);
    return rc ? NULL : Py_NewRef(Py_None);
}

static PyObject *py_face_quads(PyObject *self, PyObject *args)
{
    Py_buffer keys, faces;
    Py_ssize_t pz, py, px, n = -1;
    int wide;
    Buf unique = {0};
    if (!PyArg_ParseTuple(args, "y*pnnnw*", &keys, &wide, &pz, &py, &px, &faces))
        return NULL;
    Py_ssize_t nkeys = keys.len / (wide ? 8 : 4);
    if (pz < 3 || py < 3 || px < 3 || faces.len != 32 * nkeys)
        PyErr_SetString(PyExc_ValueError, "output buffer does not match the keys");
    else {
        Py_BEGIN_ALLOW_THREADS
        n = face_quads(keys.buf, wide, nkeys, pz, py, px, faces.buf, &unique);
        Py_END_ALLOW_THREADS
        if (n < 0)
            PyErr_NoMemory();
    }
    PyBuffer_Release(&keys), PyBuffer_Release(&faces);
    PyObject *result = n < 0 ? NULL : block_from(&unique);
    free(unique.p);
    return result;
}

static PyObject *py_wall_faces(PyObject *self, PyObject *args)
{
    Py_buffer keys, wall;
    Py_ssize_t pz, py, px;
    int wide, ok = 0;
    if (!PyArg_ParseTuple(args, "y*pnnnw*", &keys, &wide, &pz, &py, &px, &wall))
        return NULL;
    Py_ssize_t nkeys = keys.len / (wide ? 8 : 4);
    if (pz < 3 || py < 3 || px < 3 || wall.len != nkeys)
        PyErr_SetString(PyExc_ValueError, "output buffer does not match the keys");
    else {
        Py_BEGIN_ALLOW_THREADS
        wall_faces(keys.buf, wide, nkeys, pz, py, px, wall.buf);
        Py_END_ALLOW_THREADS
        ok = 1;
    }
    PyBuffer_Release(&keys), PyBuffer_Release(&wall);
    return ok ? Py_NewRef(Py_None) : NULL;
}

static PyObject *py_largest_piece(PyObject *self, PyObject *args)
{
    Py_buffer neighbours, keys, uncounted, mask;
    int wide, rc = -1;
    double area[6];
    if (!PyArg_ParseTuple(args, "y*py*y*(dddddd)w*", &neighbours, &wide, &keys, &uncounted,
                          &area[0], &area[1], &area[2], &area[3], &area[4], &area[5], &mask))
        return NULL;
    Py_ssize_t item = wide ? 8 : 4, nkeys = keys.len / item;
    if (neighbours.len != 4 * nkeys * item || uncounted.len != nkeys || mask.len != nkeys)
        PyErr_SetString(PyExc_ValueError, "neighbours, keys and masks do not agree");
    else {
        Py_BEGIN_ALLOW_THREADS
        rc = largest_piece(neighbours.buf, wide, keys.buf, nkeys, uncounted.buf, area, mask.buf);
        Py_END_ALLOW_THREADS
        if (rc == -2)
            PyErr_SetString(PyExc_ValueError, "a neighbour index is not a face");
        else if (rc)
            PyErr_NoMemory();
    }
    PyBuffer_Release(&neighbours), PyBuffer_Release(&keys);
    PyBuffer_Release(&uncounted), PyBuffer_Release(&mask);
    return rc ? NULL : Py_NewRef(Py_None);
}

static PyObject *py_track_vertices(PyObject *self, PyObject *args)
{
    Py_buffer data, keys, faces, unique, vertices, normals, band;
    int dtype, wide, band_const, rc = -1;
    Py_ssize_t nz, ny, nx, pz, py, px;
    double spacing[3], origin[3], low, high;
    Volume v;
    if (!PyArg_ParseTuple(args, "y*innn" "y*py*y*nnn" "(ddd)(ddd)ddi" "w*w*w*",
                          &data, &dtype, &nz, &ny, &nx, &keys, &wide, &faces, &unique,
                          &pz, &py, &px, &spacing[0], &spacing[1], &spacing[2],
                          &origin[0], &origin[1], &origin[2], &low, &high, &band_const,
                          &vertices, &normals, &band))
        return NULL;
    Py_ssize_t nkeys = keys.len / (wide ? 8 : 4), nvert = unique.len / 8;
    if (parse_volume(&data, dtype, nz, ny, nx, 0.0, 0.0, &v) == 0) {
        if (pz != nz + 2 || py != ny + 2 || px != nx + 2 || faces.len != 32 * nkeys
            || vertices.len != 24 * nvert || normals.len != 24 * nvert || band.len != nvert)
            PyErr_SetString(PyExc_ValueError, "track arrays do not agree");
        else {
            Py_BEGIN_ALLOW_THREADS
            rc = track_vertices(&v, keys.buf, wide, nkeys, faces.buf, unique.buf, nvert, py, px,
                                spacing, origin, low, high, band_const, vertices.buf, normals.buf,
                                band.buf);
            Py_END_ALLOW_THREADS
            if (rc == -2)
                PyErr_SetString(PyExc_ValueError, "a face corner is not a vertex");
            else if (rc)
                PyErr_NoMemory();
        }
    }
    PyBuffer_Release(&data), PyBuffer_Release(&keys), PyBuffer_Release(&faces);
    PyBuffer_Release(&unique), PyBuffer_Release(&vertices), PyBuffer_Release(&normals);
    PyBuffer_Release(&band);
    return rc ? NULL : Py_NewRef(Py_None);
}

static PyObject *py_slice_contours(PyObject *self, PyObject *args)
{
    Py_buffer data;
    int dtype;
    Py_ssize_t nz, ny, nx, z, n = -1;
    double low, high;
    Volume v;
    Buf points = {0}, band = {0}, lengths = {0};
    if (!PyArg_ParseTuple(args, "y*innnndd", &data, &dtype, &nz, &ny, &nx, &z, &low, &high))
        return NULL;
    if (parse_volume(&data, dtype, nz, ny, nx, 0.0, 0.0, &v) == 0) {
        if (z < 0 || z >= nz || (ny + 2) * (nx + 2) > (1 << 29))
            PyErr_SetString(PyExc_ValueError, "slice out of range or too large");
        else {
            Py_BEGIN_ALLOW_THREADS
            n = slice_contours(&v, z, low, high, &points, &band, &lengths);
            Py_END_ALLOW_THREADS
            if (n < 0)
                PyErr_NoMemory();
        }
    }
    PyBuffer_Release(&data);
    PyObject *result = n < 0 ? NULL : Py_BuildValue("NNN", block_from(&points),
                                                    block_from(&band), block_from(&lengths));
    free(points.p), free(band.p), free(lengths.p);
    return result;
}

static PyObject *py_gradient_at(PyObject *self, PyObject *args)
{
    Py_buffer data, points, out;
    int dtype, ok = 0;
    Py_ssize_t nz, ny, nx;
    double h[3];
    Volume v;
    if (!PyArg_ParseTuple(args, "y*innny*(ddd)w*", &data, &dtype, &nz, &ny, &nx, &points,
                          &h[0], &h[1], &h[2], &out))
        return NULL;
    if (parse_volume(&data, dtype, nz, ny, nx, 0.0, 0.0, &v) == 0) {
        if (points.len % 24 || out.len != points.len)
            PyErr_SetString(PyExc_ValueError, "points and output do not agree");
        else {
            Py_BEGIN_ALLOW_THREADS
            gradient_at(&v, points.buf, points.len / 24, h, out.buf);
            Py_END_ALLOW_THREADS
            ok = 1;
        }
    }
    PyBuffer_Release(&data), PyBuffer_Release(&points), PyBuffer_Release(&out);
    return ok ? Py_NewRef(Py_None) : NULL;
}

static PyMethodDef methods[] = {
    {"march", py_march, METH_VARARGS, "Marching cubes over a run of slabs."},
    {"classify_padded", py_classify_padded, METH_VARARGS, "1-voxels into a padded byte volume."},
    {"boundary_faces", py_boundary_faces, METH_VARARGS, "Sorted boundary face keys."},
    {"face_neighbours", py_face_neighbours, METH_VARARGS, "The face across each face edge."},
    {"surface_component", py_surface_component, METH_VARARGS, "Faces connected to the seed."},
    {"face_quads", py_face_quads, METH_VARARGS, "Quads on shared lattice corners."},
    {"wall_faces", py_wall_faces, METH_VARARGS, "Faces on the voxel box."},
    {"largest_piece", py_largest_piece, METH_VARARGS, "Faces of the largest piece by area."},
    {"track_vertices", py_track_vertices, METH_VARARGS, "Positions, band ends, normals."},
    {"slice_contours", py_slice_contours, METH_VARARGS, "Marching squares on one z slice."},
    {"gradient_at", py_gradient_at, METH_VARARGS, "Trilinear node gradients at points."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_native", "Compiled kernels of march, track and the slice contours.", -1, methods,
    NULL, NULL, NULL, NULL,
};

/* Bumped whenever a function's arguments or results change, so a module left
 * over from an older build is not used by a newer wrapper (it falls back to numpy). */
#define INTERFACE 4

PyMODINIT_FUNC PyInit__native(void)
{
    if (PyType_Ready(&BlockType) < 0)
        return NULL;
    PyObject *m = PyModule_Create(&module);
    if (m && PyModule_AddIntConstant(m, "INTERFACE", INTERFACE) < 0)
        Py_CLEAR(m);
    return m;
}
