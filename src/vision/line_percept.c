#include "cb/line_percept.h"

#include <math.h>
#ifdef CB_LINE_DEBUG
#include <stdio.h>
#endif
#include <string.h>

#include "cb/ball_percept.h"
#include "cb/camera_matrix.h"
#include "cb/color.h"

#define DEG (3.14159265f / 180.0f)

void cb_line_default_params(struct cb_line_params *p)
{
    p->max_run_m = 0.3f;
    p->max_dist_m = 3.5f;
    p->link_m = 0.35f;
    p->split_m = 0.04f;
    p->min_points = 4;
    p->row_spacing = 8;
    p->merge_deg = 10.0f;
    p->circle_radius = 0.65f;
    p->circle_tol = 0.15f;
    p->circle_rms_m = 0.025f;
    p->circle_min_arc = 1.0f;
    p->corner_tol_deg = 20.0f;
    p->corner_gap_m = 0.25f;
}

int cb_line_fit_points(const struct cb_vec2 *pts, int n, struct cb_line_fit *out)
{
    if (n < 2)
        return -1;
    double mx = 0.0, my = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (int i = 0; i < n; i++)
        mx += pts[i].x, my += pts[i].y;
    mx /= n, my /= n;
    for (int i = 0; i < n; i++) {
        double dx = pts[i].x - mx, dy = pts[i].y - my;
        sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
    }
    if (sxx + syy < 1e-12)
        return -1;
    /* The principal axis of the scatter matrix: angle 0.5 atan2(2 sxy, sxx - syy). */
    double a = 0.5 * atan2(2.0 * sxy, sxx - syy);
    out->centre = cb_vec2_make((float)mx, (float)my);
    out->dir = cb_vec2_make((float)cos(a), (float)sin(a));
    out->s0 = 1e9f, out->s1 = -1e9f;
    double r2 = 0.0;
    for (int i = 0; i < n; i++) {
        struct cb_vec2 d = cb_vec2_sub(pts[i], out->centre);
        float s = cb_vec2_dot(d, out->dir), q = cb_vec2_cross(out->dir, d);
        out->s0 = fminf(out->s0, s);
        out->s1 = fmaxf(out->s1, s);
        r2 += (double)q * q;
    }
    out->rms = (float)sqrt(r2 / n);
    out->n = n;
    return 0;
}

/* Ground point (robot frame) of image point (u, v), or -1. */
static int ground(const struct cb_camera *cam, float u, float v, struct cb_vec2 *g)
{
    struct cb_vec3 p;
    if (cb_camera_project_to_plane(cam, u, v, 0.0f, &p) != 0)
        return -1;
    *g = cb_vec2_make(p.x, p.y);
    return 0;
}

static float half_step_sigma(const struct cb_camera *cam, struct cb_vec2 m, float step)
{
    /* Ground error of half a sampling step down a scanline: d(dist)/dv = (d^2 + h^2) / (h f). */
    float h = cam->camera_to_robot.trans.z;
    float d = cb_vec2_dist(m, cb_vec2_make(cam->camera_to_robot.trans.x, cam->camera_to_robot.trans.y));
    return (d * d + h * h) / (fmaxf(h, 0.05f) * cam->focal_px) * 0.5f * step;
}

static int add_point(const struct cb_line_params *p, struct cb_line_point *pts, int n, float u, float v,
                     struct cb_vec2 g, int line, int across, float sigma)
{
    if (cb_vec2_norm(g) > p->max_dist_m)
        return n;
    pts[n].u = u;
    pts[n].v = v;
    pts[n].g = g;
    pts[n].line = line;
    pts[n].across = across;
    pts[n].sigma = sigma;
    return n + 1;
}

/* A white run too long for a crossing: a line seen along the scanline. Rows
 * down it, every `every` px, are crossed sideways (green, white, green
 * along the row); the white's middle on each row is a point. */
static int along_points(const struct cb_line_params *p, const struct cb_camera *cam, const struct cb_image *img,
                        const struct cb_colortable *t, const struct cb_scan_run *r, int line, struct cb_line_point *pts,
                        int n, int max)
{
    int every = img->width / 80 > 2 ? img->width / 80 : 2, reach = img->width / 8;
    for (int v = r->v0 + every / 2; v <= r->v1 && n < max; v += every) {
        int u = r->v1 > r->v0 ? r->u0 + (r->u1 - r->u0) * (v - r->v0) / (r->v1 - r->v0) : r->u0;
        int a = u, b = u;
        if (u < 0 || u >= img->width || cb_scan_classify_pixel(t, img, u, v) != CB_COLOR_WHITE)
            continue;
        while (a > 0 && u - a < reach && cb_scan_classify_pixel(t, img, a - 1, v) == CB_COLOR_WHITE)
            a--;
        while (b < img->width - 1 && b - u < reach && cb_scan_classify_pixel(t, img, b + 1, v) == CB_COLOR_WHITE)
            b++;
        if (a == 0 || b == img->width - 1 || cb_scan_classify_pixel(t, img, a - 1, v) != CB_COLOR_GREEN ||
            cb_scan_classify_pixel(t, img, b + 1, v) != CB_COLOR_GREEN)
            continue;
        struct cb_vec2 ga, gb, m;
        if (ground(cam, (float)a - 0.5f, (float)v, &ga) != 0 || ground(cam, (float)b + 0.5f, (float)v, &gb) != 0 ||
            ground(cam, 0.5f * (float)(a + b), (float)v, &m) != 0 || cb_vec2_dist(ga, gb) > p->max_run_m)
            continue;
        n = add_point(p, pts, n, 0.5f * (float)(a + b), (float)v, m, line, 1, half_step_sigma(cam, m, 1.0f));
    }
    return n;
}

/* 1 when run r is a single unclassified sample. */
static int one_none(const struct cb_scan_run *r)
{
    return r->cls == CB_COLOR_NONE && r->v0 == r->v1 && r->u0 == r->u1;
}

/* A green, white, green triple ending at sample u on row v (white from wa
 * to wb, samples `step` apart): its middle is a point when the white is
 * at most max_run_m long on the ground. */
static int row_point(const struct cb_line_params *p, const struct cb_camera *cam, int wa, int wb, int v, int step,
                     int line, struct cb_line_point *pts, int n)
{
    struct cb_vec2 a, b, m;
    float um = 0.5f * (float)(wa + wb);
    if (ground(cam, (float)wa - 0.5f * (float)step, (float)v, &a) != 0 ||
        ground(cam, (float)wb + 0.5f * (float)step, (float)v, &b) != 0 || ground(cam, um, (float)v, &m) != 0 ||
        cb_vec2_dist(a, b) > p->max_run_m)
        return n;
    /* Sampling error across the row: half a step at that range. */
    float d = cb_vec2_dist(m, cb_vec2_make(cam->camera_to_robot.trans.x, cam->camera_to_robot.trans.y));
    return add_point(p, pts, n, um, (float)v, m, line, 0, d * 0.5f * (float)step / cam->focal_px);
}

/* Image rows every row_spacing px from the bottom up to where the ground is
 * max_dist_m away (at the centre column), stepped every 4th pixel (a
 * 5 cm line within 3.5 m is about 4 px wide or more; every 2nd pixel cost
 * 40,000 instructions a frame more for the same figures): lines
 * running away from the robot look upright in the image and fall between
 * the scanlines, which run down the image; the rows cross them. Their
 * points are numbered after the scanlines' (line = CB_LINE_ROW_BASE +
 * row * reach / 2) so that a row's points link to the next two rows'. */
static int row_points(const struct cb_line_params *p, const struct cb_camera *cam, const struct cb_image *img,
                      const struct cb_colortable *t, int reach, struct cb_line_point *pts, int n, int max)
{
    int spacing = p->row_spacing * img->width / 320, step = img->width >= 640 ? 8 : 4, row = 0;
    if (p->row_spacing <= 0 || spacing < 1)
        return n;
    for (int v = img->height - 1 - spacing / 2; v >= 0 && n < max; v -= spacing, row++) {
        struct cb_vec2 c;
        if (ground(cam, 0.5f * (float)img->width, (float)v, &c) != 0 || cb_vec2_norm(c) > p->max_dist_m)
            break;
        int line = CB_LINE_ROW_BASE + row * (reach / 2 > 0 ? reach / 2 : 1);
        int prev_cls = -1, cls = -1, run0 = 0, wa = -1, wb = -1, white_after_green = 0, pending = -1;
        for (int u = 0; u < img->width && n < max; u += step) {
            int k = cb_scan_classify_pixel(t, img, u, v);
            /* A single unclassified sample inside a run is noise: held
             * back, and dropped when the next sample is classified. */
            if (k == CB_COLOR_NONE && pending < 0 && cls != CB_COLOR_NONE) {
                pending = u;
                continue;
            }
            if (k == CB_COLOR_NONE && pending >= 0)
                u = pending; /* two in a row: a real run, from the first */
            pending = -1;
            if (k == cls)
                continue;
            /* The run of cls [run0, u - step] ends here. */
            if (cls == CB_COLOR_WHITE) {
                white_after_green = prev_cls == CB_COLOR_GREEN;
                wa = run0, wb = u - step;
            } else if (cls == CB_COLOR_GREEN && white_after_green && wa >= 0) {
                n = row_point(p, cam, wa, wb, v, step, line, pts, n);
                white_after_green = 0;
            }
            if (cls == CB_COLOR_GREEN && k == CB_COLOR_WHITE)
                prev_cls = CB_COLOR_GREEN;
            else if (cls != CB_COLOR_WHITE)
                prev_cls = cls;
            cls = k;
            run0 = u;
        }
        if (cls == CB_COLOR_GREEN && white_after_green && wa >= 0 && n < max)
            n = row_point(p, cam, wa, wb, v, step, line, pts, n);
    }
    return n;
}

int cb_line_points(const struct cb_line_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                   const struct cb_image *img, const struct cb_colortable *t, struct cb_line_point *pts, int max)
{
    int n = 0;
    for (int li = 0; li < scan->n_lines && n < max; li++) {
        const struct cb_scanline *ln = &scan->lines[li];
        const struct cb_scan_run *r = &scan->runs[ln->first_run];
        for (int i = 1; i + 1 < ln->n_runs && n < max; i++) {
            /* The white may be broken by single unclassified samples
             * (noise, the blend at a line's edge): white, one none, white
             * is one white stretch i..j, and one none may stand between
             * it and the green on either side. */
            int lo = i - 1, j = i, hi;
            if (r[i].cls != CB_COLOR_WHITE)
                continue;
            if (one_none(&r[lo]) && lo > 0)
                lo--;
            if (r[lo].cls != CB_COLOR_GREEN)
                continue;
            while (j + 2 < ln->n_runs && one_none(&r[j + 1]) && r[j + 2].cls == CB_COLOR_WHITE)
                j += 2;
            hi = j + 1;
            if (hi + 1 < ln->n_runs && one_none(&r[hi]))
                hi++;
            if (hi >= ln->n_runs || r[hi].cls != CB_COLOR_GREEN)
                continue;
            struct cb_scan_run w = r[i];
            w.u1 = r[j].u1, w.v1 = r[j].v1;
            i = j;
            struct cb_vec2 a, b, m;
            float um = 0.5f * (float)(w.u0 + w.u1), vm = 0.5f * (float)(w.v0 + w.v1);
            if (ground(cam, (float)w.u0, (float)w.v0 - 0.5f * (float)w.step, &a) != 0 ||
                ground(cam, (float)w.u1, (float)w.v1 + 0.5f * (float)w.step, &b) != 0 ||
                ground(cam, um, vm, &m) != 0)
                continue;
            if (cb_vec2_dist(a, b) > p->max_run_m) {
                if (img && t)
                    n = along_points(p, cam, img, t, &w, li, pts, n, max);
                continue;
            }
            n = add_point(p, pts, n, um, vm, m, li, 0, half_step_sigma(cam, m, (float)w.step));
        }
    }
    if (img && t) {
        int top = 0;
        for (int i = 0; i < scan->n_lines; i++)
            top = scan->lines[i].level > top ? scan->lines[i].level : top;
        n = row_points(p, cam, img, t, 2 << top, pts, n, max);
    }
    return n;
}

/* ---------------------------------------------------------------- chains and pieces */

struct work {
    struct cb_line_point pts[CB_LINE_MAX_POINTS];
    int n;
    int next[CB_LINE_MAX_POINTS], has_prev[CB_LINE_MAX_POINTS];
    int order[CB_LINE_MAX_POINTS];          /* points chain by chain */
    int chain_start[CB_LINE_MAX_POINTS + 1], n_chains;
    int piece_start[CB_LINE_MAX_PIECES], piece_n[CB_LINE_MAX_PIECES], n_pieces; /* ranges of order[] */
    struct cb_vec2 tmp[CB_LINE_MAX_POINTS];
};

/* Links each point to the nearest point within link_m on one of the next
 * two scanlines that run that far down: below the horizon only every
 * 2^levels-th line runs, so the window is `reach` line indices. */
static void link_chains(const struct cb_line_params *p, struct work *w, int reach)
{
    /* w->n and w->pts[0..n) are written by cb_line_points before the call;
     * cppcheck's cross-function check does not see it (zeroing the 16 KB
     * work area each frame to quiet it cost 25,000 instructions). */
    float link_d[CB_LINE_MAX_POINTS];
    int prev[CB_LINE_MAX_POINTS];
    /* cppcheck-suppress ctuuninitvar */
    for (int i = 0; i < w->n; i++)
        w->next[i] = -1, w->has_prev[i] = 0, prev[i] = -1, link_d[i] = 0.0f;
    for (int i = 0; i < w->n; i++) {
        int best = -1;
        float best_d = p->link_m;
        for (int j = i + 1; j < w->n && w->pts[j].line <= w->pts[i].line + reach; j++) {
            /* Crossings link across scanlines; points of a line seen along
             * one scanline link down it. A point already linked to is
             * taken over by a shorter link (first come is not nearest: a
             * line's point would otherwise lose its neighbour to a point
             * of another line a few scanlines back). */
            int same = w->pts[j].line == w->pts[i].line;
            if (same && !(w->pts[i].across && w->pts[j].across))
                continue;
            float d = cb_vec2_dist(w->pts[i].g, w->pts[j].g);
            if (d < best_d && (!w->has_prev[j] || d < link_d[j]))
                best_d = d, best = j;
        }
        if (best >= 0) {
            if (w->has_prev[best])
                w->next[prev[best]] = -1;
            w->next[i] = best;
            w->has_prev[best] = 1;
            prev[best] = i;
            link_d[best] = best_d;
        }
    }
    int k = 0;
    w->n_chains = 0;
    for (int i = 0; i < w->n; i++) {
        if (w->has_prev[i])
            continue;
        w->chain_start[w->n_chains++] = k;
        for (int j = i; j >= 0; j = w->next[j])
            w->order[k++] = j;
    }
    w->chain_start[w->n_chains] = k;
}

/* Douglas-Peucker on order[a..b]: pieces appended (iterative, bounded stack). */
static void split(const struct cb_line_params *p, struct work *w, int a, int b)
{
    int stack[2 * CB_LINE_MAX_POINTS], sp = 0;
    stack[sp++] = a, stack[sp++] = b;
    while (sp >= 2) {
        sp -= 2;
        int lo = stack[sp], hi = stack[sp + 1];
        struct cb_vec2 pa = w->pts[w->order[lo]].g, pb = w->pts[w->order[hi]].g, d = cb_vec2_sub(pb, pa);
        float len = cb_vec2_norm(d), worst = 0.0f;
        int at = -1;
        for (int i = lo + 1; i < hi; i++) {
            struct cb_vec2 q = cb_vec2_sub(w->pts[w->order[i]].g, pa);
            float e = len > 1e-6f ? fabsf(cb_vec2_cross(d, q)) / len : cb_vec2_norm(q);
            if (e > worst)
                worst = e, at = i;
        }
        float tol = p->split_m + 1.5f * fmaxf(w->pts[w->order[lo]].sigma, w->pts[w->order[hi]].sigma);
        if (at >= 0 && worst > tol && sp + 4 <= 2 * CB_LINE_MAX_POINTS) {
            /* Right half pushed first so pieces come out in chain order. */
            stack[sp++] = at, stack[sp++] = hi;
            stack[sp++] = lo, stack[sp++] = at;
            continue;
        }
        if (hi - lo + 1 >= p->min_points && w->n_pieces < CB_LINE_MAX_PIECES) {
            w->piece_start[w->n_pieces] = lo;
            w->piece_n[w->n_pieces] = hi - lo + 1;
            w->n_pieces++;
        }
    }
}

static int gather(const struct work *w, int start, int n, struct cb_vec2 *out, int k)
{
    for (int i = 0; i < n && k < CB_LINE_MAX_POINTS; i++)
        out[k++] = w->pts[w->order[start + i]].g;
    return k;
}

/* ---------------------------------------------------------------- circle */

/* Circle through three points; -1 when they are (nearly) collinear. */
static int circle3(struct cb_point2 a, struct cb_point2 b, struct cb_point2 c, struct cb_circle *o)
{
    float bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y, d = 2.0f * (bx * cy - by * cx);
    if (fabsf(d) < 1e-6f)
        return -1;
    float b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    float ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
    o->cx = a.x + ux;
    o->cy = a.y + uy;
    o->r = sqrtf(ux * ux + uy * uy);
    o->rms = 0.0f;
    return 0;
}

/* Points of q within band of circle t (squared distances: no root). */
static int circle_inliers(const struct cb_point2 *q, int n, const struct cb_circle *t, float band)
{
    float lo = t->r > band ? (t->r - band) * (t->r - band) : 0.0f, hi = (t->r + band) * (t->r + band);
    int in = 0;
    for (int k = 0; k < n; k++) {
        float dx = q[k].x - t->cx, dy = q[k].y - t->cy, d2 = dx * dx + dy * dy;
        in += d2 >= lo && d2 <= hi;
    }
    return in;
}

/* The centre circle among the n points q (m), which come chain by chain
 * (chain j is q[cs[j] .. cs[j + 1])): circles through the first, middle
 * and last point of every chain of 5 or more points (an arc's chain bends
 * with it), and through spread triples of the pool (i, i + n/3, i + 2n/3),
 * whose radius is the field's; the one with most points within 2 split_m
 * wins; Kasa's fit and the geometric refinement on its points; then the
 * radius, rms, arc and count checks. Returns 0 and c, or -1. */
static int fit_circle(const struct cb_line_params *p, struct cb_point2 *q, int n, const int *cs, int n_chains,
                      struct cb_circle *c)
{
    struct cb_circle best;
    int best_in = 0, step = n / 24 > 1 ? n / 24 : 1;
    float band = 2.0f * p->split_m;
    if (n < 8)
        return -1;
    for (int j = 0; j < n_chains + n / 3; j++) {
        struct cb_circle t;
        int a, b, e;
        if (j < n_chains) {
            a = cs[j], e = cs[j + 1] - 1, b = (a + e) / 2;
            if (e - a < 4)
                continue;
        } else {
            a = (j - n_chains) * step;
            if (a >= n / 3)
                break;
            b = a + n / 3, e = a + 2 * (n / 3);
        }
        if (circle3(q[a], q[b], q[e], &t) != 0 || fabsf(t.r - p->circle_radius) > p->circle_tol * p->circle_radius)
            continue;
        int in = circle_inliers(q, n, &t, band);
        if (in > best_in)
            best_in = in, best = t;
    }
    if (best_in < 12)
        return -1;
    int k = 0;
    for (int i = 0; i < n; i++) {
        float dx = q[i].x - best.cx, dy = q[i].y - best.cy;
        if (fabsf(sqrtf(dx * dx + dy * dy) - best.r) <= band)
            q[k++] = q[i];
    }
    n = k;
    *c = best;
    if (cb_circle_fit_kasa(q, n, c) != 0 || cb_circle_fit_refine(q, n, 5, c) != 0)
        return -1;
    if (fabsf(c->r - p->circle_radius) > p->circle_tol * p->circle_radius || c->rms > p->circle_rms_m)
        return -1;
    /* Arc covered: the mean resultant length R of the points' directions is
     * sin(a/2) / (a/2) for an evenly covered arc a. */
    float sx = 0.0f, sy = 0.0f;
    for (int i = 0; i < n; i++) {
        float dx = q[i].x - c->cx, dy = q[i].y - c->cy, l = sqrtf(dx * dx + dy * dy);
        if (l > 1e-6f)
            sx += dx / l, sy += dy / l;
    }
    float R = sqrtf(sx * sx + sy * sy) / (float)n, h = 0.5f * p->circle_min_arc;
    return R > sinf(h) / h ? -1 : 0;
}

/* ---------------------------------------------------------------- corners */

int cb_line_corner(const struct cb_line_params *p, const struct cb_line_fit *a, const struct cb_line_fit *b,
                   struct cb_corner_percept *c)
{
    float cr = cb_vec2_cross(a->dir, b->dir);
    if (a->s1 - a->s0 < 0.5f * p->corner_gap_m || b->s1 - b->s0 < 0.5f * p->corner_gap_m)
        return 0; /* too short for a direction, or an arc's chord */
    if (fabsf(cr) < cosf(p->corner_tol_deg * DEG))
        return 0; /* not 90 +- tol degrees apart */
    struct cb_vec2 d = cb_vec2_sub(b->centre, a->centre);
    float s = cb_vec2_cross(d, b->dir) / cr, t = cb_vec2_cross(d, a->dir) / cr;
    float g = p->corner_gap_m;
    /* Both seen near X. */
    if (s < a->s0 - g || s > a->s1 + g || t < b->s0 - g || t > b->s1 + g)
        return 0;
    int end_a = s < a->s0 + g || s > a->s1 - g, end_b = t < b->s0 + g || t > b->s1 - g;
    struct cb_vec2 x = cb_vec2_add(a->centre, cb_vec2_scale(a->dir, s));
    /* Directions from X into each segment. */
    struct cb_vec2 ea = cb_vec2_scale(a->dir, s - a->s0 < a->s1 - s ? 1.0f : -1.0f);
    struct cb_vec2 eb = cb_vec2_scale(b->dir, t - b->s0 < b->s1 - t ? 1.0f : -1.0f);
    if (end_a && end_b) {
        c->type = CB_CORNER_L;
        c->orientation = cb_vec2_angle(cb_vec2_add(ea, eb));
    } else if (end_a != end_b) {
        c->type = CB_CORNER_T;
        c->orientation = cb_vec2_angle(end_a ? ea : eb);
    } else {
        return 0; /* a crossing */
    }
    c->pos = x;
    float n = (float)(a->n < b->n ? a->n : b->n);
    c->confidence = n >= 8.0f ? 1.0f : n / 8.0f;
    return 1;
}

/* ---------------------------------------------------------------- all */

/* Unit direction from x into segment f (towards its farther end). */
static struct cb_vec2 arm(const struct cb_line_fit *f, struct cb_vec2 x)
{
    float s = cb_vec2_dot(cb_vec2_sub(x, f->centre), f->dir);
    return cb_vec2_scale(f->dir, s - f->s0 < f->s1 - s ? 1.0f : -1.0f);
}

/* What the image shows at ground point g: 1 white, 0 green, -1 anything
 * else or out of the image. */
static int ground_class(const struct cb_camera *cam, const struct cb_image *img, const struct cb_colortable *t,
                        struct cb_vec2 g)
{
    float u, v;
    if (cb_camera_project_point(cam, cb_vec3_make(g.x, g.y, 0.0f), &u, &v) != 0)
        return -1;
    int iu = (int)lrintf(u), iv = (int)lrintf(v);
    if (iu < 0 || iv < 0 || iu >= img->width || iv >= img->height)
        return -1;
    int c = cb_scan_classify_pixel(t, img, iu, iv);
    return c == CB_COLOR_WHITE ? 1 : (c == CB_COLOR_GREEN ? 0 : -1);
}

/* 1 when ground point g looks white in the image within 1 px (3x3), 0 when
 * not, -1 when it is out of the image (1 px margin) or behind the camera. */
static int white_near(const struct cb_camera *cam, const struct cb_image *img, const struct cb_colortable *t,
                      struct cb_vec2 g)
{
    float u, v;
    if (cb_camera_project_point(cam, cb_vec3_make(g.x, g.y, 0.0f), &u, &v) != 0)
        return -1;
    int iu = (int)lrintf(u), iv = (int)lrintf(v);
    if (iu < 1 || iv < 1 || iu >= img->width - 1 || iv >= img->height - 1)
        return -1;
    for (int dv = -1; dv <= 1; dv++)
        for (int du = -1; du <= 1; du++)
            if (cb_scan_classify_pixel(t, img, iu + du, iv + dv) == CB_COLOR_WHITE)
                return 1;
    return 0;
}

/* The image's word on a fitted circle: at 32 points around it (those in
 * the image and within max_dist_m) the line must be painted (white within
 * 1 px) at 60 % of them, and 0.15 m inside and outside it not at 70 % (a
 * circle through a goal's white supports or through bits of straight lines
 * passes over green and white alike). At least 8 points must be checkable. */
static int circle_painted(const struct cb_line_params *p, const struct cb_camera *cam, const struct cb_image *img,
                          const struct cb_colortable *t, const struct cb_circle *c)
{
    int seen = 0, on = 0, off_seen = 0, off_clear = 0;
    for (int k = 0; k < 32; k++) {
        float a = (float)k * (float)(2.0 * CB_PI / 32.0), ca = cosf(a), sa = sinf(a);
        struct cb_vec2 q = cb_vec2_make(c->cx + c->r * ca, c->cy + c->r * sa);
        if (cb_vec2_norm(q) > p->max_dist_m)
            continue;
        int w = white_near(cam, img, t, q);
        if (w < 0)
            continue;
        seen++;
        on += w;
        for (int side = -1; side <= 1; side += 2) {
            float r = c->r + 0.15f * (float)side;
            int x = white_near(cam, img, t, cb_vec2_make(c->cx + r * ca, c->cy + r * sa));
            if (x >= 0)
                off_seen++, off_clear += !x;
        }
    }
    return seen >= 8 && (float)on >= 0.6f * (float)seen && (float)off_clear >= 0.7f * (float)off_seen;
}

/* Beyond X along the extension of an arm (0.1, 0.15, 0.2 m past it): the
 * majority of 1 white (the line goes on), 0 green (it ends), -1 unknown. */
static int beyond(const struct cb_camera *cam, const struct cb_image *img, const struct cb_colortable *t,
                  struct cb_vec2 x, struct cb_vec2 into)
{
    int white = 0, green = 0;
    for (int k = 0; k < 3; k++) {
        int c = ground_class(cam, img, t, cb_vec2_sub(x, cb_vec2_scale(into, 0.1f + 0.05f * (float)k)));
        white += c == 1;
        green += c == 0;
    }
    return white >= 2 ? 1 : (green >= 2 ? 0 : -1);
}

/* The image's word on corner c of lines a and b: an L needs both lines to
 * end at X (green beyond both); when one goes on beyond X (white) it is the
 * bar of a T whose stem is the other (a T whose bar's far side was out of
 * the image or too far, seen as an L); a T needs its stem not to go on
 * across the bar (that is a crossing). Returns 1 (c possibly retyped) or 0
 * (drop: not decidable or not a corner). */
static int confirm_ends(const struct cb_line_params *p, const struct cb_camera *cam, const struct cb_image *img,
                        const struct cb_colortable *t, const struct cb_line_fit *a, const struct cb_line_fit *b,
                        struct cb_corner_percept *c)
{
    (void)p;
    struct cb_vec2 ea = arm(a, c->pos), eb = arm(b, c->pos);
    int xa = beyond(cam, img, t, c->pos, ea), xb = beyond(cam, img, t, c->pos, eb);
    if (c->type == CB_CORNER_L) {
        if (xa == 0 && xb == 0)
            return 1;
        if (xa == 1 && xb == 0) {
            c->type = CB_CORNER_T;
            c->orientation = cb_vec2_angle(eb);
            return 1;
        }
        if (xb == 1 && xa == 0) {
            c->type = CB_CORNER_T;
            c->orientation = cb_vec2_angle(ea);
            return 1;
        }
        return 0;
    }
    /* T: the stem is the arm whose direction is the orientation. */
    float oa = fabsf(cb_angle_diff(cb_vec2_angle(ea), c->orientation));
    int stem_beyond = oa < 0.1f ? xa : xb;
    return stem_beyond != 1;
}

/* 1 when the image shows line paint where ground point g is: white within
 * 2 px (at 320 px width) of its projection. Where two lines really meet
 * they are painted; two extrapolated ones often meet on the carpet. A
 * point out of the image passes (nothing to check). */
static int painted(const struct cb_camera *cam, const struct cb_image *img, const struct cb_colortable *t,
                   struct cb_vec2 g)
{
    float u, v;
    if (cb_camera_project_point(cam, cb_vec3_make(g.x, g.y, 0.0f), &u, &v) != 0)
        return 0;
    int iu = (int)lrintf(u), iv = (int)lrintf(v), r = (2 * img->width + 160) / 320;
    if (iu < 0 || iv < 0 || iu >= img->width || iv >= img->height)
        return 1;
    for (int dv = -r; dv <= r; dv++)
        for (int du = -r; du <= r; du++) {
            int x = iu + du, y = iv + dv;
            if (x >= 0 && y >= 0 && x < img->width && y < img->height &&
                cb_scan_classify_pixel(t, img, x, y) == CB_COLOR_WHITE)
                return 1;
        }
    return 0;
}

/* 1 when circle c's centre is within 2 m of one of the goal posts' feet:
 * the centre circle's centre is 3.08 m from every post, so such a fit runs
 * through the lines at a goal (its goal line, penalty lines, supports). */
static int near_a_goal(const struct cb_circle *c, const struct cb_vec2 *goal_feet, int n_goal_feet)
{
    for (int i = 0; i < n_goal_feet; i++)
        if (cb_vec2_dist(goal_feet[i], cb_vec2_make(c->cx, c->cy)) < 2.0f)
            return 1;
    return 0;
}

void cb_line_detect(const struct cb_line_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                    const struct cb_image *img, const struct cb_colortable *t, const struct cb_vec2 *goal_feet,
                    int n_goal_feet, struct cb_percepts *out)
{
    struct work w;
    struct cb_line_fit fits[CB_LINE_MAX_PIECES], lines[CB_LINE_MAX_PIECES];
    int group[CB_LINE_MAX_PIECES] = {0}, line_of[CB_LINE_MAX_PIECES] = {0}, n_fits = 0;
    float tol[CB_LINE_MAX_PIECES] = {0};
    out->n_lines = 0;
    out->n_corners = 0;
    out->circle_seen = 0;
    w.n = cb_line_points(p, scan, cam, img, t, w.pts, CB_LINE_MAX_POINTS);
    w.n_pieces = 0;
    int top = 0;
    for (int i = 0; i < scan->n_lines; i++)
        top = scan->lines[i].level > top ? scan->lines[i].level : top;
    link_chains(p, &w, 2 << top);
#ifdef CB_LINE_DEBUG
    for (int ch = 0; ch < w.n_chains; ch++)
        for (int k = w.chain_start[ch]; k < w.chain_start[ch + 1]; k++)
            fprintf(stderr, "lpt %d %.1f %.1f %.2f %.2f %d\n", ch, w.pts[w.order[k]].u, w.pts[w.order[k]].v,
                    w.pts[w.order[k]].g.x, w.pts[w.order[k]].g.y, w.pts[w.order[k]].line);
#endif
    for (int ch = 0; ch < w.n_chains; ch++)
        if (w.chain_start[ch + 1] - w.chain_start[ch] >= p->min_points)
            split(p, &w, w.chain_start[ch], w.chain_start[ch + 1] - 1);
    /* Pieces of one field line merged: a group per line, led by its first
     * piece; a piece joins the first group whose current fit (refitted at
     * each join: far away the pieces stair-step along image rows) it lies
     * on. fits[j] is group j's fit for a leader j. */
    for (int i = 0; i < w.n_pieces; i++) {
        struct cb_line_fit f;
        group[i] = i;
        line_of[i] = -1;
        gather(&w, w.piece_start[i], w.piece_n[i], w.tmp, 0);
        if (cb_line_fit_points(w.tmp, w.piece_n[i], &f) != 0) {
            group[i] = -1;
            continue;
        }
        fits[i] = f;
        tol[i] = p->split_m + 1.5f * w.pts[w.order[w.piece_start[i] + w.piece_n[i] / 2]].sigma;
        for (int j = 0; j < i; j++) {
            if (group[j] != j)
                continue;
            struct cb_vec2 dc = cb_vec2_sub(f.centre, fits[j].centre);
            float dot = fabsf(cb_vec2_dot(fits[j].dir, f.dir));
            float off = fabsf(cb_vec2_cross(fits[j].dir, dc));
            if (!(dot > cosf(p->merge_deg * DEG) || f.s1 - f.s0 < 0.5f * (fits[j].s1 - fits[j].s0)) ||
                off >= fmaxf(tol[i], tol[j]))
                continue;
            int k = 0;
            group[i] = j;
            for (int m = j; m <= i; m++)
                if (group[m] == j)
                    k = gather(&w, w.piece_start[m], w.piece_n[m], w.tmp, k);
            struct cb_line_fit g;
            if (cb_line_fit_points(w.tmp, k, &g) == 0 && g.rms < fmaxf(tol[i], tol[j])) {
                fits[j] = g;
                break;
            }
            group[i] = i; /* the union is not one line after all */
        }
    }
    for (int i = 0; i < w.n_pieces; i++) {
        if (group[i] != i)
            continue;
        int k = 0;
        for (int j = i; j < w.n_pieces; j++)
            if (group[j] == i)
                k = gather(&w, w.piece_start[j], w.piece_n[j], w.tmp, k);
        if (k < p->min_points || cb_line_fit_points(w.tmp, k, &lines[n_fits]) != 0)
            continue;
        for (int j = i; j < w.n_pieces; j++)
            if (group[j] == i)
                line_of[j] = n_fits;
        n_fits++;
    }
    /* The centre circle first, from the points not on lines longer than its
     * diameter (its arc breaks into short chords; a long line is a field line). */
    struct cb_point2 q[CB_LINE_MAX_POINTS];
    int nq = 0, on_circle[CB_LINE_MAX_PIECES] = {0};
    unsigned char on_long[CB_LINE_MAX_POINTS] = {0};
    for (int i = 0; i < w.n_pieces; i++) {
        int l = line_of[i];
        if (l >= 0 && lines[l].s1 - lines[l].s0 > 1.2f * p->circle_radius)
            for (int j = 0; j < w.piece_n[i]; j++)
                on_long[w.order[w.piece_start[i] + j]] = 1;
    }
    int cs[CB_LINE_MAX_POINTS + 1], n_cs = 0;
    for (int ch = 0; ch < w.n_chains; ch++) {
        cs[n_cs] = nq;
        for (int k = w.chain_start[ch]; k < w.chain_start[ch + 1]; k++) {
            int i = w.order[k];
            if (on_long[i])
                continue;
            q[nq].x = w.pts[i].g.x;
            q[nq].y = w.pts[i].g.y;
            nq++;
        }
        n_cs += nq > cs[n_cs];
    }
    cs[n_cs] = nq;
    struct cb_circle circle;
    if (fit_circle(p, q, nq, cs, n_cs, &circle) == 0 && !near_a_goal(&circle, goal_feet, n_goal_feet) &&
        (!img || !t || circle_painted(p, cam, img, t, &circle))) {
        out->circle_seen = 1;
        out->circle.centre = cb_vec2_make(circle.cx, circle.cy);
        out->circle.confidence = 1.0f - 0.5f * circle.rms / p->circle_rms_m;
        /* Lines lying on the circle are its chords, not field lines. */
        for (int i = 0; i < n_fits; i++) {
            struct cb_vec2 e[3] = {cb_vec2_add(lines[i].centre, cb_vec2_scale(lines[i].dir, lines[i].s0)),
                                   lines[i].centre,
                                   cb_vec2_add(lines[i].centre, cb_vec2_scale(lines[i].dir, lines[i].s1))};
            int on = 0;
            for (int k = 0; k < 3; k++)
                on += fabsf(cb_vec2_dist(e[k], cb_vec2_make(circle.cx, circle.cy)) - circle.r) < 3.0f * p->split_m;
            on_circle[i] = on == 3;
        }
    }
    for (int i = 0; i < n_fits && out->n_lines < CB_MAX_LINES; i++) {
        if (on_circle[i])
            continue;
        struct cb_line_percept *l = &out->lines[out->n_lines++];
        l->p0 = cb_vec2_add(lines[i].centre, cb_vec2_scale(lines[i].dir, lines[i].s0));
        l->p1 = cb_vec2_add(lines[i].centre, cb_vec2_scale(lines[i].dir, lines[i].s1));
    }
    if (out->circle_seen)
        return; /* the report: no corner search once the circle is found */
    for (int i = 0; i < n_fits; i++)
        for (int j = i + 1; j < n_fits && out->n_corners < CB_MAX_CORNERS; j++) {
            struct cb_corner_percept c;
            if (!cb_line_corner(p, &lines[i], &lines[j], &c))
                continue;
            if (img && t && (!painted(cam, img, t, c.pos) || !confirm_ends(p, cam, img, t, &lines[i], &lines[j], &c)))
                continue;
            out->corners[out->n_corners++] = c;
        }
}
