/* Marching cubes, cell by cell, with exactly the output of the numpy kernel
 * (rqs.algorithms._mc_kernel), whose notes define the layout: extended cells
 * own the +x, +y, +z edges of their corner; slabs of `depth` layers overlap
 * by one node layer; within a slab the vertices come slot by slot (all x
 * edges, then y, then z, each in node order) and the triangles j by j (every
 * cell's first triangle, then every second one, ...).
 *
 * One pass per extended layer L numbers the crossed edges leaving layer L
 * and computes their vertices, then triangulates the real cells of layer
 * L - 1, whose edges are all numbered by then.  Nodes are classified once,
 * one byte each, into a ring of three layers; uniform rows are skipped and
 * the rest are scanned eight nodes at a time.  Edge ids stay encoded until
 * the slab ends (slot bases are known only then):
 *
 *   (rank << 3) | slot    an edge numbered in this slab (slot 0, 1, 2)
 *   (id << 3) | 3         an edge carried from the previous slab, final id
 *   (rank << 3) | 4 or 5  an x or y edge of the chunk's first layer, numbered
 *                         by the chunk before; written out as -1 - 2 rank
 *                         (x) or -2 - 2 rank (y) for the caller to resolve.
 */
#include <math.h>
#include <stdlib.h>

#include "kernels.h"

/* An x row of classified nodes: all outside (EMPTY), one run of inside nodes
 * [s, e) (RUN; the whole row when s = 0, e = nx), or anything else (MIXED). */
enum { EMPTY, RUN, MIXED };
typedef struct {
    int32_t s, e;
    int kind;
} Row;

typedef struct {
    const MarchParams *p;
    const Volume *v;
    ptrdiff_t nx, ny, nz, layer;
    uint8_t *cls[3];        /* classified node layers, ring by z % 3 */
    Row *rows[3];           /* what each of their x rows holds */
    ptrdiff_t loaded[3];    /* which layer each ring entry holds */
    int32_t *map[3][2];     /* encoded edge ids per slot, ring by z % 2 */
    int8_t edge_axis[12], edge_dz[12];
    ptrdiff_t edge_offset[12];  /* each cube edge: owner's axis, z step, row offset */
    Buf sv[3], sn[3], sb[3];    /* this slab's vertices per slot */
    Buf tri[5];                 /* this slab's triangles per j, encoded */
    int64_t count[3];           /* edges numbered per slot in this slab */
    int64_t head[2];            /* chunk-first-layer x/y edges seen */
    int64_t prev_base, prev_slot[3];  /* the previous slab's bases */
    int error;
} State;

static inline uint64_t load8(const uint8_t *p)
{
    uint64_t w;
    memcpy(&w, p, 8);
    return w;
}

/* The bytes of a word at positions below k (0 <= k; 8 or more: all). */
static inline uint64_t below(ptrdiff_t k)
{
    return k >= 8 ? ~0ULL : (1ULL << (8 * k)) - 1;
}

static void load_layer(State *s, ptrdiff_t z)
{
    int r = (int)(z % 3);
    if (s->loaded[r] == z)
        return;
    const ptrdiff_t nx = s->nx;
    for (ptrdiff_t y = 0; y < s->ny; y++) {
        const uint8_t *cls = s->cls[r] + y * nx;
        Row *row = &s->rows[r][y];
        int state = classify_row(s->v, z * s->layer + y * nx, s->cls[r] + y * nx);
        row->kind = state == 0 ? EMPTY : RUN;
        row->s = 0;
        row->e = (int32_t)nx;
        if (state != 2)
            continue;
        ptrdiff_t first = -1, last = 0, count = 0;
        for (ptrdiff_t x = 0; x < nx; x += 8) {
            uint64_t w = load8(cls + x) & below(nx - x);
            if (!w)
                continue;
            if (first < 0)
                first = x + (__builtin_ctzll(w) >> 3);
            last = x + ((63 - __builtin_clzll(w)) >> 3);
            count += (ptrdiff_t)((w * 0x0101010101010101ULL) >> 56);   /* bytes are 0 or 1 */
        }
        row->s = (int32_t)first;
        row->e = (int32_t)last + 1;
        row->kind = count == last + 1 - first ? RUN : MIXED;
    }
    s->loaded[r] = z;
}

/* The x ranges [lo[i], hi[i]) outside which no node of these rows starts a crossed
 * edge and no cell on them is active (rows of runs change only near the ends of
 * their runs); returns how many (0 to 2). */
static int active_ranges(const Row *const *rows, int n, ptrdiff_t nx, ptrdiff_t lo[2],
                         ptrdiff_t hi[2])
{
    int empty = 0, full = 0;
    ptrdiff_t min_s = nx, max_s = 0, min_e = nx, max_e = 0;
    for (int i = 0; i < n; i++) {
        const Row *r = rows[i];
        if (r->kind == MIXED) {
            lo[0] = 0, hi[0] = nx;
            return 1;
        }
        if (r->kind == EMPTY) {
            empty++;
            continue;
        }
        full += r->s == 0 && r->e == nx;
        min_s = r->s < min_s ? r->s : min_s;
        max_s = r->s > max_s ? r->s : max_s;
        min_e = r->e < min_e ? r->e : min_e;
        max_e = r->e > max_e ? r->e : max_e;
    }
    if (empty == n || full == n)
        return 0;
    int count;
    if (empty || max_s + 1 >= min_e - 1) {     /* one range over all the runs */
        lo[0] = min_s - 1, hi[0] = max_e + 1;
        count = 1;
    } else {
        lo[0] = min_s - 1, hi[0] = max_s + 1;
        lo[1] = min_e - 1, hi[1] = max_e + 1;
        count = 2;
    }
    for (int i = 0; i < count; i++) {
        lo[i] = lo[i] < 0 ? 0 : lo[i];
        hi[i] = hi[i] > nx ? nx : hi[i];
    }
    return count;
}

/* Node gradient by central differences, one-sided on the border (node_gradient). */
static void node_gradient(const State *s, ptrdiff_t i, const ptrdiff_t c[3], double g[3])
{
    const ptrdiff_t size[3] = {s->nx, s->ny, s->nz}, stride[3] = {1, s->nx, s->layer};
    for (int k = 0; k < 3; k++) {
        double h = s->p->spacing[k];
        if (size[k] < 2 || h == 0) {
            g[k] = 0.0;
            continue;
        }
        int up = c[k] < size[k] - 1, down = c[k] > 0;
        double diff = fetch(s->v, i + up * stride[k]) - fetch(s->v, i - down * stride[k]);
        g[k] = diff / ((double)(up + down) * h);
    }
}

/* (1 - t) grad F(Va) + t grad F(Vb) (edge_gradient) on an interior edge; WORK is
 * float for float32 data, whose values F reads directly (the common case). */
#define EDGE_GRADIENT(WORK, F)                                                        \
    {                                                                                 \
        WORK ti = (WORK)t, si = 1 - ti;                                               \
        for (int k = 0; k < 3; k++) {                                                 \
            ptrdiff_t d = stride[k];                                                  \
            WORK diff;                                                                \
            if (k == slot)                                                            \
                diff = si * ((WORK)fb - (WORK)F(a - d)) + ti * ((WORK)F(b + d) - (WORK)fa); \
            else                                                                      \
                diff = si * ((WORK)F(a + d) - (WORK)F(a - d))                         \
                       + ti * ((WORK)F(b + d) - (WORK)F(b - d));                      \
            double h = s->p->spacing[k];                                              \
            g[k] = h ? (double)(diff / (WORK)(2.0 * h)) : 0.0;                        \
        }                                                                             \
    }
#define FLOAT_AT(i) (f4[i])
#define VALUE_AT(i) fetch(v, i)

/* Vertex, band end and normal of the crossed edge a -> a + stride[slot] (_edge_vertices). */
static void edge_vertex(State *s, ptrdiff_t a, const ptrdiff_t c[3], int slot, int a_inside)
{
    const MarchParams *p = s->p;
    const Volume *v = s->v;
    const ptrdiff_t stride[3] = {1, s->nx, s->layer};
    const double low = p->low, high = p->high;
    ptrdiff_t b = a + stride[slot];
    const float *f4 = v->dtype == T_F4 ? v->data : NULL;
    double fa = f4 ? f4[a] : fetch(v, a), fb = f4 ? f4[b] : fetch(v, b);
    int upper;
    if (high == INFINITY)
        upper = 0;
    else if (low == -INFINITY)
        upper = 1;
    else
        upper = (a_inside ? fb : fa) > high;
    double tau = (low > -INFINITY && high < INFINITY) ? (upper ? high : low)
                                                      : (low == -INFINITY ? high : low);
    double t = (tau - fa) / (fb - fa);
    if (isnan(t)) {
        double inner = a_inside ? fa : fb;
        upper = (high - inner) < (inner - low);
        t = 0.5;
    }
    double vert[3];
    for (int k = 0; k < 3; k++) {
        double g = (double)c[k];
        if (k == slot)
            g += t;
        vert[k] = g * p->spacing[k];
        vert[k] += p->origin[k];
    }
    int8_t band = (int8_t)upper;
    s->error |= buf_push(&s->sv[slot], vert, sizeof vert);
    s->error |= buf_push(&s->sb[slot], &band, 1);
    if (!p->normals)
        return;
    const ptrdiff_t size[3] = {s->nx, s->ny, s->nz};
    int interior = 1;
    for (int k = 0; k < 3; k++)
        interior &= (c[k] > 0) & (c[k] < size[k] - 1 - (k == slot));
    double g[3];
    if (interior) {
        if (f4)
            EDGE_GRADIENT(float, FLOAT_AT)
        else
            EDGE_GRADIENT(double, VALUE_AT)
    } else {
        double ga[3], gb[3];
        ptrdiff_t cb[3] = {c[0], c[1], c[2]};
        cb[slot] += 1;
        node_gradient(s, a, c, ga);
        node_gradient(s, b, cb, gb);
        for (int k = 0; k < 3; k++)
            g[k] = ga[k] + t * (gb[k] - ga[k]);
    }
    /* numpy's einsum sums the three squares in this order. */
    double length = sqrt((g[0] * g[0] + g[2] * g[2]) + g[1] * g[1]);
    if (length == 0)
        length = 1.0;
    if (!upper)
        length = -length;
    for (int k = 0; k < 3; k++)
        g[k] /= length;
    s->error |= buf_push(&s->sn[slot], g, sizeof g);
}

/* One crossed edge leaving node (x, y, z) along `slot`. */
static inline void number_edge(State *s, int slot, int head, ptrdiff_t x, ptrdiff_t y,
                               ptrdiff_t z, int a_inside)
{
    int32_t *map = s->map[slot][z & 1];
    ptrdiff_t i = y * s->nx + x;
    if (head) {     /* numbered by the chunk before: remember its rank only */
        map[i] = (int32_t)(s->head[slot]++ << 3) | (4 + slot);
        return;
    }
    map[i] = (int32_t)(s->count[slot]++ << 3) | slot;
    const ptrdiff_t c[3] = {x, y, z};
    edge_vertex(s, z * s->layer + i, c, slot, a_inside);
}

/* Number the crossed edges leaving node layer z: x and y edges if do_xy, z edges if do_z. */
static void number_layer(State *s, ptrdiff_t z, int do_xy, int head, int do_z)
{
    const ptrdiff_t nx = s->nx, ny = s->ny;
    ptrdiff_t z1 = z + 1 < s->nz ? z + 1 : z;
    do_z &= z1 != z;
    const uint8_t *cur = s->cls[z % 3], *nxt = s->cls[z1 % 3];
    const Row *rs = s->rows[z % 3], *rn = s->rows[z1 % 3];
    for (ptrdiff_t y = 0; y < ny; y++) {
        ptrdiff_t y1 = y + 1 < ny ? y + 1 : y;
        const Row *involved[3] = {&rs[y], &rs[y1], &rn[y]};
        ptrdiff_t lo[2], hi[2];
        int ranges = active_ranges(involved, 3, nx, lo, hi);
        const uint8_t *r0 = cur + y * nx, *r1 = cur + y1 * nx, *q0 = nxt + y * nx;
        int ex = do_xy, ey = do_xy && y1 != y, ez = do_z;
        /* Eight nodes a word; the last word's loads run into the next row or the
         * buffer's slack, and are masked off. */
        for (int i = 0; i < ranges; i++)
            for (ptrdiff_t x = lo[i]; x < hi[i]; x += 8) {
                uint64_t w = load8(r0 + x), valid = below(hi[i] - x);
                uint64_t mx = ex ? (w ^ load8(r0 + x + 1)) & valid & below(nx - 1 - x) : 0;
                uint64_t my = ey ? (w ^ load8(r1 + x)) & valid : 0;
                uint64_t mz = ez ? (w ^ load8(q0 + x)) & valid : 0;
                uint64_t m = mx | my | mz;
                while (m) {
                    int k = __builtin_ctzll(m) >> 3;
                    uint64_t byte = 0xffULL << (8 * k);
                    int inside = r0[x + k];
                    if (mx & byte)
                        number_edge(s, 0, head, x + k, y, z, inside);
                    if (my & byte)
                        number_edge(s, 1, head, x + k, y, z, inside);
                    if (mz & byte)
                        number_edge(s, 2, 0, x + k, y, z, inside);
                    m &= ~byte;
                }
            }
    }
}

/* Triangles of one active real cell (x, y, z): corners looked up in the edge maps. */
static void emit_cell(State *s, ptrdiff_t x, ptrdiff_t y, ptrdiff_t z, int code, int carried)
{
    const MarchParams *p = s->p;
    const int n = (int)p->ntri[code];
    const int64_t *tri = p->tri + code * 15;
    const ptrdiff_t at = y * s->nx + x;
    int32_t *const lower[3] = {s->map[0][z & 1], s->map[1][z & 1], s->map[2][z & 1]};
    int32_t *const upper[2] = {s->map[0][(z + 1) & 1], s->map[1][(z + 1) & 1]};
    for (int j = 0; j < n; j++) {
        int64_t corner[3];
        for (int c = 0; c < 3; c++) {
            int e = (int)tri[3 * j + c], axis = s->edge_axis[e];
            ptrdiff_t i = at + s->edge_offset[e];
            int64_t ref = s->edge_dz[e] ? upper[axis][i] : lower[axis][i];
            if (carried && !s->edge_dz[e] && axis < 2 && (ref & 7) < 3)
                ref = ((s->prev_base + s->prev_slot[ref & 7] + (ref >> 3)) << 3) | 3;
            corner[c] = ref;
        }
        if (s->tri[j].n + sizeof corner > s->tri[j].cap && buf_reserve(&s->tri[j], sizeof corner)) {
            s->error = 1;
            return;
        }
        memcpy(s->tri[j].p + s->tri[j].n, corner, sizeof corner);
        s->tri[j].n += sizeof corner;
    }
}

/* Triangulate the real cells of layer z (nodes z and z + 1). */
static void emit_layer(State *s, ptrdiff_t z, int carried)
{
    const ptrdiff_t nx = s->nx, ny = s->ny;
    const uint8_t *bottom = s->cls[z % 3], *top = s->cls[(z + 1) % 3];
    const Row *rl = s->rows[z % 3], *rh = s->rows[(z + 1) % 3];
    for (ptrdiff_t y = 0; y + 1 < ny; y++) {
        const Row *involved[4] = {&rl[y], &rl[y + 1], &rh[y], &rh[y + 1]};
        ptrdiff_t lo[2], hi[2];
        int ranges = active_ranges(involved, 4, nx, lo, hi);
        const uint8_t *a0 = bottom + y * nx, *a1 = a0 + nx, *b0 = top + y * nx, *b1 = b0 + nx;
        for (int i = 0; i < ranges; i++)
            for (ptrdiff_t x = lo[i]; x < hi[i] && x + 1 < nx; x += 8) {   /* cells x..x+7 */
                uint64_t w = load8(a0 + x);
                uint64_t m = (w ^ load8(a0 + x + 1)) | (w ^ load8(a1 + x))
                             | (w ^ load8(a1 + x + 1)) | (w ^ load8(b0 + x))
                             | (w ^ load8(b0 + x + 1)) | (w ^ load8(b1 + x))
                             | (w ^ load8(b1 + x + 1));
                m &= below(hi[i] - x) & below(nx - 1 - x);
                while (m) {
                    int k = __builtin_ctzll(m) >> 3;
                    ptrdiff_t c = x + k;
                    int code = a0[c] | a1[c] << 1 | b0[c] << 2 | b1[c] << 3 | a0[c + 1] << 4
                               | a1[c + 1] << 5 | b0[c + 1] << 6 | b1[c + 1] << 7;
                    emit_cell(s, c, y, z, code, carried);
                    m &= ~(0xffULL << (8 * k));
                }
            }
    }
}

/* Append this slab's vertices (slot by slot) and resolved triangles (j by j) to out. */
static void flush_slab(State *s, MarchOut *out)
{
    const int64_t slot[3] = {0, s->count[0], s->count[0] + s->count[1]};
    int64_t base = out->nvert;
    for (int k = 0; k < 3; k++) {
        s->error |= buf_push(&out->vertices, s->sv[k].p, s->sv[k].n);
        s->error |= buf_push(&out->band, s->sb[k].p, s->sb[k].n);
        if (s->p->normals)
            s->error |= buf_push(&out->normals, s->sn[k].p, s->sn[k].n);
        s->sv[k].n = s->sb[k].n = s->sn[k].n = 0;
    }
    for (int j = 0; j < 5; j++) {
        size_t n = s->tri[j].n / sizeof(int64_t);
        if (buf_reserve(&out->faces, n * sizeof(int64_t))) {
            s->error = 1;
            return;
        }
        const int64_t *src = (const int64_t *)s->tri[j].p;
        int64_t *dst = (int64_t *)(out->faces.p + out->faces.n);
        for (size_t i = 0; i < n; i++) {
            int64_t e = src[i], tag = e & 7, value = e >> 3;
            dst[i] = tag < 3 ? base + slot[tag] + value
                   : tag == 3 ? value
                   : -1 - 2 * value - (tag - 4);
        }
        out->faces.n += n * sizeof(int64_t);
        s->tri[j].n = 0;
    }
    s->prev_base = base;
    memcpy(s->prev_slot, slot, sizeof slot);
    out->nvert = base + slot[2] + s->count[2];
}

int march_slabs(const MarchParams *p, MarchOut *out)
{
    State s;
    memset(&s, 0, sizeof s);
    s.p = p;
    s.v = &p->vol;
    s.nx = p->vol.nx;
    s.ny = p->vol.ny;
    s.nz = p->vol.nz;
    s.layer = s.nx * s.ny;
    for (int r = 0; r < 3; r++) {
        s.cls[r] = malloc(s.layer + 16);     /* slack for the 8-byte loads */
        s.rows[r] = malloc(s.ny * sizeof(Row));
        s.loaded[r] = -1;
        s.error |= !s.cls[r] || !s.rows[r];
        for (int q = 0; q < 2; q++) {
            s.map[r][q] = malloc(s.layer * sizeof(int32_t));
            s.error |= !s.map[r][q];
        }
    }
    for (int e = 0; e < 12; e++) {
        const int64_t *st = p->edge_start + 3 * e;
        s.edge_axis[e] = (int8_t)p->edge_axis[e];
        s.edge_dz[e] = (int8_t)st[2];
        s.edge_offset[e] = st[1] * s.nx + st[0];
    }
    out->top_first[0] = out->top_first[1] = 0;
    const ptrdiff_t nz = s.nz;
    for (ptrdiff_t z0 = p->z_begin; z0 < p->z_end && !s.error; z0 += p->depth) {
        ptrdiff_t z1 = z0 + p->depth < nz ? z0 + p->depth : nz;
        ptrdiff_t top = z1 < nz - 1 ? z1 : nz - 1;
        int first = z0 == p->z_begin;
        s.count[0] = s.count[1] = s.count[2] = 0;
        for (ptrdiff_t z = z0; z <= top; z++) {
            load_layer(&s, z);
            if (z + 1 < nz)
                load_layer(&s, z + 1);
            if (z == top && z1 < nz) {
                out->top_first[0] = out->nvert + s.count[0];
                out->top_first[1] = out->nvert + s.count[1];   /* + x count, below */
            }
            int carried = z == z0 && z0 > 0;
            number_layer(&s, z, !carried || first, carried && first, !(z == top && z1 < nz));
            if (z > z0)
                emit_layer(&s, z - 1, z - 1 == z0 && z0 > 0 && !first);
        }
        if (z1 < nz)
            out->top_first[1] += s.count[0];
        flush_slab(&s, out);
    }
    for (int r = 0; r < 3; r++) {
        free(s.cls[r]);
        free(s.rows[r]);
        for (int q = 0; q < 2; q++)
            free(s.map[r][q]);
    }
    for (int k = 0; k < 3; k++) {
        free(s.sv[k].p);
        free(s.sn[k].p);
        free(s.sb[k].p);
    }
    for (int j = 0; j < 5; j++)
        free(s.tri[j].p);
    return s.error ? -1 : 0;
}
