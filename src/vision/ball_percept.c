#include "cb/ball_percept.h"

#include <math.h>
#include <string.h>

#include "cb/camera_matrix.h"

/* 32 unit directions, counter-clockwise from +u (image axes, v down). */
static const float ray_dir[32][2] = {
    {1.000000f, 0.000000f},   {0.980785f, 0.195090f},   {0.923880f, 0.382683f},   {0.831470f, 0.555570f},
    {0.707107f, 0.707107f},   {0.555570f, 0.831470f},   {0.382683f, 0.923880f},   {0.195090f, 0.980785f},
    {0.000000f, 1.000000f},   {-0.195090f, 0.980785f},  {-0.382683f, 0.923880f},  {-0.555570f, 0.831470f},
    {-0.707107f, 0.707107f},  {-0.831470f, 0.555570f},  {-0.923880f, 0.382683f},  {-0.980785f, 0.195090f},
    {-1.000000f, 0.000000f},  {-0.980785f, -0.195090f}, {-0.923880f, -0.382683f}, {-0.831470f, -0.555570f},
    {-0.707107f, -0.707107f}, {-0.555570f, -0.831470f}, {-0.382683f, -0.923880f}, {-0.195090f, -0.980785f},
    {0.000000f, -1.000000f},  {0.195090f, -0.980785f},  {0.382683f, -0.923880f},  {0.555570f, -0.831470f},
    {0.707107f, -0.707107f},  {0.831470f, -0.555570f},  {0.923880f, -0.382683f},  {0.980785f, -0.195090f},
};

/* The algebraic (Kasa) fit of cb_circle_fit_kasa without the rms, which
 * the perceptor's own fits do not read (the refinement recomputes it). */
static int kasa_fit(const struct cb_point2 *pts, int n, struct cb_circle *out)
{
    double mx = 0.0, my = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0, sxz = 0.0, syz = 0.0, sz = 0.0, det, D, E, F, r2;
    if (n < 3)
        return -1;
    for (int i = 0; i < n; i++) {
        mx += pts[i].x;
        my += pts[i].y;
    }
    mx /= n;
    my /= n;
    for (int i = 0; i < n; i++) {
        double x = pts[i].x - mx, y = pts[i].y - my, z = x * x + y * y;
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        sxz += x * z;
        syz += y * z;
        sz += z;
    }
    /* x^2 + y^2 + D x + E y + F = 0 in least squares; with centred points
     * the normal equations split: [sxx sxy; sxy syy] [D E]' = -[sxz syz]',
     * F = -sz / n. */
    det = sxx * syy - sxy * sxy;
    if (!(fabs(det) > 1e-9 * (sxx + syy) * (sxx + syy)) || det == 0.0)
        return -1;
    D = -(sxz * syy - syz * sxy) / det;
    E = -(syz * sxx - sxz * sxy) / det;
    F = -sz / n;
    r2 = 0.25 * (D * D + E * E) - F;
    if (!(r2 > 0.0))
        return -1;
    out->cx = (float)(mx - 0.5 * D);
    out->cy = (float)(my - 0.5 * E);
    out->r = (float)sqrt(r2);
    return 0;
}

int cb_circle_fit_kasa(const struct cb_point2 *pts, int n, struct cb_circle *out)
{
    double rr = 0.0;
    if (kasa_fit(pts, n, out) != 0)
        return -1;
    for (int i = 0; i < n; i++) {
        double dx = pts[i].x - out->cx, dy = pts[i].y - out->cy, d = sqrt(dx * dx + dy * dy) - out->r;
        rr += d * d;
    }
    out->rms = (float)sqrt(rr / n);
    return 0;
}

/* Solves the symmetric 3x3 system a x = b (a's upper triangle a00 a01 a02
 * a11 a12 a22) by Cramer's rule with the shared cofactors. */
static int solve3(const double a[6], const double b[3], double x[3])
{
    const double a00 = a[0], a01 = a[1], a02 = a[2], a11 = a[3], a12 = a[4], a22 = a[5];
    /* Cofactors of the symmetric matrix: its inverse is c / det. */
    const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    const double det = a00 * c00 + a01 * c01 + a02 * c02;
    if (fabs(det) < 1e-12)
        return -1;
    x[0] = (c00 * b[0] + c01 * b[1] + c02 * b[2]) / det;
    x[1] = (c01 * b[0] + c11 * b[1] + c12 * b[2]) / det;
    x[2] = (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det;
    return 0;
}

int cb_circle_fit_refine(const struct cb_point2 *pts, int n, int iterations, struct cb_circle *c)
{
    double a = c->cx, b = c->cy, r = c->r, rr = 0.0;
    if (n < 3)
        return -1;
    for (int it = 0; it < iterations; it++) {
        /* Normal equations J'J dx = -J'e with the rows j = (-ex/rho, -ey/rho, -1),
         * e = rho - r: sums of the unit vector's products, its sum, the count. */
        double sxx = 0.0, sxy = 0.0, syy = 0.0, sx = 0.0, sy = 0.0, sxe = 0.0, sye = 0.0, se = 0.0, m = 0.0;
        double jtj[6], jte[3], dx[3];
        for (int i = 0; i < n; i++) {
            double ex = pts[i].x - a, ey = pts[i].y - b, rho = sqrt(ex * ex + ey * ey), ux, uy, e;
            if (rho < 1e-9)
                continue;
            ux = ex / rho;
            uy = ey / rho;
            e = rho - r;
            sxx += ux * ux;
            sxy += ux * uy;
            syy += uy * uy;
            sx += ux;
            sy += uy;
            sxe += ux * e;
            sye += uy * e;
            se += e;
            m += 1.0;
        }
        jtj[0] = sxx;
        jtj[1] = sxy;
        jtj[2] = sx;
        jtj[3] = syy;
        jtj[4] = sy;
        jtj[5] = m;
        jte[0] = sxe;
        jte[1] = sye;
        jte[2] = se;
        if (solve3(jtj, jte, dx) != 0)
            return -1;
        a += dx[0];
        b += dx[1];
        r += dx[2];
        if (fabs(dx[0]) + fabs(dx[1]) + fabs(dx[2]) < 1e-4)
            break;
    }
    if (!(r > 0.0) || !isfinite(a) || !isfinite(b))
        return -1;
    for (int i = 0; i < n; i++) {
        double ex = pts[i].x - a, ey = pts[i].y - b, d = sqrt(ex * ex + ey * ey) - r;
        rr += d * d;
    }
    c->cx = (float)a;
    c->cy = (float)b;
    c->r = (float)r;
    c->rms = (float)sqrt(rr / n);
    return 0;
}

float cb_ball_distance_from_radius(float R, float r, float f)
{
    if (!(r > 0.0f))
        return INFINITY;
    return R * sqrtf(r * r + f * f) / r;
}

/* What the ray casts read, the pointers taken out of image and table once. */
struct ball_ctx {
    const uint8_t *yuyv; /* the image's pixels, YUYV */
    const uint8_t *cls;  /* the colour table's cells */
    int W, H;            /* px */
};

/* cb_scan_classify_pixel(t, image, u, v) == orange, from the context. */
static inline int is_orange(const struct ball_ctx *b, int u, int v)
{
    const uint8_t *p = b->yuyv + ((long)v * b->W + (u & ~1)) * 2;
    return b->cls[((p[(u & 1) << 1] >> 2) << 8) | ((p[1] >> 4) << 4) | (p[3] >> 4)] == CB_COLOR_ORANGE;
}

static inline int inside(const struct ball_ctx *b, int u, int v)
{
    /* One unsigned compare a coordinate: a negative one wraps above W, H. */
    return (unsigned)u < (unsigned)b->W && (unsigned)v < (unsigned)b->H;
}

/* floorf(x + 0.5) for |x| < 2^30, without a library call. */
static inline int round_px(float x)
{
    float y = x + 0.5f;
    int i = (int)y;
    return i - (y < (float)i);
}

/* Casts a ray from (x0, y0) along d; writes the point where orange ends.
 * Returns 1 for an edge point, 0 when the ray found no orange or left the
 * image while still in orange. */
static int cast_ray(const struct ball_ctx *b, float x0, float y0, const float d[2], float r_guess,
                    struct cb_point2 *edge)
{
    float tmax = 2.5f * r_guess + 4.0f;
    float q = r_guess / 6.0f;
    float t = 0.0f, last = -1.0f;
    if (q < 1.0f)
        q = 1.0f;
    /* Find orange (the seed may sit on a highlight or off the ball). */
    while (t <= r_guess + 1.0f) {
        int u = round_px(x0 + t * d[0]), v = round_px(y0 + t * d[1]);
        if (!inside(b, u, v))
            return 0;
        if (is_orange(b, u, v)) {
            last = t;
            break;
        }
        t += 1.0f;
    }
    if (last < 0.0f)
        return 0;
    /* Coarse steps through orange, unit steps at its end; the edge is where
     * two pixels in a row are not orange. */
    for (;;) {
        float tc = last + q, tu;
        int u = round_px(x0 + tc * d[0]), v = round_px(y0 + tc * d[1]), misses = 0, resumed = 0;
        if (tc <= tmax && inside(b, u, v) && is_orange(b, u, v)) {
            last = tc;
            continue;
        }
        for (tu = last + 1.0f; tu <= tmax; tu += 1.0f) {
            u = round_px(x0 + tu * d[0]);
            v = round_px(y0 + tu * d[1]);
            if (!inside(b, u, v))
                return 0;
            if (is_orange(b, u, v)) {
                last = tu;
                resumed = 1;
                break;
            }
            if (++misses == 2) {
                /* Half a pixel past the last orange one; less along u, where
                 * YUV422's shared chroma makes the orange reach half a pixel
                 * further on average (a pixel pair has one U and V). */
                float t_edge = last + 0.5f - 0.5f * fabsf(d[0]);
                edge->x = x0 + t_edge * d[0];
                edge->y = y0 + t_edge * d[1];
                return 1;
            }
        }
        if (!resumed)
            return 0;
    }
}

struct candidate {
    int u0, u1, v0, v1; /* px, bounding box of its runs */
};

static int find_root(int *parent, int i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

static int collect_candidates(const struct cb_scan *scan, struct candidate *cand, int max)
{
    int idx[CB_BALL_MAX_RUNS], parent[CB_BALL_MAX_RUNS], root_cand[CB_BALL_MAX_RUNS];
    int n = 0, nc = 0;
    for (int i = scan->first[CB_COLOR_ORANGE]; i >= 0 && n < CB_BALL_MAX_RUNS; i = scan->runs[i].next)
        idx[n++] = i;
    for (int i = 0; i < n; i++) {
        const struct cb_scan_run *ri = &scan->runs[idx[i]];
        parent[i] = i;
        root_cand[i] = -1;
        for (int j = i - 1; j >= 0; j--) {
            const struct cb_scan_run *rj = &scan->runs[idx[j]];
            int step = ri->step > rj->step ? ri->step : rj->step;
            int gap = (5 * scan->spacing * step) / 2;
            int tol = 2 * step;
            int du = ri->u0 - rj->u0;
            if (du > gap + 2 * scan->spacing * 8)
                break; /* runs are in line order, lines in column order */
            if (du < 0)
                du = -du;
            if (du <= gap && ri->v0 <= rj->v1 + tol && rj->v0 <= ri->v1 + tol) {
                int a = find_root(parent, i), b = find_root(parent, j);
                if (a != b)
                    parent[a] = b;
            }
        }
    }
    for (int i = 0; i < n; i++) {
        const struct cb_scan_run *r = &scan->runs[idx[i]];
        int root = find_root(parent, i);
        int umin = r->u0 < r->u1 ? r->u0 : r->u1, umax = r->u0 < r->u1 ? r->u1 : r->u0;
        struct candidate *c;
        if (root_cand[root] < 0) {
            if (nc >= max)
                continue;
            root_cand[root] = nc;
            c = &cand[nc++];
            c->u0 = umin;
            c->u1 = umax;
            c->v0 = r->v0;
            c->v1 = r->v1;
            continue;
        }
        c = &cand[root_cand[root]];
        c->u0 = umin < c->u0 ? umin : c->u0;
        c->u1 = umax > c->u1 ? umax : c->u1;
        c->v0 = r->v0 < c->v0 ? r->v0 : c->v0;
        c->v1 = r->v1 > c->v1 ? r->v1 : c->v1;
    }
    return nc;
}

static int edge_points(const struct ball_ctx *b, const struct cb_ball_params *p, float x0, float y0, float r_guess,
                       struct cb_point2 *pts)
{
    int rays = p->rays, stride, n = 0;
    if (rays < 8)
        rays = 8;
    if (rays > 32)
        rays = 32;
    stride = 32 / rays;
    for (int k = 0; k < 32; k += stride)
        n += cast_ray(b, x0, y0, ray_dir[k], r_guess, &pts[n]);
    return n;
}

/* Drops points far inside or outside c; returns the number kept. */
static int drop_outliers(struct cb_point2 *pts, int n, const struct cb_circle *c)
{
    float in = c->r * 0.15f, out = c->r * 0.25f;
    int k = 0;
    if (in < 1.0f)
        in = 1.0f;
    if (out < 1.5f)
        out = 1.5f;
    for (int i = 0; i < n; i++) {
        float dx = pts[i].x - c->cx, dy = pts[i].y - c->cy, d = sqrtf(dx * dx + dy * dy) - c->r;
        if (d >= -in && d <= out)
            pts[k++] = pts[i];
    }
    return k;
}

static float fill_ratio(const struct ball_ctx *b, const struct cb_circle *c)
{
    int step = (int)(c->r / 5.0f), orange = 0, all = 0;
    int r = (int)c->r;
    int cu = round_px(c->cx), cv = round_px(c->cy);
    if (step < 1)
        step = 1;
    for (int dv = -r; dv <= r; dv += step)
        for (int du = -r; du <= r; du += step) {
            int u = cu + du, v = cv + dv;
            if ((float)(du * du + dv * dv) > 0.8f * c->r * c->r || !inside(b, u, v))
                continue;
            all++;
            orange += is_orange(b, u, v);
        }
    return all > 0 ? (float)orange / (float)all : 0.0f;
}

static int fit(const struct ball_ctx *b, const struct cb_ball_params *p, float x0, float y0, float r_guess,
               struct cb_circle *c)
{
    struct cb_point2 pts[CB_BALL_MAX_EDGE_POINTS];
    int n = edge_points(b, p, x0, y0, r_guess, pts);
    if (n < 5 || kasa_fit(pts, n, c) != 0)
        return -1;
    n = drop_outliers(pts, n, c);
    if (n < 5 || kasa_fit(pts, n, c) != 0)
        return -1;
    if (cb_circle_fit_refine(pts, n, 5, c) != 0)
        return -1;
    return 0;
}

/* Distance (m, along the viewing ray with unit direction d) from the
 * radius r px: the fitted model (ground distance from the camera's ground
 * point for the radius at 320 px width, turned along the ray) when there is
 * one and it gives at least 0.1 m (its power law turns negative for a ball
 * at the feet), else R / sin(atan(r / f)). */
static float radius_distance(const struct cb_ball_params *p, const struct cb_distance_model *m,
                             const struct cb_camera *cam, float r, struct cb_vec3 d)
{
    float dr = cb_ball_distance_from_radius(p->radius, r, cam->focal_px), hor = sqrtf(d.x * d.x + d.y * d.y);
    if (!m || hor < 0.05f)
        return dr;
    float g = cb_distance_model_eval(m, r * 320.0f / (float)cam->width);
    return g >= 0.1f ? g / hor : dr;
}

static void locate(const struct cb_ball_params *p, const struct cb_distance_model *m, const struct cb_camera *cam,
                   const struct cb_circle *c, struct cb_ball_percept *out, float *agreement)
{
    const struct cb_vec3 *pos = &cam->camera_to_robot.trans;
    struct cb_vec3 d = cb_camera_ray(cam, c->cx, c->cy), ball;
    float dr = radius_distance(p, m, cam, c->r, d), dist = dr;
    float h = pos->z - p->radius;
    /* The foot (the ball's lowest point) in the image: the projection is
     * measured; a ball cut by the image's bottom edge has only the radius. */
    int foot = c->cy + c->r < (float)cam->height - 1.0f;
    /* The ball lies on the carpet, below the camera: a candidate at or above
     * the horizon (orange-ish pixels on a goal or a robot far off) is none.
     * Its radius alone would put it metres beyond the field. */
    *agreement = 0.0f;
    if (d.z < -1e-4f && h > 0.0f) {
        float sin_e = -d.z, cos_e = sqrtf(1.0f - sin_e * sin_e);
        float dp = h / sin_e;
        float sr = dr * p->sigma_radius / c->r;
        float sp = dp * dp * cos_e / h * p->sigma_angle;
        float wr = 1.0f / (sr * sr + 1e-9f), wp = foot ? 1.0f / (sp * sp + 1e-9f) : 0.0f;
        dist = (wr * dr + wp * dp) / (wr + wp);
        *agreement = dr < dp ? dr / dp : dp / dr;
    }
    ball = cb_vec3_add(*pos, cb_vec3_scale(d, dist));
    out->dist = sqrtf(ball.x * ball.x + ball.y * ball.y);
    out->bearing = atan2f(ball.y, ball.x);
    out->u = (int16_t)round_px(c->cx);
    out->v = (int16_t)round_px(c->cy);
    out->radius = (int16_t)round_px(c->r);
}

int cb_ball_detect(const struct cb_ball_params *p, const struct cb_distance_model *radius_model,
                   const struct cb_scan *scan, const struct cb_camera *cam,
                   const struct cb_image *image, const struct cb_colortable *t, struct cb_ball_percept *out,
                   int max)
{
    struct candidate cand[16];
    struct ball_ctx b;
    int nc, found = 0;
    if (!image->yuyv || max <= 0 || image->width != cam->width || image->height != cam->height)
        return 0;
    b.yuyv = image->yuyv;
    b.cls = t->cls;
    b.W = image->width;
    b.H = image->height;
    nc = collect_candidates(scan, cand, (int)(sizeof cand / sizeof cand[0]));
    for (int i = 0; i < nc; i++) {
        struct cb_circle c;
        struct cb_ball_percept bp;
        float x0 = 0.5f * (float)(cand[i].u0 + cand[i].u1), y0 = 0.5f * (float)(cand[i].v0 + cand[i].v1);
        float hw = 0.5f * (float)(cand[i].u1 - cand[i].u0) + 0.5f * (float)scan->spacing;
        float hh = 0.5f * (float)(cand[i].v1 - cand[i].v0 + 1);
        float r_guess = hw > hh ? hw : hh, fill, fit_term, agreement, conf;
        int slot;
        if (fit(&b, p, x0, y0, r_guess, &c) != 0)
            continue;
        /* A seed far off the centre casts lopsided rays: cast again from the fit. */
        if (hypotf(c.cx - x0, c.cy - y0) > 0.1f * c.r) {
            struct cb_circle c2;
            if (fit(&b, p, c.cx, c.cy, c.r, &c2) == 0)
                c = c2;
        }
        if (c.r < (float)p->min_radius || c.rms > p->max_rms * c.r + 0.7f)
            continue;
        fill = fill_ratio(&b, &c);
        if (fill < p->min_fill)
            continue;
        locate(p, radius_model, cam, &c, &bp, &agreement);
        if (agreement < p->min_agreement)
            continue;
        fit_term = c.rms / (0.1f * c.r + 0.5f);
        fit_term = expf(-fit_term * fit_term);
        conf = fill * fit_term * (0.5f + 0.5f * agreement);
        bp.confidence = conf > 1.0f ? 1.0f : conf;
        if (bp.confidence < p->min_confidence)
            continue;
        /* Keep the best max, dropping one whose centre lies inside a better one. */
        slot = found;
        for (int k = 0; k < found; k++) {
            float dx = (float)(bp.u - out[k].u), dy = (float)(bp.v - out[k].v);
            float rk = (float)(out[k].radius > bp.radius ? out[k].radius : bp.radius);
            if (dx * dx + dy * dy < rk * rk) {
                slot = out[k].confidence >= bp.confidence ? -1 : k;
                break;
            }
        }
        if (slot < 0)
            continue;
        if (slot == found) {
            if (found < max)
                found++;
            else if (out[max - 1].confidence < bp.confidence)
                slot = max - 1;
            else
                continue;
        }
        out[slot] = bp;
        /* Insertion by confidence. */
        for (int k = slot; k > 0 && out[k].confidence > out[k - 1].confidence; k--) {
            struct cb_ball_percept tmp = out[k];
            out[k] = out[k - 1];
            out[k - 1] = tmp;
        }
    }
    return found;
}
