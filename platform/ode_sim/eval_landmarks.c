#include "eval_landmarks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cb/camera_matrix.h"
#include "cb/world.h"

#define POST_MIN_PIXELS 20   /* a true post counts for recall with this many visible pixels */
#define POST_RANGE 4.0f      /* m */
#define LM_RANGE 2.5f        /* m, circle and corners */

void eval_landmarks_reset(struct eval_landmarks *a)
{
    memset(a, 0, sizeof *a);
}

static struct cb_vec3 to_robot(struct cb_pose2d pose, struct cb_vec3 w)
{
    float c = cosf(pose.theta), s = sinf(pose.theta), dx = w.x - pose.x, dy = w.y - pose.y;
    return cb_vec3_make(c * dx + s * dy, -s * dx + c * dy, w.z);
}

static float wrap_deg(float a)
{
    while (a > CB_PI)
        a -= 2.0f * CB_PI;
    while (a < -CB_PI)
        a += 2.0f * CB_PI;
    return fabsf(a) * (float)(180.0 / CB_PI);
}

static void add_err(struct eval_lm_count *k, float rel, float deg)
{
    int cap = (int)(sizeof k->dist_err / sizeof k->dist_err[0]);
    if (k->n_err >= cap)
        return;
    k->dist_err[k->n_err] = rel;
    k->bear_err[k->n_err] = deg;
    k->n_err++;
}

/* Image column of the true post's axis at row v, and its half width (px);
 * -1 when the post is not in front of the camera. */
static int post_column(const struct cb_camera *cam, struct cb_vec3 foot, struct cb_vec3 top, float v, float *u,
                       float *half)
{
    float uf, vf, ut, vt;
    if (cb_camera_project_point(cam, foot, &uf, &vf) != 0 || cb_camera_project_point(cam, top, &ut, &vt) != 0)
        return -1;
    *u = fabsf(vt - vf) > 1e-3f ? uf + (v - vf) * (ut - uf) / (vt - vf) : uf;
    struct cb_vec3 d = cb_vec3_sub(foot, cam->camera_to_robot.trans);
    *half = cam->focal_px * cb_field_2008.post_radius / fmaxf(cb_vec3_norm(d), 0.1f);
    return 0;
}

/* What a fair detector could see of a true post: its axis projected at 48
 * heights, each stretch of rows clipped to the image and its width clipped
 * to the image's columns. Fills the unoccluded in-image area (px), the
 * in-image rows, and the smallest fraction of the post's width inside the
 * image. Returns -1 when the post is not in front of the camera. */
struct post_view {
    float area, rows, width_frac, half, half_max; /* px^2, px, 0..1, px at the foot, px widest */
};

static int post_view(const struct cb_camera *cam, struct cb_vec3 foot, struct cb_vec3 top, struct post_view *pv)
{
    enum { N = 48 };
    float W = (float)cam->width, H = (float)cam->height, pu = 0.0f, pvv = 0.0f, ph = 0.0f;
    memset(pv, 0, sizeof *pv);
    pv->width_frac = 1.0f;
    for (int i = 0; i <= N; i++) {
        struct cb_vec3 p = cb_vec3_add(foot, cb_vec3_scale(cb_vec3_sub(top, foot), (float)i / (float)N));
        float u, v;
        if (cb_camera_project_point(cam, p, &u, &v) != 0)
            return -1;
        struct cb_vec3 d = cb_vec3_sub(p, cam->camera_to_robot.trans);
        float half = cam->focal_px * cb_field_2008.post_radius / fmaxf(cb_vec3_norm(d), 0.05f);
        if (i == 0)
            pv->half = half;
        pv->half_max = fmaxf(pv->half_max, half);
        if (i > 0) {
            float va = fminf(pvv, v), vb = fmaxf(pvv, v);
            float rows = fminf(vb, H) - fmaxf(va, 0.0f);
            float hm = 0.5f * (half + ph), um = 0.5f * (u + pu);
            float w = fminf(um + hm, W) - fmaxf(um - hm, 0.0f);
            if (rows > 0.0f && w > 0.0f) {
                pv->area += rows * w;
                pv->rows += rows;
                pv->width_frac = fminf(pv->width_frac, w / (2.0f * hm));
            }
        }
        pu = u, pvv = v, ph = half;
    }
    return 0;
}

/* The truth rule for a post "in view" (what recall counts): at least
 * POST_MIN_PIXELS unoccluded pixels; at least half of its unoccluded
 * in-image area really visible (not hidden behind a robot or the other
 * post); at least 2/3 of its width inside the image (not a sliver at the
 * side); at least 3 widths of rows inside the image (not a stub at the top
 * or bottom edge); and not touching the other post of its goal in the
 * image when that one is nearer (the two then make one blob of the goal
 * colour). */
static int post_fair(const struct cb_camera *cam, struct cb_pose2d pose, const struct render_object *t,
                     const struct render_object *other)
{
    struct post_view pv, po;
    if (!t || t->pixels < POST_MIN_PIXELS || post_view(cam, to_robot(pose, t->pos), to_robot(pose, t->pos2), &pv) != 0)
        return 0;
    if ((float)t->pixels < 0.5f * pv.area || pv.width_frac < 0.67f || pv.rows < 6.0f * pv.half)
        return 0;
    if (other && other->pixels > 0 && other->dist < t->dist &&
        post_view(cam, to_robot(pose, other->pos), to_robot(pose, other->pos2), &po) == 0) {
        for (float z = 0.0f; z <= 1.0f; z += 0.25f) {
            float v = 0.0f, ua, ha, ub, hb;
            struct cb_vec3 p = to_robot(pose, cb_vec3_add(t->pos, cb_vec3_scale(cb_vec3_sub(t->pos2, t->pos), z)));
            float pu;
            if (cb_camera_project_point(cam, p, &pu, &v) != 0)
                continue;
            if (post_column(cam, to_robot(pose, t->pos), to_robot(pose, t->pos2), v, &ua, &ha) != 0 ||
                post_column(cam, to_robot(pose, other->pos), to_robot(pose, other->pos2), v, &ub, &hb) != 0)
                continue;
            if (v >= 0.0f && v < (float)cam->height && fabsf(ua - ub) < ha + po.half_max + 2.0f)
                return 0;
        }
    }
    return 1;
}

/* 1 when the penalty area's T on the goal line beside true post t (0.3 m
 * outside it) is in the image unoccluded, with 0.3 m of its stem into the
 * field in the image too: the cue that tells a post's side from the lines. */
static int penalty_t_in_view(const struct render_frame *fr, struct cb_pose2d pose, const struct cb_camera *cam,
                             const struct render_object *t)
{
    float hw = 0.5f * cb_field_2008.penalty_width;
    for (int i = 0; i < fr->n_objects; i++) {
        const struct render_object *c = &fr->objects[i];
        if (c->type != RENDER_OBJ_CORNER_T || !c->visible || fabsf(c->pos.x - t->pos.x) > 0.01f ||
            fabsf(c->pos.y - (t->pos.y > 0.0f ? hw : -hw)) > 0.01f)
            continue;
        float u, v, sx = c->pos.x > 0.0f ? -1.0f : 1.0f;
        struct cb_vec3 s = cb_vec3_make(c->pos.x + 0.3f * sx, c->pos.y, 0.0f);
        return cb_camera_project_point(cam, to_robot(pose, s), &u, &v) == 0 && u >= 0.0f && v >= 0.0f &&
               u < (float)cam->width && v < (float)cam->height;
    }
    return 0;
}

/* 1 when the viewer stands behind goal `goal`'s line (0 blue at -x, 1
 * yellow at +x; the carpet reaches 0.2 m past it): the image then shows
 * that goal from behind, mirrored, and "left as seen facing the goal from
 * the field" is no property of the image. Its posts count neither as truth
 * nor as percepts (post_behind counts the percepts left out). */
static int behind_goal_line(struct cb_pose2d pose, int goal)
{
    float gx = 0.5f * cb_field_2008.length;
    return goal ? pose.x > gx : pose.x < -gx;
}


/* Debugging: which stage lost the missed true post t (goal colour cls):
 * how its truth pixels classify, the longest scan segment on it, and the
 * goal-bar candidates on it with their confidence squares. */
static void trace_miss(const struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                       const struct cb_camera *cam, const struct render_object *t, int id)
{
    int cls = id / 2 ? CB_COLOR_YELLOW : CB_COLOR_BLUE, n_true = 0, n_ok = 0, n_other[CB_COLOR_NUM] = {0};
    struct cb_vec3 foot = to_robot(pose, t->pos), top = to_robot(pose, t->pos2);
    for (int v = 0; v < fr->height; v++) {
        float u, half;
        if (post_column(cam, foot, top, (float)v, &u, &half) != 0)
            return;
        for (int iu = (int)floorf(u - half); iu <= (int)ceilf(u + half); iu++) {
            if (iu < 0 || iu >= fr->width || fr->classes[v * fr->width + iu] != cls)
                continue;
            int c = a->dbg_image && a->dbg_table ? cb_scan_classify_pixel(a->dbg_table, a->dbg_image, iu, v) : cls;
            n_true++;
            n_ok += c == cls;
            n_other[c]++;
        }
    }
    fprintf(stderr, "trace: frame post %d true_px=%d classified=%.2f (", id, n_true, n_true ? (double)n_ok / n_true : 0.0);
    for (int c = 0; c < CB_COLOR_NUM; c++)
        if (n_other[c] && c != cls)
            fprintf(stderr, " c%d=%d", c, n_other[c]);
    fprintf(stderr, " )");
    int bars = 0;
    if (a->dbg_goals) {
        const struct cb_goal_result *g = a->dbg_goals;
        for (int k = 0; k < g->n_bars[id / 2]; k++) {
            const struct cb_goal_bar *b = &g->bars[id / 2][k];
            float bu = 0.25f * (b->corners[0][0] + b->corners[1][0] + b->corners[2][0] + b->corners[3][0]);
            float bv = 0.25f * (b->corners[0][1] + b->corners[1][1] + b->corners[2][1] + b->corners[3][1]), u, half;
            if (post_column(cam, foot, top, bv, &u, &half) != 0 || fabsf(bu - u) > half + 3.0f)
                continue;
            bars++;
            fprintf(stderr, " bar%d q=[%.1f,%.1f] t=[%.1f,%.1f] top=%d foot=%d fill=%.2f clear=%.2f xl=%.2f xr=%.2f "
                            "L=%.2f R=%.2f rep=%d",
                    k, b->q0, b->q1, b->t0, b->t1, b->top_visible, b->foot_visible, b->fill, b->clear, b->xbar_left,
                    b->xbar_right, cb_goal_side_confidence(g->bars[id / 2], g->n_bars[id / 2], k, 1),
                    cb_goal_side_confidence(g->bars[id / 2], g->n_bars[id / 2], k, 0), g->reported[id / 2][k]);
        }
    }
    fprintf(stderr, " nbars_on=%d\n", bars);
}

static void posts(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                  const struct cb_camera *cam, const struct cb_percepts *pc)
{
    const struct render_object *truth[CB_POST_ID_NUM] = {0};
    for (int i = 0; i < fr->n_objects; i++)
        if (fr->objects[i].type == RENDER_OBJ_POST && fr->objects[i].kind >= 0 && fr->objects[i].kind < CB_POST_ID_NUM)
            truth[fr->objects[i].kind] = &fr->objects[i];
    int found[CB_POST_ID_NUM] = {0};
    for (int i = 0; i < pc->n_posts; i++) {
        const struct cb_post_percept *p = &pc->posts[i];
        if (p->id < 0 || p->id >= CB_POST_ID_NUM)
            continue;
        struct eval_lm_count *k = &a->post[p->id];
        k->percepts++;
        float uc = 0.5f * (float)(p->u0 + p->u1), vc = 0.5f * (float)(p->v0 + p->v1);
        int goal = p->id / 2, match = -1;
        float best = 1e9f;
        if (behind_goal_line(pose, goal)) {
            k->percepts--;
            a->post_behind++;
            continue;
        }
        for (int side = 0; side < 2; side++) {
            const struct render_object *t = truth[goal * 2 + side];
            float u, half;
            if (!t || !t->visible)
                continue;
            if (post_column(cam, to_robot(pose, t->pos), to_robot(pose, t->pos2), vc, &u, &half) != 0)
                continue;
            /* Seen along the goal line both posts share a column: the one
             * at the percept's distance. */
            float e = fabsf(p->dist - t->dist);
            if (fabsf(uc - u) <= half + 3.0f && e < best)
                match = goal * 2 + side, best = e;
        }
        if (match < 0) {
            if (getenv("EVAL_DEBUG"))
                fprintf(stderr, "debug: frame %u post percept id=%d unmatched box=%d,%d,%d,%d\n", pc->frame, p->id,
                        p->u0, p->v0, p->u1, p->v1);
            continue;
        }
        a->post_matched++;
        if (match != p->id) {
            if (getenv("EVAL_DEBUG"))
                fprintf(stderr, "debug: frame %u post percept id=%d wrong side conf=%.2f foot=%d pose=%.2f,%.2f,%.2f\n",
                        pc->frame, p->id, p->confidence, p->foot_visible, pose.x, pose.y, pose.theta);
            a->post_wrong_side++;
            continue;
        }
        k->tp++;
        found[p->id] = 1;
        struct cb_vec3 r = to_robot(pose, truth[match]->pos);
        float td = sqrtf(r.x * r.x + r.y * r.y), tb = atan2f(r.y, r.x);
        if (td <= POST_RANGE)
            add_err(k, fabsf(p->dist - td) / td, wrap_deg(p->bearing - tb));
    }
    for (int id = 0; id < CB_POST_ID_NUM; id++) {
        const struct render_object *t = truth[id], *o = truth[id ^ 1];
        if (behind_goal_line(pose, id / 2) || !post_fair(cam, pose, t, o))
            continue;
        struct cb_vec3 r = to_robot(pose, t->pos);
        if (sqrtf(r.x * r.x + r.y * r.y) > POST_RANGE)
            continue;
        struct eval_lm_count *k = &a->post[id];
        k->in_view++;
        k->found += found[id];
        /* The crossbar cue: the top in the image and the bar 0.2 m beside
         * it (towards the other post) too. */
        float ut, vt, ub, vb;
        struct cb_vec3 bar = cb_vec3_add(t->pos2, cb_vec3_scale(cb_vec3_sub(o ? o->pos2 : t->pos2, t->pos2), 0.2f / 1.4f));
        int top_in = cb_camera_project_point(cam, to_robot(pose, t->pos2), &ut, &vt) == 0 && ut >= 0.0f &&
                     vt >= 2.0f && ut < (float)cam->width && vt < (float)cam->height &&
                     cb_camera_project_point(cam, to_robot(pose, bar), &ub, &vb) == 0 && ub >= 0.0f && vb >= 0.0f &&
                     ub < (float)cam->width && vb < (float)cam->height;
        int pen = penalty_t_in_view(fr, pose, cam, t);
        if (top_in || post_fair(cam, pose, o, t) || pen) {
            k->decidable++;
            if (getenv("EVAL_DEBUG") && !found[id])
                fprintf(stderr, "debug: frame %u post %d missed: pixels=%d dist=%.2f u=%.1f v=%.1f top_in=%d pen=%d\n",
                        pc->frame, id, t->pixels, sqrtf(r.x * r.x + r.y * r.y), t->u, t->v, top_in, pen);
            if (getenv("EVAL_DEBUG") && !found[id])
                trace_miss(a, fr, pose, cam, t, id);
            k->decidable_found += found[id];
        } else if (getenv("EVAL_DEBUG") && found[id])
            fprintf(stderr, "debug: frame %u post %d found though undecidable\n", pc->frame, id);
    }
}

static struct cb_vec2 xy(struct cb_vec3 p)
{
    return cb_vec2_make(p.x, p.y);
}

/* Undirected angle (deg) between directions a and b. */
static float line_angle(struct cb_vec2 a, struct cb_vec2 b)
{
    float d = fabsf(cb_vec2_dot(a, b)) / fmaxf(cb_vec2_norm(a) * cb_vec2_norm(b), 1e-9f);
    return acosf(fminf(d, 1.0f)) * (float)(180.0 / CB_PI);
}

/* 1 when percept segment (p0, p1) lies on the true segment (a, b): within
 * 10 deg, its middle within 0.15 m of the line and inside the segment
 * (0.2 m margin). */
static int on_line(struct cb_vec2 p0, struct cb_vec2 p1, struct cb_vec2 a, struct cb_vec2 b, float *angle)
{
    struct cb_vec2 d = cb_vec2_sub(b, a), m = cb_vec2_scale(cb_vec2_add(p0, p1), 0.5f);
    float len = cb_vec2_norm(d);
    if (len < 1e-3f)
        return 0;
    struct cb_vec2 q = cb_vec2_sub(m, a);
    float s = cb_vec2_dot(q, d) / len, off = fabsf(cb_vec2_cross(d, q)) / len;
    *angle = line_angle(cb_vec2_sub(p1, p0), d);
    return *angle < 10.0f && off < 0.15f && s > -0.2f && s < len + 0.2f;
}

static void lines(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                  const struct cb_percepts *pc)
{
    int found[RENDER_MAX_OBJECTS] = {0};
    for (int i = 0; i < pc->n_lines; i++) {
        const struct cb_line_percept *l = &pc->lines[i];
        int hit = 0;
        float best = 90.0f;
        a->line.percepts++;
        for (int k = 0; k < fr->n_objects; k++) {
            const struct render_object *o = &fr->objects[k];
            float ang;
            if (o->type != RENDER_OBJ_LINE)
                continue;
            if (on_line(l->p0, l->p1, xy(to_robot(pose, o->pos)), xy(to_robot(pose, o->pos2)), &ang)) {
                hit = 1;
                found[k] = 1;
                best = fminf(best, ang);
            }
        }
        a->line.tp += hit;
        if (hit && a->line_angle_n < (int)(sizeof a->line_angle_err / sizeof a->line_angle_err[0]))
            a->line_angle_err[a->line_angle_n++] = best;
    }
    for (int k = 0; k < fr->n_objects; k++) {
        const struct render_object *o = &fr->objects[k];
        if (o->type != RENDER_OBJ_LINE || o->pixels < 6 || o->dist > 3.0f)
            continue;
        a->line.in_view++;
        a->line.found += found[k];
    }
}

#define CORNER_ARM_M 0.2f /* m along each arm that must be in view */

/* 1 when the point 0.2 m along every arm of the true corner at c (world)
 * shows white in the truth classes within 1 px, inside the image: a fair
 * detector needs a piece of each line near the corner, and a corner whose
 * arm is out of the image or behind a robot has lost its shape (an L with
 * one arm is a line's end, a T without its stem a line). */
static int corner_arms_seen(const struct render_frame *fr, struct cb_pose2d pose, const struct cb_camera *cam,
                            struct cb_vec3 c)
{
    const struct cb_field *f = &cb_field_2008;
    struct cb_vec2 x = cb_vec2_make(c.x, c.y);
    int arms = 0;
    for (int i = 0; i < f->n_lines; i++) {
        struct cb_vec2 a = cb_vec2_make(f->lines[i].a.x, f->lines[i].a.y), b = cb_vec2_make(f->lines[i].b.x, f->lines[i].b.y);
        struct cb_vec2 d = cb_vec2_sub(b, a);
        float len = cb_vec2_norm(d), s = cb_vec2_dot(cb_vec2_sub(x, a), d) / fmaxf(len, 1e-6f);
        if (len < 1e-3f || fabsf(cb_vec2_cross(d, cb_vec2_sub(x, a))) / len > 0.01f || s < -0.01f || s > len + 0.01f)
            continue;
        for (int end = 0; end < 2; end++) {
            float room = end ? len - s : s;
            if (room < CORNER_ARM_M)
                continue;
            struct cb_vec2 q = cb_vec2_add(x, cb_vec2_scale(d, (end ? 1.0f : -1.0f) * CORNER_ARM_M / len));
            float u, v;
            if (cb_camera_project_point(cam, to_robot(pose, cb_vec3_make(q.x, q.y, 0.0f)), &u, &v) != 0)
                return 0;
            int iu = (int)lrintf(u), iv = (int)lrintf(v), white = 0;
            if (iu < 1 || iv < 1 || iu >= fr->width - 1 || iv >= fr->height - 1)
                return 0;
            for (int dv = -1; dv <= 1; dv++)
                for (int du = -1; du <= 1; du++)
                    white |= fr->classes[(iv + dv) * fr->width + iu + du] == CB_COLOR_WHITE;
            if (!white)
                return 0;
            arms++;
        }
    }
    return arms >= 2;
}

static void circle_corners(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                           const struct cb_camera *cam, const struct cb_percepts *pc)
{
    for (int k = 0; k < fr->n_objects; k++) {
        const struct render_object *o = &fr->objects[k];
        if (o->type != RENDER_OBJ_CIRCLE)
            continue;
        struct cb_vec2 t = xy(to_robot(pose, o->pos));
        float td = cb_vec2_norm(t);
        int match = pc->circle_seen && cb_vec2_dist(pc->circle.centre, t) < 0.3f;
        if (pc->circle_seen && !match && getenv("EVAL_DEBUG"))
            fprintf(stderr, "debug: frame %u false circle at (%.2f, %.2f), true (%.2f, %.2f)\n", pc->frame,
                    pc->circle.centre.x, pc->circle.centre.y, t.x, t.y);
        if (pc->circle_seen) {
            a->circle.percepts++;
            a->circle.tp += match;
            if (match && td <= LM_RANGE)
                add_err(&a->circle, fabsf(cb_vec2_norm(pc->circle.centre) - td) / fmaxf(td, 0.1f),
                        wrap_deg(cb_vec2_angle(pc->circle.centre) - cb_vec2_angle(t)));
        }
        if (o->pixels >= 8 && td <= LM_RANGE) {
            if (getenv("EVAL_DEBUG") && !match)
                fprintf(stderr, "debug: frame %u circle missed: samples=%d dist=%.2f\n", pc->frame, o->pixels, td);
            a->circle.in_view++;
            a->circle.found += match;
        }
    }
    int found[RENDER_MAX_OBJECTS] = {0};
    for (int i = 0; i < pc->n_corners; i++) {
        const struct cb_corner_percept *c = &pc->corners[i];
        int type = c->type == CB_CORNER_T ? RENDER_OBJ_CORNER_T : RENDER_OBJ_CORNER_L, hit = -1;
        struct eval_lm_count *k = &a->corner[c->type == CB_CORNER_T];
        k->percepts++;
        for (int j = 0; j < fr->n_objects; j++) {
            const struct render_object *o = &fr->objects[j];
            if (o->type == type && cb_vec2_dist(c->pos, xy(to_robot(pose, o->pos))) < 0.3f)
                hit = j;
        }
        if (hit < 0) {
            if (getenv("EVAL_DEBUG")) {
                float nd = 1e9f;
                int nt = -1;
                for (int j = 0; j < fr->n_objects; j++) {
                    const struct render_object *o = &fr->objects[j];
                    if (o->type != RENDER_OBJ_CORNER_L && o->type != RENDER_OBJ_CORNER_T)
                        continue;
                    float d = cb_vec2_dist(c->pos, xy(to_robot(pose, o->pos)));
                    if (d < nd)
                        nd = d, nt = o->type == RENDER_OBJ_CORNER_T;
                }
                fprintf(stderr, "debug: frame %u false corner type=%d at (%.2f, %.2f) nearest true type=%d %.2f m\n",
                        pc->frame, c->type, c->pos.x, c->pos.y, nt, nd);
            }
            continue;
        }
        k->tp++;
        found[hit] = 1;
        struct cb_vec2 t = xy(to_robot(pose, fr->objects[hit].pos));
        float td = cb_vec2_norm(t);
        if (td <= LM_RANGE)
            add_err(k, fabsf(cb_vec2_norm(c->pos) - td) / fmaxf(td, 0.1f), wrap_deg(cb_vec2_angle(c->pos) - cb_vec2_angle(t)));
    }
    for (int j = 0; j < fr->n_objects; j++) {
        const struct render_object *o = &fr->objects[j];
        if ((o->type != RENDER_OBJ_CORNER_L && o->type != RENDER_OBJ_CORNER_T) || !o->visible)
            continue;
        if (!corner_arms_seen(fr, pose, cam, o->pos))
            continue;
        if (cb_vec2_norm(xy(to_robot(pose, o->pos))) > LM_RANGE)
            continue;
        struct eval_lm_count *k = &a->corner[o->type == RENDER_OBJ_CORNER_T];
        if (getenv("EVAL_DEBUG") && !found[j]) {
            /* Which stage lost it: lines through the corner seen (within
             * 0.1 m of it, their nearest point within 0.25 m), directions. */
            struct cb_vec2 t = xy(to_robot(pose, o->pos));
            int near_lines = 0;
            float dirs[4] = {0};
            for (int i = 0; i < pc->n_lines; i++) {
                struct cb_vec2 p0 = pc->lines[i].p0, p1 = pc->lines[i].p1, d = cb_vec2_sub(p1, p0);
                float len = cb_vec2_norm(d);
                if (len < 1e-3f)
                    continue;
                float s = cb_vec2_dot(cb_vec2_sub(t, p0), d) / len, off = fabsf(cb_vec2_cross(d, cb_vec2_sub(t, p0))) / len;
                float gap = s < 0.0f ? -s : (s > len ? s - len : 0.0f);
                if (off < 0.1f && gap < 0.25f && near_lines < 4)
                    dirs[near_lines++] = atan2f(d.y, d.x) * 57.3f;
            }
            fprintf(stderr, "debug: frame %u corner type=%d missed at u=%.0f v=%.0f dist=%.2f circle=%d lines_near=%d dirs=%.0f,%.0f,%.0f\n",
                    pc->frame, o->type == RENDER_OBJ_CORNER_T, o->u, o->v, o->dist, pc->circle_seen, near_lines, dirs[0], dirs[1], dirs[2]);
        }
        k->in_view++;
        k->found += found[j];
    }
}

/* True free runs along the opponent (yellow) goal's line, from the truth
 * classes: columns whose +-2 rows around the line between the projected
 * post feet are carpet, line or goal colour. Fills the bearing intervals
 * [lo, hi] (rad) of runs at least 0.2 m wide; returns how many, or -1 when
 * the robot does not face the goal (a foot outside the image). */
static int true_gaps(const struct render_frame *fr, struct cb_pose2d pose, const struct cb_camera *cam, float *lo,
                     float *hi, int max)
{
    const struct render_object *l = NULL, *r = NULL;
    for (int i = 0; i < fr->n_objects; i++) {
        if (fr->objects[i].type != RENDER_OBJ_POST)
            continue;
        if (fr->objects[i].kind == CB_OBJ_POST_YELLOW_LEFT)
            l = &fr->objects[i];
        if (fr->objects[i].kind == CB_OBJ_POST_YELLOW_RIGHT)
            r = &fr->objects[i];
    }
    float lu, lv, ru, rv;
    if (!l || !r || !l->visible || !r->visible || cb_camera_project_point(cam, to_robot(pose, l->pos), &lu, &lv) ||
        cb_camera_project_point(cam, to_robot(pose, r->pos), &ru, &rv))
        return -1;
    if (lu < 0 || ru >= (float)fr->width || lv < 0 || rv < 0 || lv >= (float)fr->height || rv >= (float)fr->height ||
        ru - lu < 4.0f)
        return -1;
    int n = 0, run = 0;
    float half = cam->focal_px * 0.05f / fmaxf(l->dist, 0.1f) + 1.0f, half_r = cam->focal_px * 0.05f / fmaxf(r->dist, 0.1f) + 1.0f;
    int u0 = (int)ceilf(lu + half), u1 = (int)floorf(ru - half_r);
    for (int u = u0; u <= u1 + 1; u++) {
        int free_col = 0;
        if (u <= u1) {
            float v = lv + (rv - lv) * ((float)u - lu) / (ru - lu);
            free_col = 1;
            for (int dv = -2; dv <= 2; dv++) {
                int iv = (int)lrintf(v) + dv;
                if (iv < 0 || iv >= fr->height)
                    continue;
                int c = fr->classes[iv * fr->width + u];
                free_col &= c == CB_COLOR_GREEN || c == CB_COLOR_WHITE || c == CB_COLOR_YELLOW;
            }
        }
        if (free_col) {
            run++;
            continue;
        }
        if (run > 0 && n < max) {
            float a = (float)(u - run), b = (float)(u - 1);
            struct cb_vec3 ga, gb;
            float va = lv + (rv - lv) * (a - lu) / (ru - lu), vb = lv + (rv - lv) * (b - lu) / (ru - lu);
            if (cb_camera_project_to_plane(cam, a, va, 0.0f, &ga) == 0 &&
                cb_camera_project_to_plane(cam, b, vb, 0.0f, &gb) == 0 &&
                cb_vec2_dist(xy(ga), xy(gb)) >= 0.2f) {
                hi[n] = atan2f(ga.y, ga.x);
                lo[n] = atan2f(gb.y, gb.x);
                n++;
            }
        }
        run = 0;
    }
    return n;
}

static void goal_target(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                        const struct cb_camera *cam, const struct cb_percepts *pc)
{
    float lo[16], hi[16];
    int n = true_gaps(fr, pose, cam, lo, hi, 16);
    if (pc->goal_target_known) {
        float c = 0.5f * (pc->goal_target.bearing_left + pc->goal_target.bearing_right);
        int ok = 0;
        for (int i = 0; i < n; i++)
            ok |= c >= lo[i] && c <= hi[i];
        a->target.percepts++;
        a->target.tp += ok;
    }
    if (n > 0) {
        a->target.in_view++;
        a->target.found += pc->goal_target_known;
    }
}

void eval_landmarks_frame(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                          const struct cb_camera *cam, const struct cb_percepts *pc)
{
    if (!cam->valid)
        return;
    posts(a, fr, pose, cam, pc);
    lines(a, fr, pose, pc);
    circle_corners(a, fr, pose, cam, pc);
    goal_target(a, fr, pose, cam, pc);
}

static int cmp_float(const void *x, const void *y)
{
    float p = *(const float *)x, q = *(const float *)y;
    return (p > q) - (p < q);
}

static float median(float *v, int n)
{
    if (n == 0)
        return 0.0f;
    qsort(v, (size_t)n, sizeof *v, cmp_float);
    return v[(n - 1) / 2];
}

static double ratio(int a, int b)
{
    return b ? (double)a / (double)b : 0.0;
}

/* Prints one object's line. recall_decidable: for posts, over the true
 * ones whose side the image can tell (top in the image or the goal's other
 * post in view); every other object is decidable when in view. */
static void print_count(const char *name, struct eval_lm_count *k, float range, int is_post)
{
    if (!is_post) {
        k->decidable = k->in_view;
        k->decidable_found = k->found;
    }
    printf("vision: object=%s percepts=%d true=%d in_view=%d range_m=%.1f precision=%.4f recall=%.4f "
           "recall_decidable=%.4f dist_rel_med=%.4f bearing_deg_med=%.3f\n",
           name, k->percepts, k->tp, k->in_view, range, k->percepts ? ratio(k->tp, k->percepts) : 1.0,
           ratio(k->found, k->in_view), ratio(k->decidable_found, k->decidable), median(k->dist_err, k->n_err),
           median(k->bear_err, k->n_err));
}

void eval_landmarks_print(struct eval_landmarks *a)
{
    static const char *const post_names[CB_POST_ID_NUM] = {"post_blue_left", "post_blue_right", "post_yellow_left",
                                                          "post_yellow_right"};
    struct eval_lm_count all;
    memset(&all, 0, sizeof all);
    for (int id = 0; id < CB_POST_ID_NUM; id++) {
        struct eval_lm_count *k = &a->post[id];
        for (int i = 0; i < k->n_err; i++)
            add_err(&all, k->dist_err[i], k->bear_err[i]);
        print_count(post_names[id], k, POST_RANGE, 1);
    }
    print_count("circle", &a->circle, LM_RANGE, 0);
    print_count("corner_l", &a->corner[0], LM_RANGE, 0);
    print_count("corner_t", &a->corner[1], LM_RANGE, 0);
    print_count("goal_target", &a->target, 0.0f, 0);
    printf("vision: object=line percepts=%d true=%d in_view=%d precision=%.4f recall_3m=%.4f angle_deg_med=%.3f\n",
           a->line.percepts, a->line.tp, a->line.in_view, a->line.percepts ? ratio(a->line.tp, a->line.percepts) : 1.0,
           ratio(a->line.found, a->line.in_view), median(a->line_angle_err, a->line_angle_n));
    printf("vision: object=post matched=%d behind_goal_line=%d identity_error=%.4f dist_rel_med=%.4f "
           "bearing_deg_med=%.3f\n",
           a->post_matched, a->post_behind, ratio(a->post_wrong_side, a->post_matched), median(all.dist_err, all.n_err),
           median(all.bear_err, all.n_err));
}

void eval_landmarks_debug(const struct render_frame *fr, const struct cb_camera *cam, const struct cb_goal_result *g,
                          const struct cb_percepts *pc, const struct cb_image *img, const struct cb_colortable *t,
                          const char *path)
{
    static uint8_t rgb[RENDER_MAX_PIXELS * 3], cls[RENDER_MAX_PIXELS];
    for (int i = 0; i < fr->width * fr->height; i++)
        cls[i] = img && t ? (uint8_t)cb_scan_classify_pixel(t, img, i % fr->width, i / fr->width) : fr->classes[i];
    render_classes_to_rgb(cls, fr->width, fr->height, rgb);
    for (int i = 0; i < pc->n_lines; i++) {
        fprintf(stderr, "debug: line %d (%.2f,%.2f)-(%.2f,%.2f)\n", i, pc->lines[i].p0.x, pc->lines[i].p0.y,
                pc->lines[i].p1.x, pc->lines[i].p1.y);
        for (int s = 0; s <= 200; s++) {
            float f = (float)s / 200.0f, u, v;
            struct cb_vec3 q = cb_vec3_make(pc->lines[i].p0.x + f * (pc->lines[i].p1.x - pc->lines[i].p0.x),
                                            pc->lines[i].p0.y + f * (pc->lines[i].p1.y - pc->lines[i].p0.y), 0.0f);
            if (cb_camera_project_point(cam, q, &u, &v) != 0)
                continue;
            int iu = (int)u, iv = (int)v;
            if (iu >= 0 && iv >= 0 && iu < fr->width && iv < fr->height) {
                uint8_t *px = rgb + 3 * (iv * fr->width + iu);
                px[0] = (uint8_t)(40 * i), px[1] = 0, px[2] = 255;
            }
        }
    }
    for (int i = 0; i < pc->n_corners; i++)
        fprintf(stderr, "debug: corner type=%d (%.2f,%.2f)\n", pc->corners[i].type, pc->corners[i].pos.x,
                pc->corners[i].pos.y);
    if (pc->circle_seen)
        fprintf(stderr, "debug: circle (%.2f,%.2f)\n", pc->circle.centre.x, pc->circle.centre.y);
    for (int c = 0; c < 2; c++)
        for (int k = 0; k < g->n_bars[c]; k++) {
            const struct cb_goal_bar *b = &g->bars[c][k];
            fprintf(stderr, "debug: bar cls=%d k=%d q=[%.1f,%.1f] t=[%.1f,%.1f] o=(%.1f,%.1f) top=%d foot=%d fill=%.2f "
                            "clear=%.2f xl=%.2f xr=%.2f L=%.2f R=%.2f\n",
                    b->cls, k, b->q0, b->q1, b->t0, b->t1, b->ou, b->ov, b->top_visible, b->foot_visible, b->fill,
                    b->clear, b->xbar_left, b->xbar_right, cb_goal_side_confidence(g->bars[c], g->n_bars[c], k, 1),
                    cb_goal_side_confidence(g->bars[c], g->n_bars[c], k, 0));
            for (int e = 0; e < 4; e++) {
                const float *p0 = b->corners[e], *p1 = b->corners[(e + 1) & 3];
                for (int s = 0; s <= 100; s++) {
                    int u = (int)lrintf(p0[0] + (p1[0] - p0[0]) * (float)s / 100.0f);
                    int v = (int)lrintf(p0[1] + (p1[1] - p0[1]) * (float)s / 100.0f);
                    if (u >= 0 && v >= 0 && u < fr->width && v < fr->height) {
                        uint8_t *q = rgb + 3 * (v * fr->width + u);
                        q[0] = 255, q[1] = 0, q[2] = (uint8_t)(k * 120);
                    }
                }
            }
        }
    for (int i = 0; i < pc->n_posts; i++)
        fprintf(stderr, "debug: post id=%d dist=%.2f bearing=%.3f conf=%.2f foot=%d box=%d,%d,%d,%d\n", pc->posts[i].id,
                pc->posts[i].dist, pc->posts[i].bearing, pc->posts[i].confidence, pc->posts[i].foot_visible,
                pc->posts[i].u0, pc->posts[i].v0, pc->posts[i].u1, pc->posts[i].v1);
    render_write_png(path, rgb, fr->width, fr->height);
}

int eval_landmarks_distance_pairs(const struct render_frame *fr, struct cb_pose2d pose, const struct cb_camera *cam,
                                  const struct cb_goal_result *g, const struct cb_percepts *pc,
                                  struct eval_distance_pairs *out)
{
    int added = 0;
    float s320 = 320.0f / (float)cam->width;
    for (int c = 0; c < 2; c++)
        for (int k = 0; k < g->n_bars[c]; k++) {
            const struct cb_goal_bar *b = &g->bars[c][k];
            float uc = 0.25f * (b->corners[0][0] + b->corners[1][0] + b->corners[2][0] + b->corners[3][0]);
            float vc = 0.25f * (b->corners[0][1] + b->corners[1][1] + b->corners[2][1] + b->corners[3][1]);
            const struct render_object *hit = NULL;
            int n_hit = 0;
            for (int i = 0; i < fr->n_objects; i++) {
                const struct render_object *t = &fr->objects[i];
                float u, half;
                if (t->type != RENDER_OBJ_POST || !t->visible || t->kind / 2 != c)
                    continue;
                if (post_column(cam, to_robot(pose, t->pos), to_robot(pose, t->pos2), vc, &u, &half) != 0)
                    continue;
                if (fabsf(uc - u) <= half + 2.0f)
                    hit = t, n_hit++;
            }
            if (n_hit != 1 || b->fill < 0.8f || b->clear < 0.8f)
                continue;
            float w = (b->q1 - b->q0 + 1.0f) * s320, h = (b->t1 - b->t0 + 1.0f) * s320;
            /* Only a bar seen whole across (not cut by the image's sides) measures the width. */
            if (b->corners[0][0] > 1.0f && b->corners[1][0] < (float)cam->width - 2.0f &&
                out->n[CB_DIST_POST_WIDTH] < EVAL_MAX_PAIRS) {
                out->x[CB_DIST_POST_WIDTH][out->n[CB_DIST_POST_WIDTH]] = w;
                out->y[CB_DIST_POST_WIDTH][out->n[CB_DIST_POST_WIDTH]++] = hit->dist;
                added++;
            }
            if (b->top_visible && b->foot_visible && out->n[CB_DIST_POST_HEIGHT] < EVAL_MAX_PAIRS) {
                out->x[CB_DIST_POST_HEIGHT][out->n[CB_DIST_POST_HEIGHT]] = h;
                out->y[CB_DIST_POST_HEIGHT][out->n[CB_DIST_POST_HEIGHT]++] = hit->dist;
                added++;
            }
        }
    for (int i = 0; i < fr->n_objects; i++) {
        const struct render_object *t = &fr->objects[i];
        if (t->type != RENDER_OBJ_BALL || !t->visible || !t->in_front)
            continue;
        for (int k = 0; k < pc->n_balls; k++) {
            const struct cb_ball_percept *bp = &pc->balls[k];
            float du = (float)bp->u - (t->u - 0.5f), dv = (float)bp->v - (t->v - 0.5f), tol = fmaxf(t->radius_px, 3.0f);
            if (du * du + dv * dv > tol * tol || bp->radius <= 0 || out->n[CB_DIST_BALL_RADIUS] >= EVAL_MAX_PAIRS)
                continue;
            out->x[CB_DIST_BALL_RADIUS][out->n[CB_DIST_BALL_RADIUS]] = (float)bp->radius * s320;
            out->y[CB_DIST_BALL_RADIUS][out->n[CB_DIST_BALL_RADIUS]++] = t->dist;
            added++;
            break;
        }
    }
    return added;
}
