/* Shared pieces of the compiled march and track kernels: volumes of any
 * supported dtype, the band test, and growable output buffers.
 *
 * The kernels reproduce the numpy kernels (rqs.algorithms._mc_kernel and
 * _track_kernel) bit for bit, so they are compiled with -ffp-contract=off:
 * no fused multiply-add may change a rounding. */
#ifndef RQS_NATIVE_KERNELS_H
#define RQS_NATIVE_KERNELS_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

/* Data types, numbered as the Python wrapper passes them. */
enum { T_U1, T_I1, T_U2, T_I2, T_U4, T_I4, T_F4, T_F8, T_COUNT };

typedef struct {
    const void *data;   /* data[z][y][x], C order */
    int dtype;
    ptrdiff_t nx, ny, nz;
    double lo, hi;      /* band thresholds in the data's dtype (wrapper rounds them) */
} Volume;

/* Value of node i as a double (exact for every supported dtype). */
static inline double fetch(const Volume *v, ptrdiff_t i)
{
    switch (v->dtype) {
    case T_U1: return ((const uint8_t *)v->data)[i];
    case T_I1: return ((const int8_t *)v->data)[i];
    case T_U2: return ((const uint16_t *)v->data)[i];
    case T_I2: return ((const int16_t *)v->data)[i];
    case T_U4: return ((const uint32_t *)v->data)[i];
    case T_I4: return ((const int32_t *)v->data)[i];
    case T_F4: return ((const float *)v->data)[i];
    default:   return ((const double *)v->data)[i];
    }
}

/* out[x] = (lo <= row[x] <= hi) for one x row starting at node `start`;
 * returns 0 (all outside), 1 (all inside) or 2 (mixed). */
int classify_row(const Volume *v, ptrdiff_t start, uint8_t *out);

/* A growable byte buffer; realloc of large blocks is a remap, not a copy. */
typedef struct { char *p; size_t n, cap; } Buf;

int buf_reserve(Buf *b, size_t extra);
static inline int buf_push(Buf *b, const void *src, size_t size)
{
    if (b->n + size > b->cap && buf_reserve(b, size))
        return -1;
    memcpy(b->p + b->n, src, size);
    b->n += size;
    return 0;
}

/* Marching cubes over slabs [z_begin, z_end) (details in march.c). */
typedef struct {
    Volume vol;
    ptrdiff_t z_begin, z_end, depth;
    double low, high, spacing[3], origin[3];
    int normals;
    const int64_t *ntri, *tri, *edge_start, *edge_axis;   /* case tables, kernel code order */
} MarchParams;

typedef struct {
    Buf vertices, normals, band, faces;
    int64_t nvert, top_first[2];
} MarchOut;

int march_slabs(const MarchParams *p, MarchOut *out);

/* Surface tracking (details in track.c). */
void classify_padded(const Volume *v, uint8_t *padded);
int boundary_faces(const uint8_t *padded, ptrdiff_t pz, ptrdiff_t py, ptrdiff_t px,
                   int wide, Buf *keys);
int face_neighbours(const void *keys, int wide, ptrdiff_t nkeys, const uint8_t *padded,
                     ptrdiff_t pz, ptrdiff_t py, ptrdiff_t px, void *out);
int surface_component(const void *neighbours, int wide, ptrdiff_t nkeys, ptrdiff_t seed,
                      uint8_t *mask);
ptrdiff_t face_quads(const void *keys, int wide, ptrdiff_t nkeys, ptrdiff_t pz, ptrdiff_t py,
                     ptrdiff_t px, int64_t *faces, Buf *unique);
void wall_faces(const void *keys, int wide, ptrdiff_t nkeys, ptrdiff_t pz, ptrdiff_t py,
                ptrdiff_t px, uint8_t *wall);
int largest_piece(const void *neighbours, int wide, const void *keys, ptrdiff_t nkeys,
                  const uint8_t *uncounted, const double area[6], uint8_t *mask);
int track_vertices(const Volume *v, const void *keys, int wide, ptrdiff_t nkeys,
                   const int64_t *faces, const int64_t *unique, ptrdiff_t nvert, ptrdiff_t py,
                   ptrdiff_t px, const double spacing[3], const double origin[3], double low,
                   double high, int band_const, double *vertices, double *normals, int8_t *band);

/* Marching squares on slice z: curves appended to points (x, y doubles), band (int8)
 * and lengths (int64); returns the number of curves, -1 when out of memory. */
ptrdiff_t slice_contours(const Volume *v, ptrdiff_t z, double low, double high, Buf *points,
                         Buf *band, Buf *lengths);

/* Trilinear node gradients at points (K, 3) in index x, y, z (rqs.algorithms.normals). */
void gradient_at(const Volume *v, const double *points, ptrdiff_t npoints, const double h[3],
                 double *out);

#endif
