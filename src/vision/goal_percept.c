#include "cb/goal_percept.h"

#include <math.h>
#include <string.h>

#include "cb/camera_matrix.h"

void cb_goal_default_params(struct cb_goal_params *p)
{
    p->max_gap = 4;
    p->min_base = 4;
    p->rangers = 8;
    p->ranger_gap = 1;
    p->min_aspect = 1.5f;
    p->min_width = 3;
    p->min_confidence = 0.7f;
    p->min_confidence_lines = 0.5f;
    p->post_radius = 0.05f;
    p->sigma_px = 1.0f;
    p->sigma_angle = 0.0175f;
}

/* ---------------------------------------------------------------- sampling in a bar's frame */

struct frame {
    const struct cb_image *img;
    const struct cb_colortable *t;
    float ou, ov, du, dv; /* origin, unit down; across = (dv, -du) */
};

/* Class at (q, t) of f, or -1 outside the image. */
static int class_at(const struct frame *f, float q, float t)
{
    float u = f->ou + q * f->dv + t * f->du, v = f->ov - q * f->du + t * f->dv;
    int iu = (int)lrintf(u), iv = (int)lrintf(v);
    if (iu < 0 || iv < 0 || iu >= f->img->width || iv >= f->img->height)
        return -1;
    return cb_scan_classify_pixel(f->t, f->img, iu, iv);
}

/* Walks from (q, t) in steps of (sq, st) while the class is cls, stepping
 * over up to gap other pixels. Returns the number of steps to the last cls
 * pixel (0: none beyond the start); *border is set when the image's border
 * ended the walk. */
static int walk(const struct frame *f, float q, float t, float sq, float st, int cls, int gap, int max, int *border)
{
    int last = 0, miss = 0;
    *border = 0;
    for (int k = 1; k <= max; k++) {
        int c = class_at(f, q + (float)k * sq, t + (float)k * st);
        if (c < 0) {
            *border = miss == 0;
            break;
        }
        if (c == cls) {
            last = k;
            miss = 0;
        } else if (++miss > gap) {
            break;
        }
    }
    return last;
}

/* Ratio of samples of class cls (want 1) or not cls (want 0) over an n x n
 * grid in the rectangle [qa, qb] x [ta, tb]; -1 when no sample is inside the image. */
static float square_ratio(const struct frame *f, float qa, float qb, float ta, float tb, int cls, int want)
{
    const int n = 4;
    int in = 0, hit = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            float q = qa + (qb - qa) * ((float)i + 0.5f) / (float)n, t = ta + (tb - ta) * ((float)j + 0.5f) / (float)n;
            int c = class_at(f, q, t);
            if (c < 0)
                continue;
            in++;
            hit += (c == cls) == want;
        }
    return in ? (float)hit / (float)in : -1.0f;
}

/* Stage 3: the fullest 1 px histogram bin of the n values (counting those
 * within +-1 px), as the mean of its members. */
static float histogram_edge(const float *x, int n)
{
    int best = -1, best_n = 0;
    for (int i = 0; i < n; i++) {
        int c = 0;
        for (int j = 0; j < n; j++)
            c += fabsf(x[j] - x[i]) <= 1.0f;
        if (c > best_n) {
            best_n = c;
            best = i;
        }
    }
    float s = 0.0f;
    int m = 0;
    for (int j = 0; j < n; j++)
        if (fabsf(x[j] - x[best]) <= 1.0f) {
            s += x[j];
            m++;
        }
    return s / (float)m;
}

/* Unit image direction of the world's downward vertical at (u, v): towards
 * the vertical's vanishing point (the image of the robot-frame direction
 * (0, 0, -1)), continuous through the case where it is at infinity. */
static void down_direction(const struct cb_camera *cam, float u, float v, float *du, float *dv)
{
    const struct cb_mat3 *r = &cam->camera_to_robot.rot;
    float x = -r->m[2][0], y = -r->m[2][1], z = -r->m[2][2]; /* R^T (0, 0, -1) */
    float a = x * (cam->cx - u) - cam->focal_px * y, b = x * (cam->cy - v) - cam->focal_px * z;
    float n = sqrtf(a * a + b * b);
    if (n < 1e-6f) {
        *du = 0.0f;
        *dv = 1.0f;
        return;
    }
    *du = a / n;
    *dv = b / n;
}

/* ---------------------------------------------------------------- stage 1 */

struct segment {
    int16_t u0, v0, u1, v1; /* px, first and last pixel */
    int len;                /* px */
    int used;
};

/* The runs of class cls joined along each scanline where the gaps are at most gap px. */
static int segments(const struct cb_scan *s, int cls, int gap, struct segment *seg, int max)
{
    int n = 0, line = -1;
    for (int i = s->first[cls]; i >= 0; i = s->runs[i].next) {
        const struct cb_scan_run *r = &s->runs[i];
        if (n > 0 && r->line == line && r->v0 - seg[n - 1].v1 <= gap + r->step) {
            seg[n - 1].u1 = r->u1;
            seg[n - 1].v1 = r->v1;
            seg[n - 1].len = seg[n - 1].v1 - seg[n - 1].v0 + 1;
            continue;
        }
        if (n >= max)
            break;
        seg[n].u0 = r->u0;
        seg[n].v0 = r->v0;
        seg[n].u1 = r->u1;
        seg[n].v1 = r->v1;
        seg[n].len = r->v1 - r->v0 + 1;
        seg[n].used = 0;
        line = r->line;
        n++;
    }
    return n;
}

/* ---------------------------------------------------------------- stages 2-4 */

static void frame_of(const struct cb_goal_bar *b, const struct cb_image *img, const struct cb_colortable *t,
                     struct frame *f)
{
    f->img = img;
    f->t = t;
    f->ou = b->ou;
    f->ov = b->ov;
    f->du = b->down_u;
    f->dv = b->down_v;
}

static void to_image(const struct cb_goal_bar *b, float q, float t, float *u, float *v)
{
    *u = b->ou + q * b->down_v + t * b->down_u;
    *v = b->ov - q * b->down_u + t * b->down_v;
}

/* Ranger lines across the base, then along the vertical inside the bar;
 * histogram bounds. Returns 0, or -1 when too few ranger lines found the bar. */
static int bounds(const struct cb_goal_params *p, const struct frame *f, int cls, float qa, float ta, float qb,
                  float tb, struct cb_goal_bar *b)
{
    float lo[CB_GOAL_MAX_RANGERS], hi[CB_GOAL_MAX_RANGERS];
    int K = p->rangers < 3 ? 3 : (p->rangers > CB_GOAL_MAX_RANGERS ? CB_GOAL_MAX_RANGERS : p->rangers);
    int n = 0, border, max = f->img->width + f->img->height;
    for (int k = 0; k < K; k++) {
        float s = ((float)k + 0.5f) / (float)K, q = qa + s * (qb - qa), t = ta + s * (tb - ta);
        if (class_at(f, q, t) != cls)
            continue;
        lo[n] = q - (float)walk(f, q, t, -1.0f, 0.0f, cls, p->ranger_gap, max, &border);
        hi[n] = q + (float)walk(f, q, t, 1.0f, 0.0f, cls, p->ranger_gap, max, &border);
        n++;
    }
    if (n < 2)
        return -1;
    b->q0 = histogram_edge(lo, n);
    b->q1 = histogram_edge(hi, n);
    if (b->q1 < b->q0)
        return -1;
    float top[CB_GOAL_MAX_RANGERS], bot[CB_GOAL_MAX_RANGERS];
    float t_top = ta < tb ? ta : tb, t_bot = ta < tb ? tb : ta;
    int top_border = 0, bot_border = 0;
    for (int k = 0; k < K; k++) {
        float q = b->q0 + (b->q1 - b->q0) * ((float)k + 0.5f) / (float)K;
        top[k] = t_top - (float)walk(f, q, t_top, 0.0f, -1.0f, cls, p->ranger_gap, max, &border);
        top_border += border;
        bot[k] = t_bot + (float)walk(f, q, t_bot, 0.0f, 1.0f, cls, p->ranger_gap, max, &border);
        bot_border += border;
    }
    b->t0 = histogram_edge(top, K);
    b->t1 = histogram_edge(bot, K);
    float qc = 0.5f * (b->q0 + b->q1);
    b->top_visible = class_at(f, qc, b->t0 - 2.0f) >= 0 && 2 * top_border < K;
    b->foot_visible = 0;
    if (class_at(f, qc, b->t1 + 2.0f) >= 0 && 2 * bot_border < K)
        for (int d = 1; d <= 3 && !b->foot_visible; d++) {
            int c = class_at(f, qc, b->t1 + (float)d);
            b->foot_visible = c == CB_COLOR_GREEN || c == CB_COLOR_WHITE;
        }
    return 0;
}

/* Crossbar square beside the bar's top: the fraction of its n columns
 * (q from qa to qb) holding the goal colour somewhere in [ta, tb] (the
 * crossbar leaves the top sloped by perspective, so a column test); -1
 * when no column is inside the image. */
static float crossbar_ratio(const struct frame *f, float qa, float qb, float ta, float tb, int cls)
{
    const int n = 4;
    int in = 0, hit = 0;
    int rows = (int)(tb - ta) + 1;
    for (int i = 0; i < n; i++) {
        float q = qa + (qb - qa) * ((float)i + 0.5f) / (float)n;
        int any = 0, seen = 0;
        for (int j = 0; j < rows && !any; j++) {
            int c = class_at(f, q, ta + (float)j);
            if (c < 0)
                continue;
            seen = 1;
            any = c == cls;
        }
        in += seen;
        hit += any;
    }
    return in ? (float)hit / (float)in : -1.0f;
}

/* Confidence squares: fill, clear sides, crossbar squares. */
static void squares(const struct frame *f, int cls, struct cb_goal_bar *b)
{
    float w = b->q1 - b->q0 + 1.0f, s = w > 2.0f ? w : 2.0f, h = b->t1 - b->t0;
    float tc = b->t0 + 0.67f * h;
    b->fill = square_ratio(f, b->q0, b->q1, b->t0, b->t1, cls, 1);
    float cl = square_ratio(f, b->q0 - 1.0f - s, b->q0 - 2.0f, tc - 0.5f * s, tc + 0.5f * s, cls, 0);
    float cr = square_ratio(f, b->q1 + 2.0f, b->q1 + 1.0f + s, tc - 0.5f * s, tc + 0.5f * s, cls, 0);
    if (cl < 0.0f)
        cl = cr < 0.0f ? 1.0f : cr;
    if (cr < 0.0f)
        cr = cl;
    b->clear = 0.5f * (cl + cr);
    b->xbar_left = b->xbar_right = -1.0f;
    if (b->top_visible) {
        b->xbar_left = crossbar_ratio(f, b->q0 - 1.0f - s, b->q0 - 2.0f, b->t0 - 0.5f * s, b->t0 + s, cls);
        b->xbar_right = crossbar_ratio(f, b->q1 + 2.0f, b->q1 + 1.0f + s, b->t0 - 0.5f * s, b->t0 + s, cls);
    }
}

static void finish_box(struct cb_goal_bar *b)
{
    to_image(b, b->q0, b->t0, &b->corners[0][0], &b->corners[0][1]);
    to_image(b, b->q1, b->t0, &b->corners[1][0], &b->corners[1][1]);
    to_image(b, b->q1, b->t1, &b->corners[2][0], &b->corners[2][1]);
    to_image(b, b->q0, b->t1, &b->corners[3][0], &b->corners[3][1]);
}

/* 1 when image point (u, v) lies in bar b's box widened by m px. */
static int inside(const struct cb_goal_bar *b, float u, float v, float m)
{
    float du = u - b->ou, dv = v - b->ov;
    float q = du * b->down_v - dv * b->down_u, t = du * b->down_u + dv * b->down_v;
    return q >= b->q0 - m && q <= b->q1 + m && t >= b->t0 - m && t <= b->t1 + m;
}

int cb_goal_bar_candidates(const struct cb_goal_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                           const struct cb_image *image, const struct cb_colortable *t, int cls,
                           struct cb_goal_bar *bars)
{
    struct segment seg[CB_GOAL_MAX_SEGMENTS];
    float scale = (float)image->width / 320.0f;
    int gap = (int)lrintf((float)p->max_gap * scale), min_base = (int)lrintf((float)p->min_base * scale);
    int n_seg = segments(scan, cls, gap, seg, CB_GOAL_MAX_SEGMENTS), n = 0;
    /* A bounded number of tries: each costs a few hundred pixel lookups. */
    for (int tries = 0; tries < 3 * CB_GOAL_CANDIDATES && n < CB_GOAL_CANDIDATES; tries++) {
        int best = -1;
        for (int i = 0; i < n_seg; i++)
            if (!seg[i].used && seg[i].len >= min_base && (best < 0 || seg[i].len > seg[best].len))
                best = i;
        if (best < 0)
            break;
        struct segment *sg = &seg[best];
        sg->used = 1;
        float um = 0.5f * (float)(sg->u0 + sg->u1), vm = 0.5f * (float)(sg->v0 + sg->v1);
        int covered = 0;
        for (int k = 0; k < n && !covered; k++)
            covered = inside(&bars[k], um, vm, 2.0f);
        if (covered) {
            tries--; /* a base of a bar already found costs no lookups */
            continue;
        }
        struct cb_goal_bar *b = &bars[n];
        struct frame f;
        memset(b, 0, sizeof *b);
        b->cls = cls;
        b->ou = um;
        b->ov = vm;
        down_direction(cam, um, vm, &b->down_u, &b->down_v);
        frame_of(b, image, t, &f);
        /* The base's ends in the bar's frame. */
        float au = (float)sg->u0 - um, av = (float)sg->v0 - vm, bu = (float)sg->u1 - um, bv = (float)sg->v1 - vm;
        float qa = au * b->down_v - av * b->down_u, ta = au * b->down_u + av * b->down_v;
        float qb = bu * b->down_v - bv * b->down_u, tb = bu * b->down_u + bv * b->down_v;
        if (bounds(p, &f, cls, qa, ta, qb, tb, b) != 0)
            continue;
        float w = b->q1 - b->q0 + 1.0f, h = b->t1 - b->t0 + 1.0f;
        int cut = !b->top_visible && class_at(&f, 0.5f * (b->q0 + b->q1), b->t1 + 2.0f) < 0;
        if (!cut && h < p->min_aspect * w)
            continue;
        if (w < (float)p->min_width * scale)
            continue;
        squares(&f, cls, b);
        finish_box(b);
        n++;
    }
    return n;
}

/* ---------------------------------------------------------------- goal-bar perceptors */

static float bar_u(const struct cb_goal_bar *b)
{
    float u, v;
    to_image(b, 0.5f * (b->q0 + b->q1), 0.5f * (b->t0 + b->t1), &u, &v);
    return u;
}

/* Evidence (0..1) that bars[k] is the left (left = 1) or right post. */
static float side_score(const struct cb_goal_bar *bars, int n, int k, int left)
{
    const struct cb_goal_bar *b = &bars[k];
    float xb = 0.0f, mine = left ? b->xbar_right : b->xbar_left, other = left ? b->xbar_left : b->xbar_right;
    if (mine >= 0.0f)
        xb = mine * (1.0f - (other >= 0.0f ? other : 0.0f));
    float w = b->q1 - b->q0 + 1.0f, h = b->t1 - b->t0 + 1.0f, u = bar_u(b);
    for (int j = 0; j < n; j++) {
        if (j == k)
            continue;
        const struct cb_goal_bar *o = &bars[j];
        if (o->fill < 0.7f || o->clear < 0.5f)
            continue; /* only a bar that looks like a post vouches for the side */
        float wo = o->q1 - o->q0 + 1.0f, ho = o->t1 - o->t0 + 1.0f, du = bar_u(o) - u;
        int full = b->top_visible && b->foot_visible && o->top_visible && o->foot_visible;
        int o_cut = !o->top_visible || !o->foot_visible;
        if (!o_cut && ho < 0.3f * h)
            continue; /* a whole bar much shorter than this one is no post of its goal */
        if (wo > 3.0f * w + 2.0f || w > 3.0f * wo + 2.0f)
            continue; /* perspective: the nearer post of a goal seen from the side is up to ~3x wider */
        if (full && (ho > 2.0f * h || h > 2.0f * ho))
            continue;
        /* Apart (a gap of 3 px between the boxes: two pieces of one bar
         * touch) and not too far; seen along the goal line the nearer post
         * is wide and the other close beside it. */
        if (fabsf(du) < 0.5f * (w + wo) + 3.0f || fabsf(du) < w || fabsf(du) > 25.0f * w)
            continue;
        if (b->located && o->located) {
            float gap = cb_vec2_dist(b->pos, o->pos);
            if (gap < 0.7f || gap > 2.5f)
                continue; /* not the goal's other post on the ground */
        }
        if ((du > 0.0f) == (left != 0))
            return 1.0f;
    }
    return xb;
}

float cb_goal_side_confidence(const struct cb_goal_bar *bars, int n, int k, int left)
{
    float mine = side_score(bars, n, k, left), other = side_score(bars, n, k, !left);
    return mine * (1.0f - other);
}

int cb_goal_bar_locate(const struct cb_goal_params *p, const struct cb_distance_params *dm,
                       const struct cb_camera *cam, const struct cb_goal_bar *b, float *dist_cam,
                       struct cb_vec2 *pos)
{
    float qc = 0.5f * (b->q0 + b->q1), fu, fv, mu, mv;
    float w = b->q1 - b->q0 + 1.0f, h = b->t1 - b->t0 + 1.0f, s320 = 320.0f / (float)cam->width;
    float sum_w = 0.0f, sum_wd = 0.0f;
    const struct cb_vec3 *c = &cam->camera_to_robot.trans;
    to_image(b, qc, b->t1 + 0.5f, &fu, &fv);
    to_image(b, qc, 0.5f * (b->t0 + b->t1), &mu, &mv);
    if (b->foot_visible) {
        struct cb_vec3 g;
        if (cb_camera_project_to_plane(cam, fu, fv, 0.0f, &g) == 0) {
            float dx = g.x - c->x, dy = g.y - c->y, d = sqrtf(dx * dx + dy * dy) + p->post_radius;
            float e = (d * d + c->z * c->z) / fmaxf(c->z, 0.05f);
            float sd = e * (p->sigma_px / cam->focal_px + p->sigma_angle);
            sum_w += 1.0f / (sd * sd);
            sum_wd += d / (sd * sd);
        }
    }
    if (b->foot_visible && b->top_visible) {
        float d = cb_distance_model_eval(&dm->model[CB_DIST_POST_HEIGHT], h * s320);
        float sd = d * 1.41421356f * p->sigma_px / h;
        if (d > 0.0f) {
            sum_w += 1.0f / (sd * sd);
            sum_wd += d / (sd * sd);
        }
    }
    {
        float d = cb_distance_model_eval(&dm->model[CB_DIST_POST_WIDTH], w * s320);
        float sd = d * 1.41421356f * p->sigma_px / w;
        if (d > 0.0f) {
            sum_w += 1.0f / (sd * sd);
            sum_wd += d / (sd * sd);
        }
    }
    if (!(sum_w > 0.0f))
        return -1;
    struct cb_vec3 ray = cb_camera_ray(cam, mu, mv);
    float n = sqrtf(ray.x * ray.x + ray.y * ray.y);
    if (n < 1e-6f)
        return -1;
    *dist_cam = sum_wd / sum_w;
    *pos = cb_vec2_make(c->x + *dist_cam * ray.x / n, c->y + *dist_cam * ray.y / n);
    return 0;
}

/* Fills percept o for bar b of goal g (0 blue, 1 yellow) on side left at
 * ground position pos with confidence conf. */
static void fill_percept(struct cb_post_percept *o, int g, int left, const struct cb_goal_bar *b, struct cb_vec2 pos,
                         float conf)
{
    o->id = g ? (left ? CB_POST_YELLOW_LEFT : CB_POST_YELLOW_RIGHT) : (left ? CB_POST_BLUE_LEFT : CB_POST_BLUE_RIGHT);
    o->bearing = atan2f(pos.y, pos.x);
    o->dist = sqrtf(pos.x * pos.x + pos.y * pos.y);
    o->confidence = conf;
    o->foot_visible = (uint8_t)b->foot_visible;
    float u0 = b->corners[0][0], u1 = u0, v0 = b->corners[0][1], v1 = v0;
    for (int k = 1; k < 4; k++) {
        u0 = fminf(u0, b->corners[k][0]);
        u1 = fmaxf(u1, b->corners[k][0]);
        v0 = fminf(v0, b->corners[k][1]);
        v1 = fmaxf(v1, b->corners[k][1]);
    }
    o->u0 = (int16_t)lrintf(u0);
    o->v0 = (int16_t)lrintf(v0);
    o->u1 = (int16_t)lrintf(u1);
    o->v1 = (int16_t)lrintf(v1);
}

int cb_goal_detect(const struct cb_goal_params *p, const struct cb_distance_params *dm, const struct cb_scan *scan,
                   const struct cb_camera *cam, const struct cb_image *image, const struct cb_colortable *t,
                   struct cb_goal_result *res, struct cb_post_percept *out, int max)
{
    struct cb_goal_result local;
    int n_out = 0;
    if (!res)
        res = &local;
    memset(res, 0, sizeof *res);
    for (int g = 0; g < 2; g++) {
        int cls = g ? CB_COLOR_YELLOW : CB_COLOR_BLUE;
        struct cb_goal_bar *bars = res->bars[g];
        int n = res->n_bars[g] = cb_goal_bar_candidates(p, scan, cam, image, t, cls, bars);
        int taken = -1;
        for (int k = 0; k < n; k++) {
            float dist_cam;
            bars[k].located = cb_goal_bar_locate(p, dm, cam, &bars[k], &dist_cam, &bars[k].pos) == 0;
        }
        /* The two goal-bar perceptors of this colour: left, then right. */
        for (int left = 1; left >= 0; left--) {
            int best = -1;
            float best_c = p->min_confidence;
            for (int k = 0; k < n; k++) {
                if (k == taken)
                    continue;
                float c = bars[k].fill * bars[k].clear * cb_goal_side_confidence(bars, n, k, left);
                if (c > best_c) {
                    best_c = c;
                    best = k;
                }
            }
            if (best < 0 || n_out >= max)
                continue;
            float dist_cam;
            struct cb_vec2 pos;
            if (cb_goal_bar_locate(p, dm, cam, &bars[best], &dist_cam, &pos) != 0)
                continue;
            taken = best;
            res->reported[g][best] = 1;
            res->side_reported[g][left] = 1;
            fill_percept(&out[n_out++], g, left, &bars[best], pos, best_c);
        }
    }
    return n_out;
}

/* Side (1 left, 0 right) of the post whose foot is at f from a penalty-area
 * side line (T at `at` on the goal line, its stem n into the field), -1 when
 * the geometry does not fit: the T 0.3 m beside the foot (0.18..0.45 m),
 * the robot (origin) on the stem's side. */
static int side_of_t(struct cb_vec2 f, struct cb_vec2 at, struct cb_vec2 n)
{
    float d = cb_vec2_dist(at, f);
    if (d < 0.18f || d > 0.45f || cb_vec2_dot(n, cb_vec2_scale(at, -1.0f)) <= 0.0f)
        return -1;
    struct cb_vec2 l = cb_vec2_make(n.y, -n.x); /* left, facing the goal (-n) */
    return cb_vec2_dot(cb_vec2_sub(at, f), l) > 0.0f;
}

/* Side (1 left, 0 right) of the post with foot f from the penalty area's
 * L corner at `at` with bisector b (unit): 0.6 m into the field and 0.3 m
 * outside the post, so 0.67 m from the foot (0.52..0.82), its bisector
 * pointing back towards the foot (within 37 deg); the L lies on the
 * bisector's right for the left post. -1 when the geometry does not fit. */
static int side_of_l(struct cb_vec2 f, struct cb_vec2 at, struct cb_vec2 b)
{
    struct cb_vec2 v = cb_vec2_sub(at, f);
    float d = cb_vec2_norm(v);
    if (d < 0.52f || d > 0.82f || cb_vec2_dot(v, b) > -0.8f * d)
        return -1;
    return cb_vec2_cross(b, v) < 0.0f;
}

int cb_goal_side_from_lines(struct cb_vec2 foot, const struct cb_percepts *pc)
{
    int votes[2] = {0, 0};
    for (int i = 0; i < pc->n_corners; i++) {
        const struct cb_corner_percept *c = &pc->corners[i];
        struct cb_vec2 dir = cb_vec2_make(cosf(c->orientation), sinf(c->orientation));
        int s = c->type == CB_CORNER_T ? side_of_t(foot, c->pos, dir) : side_of_l(foot, c->pos, dir);
        if (s >= 0)
            votes[s]++;
    }
    for (int i = 0; i < pc->n_lines; i++) {
        struct cb_vec2 a = pc->lines[i].p0, b = pc->lines[i].p1, ab = cb_vec2_sub(b, a);
        float len = cb_vec2_norm(ab);
        if (len < 0.15f)
            continue;
        struct cb_vec2 d = cb_vec2_scale(ab, 1.0f / len);
        float sf = cb_vec2_dot(cb_vec2_sub(foot, a), d);
        struct cb_vec2 at = cb_vec2_add(a, cb_vec2_scale(d, sf)); /* the foot's projection: where the T would be */
        float s0 = -sf, s1 = len - sf; /* the ends along d from there */
        float near = fabsf(s0) < fabsf(s1) ? s0 : s1, far = fabsf(s0) < fabsf(s1) ? s1 : s0;
        /* A penalty side line ends at the goal line (0.6 m long): it must
         * not straddle the T, and start near it. */
        if (s0 * s1 < 0.0f && fminf(fabsf(s0), fabsf(s1)) > 0.12f)
            continue;
        if (fabsf(near) > 0.25f || fabsf(far) > 0.9f)
            continue;
        int s = side_of_t(foot, at, cb_vec2_scale(d, far > 0.0f ? 1.0f : -1.0f));
        if (s < 0)
            continue;
        /* A seen goal line through the foot must be square to it. */
        int square = 1;
        for (int j = 0; j < pc->n_lines; j++) {
            struct cb_vec2 ga = pc->lines[j].p0, gd = cb_vec2_sub(pc->lines[j].p1, ga);
            float gl = cb_vec2_norm(gd);
            if (j == i || gl < 0.3f)
                continue;
            float off = fabsf(cb_vec2_cross(gd, cb_vec2_sub(foot, ga))) / gl;
            if (off < 0.1f && fabsf(cb_vec2_dot(gd, d)) / gl > 0.35f)
                square = 0;
        }
        if (square)
            votes[s]++;
    }
    if (votes[0] == votes[1])
        return -1;
    return votes[1] > votes[0];
}

int cb_goal_detect_line_sides(const struct cb_goal_params *p, const struct cb_distance_params *dm,
                              const struct cb_camera *cam, struct cb_goal_result *res, struct cb_percepts *pc)
{
    int added = 0;
    for (int g = 0; g < 2; g++)
        for (int k = 0; k < res->n_bars[g]; k++) {
            const struct cb_goal_bar *b = &res->bars[g][k];
            float c = b->fill * b->clear, dist_cam;
            struct cb_vec2 pos;
            if (res->reported[g][k] || !b->foot_visible || c <= p->min_confidence_lines || pc->n_posts >= CB_MAX_POSTS)
                continue;
            if (cb_goal_bar_locate(p, dm, cam, b, &dist_cam, &pos) != 0)
                continue;
            int left = cb_goal_side_from_lines(pos, pc);
            if (left < 0 || res->side_reported[g][left])
                continue;
            res->reported[g][k] = 1;
            res->side_reported[g][left] = 1;
            fill_percept(&pc->posts[pc->n_posts++], g, left, b, pos, c);
            added++;
        }
    return added;
}

int cb_goal_bar_feet(const struct cb_goal_params *p, const struct cb_distance_params *dm, const struct cb_camera *cam,
                     const struct cb_goal_result *res, struct cb_vec2 *feet, int max)
{
    int n = 0;
    for (int g = 0; g < 2; g++)
        for (int k = 0; k < res->n_bars[g] && n < max; k++) {
            const struct cb_goal_bar *b = &res->bars[g][k];
            float dist_cam;
            if (b->fill * b->clear >= 0.5f && cb_goal_bar_locate(p, dm, cam, b, &dist_cam, &feet[n]) == 0)
                n++;
        }
    return n;
}
