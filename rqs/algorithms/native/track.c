/* Surface tracking with exactly the output of the numpy kernel
 * (rqs.algorithms._track_kernel, whose notes give the rules): the padded
 * 1-voxel volume, the sorted boundary face keys 6 p + d, the face across
 * each edge, the seed's connected component and the shared quad corners.
 * Keys are int32 (`wide` 0) or int64 (`wide` 1), as the numpy kernel chooses. */
#include <math.h>
#include <stdlib.h>

#include "kernels.h"

static const int STEP[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
static const int OPPOSITE[6] = {1, 0, 3, 2, 5, 4};
static const int IN_PLANE[6][4] = {{2, 3, 4, 5}, {2, 3, 4, 5}, {0, 1, 4, 5},
                                   {0, 1, 4, 5}, {0, 1, 2, 3}, {0, 1, 2, 3}};
static const int FACE_CORNERS[6][4][3] = {
    {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},
    {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},
    {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
    {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
    {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},
};

static inline int64_t key_at(const void *keys, int wide, ptrdiff_t i)
{
    return wide ? ((const int64_t *)keys)[i] : ((const int32_t *)keys)[i];
}

static inline uint64_t load8(const uint8_t *p)
{
    uint64_t w;
    memcpy(&w, p, 8);
    return w;
}

void classify_padded(const Volume *v, uint8_t *padded)
{
    const ptrdiff_t px = v->nx + 2, py = v->ny + 2, layer = px * py;
    memset(padded, 0, layer);
    for (ptrdiff_t z = 0; z < v->nz; z++) {
        uint8_t *out = padded + (z + 1) * layer;
        memset(out, 0, px);
        for (ptrdiff_t y = 0; y < v->ny; y++) {
            uint8_t *row = out + (y + 1) * px;
            row[0] = row[px - 1] = 0;
            classify_row(v, (z * v->ny + y) * v->nx, row + 1);
        }
        memset(out + (py - 1) * px, 0, px);
    }
    memset(padded + (v->nz + 1) * layer, 0, layer);
}

static int push_key(Buf *keys, int wide, int64_t key)
{
    if (wide)
        return buf_push(keys, &key, sizeof key);
    int32_t k = (int32_t)key;
    return buf_push(keys, &k, sizeof k);
}

int boundary_faces(const uint8_t *padded, ptrdiff_t pz, ptrdiff_t py, ptrdiff_t px,
                   int wide, Buf *keys)
{
    const ptrdiff_t layer = py * px;
    const ptrdiff_t off[6] = {1, -1, px, -px, layer, -layer};
    int error = 0;
    for (ptrdiff_t z = 1; z + 1 < pz; z++)
        for (ptrdiff_t y = 1; y + 1 < py; y++) {
            const ptrdiff_t row = (z * py + y) * px;
            ptrdiff_t x = 1;
            while (x + 1 < px) {
                uint64_t m;
                int width;
                const uint8_t *p = padded + row + x;
                if (x + 9 <= px) {      /* voxels x..x+7, neighbours within the row */
                    uint64_t w = load8(p);
                    m = w ? w & ~(load8(p + 1) & load8(p - 1) & load8(p + px) & load8(p - px)
                                  & load8(p + layer) & load8(p - layer))
                          : 0;
                    width = 8;
                } else {
                    m = p[0];
                    width = 1;
                }
                while (m) {
                    int k = __builtin_ctzll(m) >> 3;
                    ptrdiff_t q = row + x + k;
                    for (int d = 0; d < 6; d++)
                        if (!padded[q + off[d]])
                            error |= push_key(keys, wide, 6 * (int64_t)q + d);
                    m &= ~(0xffULL << (8 * k));
                }
                x += width;
            }
        }
    return error ? -1 : 0;
}

/* Index of `key` in keys[lo, hi) (it is there: the relation is closed).  A row holds
 * few faces on a smooth surface: a short range is walked, a long one bisected. */
static inline ptrdiff_t find(const void *keys, int wide, ptrdiff_t lo, ptrdiff_t hi, int64_t key)
{
    while (hi - lo > 8) {
        ptrdiff_t mid = lo + (hi - lo) / 2;
        if (key_at(keys, wide, mid) < key)
            lo = mid + 1;
        else
            hi = mid;
    }
    while (lo < hi && key_at(keys, wide, lo) < key)
        lo++;
    return lo;
}

/* start[r] = the first face of padded row r = z py + y or later: faces of row r are
 * keys[start[r], start[r + 1]).  Rows are walked in order, so nothing is divided. */
static ptrdiff_t *row_starts(const void *keys, int wide, ptrdiff_t nkeys, ptrdiff_t nrows,
                             ptrdiff_t px)
{
    ptrdiff_t *start = malloc((nrows + 1) * sizeof *start);
    if (!start)
        return NULL;
    for (ptrdiff_t r = 0, i = 0; r <= nrows; r++) {
        while (i < nkeys && key_at(keys, wide, i) < 6 * (int64_t)(r * px))
            i++;
        start[r] = i;
    }
    return start;
}

int face_neighbours(const void *keys, int wide, ptrdiff_t nkeys, const uint8_t *padded,
                    ptrdiff_t pz, ptrdiff_t py, ptrdiff_t px, void *out)
{
    ptrdiff_t off[6], roff[6];      /* voxel and row steps of each direction */
    for (int d = 0; d < 6; d++) {
        roff[d] = STEP[d][1] + STEP[d][2] * py;
        off[d] = STEP[d][0] + roff[d] * px;
    }
    ptrdiff_t *start = row_starts(keys, wide, nkeys, pz * py, px);
    if (!start)
        return -1;
    for (ptrdiff_t r = 0; r < pz * py; r++)
        for (ptrdiff_t f = start[r]; f < start[r + 1]; f++) {
            int64_t key = key_at(keys, wide, f);
            ptrdiff_t v = (ptrdiff_t)(key / 6);
            int d = (int)(key - 6 * (int64_t)v);
            for (int k = 0; k < 4; k++) {
                int t = IN_PLANE[d][k];
                ptrdiff_t u = v + off[t], w = u + off[d], row;
                int64_t target;
                if (!padded[u])
                    row = r, target = 6 * (int64_t)v + t;
                else if (padded[w])
                    row = r + roff[t] + roff[d], target = 6 * (int64_t)w + OPPOSITE[t];
                else
                    row = r + roff[t], target = 6 * (int64_t)u + d;
                ptrdiff_t i = find(keys, wide, start[row], start[row + 1], target);
                if (wide)
                    ((int64_t *)out)[4 * f + k] = i;
                else
                    ((int32_t *)out)[4 * f + k] = (int32_t)i;
            }
        }
    free(start);
    return 0;
}

int surface_component(const void *neighbours, int wide, ptrdiff_t nkeys, ptrdiff_t seed,
                      uint8_t *mask)
{
    ptrdiff_t *queue = malloc((nkeys > 0 ? nkeys : 1) * sizeof *queue);
    if (!queue)
        return -1;
    ptrdiff_t head = 0, tail = 0;
    memset(mask, 0, nkeys);
    mask[seed] = 1;
    queue[tail++] = seed;
    while (head < tail) {
        ptrdiff_t f = queue[head++];
        for (int k = 0; k < 4; k++) {
            ptrdiff_t g = wide ? ((const int64_t *)neighbours)[4 * f + k]
                               : ((const int32_t *)neighbours)[4 * f + k];
            if (g < 0 || g >= nkeys) {      /* not neighbours from face_neighbours */
                free(queue);
                return -2;
            }
            if (!mask[g]) {
                mask[g] = 1;
                queue[tail++] = g;
            }
        }
    }
    free(queue);
    return 0;
}

/* Marked corners of one lattice layer: a bitmap of rows of `words` 64-bit words,
 * the marked x range of each row, and the ids once numbered. */
typedef struct {
    uint64_t *bits;
    int64_t *id;
    ptrdiff_t *row_lo, *row_hi, words;
} Corners;

static void start_layer(Corners *c, ptrdiff_t cy, ptrdiff_t cx)
{
    for (ptrdiff_t y = 0; y < cy; y++)
        c->row_lo[y] = cx, c->row_hi[y] = -1;
}

static inline void mark(Corners *c, ptrdiff_t y, ptrdiff_t x)
{
    c->bits[y * c->words + (x >> 6)] |= 1ULL << (x & 63);
    if (x < c->row_lo[y])
        c->row_lo[y] = x;
    if (x > c->row_hi[y])
        c->row_hi[y] = x;
}

/* Ids in (y, x) order for the marked corners of lattice layer k, clearing the bitmap
 * and appending their lattice indices to unique; returns the next id (-1: no memory). */
static ptrdiff_t number(Corners *c, ptrdiff_t k, ptrdiff_t cy, ptrdiff_t cx, ptrdiff_t n,
                        Buf *unique)
{
    for (ptrdiff_t y = 0; y < cy; y++) {
        if (c->row_lo[y] > c->row_hi[y])
            continue;
        for (ptrdiff_t i = c->row_lo[y] >> 6; i <= c->row_hi[y] >> 6; i++) {
            uint64_t *word = &c->bits[y * c->words + i];
            for (uint64_t w = *word; w; w &= w - 1) {
                ptrdiff_t at = y * cx + 64 * i + __builtin_ctzll(w);
                int64_t lattice = k * cx * cy + at;
                if (buf_push(unique, &lattice, sizeof lattice))
                    return -1;
                c->id[at] = n++;
            }
            *word = 0;
        }
    }
    return n;
}

ptrdiff_t face_quads(const void *keys, int wide, ptrdiff_t nkeys, ptrdiff_t pz, ptrdiff_t py,
                     ptrdiff_t px, int64_t *faces, Buf *unique)
{
    /* Lattice of voxel corners: (px - 1) x (py - 1) x (pz - 1).  Faces come in voxel
     * order; those of padded voxel layer zi have corners in lattice layers zi - 1 and
     * zi, so layer zi - 1 is complete once voxel layer zi is marked.  Numbering each
     * layer in (y, x) order gives np.unique's ids: ascending lattice index.  Until
     * resolved, a face corner holds 4 (index within its layer) + (ring entry). */
    const ptrdiff_t cx = px - 1, cy = py - 1, clayer = cx * cy;
    Corners ring[3];
    int error = 0;
    for (int r = 0; r < 3; r++) {
        ring[r].words = (cx + 63) / 64;
        ring[r].bits = calloc(cy * ring[r].words, sizeof(uint64_t));
        ring[r].id = malloc(clayer * sizeof(int64_t));
        ring[r].row_lo = malloc(cy * sizeof(ptrdiff_t));
        ring[r].row_hi = malloc(cy * sizeof(ptrdiff_t));
        error |= !ring[r].bits || !ring[r].id || !ring[r].row_lo || !ring[r].row_hi;
    }
    ptrdiff_t *start = error ? NULL : row_starts(keys, wide, nkeys, pz * py, px);
    error |= !start;
    ptrdiff_t n = 0, prev_begin = 0, prev_end = 0;
    for (ptrdiff_t zi = 1; !error && zi <= pz - 1; zi++) {
        ptrdiff_t begin = prev_end, end = begin;
        if (zi < pz - 1) {      /* mark voxel layer zi: lattice layers zi - 1 and zi */
            if (zi == 1)
                start_layer(&ring[0], cy, cx);
            start_layer(&ring[zi % 3], cy, cx);
            for (ptrdiff_t vy = 1; vy + 1 < py; vy++) {
                ptrdiff_t r = zi * py + vy;
                for (ptrdiff_t f = start[r]; f < start[r + 1]; f++) {
                    int64_t key = key_at(keys, wide, f);
                    ptrdiff_t v = (ptrdiff_t)(key / 6), vx = v - r * px;
                    int d = (int)(key - 6 * (int64_t)v);
                    for (int c = 0; c < 4; c++) {
                        const int *o = FACE_CORNERS[d][c];
                        ptrdiff_t k = zi - 1 + o[2], y = vy - 1 + o[1], x = vx - 1 + o[0];
                        int slot = (int)(k % 3);
                        faces[4 * f + c] = 4 * (y * cx + x) + slot;
                        mark(&ring[slot], y, x);
                    }
                }
            }
            end = start[(zi + 1) * py];
        }
        n = number(&ring[(zi - 1) % 3], zi - 1, cy, cx, n, unique);
        if (n < 0)
            break;
        for (ptrdiff_t g = 4 * prev_begin; g < 4 * prev_end; g++)
            faces[g] = ring[faces[g] & 3].id[faces[g] >> 2];
        prev_begin = begin;
        prev_end = end;
    }
    free(start);
    for (int r = 0; r < 3; r++) {
        free(ring[r].bits);
        free(ring[r].id);
        free(ring[r].row_lo);
        free(ring[r].row_hi);
    }
    return error ? -1 : n;
}

/* (x, y, z) of ascending flat indices on a grid of rows nx, layers ny nx, without a
 * division each: the row is advanced as the indices grow (sorted keys, sorted corners). */
typedef struct {
    ptrdiff_t nx, ny, row_base, y, z;
} Walker;

static inline void walk_to(Walker *w, int64_t index, ptrdiff_t xyz[3])
{
    if (index < w->row_base || index >= w->row_base + 64 * w->nx) {     /* a jump: divide */
        ptrdiff_t row = (ptrdiff_t)(index / w->nx);
        w->row_base = row * w->nx;
        w->y = row % w->ny;
        w->z = row / w->ny;
    }
    while (index >= w->row_base + w->nx) {
        w->row_base += w->nx;
        if (++w->y == w->ny)
            w->y = 0, w->z++;
    }
    xyz[0] = (ptrdiff_t)(index - w->row_base);
    xyz[1] = w->y;
    xyz[2] = w->z;
}

/* Voxel (x, y, z) and direction d of the next face key (keys ascending). */
static inline void key_voxel(Walker *w, int64_t key, ptrdiff_t xyz[3], int *d)
{
    int64_t v = key / 6;
    *d = (int)(key - 6 * v);
    walk_to(w, v, xyz);
}

void wall_faces(const void *keys, int wide, ptrdiff_t nkeys, ptrdiff_t pz, ptrdiff_t py,
                ptrdiff_t px, uint8_t *wall)
{
    const ptrdiff_t top[3] = {px - 1, py - 1, pz - 1};
    Walker walk = {px, py, 0, 0, 0};
    for (ptrdiff_t f = 0; f < nkeys; f++) {
        ptrdiff_t xyz[3];
        int d, on = 0;
        key_voxel(&walk, key_at(keys, wide, f), xyz, &d);
        for (int a = 0; a < 3; a++) {
            ptrdiff_t o = xyz[a] + STEP[d][a];
            on |= (o == 0) | (o == top[a]);
        }
        wall[f] = (uint8_t)on;
    }
}

int largest_piece(const void *neighbours, int wide, const void *keys, ptrdiff_t nkeys,
                  const uint8_t *uncounted, const double area[6], uint8_t *mask)
{
    /* Pieces are numbered from face 0 up (scipy's connected_components order); each
     * piece's area is summed in face order, as np.bincount sums, so the first largest
     * is the one numpy picks. */
    ptrdiff_t *label = malloc((nkeys > 0 ? nkeys : 1) * sizeof *label);
    ptrdiff_t *queue = malloc((nkeys > 0 ? nkeys : 1) * sizeof *queue);
    double *sum = NULL;
    ptrdiff_t pieces = 0;
    int rc = -1;
    if (!label || !queue)
        goto done;
    for (ptrdiff_t f = 0; f < nkeys; f++)
        label[f] = -1;
    for (ptrdiff_t s = 0; s < nkeys; s++) {
        if (label[s] >= 0)
            continue;
        ptrdiff_t head = 0, tail = 0;
        label[s] = pieces;
        queue[tail++] = s;
        while (head < tail) {
            ptrdiff_t f = queue[head++];
            for (int k = 0; k < 4; k++) {
                ptrdiff_t g = wide ? ((const int64_t *)neighbours)[4 * f + k]
                                   : ((const int32_t *)neighbours)[4 * f + k];
                if (g < 0 || g >= nkeys) {
                    rc = -2;
                    goto done;
                }
                if (label[g] < 0) {
                    label[g] = pieces;
                    queue[tail++] = g;
                }
            }
        }
        pieces++;
    }
    sum = calloc(pieces > 0 ? pieces : 1, sizeof *sum);
    if (!sum)
        goto done;
    for (ptrdiff_t f = 0; f < nkeys; f++)
        sum[label[f]] += uncounted[f] ? 0.0 : area[key_at(keys, wide, f) % 6];
    ptrdiff_t best = 0;
    for (ptrdiff_t p = 1; p < pieces; p++)
        if (sum[p] > sum[best])
            best = p;
    for (ptrdiff_t f = 0; f < nkeys; f++)
        mask[f] = (uint8_t)(label[f] == best);
    rc = 0;
done:
    free(label), free(queue), free(sum);
    return rc;
}

/* Gradient of the trilinear cell centred on lattice corner (i, j, k), as
 * _track_kernel.corner_gradient sums it: four differences per axis in a fixed
 * order, from 0, over 4 h; a value that is not finite becomes 0. */
static void corner_gradient(const Volume *v, const ptrdiff_t c[3], const double h[3], double g[3])
{
    const ptrdiff_t n[3] = {v->nx, v->ny, v->nz};
    ptrdiff_t lo[3], hi[3];
    for (int a = 0; a < 3; a++) {
        ptrdiff_t top = n[a] - 2 > 0 ? n[a] - 2 : 0, l = c[a] - 1;
        lo[a] = l < 0 ? 0 : l > top ? top : l;
        hi[a] = lo[a] + 1 < n[a] - 1 ? lo[a] + 1 : n[a] - 1;
    }
    double f[2][2][2];      /* f[a][b][c]: x index a, y b, z c */
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++)
            for (int cc = 0; cc < 2; cc++)
                f[a][b][cc] = fetch(v, ((cc ? hi[2] : lo[2]) * v->ny + (b ? hi[1] : lo[1])) * v->nx
                                           + (a ? hi[0] : lo[0]));
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            sx += f[1][a][b] - f[0][a][b];
            sy += f[a][1][b] - f[a][0][b];
            sz += f[a][b][1] - f[a][b][0];
        }
    g[0] = sx / (4 * h[0]);
    g[1] = sy / (4 * h[1]);
    g[2] = sz / (4 * h[2]);
    for (int a = 0; a < 3; a++)
        if (!isfinite(g[a]))
            g[a] = 0.0;
}

int track_vertices(const Volume *v, const void *keys, int wide, ptrdiff_t nkeys,
                   const int64_t *faces, const int64_t *unique, ptrdiff_t nvert, ptrdiff_t py,
                   ptrdiff_t px, const double spacing[3], const double origin[3], double low,
                   double high, int band_const, double *vertices, double *normals, int8_t *band)
{
    /* _track_kernel.vertex_arrays, vertex by vertex: positions, the band end across a
     * face (the last face listing the vertex wins, as numpy's assignment), and the
     * corner gradient turned to agree with the summed outward normals of its faces. */
    const ptrdiff_t cx = px - 1, cy = py - 1;
    for (ptrdiff_t i = 0; i < 4 * nkeys; i++)
        if (faces[i] < 0 || faces[i] >= nvert)
            return -2;
    int8_t *outward = calloc(nvert > 0 ? 3 * nvert : 1, 1);
    if (!outward)
        return -1;
    Walker walk = {px, py, 0, 0, 0}, corner = {cx, cy, 0, 0, 0};
    for (ptrdiff_t f = 0; f < nkeys; f++) {
        ptrdiff_t xyz[3];
        int d;
        key_voxel(&walk, key_at(keys, wide, f), xyz, &d);
        int8_t face_band = (int8_t)band_const;
        if (band_const < 0) {
            const ptrdiff_t n[3] = {v->nx, v->ny, v->nz};
            ptrdiff_t in[3], out[3], clamp[3];
            int in_grid = 1;
            for (int a = 0; a < 3; a++) {
                in[a] = xyz[a] - 1;
                out[a] = in[a] + STEP[d][a];
                in_grid &= out[a] >= 0 && out[a] < n[a];
                clamp[a] = out[a] < 0 ? 0 : out[a] > n[a] - 1 ? n[a] - 1 : out[a];
            }
            double value = fetch(v, (clamp[2] * v->ny + clamp[1]) * v->nx + clamp[0]);
            double mine = fetch(v, (in[2] * v->ny + in[1]) * v->nx + in[0]);
            face_band = (int8_t)(in_grid && !isnan(value) ? value > high
                                                           : (high - mine) < (mine - low));
        }
        for (int c = 0; c < 4; c++) {
            int64_t u = faces[4 * f + c];
            band[u] = face_band;
            for (int a = 0; a < 3; a++)
                outward[3 * u + a] = (int8_t)(outward[3 * u + a] + STEP[d][a]);
        }
    }
    for (ptrdiff_t u = 0; u < nvert; u++) {
        ptrdiff_t c[3];
        walk_to(&corner, unique[u], c);
        double g[3], o[3];
        for (int a = 0; a < 3; a++) {
            vertices[3 * u + a] = origin[a] + ((double)c[a] - 0.5) * spacing[a];
            o[a] = outward[3 * u + a];
        }
        corner_gradient(v, c, spacing, g);
        if ((g[0] * o[0] + g[1] * o[1]) + g[2] * o[2] < 0)
            for (int a = 0; a < 3; a++)
                g[a] = -g[a];
        double length = sqrt((g[0] * g[0] + g[1] * g[1]) + g[2] * g[2]);
        if (length == 0) {
            for (int a = 0; a < 3; a++)
                g[a] = o[a];
            length = sqrt((g[0] * g[0] + g[1] * g[1]) + g[2] * g[2]);
            if (length == 0)
                length = 1.0;
        }
        for (int a = 0; a < 3; a++)
            normals[3 * u + a] = g[a] / length;
    }
    free(outward);
    return 0;
}
