/* Marching squares on one z slice with exactly the output of the numpy kernel
 * (rqs.algorithms.contours._slice_contours_numpy, whose notes give the rules).
 *
 * The slice is padded by a ring of outside nodes that repeat their neighbour's
 * value.  Crossing points are numbered as numpy numbers them (the horizontal
 * edges row by row, then the vertical ones), each cell's segments link a
 * crossing to the next, and the cycles come out in order of their first
 * crossing, each starting there; a point equal to the one before it is dropped
 * and curves of fewer than 3 points with it. */
#include <math.h>
#include <stdlib.h>

#include "kernels.h"

typedef struct {
    double x, y;
} Point;

/* The crossing on the edge from node a to node b (exactly one inside): t from a,
 * and whether the band end crossed is high (numpy's _edge_points). */
static inline void crossing(double va, double vb, int ia, double low, double high, double *t,
                            int8_t *at_high)
{
    double v_in = ia ? va : vb, v_out = ia ? vb : va;
    double level = v_out < low ? low : high;
    double t_in = (level - v_in) / (v_out - v_in);
    if (isnan(t_in))
        t_in = 0.0;
    else {      /* np.clip's max-then-min, signed zeros included */
        t_in = t_in > 0.0 ? t_in : 0.0;
        t_in = t_in < 1.0 ? t_in : 1.0;
    }
    *t = ia ? t_in : 1.0 - t_in;
    *at_high = (int8_t)(v_out == v_in ? fabs(v_in - high) < fabs(v_in - low) : v_out > high);
}

static inline double clip(double p, double top)
{
    p = p > 0.0 ? p : 0.0;
    return p < top ? p : top;
}

/* in[x] = (low <= row[x] <= high) compared as doubles, as numpy compares the
 * float64 slice; returns whether any node is inside. */
#define INSIDE_ROW(T)                                                     \
    {                                                                     \
        const T *restrict r = (const T *)v->data + start;                 \
        uint8_t any = 0;                                                  \
        for (ptrdiff_t x = 0; x < v->nx; x++) {                           \
            double value = (double)r[x];                                  \
            uint8_t b = (uint8_t)((value >= low) & (value <= high));      \
            in[x] = b;                                                    \
            any |= b;                                                     \
        }                                                                 \
        return any;                                                       \
    }

static int inside_row(const Volume *v, ptrdiff_t start, double low, double high,
                      uint8_t *restrict in)
{
    switch (v->dtype) {
    case T_U1: INSIDE_ROW(uint8_t)
    case T_I1: INSIDE_ROW(int8_t)
    case T_U2: INSIDE_ROW(uint16_t)
    case T_I2: INSIDE_ROW(int16_t)
    case T_U4: INSIDE_ROW(uint32_t)
    case T_I4: INSIDE_ROW(int32_t)
    case T_F4: INSIDE_ROW(float)
    default:   INSIDE_ROW(double)
    }
}

ptrdiff_t slice_contours(const Volume *v, ptrdiff_t z, double low, double high, Buf *points,
                         Buf *band, Buf *lengths)
{
    const ptrdiff_t nx = v->nx, ny = v->ny, hx = nx + 2, hy = ny + 2;
    const ptrdiff_t n_h = hy * (hx - 1), n_edges = n_h + (hy - 1) * hx;
    const ptrdiff_t base = z * ny * nx;
    uint8_t *in = calloc(hy * hx, 1);
    int32_t *compact = malloc(n_edges * sizeof *compact);
    Point *pt = NULL;
    int8_t *hi_end = NULL;
    int32_t *nxt = NULL;
    uint8_t *seen = NULL;
    ptrdiff_t ncurves = -1, count = 0, cap = 0;
    if (!in || !compact)
        goto done;
    /* Inside nodes on the padded grid, and the padded box [y0, y1] x [x0, x1] holding
     * every crossing and every cell with one (the inside nodes' box, one node wider). */
    ptrdiff_t y0 = hy, y1 = -1, x0 = hx, x1 = -1;
    for (ptrdiff_t y = 0; y < ny; y++) {
        uint8_t *row = in + (y + 1) * hx + 1;
        if (!inside_row(v, base + y * nx, low, high, row))
            continue;
        y0 = y0 < y ? y0 : y, y1 = y;
        ptrdiff_t lo = 0, hi = nx - 1;
        while (!row[lo])
            lo++;
        while (!row[hi])
            hi--;
        x0 = x0 < lo ? x0 : lo, x1 = x1 > hi ? x1 : hi;
    }
    if (y1 < 0) {
        ncurves = 0;
        goto done;
    }
    /* Inside nodes padded (y, x) are y0 + 1 .. y1 + 1, x0 + 1 .. x1 + 1: widen by one. */
    x1 += 2, y1 += 2;
#define VALUE(Y, X) fetch(v, base + ((Y) == 0 ? 0 : (Y) > ny ? ny - 1 : (Y) - 1) * nx \
                             + ((X) == 0 ? 0 : (X) > nx ? nx - 1 : (X) - 1))
    /* Number the crossings: horizontal edges (Y, X)-(Y, X+1), then vertical (Y, X)-(Y+1, X). */
    for (int pass = 0; pass < 2; pass++) {
        const ptrdiff_t rows = pass ? hy - 1 : hy, cols = pass ? hx : hx - 1;
        const ptrdiff_t step = pass ? hx : 1, first = pass ? n_h : 0;
        const ptrdiff_t rows_end = y1 < rows ? y1 + (pass ? 0 : 1) : rows;
        const ptrdiff_t cols_end = x1 < cols ? x1 + (pass ? 1 : 0) : cols;
        for (ptrdiff_t Y = y0; Y < rows_end; Y++)
            for (ptrdiff_t X = x0; X < cols_end; X++) {
                ptrdiff_t a = Y * hx + X;
                int ia = in[a], ib = in[a + step];
                if (ia == ib)
                    continue;
                if (count == cap) {
                    cap = cap ? 2 * cap : 1024;
                    Point *p2 = realloc(pt, cap * sizeof *pt);
                    int8_t *h2 = p2 ? realloc(hi_end, cap) : NULL;
                    if (p2)
                        pt = p2;
                    if (h2)
                        hi_end = h2;
                    if (!p2 || !h2)
                        goto done;
                }
                double t;
                crossing(VALUE(Y, X), pass ? VALUE(Y + 1, X) : VALUE(Y, X + 1), ia, low, high,
                         &t, &hi_end[count]);
                double px = pass ? (double)X : X + t, py = pass ? Y + t : (double)Y;
                pt[count].x = clip(px - 1.0, nx - 1.0);
                pt[count].y = clip(py - 1.0, ny - 1.0);
                compact[first + Y * cols + X] = (int32_t)count++;
            }
    }
    nxt = malloc((count ? count : 1) * sizeof *nxt);
    seen = calloc(count ? count : 1, 1);
    if (!nxt || !seen)
        goto done;
    /* Segments of each cell, corners c0 (Y, X) c1 (Y, X+1) c2 (Y+1, X+1) c3 (Y+1, X),
     * edge e_k from c_k to c_k+1. */
    for (ptrdiff_t Y = y0; Y < y1; Y++)
        for (ptrdiff_t X = x0; X < x1; X++) {
            const ptrdiff_t a = Y * hx + X;
            const int c[4] = {in[a], in[a + 1], in[a + hx + 1], in[a + hx]};
            const int kase = c[0] | c[1] << 1 | c[2] << 2 | c[3] << 3;
            if (kase == 0 || kase == 15)
                continue;
            const ptrdiff_t e[4] = {Y * (hx - 1) + X, n_h + Y * hx + X + 1,
                                    (Y + 1) * (hx - 1) + X, n_h + Y * hx + X};
            if (kase == 5 || kase == 10) {      /* saddle: each inside corner apart */
                for (int k = 0; k < 4; k++)
                    if (c[k])
                        nxt[compact[e[k]]] = compact[e[(k + 3) % 4]];
                continue;
            }
            ptrdiff_t start = 0, end = 0;
            for (int k = 0; k < 4; k++) {
                if (c[k] && !c[(k + 1) % 4])
                    start = e[k];
                if (!c[k] && c[(k + 1) % 4])
                    end = e[k];
            }
            nxt[compact[start]] = compact[end];
        }
    ncurves = 0;
    for (ptrdiff_t s = 0; s < count; s++) {
        if (seen[s])
            continue;
        ptrdiff_t length = 0, kept = 0, q = s;
        do {        /* the cycle's length, and the point before its start */
            seen[q] = 1;
            length++;
            if (nxt[q] == s)
                break;
            q = nxt[q];
        } while (1);
        const size_t mark_points = points->n, mark_band = band->n;
        Point prev = pt[q];
        q = s;
        for (ptrdiff_t i = 0; i < length; i++, q = nxt[q]) {
            if (pt[q].x != prev.x || pt[q].y != prev.y) {
                if (buf_push(points, &pt[q], sizeof pt[q]) || buf_push(band, &hi_end[q], 1)) {
                    ncurves = -1;
                    goto done;
                }
                kept++;
            }
            prev = pt[q];
        }
        if (kept >= 3) {
            int64_t k64 = kept;
            if (buf_push(lengths, &k64, sizeof k64)) {
                ncurves = -1;
                goto done;
            }
            ncurves++;
        } else {
            points->n = mark_points;
            band->n = mark_band;
        }
    }
#undef VALUE
done:
    free(in), free(compact), free(pt), free(hi_end), free(nxt), free(seen);
    return ncurves;
}

/* Central-difference gradient at node (x, y, z), one-sided on the border, as
 * normals.node_gradients computes it: 0 on a one-node axis or a zero spacing. */
static void node_gradient(const Volume *v, const ptrdiff_t node[3], const double h[3],
                          double g[3])
{
    const ptrdiff_t n[3] = {v->nx, v->ny, v->nz}, stride[3] = {1, v->nx, v->nx * v->ny};
    const ptrdiff_t at = node[0] + node[1] * stride[1] + node[2] * stride[2];
    for (int a = 0; a < 3; a++) {
        if (n[a] < 2 || h[a] == 0) {
            g[a] = 0.0;
            continue;
        }
        ptrdiff_t up = node[a] + 1 < n[a] - 1 ? node[a] + 1 : n[a] - 1;
        ptrdiff_t down = node[a] - 1 > 0 ? node[a] - 1 : 0;
        double diff = fetch(v, at + (up - node[a]) * stride[a])
                      - fetch(v, at + (down - node[a]) * stride[a]);
        g[a] = diff / ((double)(up - down) * h[a]);
    }
}

void gradient_at(const Volume *v, const double *points, ptrdiff_t npoints, const double h[3],
                 double *out)
{
    /* normals.gradient_at point by point: clip into the grid, the cell's base node,
     * and the eight nodes' gradients weighted ((wx wy) wz) and summed in
     * np.ndindex(2, 2, 2) order from 0. */
    const ptrdiff_t top[3] = {v->nx - 1, v->ny - 1, v->nz - 1};
    for (ptrdiff_t i = 0; i < npoints; i++) {
        ptrdiff_t base[3];
        double frac[3], sum[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < 3; a++) {
            double p = points[3 * i + a];
            p = p > 0.0 ? p : 0.0;
            p = p < (double)top[a] ? p : (double)top[a];
            ptrdiff_t b = (ptrdiff_t)floor(p), cap = top[a] - 1 > 0 ? top[a] - 1 : 0;
            base[a] = b < cap ? b : cap;
            frac[a] = p - (double)base[a];
        }
        for (int cx = 0; cx < 2; cx++)
            for (int cy = 0; cy < 2; cy++)
                for (int cz = 0; cz < 2; cz++) {
                    const int c[3] = {cx, cy, cz};
                    ptrdiff_t node[3];
                    double w[3], g[3];
                    for (int a = 0; a < 3; a++) {
                        node[a] = base[a] + c[a] < top[a] ? base[a] + c[a] : top[a];
                        w[a] = c[a] ? frac[a] : 1.0 - frac[a];
                    }
                    double weight = (w[0] * w[1]) * w[2];
                    node_gradient(v, node, h, g);
                    for (int a = 0; a < 3; a++)
                        sum[a] += weight * g[a];
                }
        for (int a = 0; a < 3; a++)
            out[3 * i + a] = sum[a];
    }
}
