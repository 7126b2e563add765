#include "cb/scanlines.h"

#include <math.h>
#include <string.h>

#include "cb/camera_matrix.h"

#define FIX_ONE 65536
#define NO_ROW 100000

/* The walk down a stretch is the whole cost of a frame; it must be inlined
 * where the pixel's parity is a constant, whatever the compiler's size
 * heuristics say. */
#if defined(__GNUC__)
#define HOT_INLINE static inline __attribute__((always_inline))
#else
#define HOT_INLINE static inline
#endif

/* Expected radius (px) of a ball of radius R lying on the ground seen at row v
 * of the centre column; 0 above the horizon. The float operations of
 * cb_camera_project_to_plane(cam, cx, v, R) in the same order, with the
 * centre column's zero u term left out (x + 0 is x), inlined because the
 * level ends' search calls it a dozen times a frame. */
static float ball_radius_at(const struct cb_camera *cam, float R, float v)
{
    const float(*m)[3] = cam->camera_to_robot.rot.m;
    const struct cb_vec3 *c = &cam->camera_to_robot.trans;
    const float f = cam->focal_px, z = cam->cy - v;
    float dx = m[0][0] * f + m[0][2] * z, dy = m[1][0] * f + m[1][2] * z, dz = m[2][0] * f + m[2][2] * z;
    float n = sqrtf(dx * dx + dy * dy + dz * dz), t, px, py, pz, D2;
    if (n != 0.0f) {
        float inv = 1.0f / n;
        dx *= inv;
        dy *= inv;
        dz *= inv;
    }
    if (fabsf(dz) < 1e-6f)
        return 0.0f;
    t = (R - c->z) / dz;
    if (!(t > 0.0f))
        return 0.0f;
    px = (c->x + dx * t) - c->x;
    py = (c->y + dy * t) - c->y;
    pz = (c->z + dz * t) - c->z;
    D2 = (px * px + py * py + pz * pz) - R * R;
    if (D2 <= 1e-6f)
        return 1e6f;
    return f * R / sqrtf(D2);
}

/* First row in [lo, H) whose expected ball radius reaches r, or H. */
static int row_for_radius(const struct cb_camera *cam, float R, float r, int lo)
{
    int hi = cam->height;
    if (lo < 0)
        lo = 0;
    if (lo >= hi)
        return hi;
    if (ball_radius_at(cam, R, (float)(hi - 1)) < r)
        return hi;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (ball_radius_at(cam, R, (float)mid) >= r)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* Level of the line with index g along the horizon: the number of times 2
 * divides g, at most levels - 1 (g = 0 takes the top level). The low four
 * bits decide it for up to CB_SCAN_MAX_LEVELS levels, negative g alike. */
static const uint8_t twos_in[16] = {CB_SCAN_MAX_LEVELS, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};

static int trailing_level(int g, int levels)
{
    int l = twos_in[(unsigned)g & 15u];
    return l < levels - 1 ? l : levels - 1;
}

/* ceilf and floorf of x as ints, for |x| < 2^30 (rows and columns; the
 * callers clamp before), without a library call. */
static int ceil_int(float x)
{
    int i = (int)x;
    return i + (x > (float)i);
}

static int floor_int(float x)
{
    int i = (int)x;
    return i - (x < (float)i);
}

/* Clamps x to +-2^29 so that the int conversions above are defined. */
static float clamp_row(float x)
{
    const float big = 536870912.0f;
    return x > big ? big : (x < -big ? -big : x);
}

void cb_scan_layout(const struct cb_scan_params *p, const struct cb_camera *cam, struct cb_scan *s)
{
    const int W = cam->width, H = cam->height;
    int levels = p->levels < 1 ? 1 : (p->levels > CB_SCAN_MAX_LEVELS ? CB_SCAN_MAX_LEVELS : p->levels);
    int s0 = (p->spacing * W + 160) / 320;
    float a = cam->horizon_a, b = cam->horizon_b, c = cam->horizon_c;
    float slope, reach, vref = (float)(H / 2), vh_centre;
    int gmin, gmax, flat, last_row[CB_SCAN_MAX_LEVELS];
    const float above = (float)p->above_horizon;
    float horizon_k;
    if (s0 < 1)
        s0 = 1;
    s->spacing = s0;
    s->n_lines = 0;
    s->n_runs = 0;
    s->overflow = 0;
    s->pixels = 0;
    for (int k = 0; k < CB_COLOR_NUM; k++) {
        s->first[k] = -1;
        s->count[k] = 0;
    }
    if (b < 0.5f) {
        /* Rolled by more than 60 degrees or looking straight up or down:
         * plain vertical lines, the horizon row taken at the centre. */
        if (fabsf(b) > 1e-3f)
            vh_centre = -(a * cam->cx + c) / b;
        else
            vh_centre = c > 0.0f ? -(float)NO_ROW : (float)NO_ROW;
        a = 0.0f;
        b = 1.0f;
        c = -vh_centre;
    }
    slope = a / b;
    s->du_fix = (int32_t)lrintf(slope * FIX_ONE);
    vh_centre = -(a * cam->cx + c) / b;
    /* Level ends at the centre column. */
    for (int l = 0; l < CB_SCAN_MAX_LEVELS; l++)
        s->level_end[l] = H;
    for (int l = 0; l < levels - 1; l++) {
        float r = p->ball_lines * (float)s0 * (float)(1 << l);
        int lo = vh_centre < 0.0f ? 0 : (vh_centre >= (float)H ? H : (int)vh_centre);
        s->level_end[l] = row_for_radius(cam, p->ball_radius, r, lo);
    }
    s->fine_end = s->level_end[0];
    if (p->fine_radius > 0.0f) {
        int lo = vh_centre < 0.0f ? 0 : (vh_centre >= (float)H ? H : (int)vh_centre);
        int e = row_for_radius(cam, p->ball_radius, p->fine_radius * (float)W / 320.0f, lo);
        if (e < s->fine_end)
            s->fine_end = e;
    }
    /* Lines cross the centre row at x = W/2 + g s0 - s0/2 for integer g
     * (so they straddle the centre); slanted lines need some beyond the
     * sides to cover the corners. */
    flat = fabsf(slope) < 1e-6f;
    reach = fabsf(slope) * (float)H * 0.5f;
    gmin = (int)floorf((-reach - (float)(W / 2) + (float)s0 * 0.5f) / (float)s0);
    gmax = (int)ceilf(((float)W + reach - (float)(W / 2) + (float)s0 * 0.5f) / (float)s0);
    /* The last row of each level's lines (the top level's: the image's). */
    for (int l = 0; l < levels; l++)
        last_row[l] = l < levels - 1 && s->level_end[l] - 1 < H - 1 ? s->level_end[l] - 1 : H - 1;
    horizon_k = a * slope * vref;
    for (int g = gmin, x = W / 2 + gmin * s0 - s0 / 2; g <= gmax && s->n_lines < CB_MAX_SCANLINES; g++, x += s0) {
        struct cb_scanline *ln;
        int level = trailing_level(g, levels);
        int v0, v1, top;
        /* Rows where the line is inside the image: 0 <= x + slope (v - vref) <= W - 1. */
        if (flat) {
            if (x < 0 || x > W - 1)
                continue;
            v0 = 0;
            v1 = last_row[level];
        } else {
            float t0 = vref + (0.0f - (float)x) / slope, t1 = vref + ((float)(W - 1) - (float)x) / slope;
            float lo = t0 < t1 ? t0 : t1, hi = t0 < t1 ? t1 : t0;
            v0 = ceil_int(clamp_row(lo)) + 1;
            v1 = floor_int(clamp_row(hi)) - 1;
            if (v0 < 0)
                v0 = 0;
            if (v1 > last_row[level])
                v1 = last_row[level];
        }
        /* Horizon row on this line: a (x + slope (v - vref)) + b v + c = 0;
         * the line starts above_horizon px above it. */
        top = ceil_int(clamp_row(b * (-c - a * (float)x + horizon_k) - above));
        if (top > v0)
            v0 = top;
        if (v0 > v1 || v0 > H - 1 || v1 < 0)
            continue;
        ln = &s->lines[s->n_lines++];
        ln->x = (int16_t)x;
        ln->v0 = (int16_t)v0;
        ln->v1 = (int16_t)v1;
        ln->level = (uint8_t)level;
        ln->first_run = 0;
        ln->n_runs = 0;
    }
}

struct run_state {
    struct cb_scan_run *runs;
    struct cb_scan_run *scratch; /* written to instead of a run that did not fit */
    int16_t *tail[CB_COLOR_NUM]; /* where the index of each class's next run goes */
    int16_t *first;              /* CB_COLOR_NUM: first run of each class, -1 when none */
    int count[CB_COLOR_NUM];     /* runs of each class */
    int n, overflow;
};

static void runs_begin(struct run_state *rs, struct cb_scan *s, int16_t first[CB_COLOR_NUM],
                       struct cb_scan_run *scratch)
{
    rs->runs = s->runs;
    rs->scratch = scratch;
    rs->first = first;
    rs->n = 0;
    rs->overflow = 0;
    for (int k = 0; k < CB_COLOR_NUM; k++) {
        first[k] = -1;
        rs->tail[k] = &first[k];
        rs->count[k] = 0;
    }
}

static void runs_end(struct run_state *rs, struct cb_scan *s)
{
    /* Each run's next is written when the next run of its class opens; the
     * last run of each class ends its chain here. */
    for (int k = 0; k < CB_COLOR_NUM; k++)
        *rs->tail[k] = -1;
    for (int k = 0; k < CB_COLOR_NUM; k++) {
        s->first[k] = rs->first[k];
        s->count[k] = rs->count[k];
    }
    s->n_runs = rs->n;
    s->overflow = rs->overflow;
}

/* Opens a run of class c at (u, v) on line li in the next free slot and
 * chains it behind its class's last run. Returns the run the next change
 * closes: the new one, or the scratch run when the array is full (counted
 * in overflow). */
HOT_INLINE struct cb_scan_run *open_run(struct run_state *rs, struct cb_scan_run **slot, int *nr, int u, int v,
                                        unsigned c, int step, int li)
{
    if (*nr >= CB_MAX_SCAN_RUNS) {
        rs->overflow++;
        return rs->scratch;
    }
    struct cb_scan_run *r = (*slot)++;
    r->u0 = (int16_t)u;
    r->v0 = (int16_t)v;
    r->cls = (uint8_t)c;
    r->step = (uint8_t)step;
    r->line = (uint16_t)li;
    *rs->tail[c] = (int16_t)*nr;
    rs->tail[c] = &r->next;
    rs->count[c]++;
    (*nr)++;
    return r;
}

/* Samples along a line whose column stays u: the number of steps of d (16.16)
 * from f before the column changes, at most n. */
static inline int same_column(int64_t f, int64_t d, int n)
{
    /* f's fraction: f - (f >> 16) 2^16, also for a negative f. */
    const int64_t frac = (int64_t)((uint64_t)f & (FIX_ONE - 1));
    int64_t k;
    if (d == 0)
        return n;
    if (d > 0)
        k = (FIX_ONE - frac + d - 1) / d;
    else
        k = frac / -d + 1;
    return k < n ? (int)k : n;
}

/* Class of the even (odd = 0) or odd (odd = 1) pixel of the pair at q. */
HOT_INLINE unsigned pixel_class(const uint8_t *cls_of, const uint8_t *q, int odd)
{
    return cls_of[cb_colortable_index_yuyv(q, odd)];
}

/* The first sample from q to last (both included, dp bytes apart) whose
 * class is not cur, with its class in *c; NULL when all are cur. Two samples
 * a round: the loop's test and step are shared. */
HOT_INLINE const uint8_t *next_change(const uint8_t *q, const uint8_t *last, long dp, int odd,
                                      const uint8_t *cls_of, unsigned cur, unsigned *c)
{
    unsigned k;
    while (q < last) {
        k = pixel_class(cls_of, q, odd);
        if (k != cur)
            goto found;
        q += dp;
        k = pixel_class(cls_of, q, odd);
        if (k != cur)
            goto found;
        q += dp;
    }
    if (q != last)
        return NULL;
    k = pixel_class(cls_of, q, odd);
    if (k == cur)
        return NULL;
found:
    *c = k;
    return q;
}

/* Rows of a line stepped alike. */
struct band {
    int end, step; /* first row after the band (centre column); px between samples */
    long dp;       /* bytes between samples */
    int64_t dstep; /* column change between samples, 16.16 */
};

/* The runs of an upright line (du_fix 0: one column u for all its rows)
 * from row v to v1 through the bands from bd on; col points to the pair
 * holding u in row 0. Returns the samples taken. The same runs as
 * scan_stretch band by band, with less to carry: a run's column is u at
 * both ends, so it is written when the run opens, and the row of a sample
 * is its offset from col over the row's bytes. */
HOT_INLINE int scan_upright(struct run_state *rs, int li, const uint8_t *cls_of, const uint8_t *col, long row_bytes,
                            int odd, int u, int v, int v1, const struct band *bd)
{
    struct cb_scan_run *open = rs->scratch, *slot = rs->runs + rs->n;
    int nr = rs->n, pixels = 0, pv = 0;
    unsigned cur = CB_COLOR_NUM, c;
    for (; v <= v1; bd++) {
        const int step = bd->step;
        const int vend = bd->end - 1 < v1 ? bd->end - 1 : v1;
        const uint8_t *q0, *last, *q;
        int n;
        if (v > vend)
            continue;
        n = (vend - v) / step + 1;
        pixels += n;
        q0 = col + (long)v * row_bytes;
        last = q0 + (long)(n - 1) * bd->dp;
        q = q0;
        while ((q = next_change(q, last, bd->dp, odd, cls_of, cur, &c)) != NULL) {
            const int vc = (int)((q - col) / row_bytes);
            if (q != q0)
                pv = vc - step;
            open->v1 = (int16_t)pv;
            open = open_run(rs, &slot, &nr, u, vc, c, step, li);
            open->u1 = (int16_t)u; /* an upright run ends in its own column */
            cur = c;
            if (q == last)
                break;
            q += bd->dp;
        }
        v += n * step;
        pv = v - step;
    }
    open->v1 = (int16_t)pv;
    rs->n = nr;
    return pixels;
}

/* The runs of a slanted line from row v to v1 through the bands from bd on,
 * ufix the column of row v (16.16, rounded: + 1/2). Returns the samples
 * taken. Along a band the line is cut into stretches of one column, each
 * walked down with a pointer; a run may span stretches, so its last sample
 * (pu, pv) is the one before the next run's first, in this stretch or the
 * one before. */
HOT_INLINE int scan_slanted(struct run_state *rs, int li, const uint8_t *cls_of, const uint8_t *yuyv, long row_bytes,
                            int64_t ufix, int v, int v1, const struct band *bd)
{
    struct cb_scan_run *open = rs->scratch, *slot = rs->runs + rs->n;
    int nr = rs->n, pixels = 0, pu = 0, pv = 0;
    unsigned cur = CB_COLOR_NUM, c;
    for (; v <= v1; bd++) {
        const int step = bd->step;
        const long dp = bd->dp;
        const int vend = bd->end - 1 < v1 ? bd->end - 1 : v1;
        int left;
        if (v > vend)
            continue;
        left = (vend - v) / step + 1;
        pixels += left;
        while (left > 0) {
            const int u = (int)(ufix >> 16);
            const int n = same_column(ufix, bd->dstep, left);
            const uint8_t *const q0 = yuyv + (long)v * row_bytes + (u & ~1) * 2;
            const uint8_t *const last = q0 + (long)(n - 1) * dp;
            const uint8_t *q = q0;
            for (;;) {
                int vc;
                /* Two copies of the walk, each with the parity a constant. */
                q = (u & 1) ? next_change(q, last, dp, 1, cls_of, cur, &c) : next_change(q, last, dp, 0, cls_of, cur, &c);
                if (!q)
                    break;
                vc = v + (int)((q - q0) / dp) * step;
                if (q != q0) {
                    pu = u;
                    pv = vc - step;
                }
                open->u1 = (int16_t)pu;
                open->v1 = (int16_t)pv;
                open = open_run(rs, &slot, &nr, u, vc, c, step, li);
                cur = c;
                if (q == last)
                    break;
                q += dp;
            }
            v += n * step;
            ufix += bd->dstep * n;
            left -= n;
            pu = u;
            pv = v - step;
        }
    }
    open->u1 = (int16_t)pu;
    open->v1 = (int16_t)pv;
    rs->n = nr;
    return pixels;
}

void cb_scan_run(const struct cb_scan_params *p, const struct cb_camera *cam, const struct cb_image *img,
                 const struct cb_colortable *t, struct cb_scan *s)
{
    struct run_state rs;
    struct cb_scan_run scratch;
    int16_t first[CB_COLOR_NUM];
    const int W = img->width;
    const int vref = cam->height / 2;
    const uint8_t *cls_of = t->cls;
    const uint8_t *yuyv = img->yuyv;
    cb_scan_layout(p, cam, s);
    if (!img->yuyv || img->width != cam->width || img->height != cam->height)
        return;
    runs_begin(&rs, s, first, &scratch);
    /* Bands down a line: rows before fine_end every pixel, then every 2nd
     * up to level_end[0], then below level l's end every 2^(l+2) px (at
     * most 8); without a fine band 1 and 2^(l+1) (scanlines.h). A band that
     * ends where the one before it does holds no row and is left out; the
     * last one ends at the image's bottom. */
    struct band band[CB_SCAN_MAX_LEVELS + 1];
    int nb = 0, prev_end = -1, unit = (p->step * W + 160) / 320;
    if (unit < 1)
        unit = 1;
    for (int k = 0; k <= CB_SCAN_MAX_LEVELS; k++) {
        int fine = s->fine_end < s->level_end[0];
        int st = k == 0 ? 1 : (fine && k == 1 ? 2 : 1 << (k - 1));
        int end = k == 0 ? s->fine_end : s->level_end[k - 1];
        if (k == CB_SCAN_MAX_LEVELS || end >= cam->height)
            end = cam->height;
        if (end <= prev_end)
            continue;
        prev_end = end;
        band[nb].end = end;
        band[nb].step = (st > 8 ? 8 : st) * unit;
        band[nb].dp = (long)W * 2 * band[nb].step;
        band[nb].dstep = (int64_t)s->du_fix * band[nb].step;
        nb++;
        if (end >= cam->height)
            break;
    }
    int pixels = 0;
    for (int li = 0; li < s->n_lines; li++) {
        struct cb_scanline *ln = &s->lines[li];
        const int v1 = ln->v1;
        int v = ln->v0, seg = 0;
        ln->first_run = (int16_t)rs.n;
        while (v >= band[seg].end)
            seg++;
        if (s->du_fix == 0) {
            /* Upright lines: one column. */
            const int u = ln->x;
            const uint8_t *const col = yuyv + (u & ~1) * 2;
            if (u & 1)
                pixels += scan_upright(&rs, li, cls_of, col, (long)W * 2, 1, u, v, v1, &band[seg]);
            else
                pixels += scan_upright(&rs, li, cls_of, col, (long)W * 2, 0, u, v, v1, &band[seg]);
            ln->n_runs = (int16_t)(rs.n - ln->first_run);
            continue;
        }
        /* Column of row v: (x << 16 + du_fix (v - vref) + 1/2) >> 16. */
        pixels += scan_slanted(&rs, li, cls_of, yuyv, (long)W * 2,
                               (int64_t)ln->x * FIX_ONE + (int64_t)s->du_fix * (v - vref) + FIX_ONE / 2, v, v1,
                               &band[seg]);
        ln->n_runs = (int16_t)(rs.n - ln->first_run);
    }
    runs_end(&rs, s);
    s->pixels = pixels;
}
