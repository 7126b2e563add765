/* The robot perceptor (cb/robot_percept.h). */
#include "cb/robot_percept.h"

#include <math.h>

#include "cb/camera_matrix.h"
#include "cb/color.h"
#include "cb/game.h"

void cb_robot_default_params(struct cb_robot_params *p)
{
    /* The simulator's robots: a band 0.044 m high centred 0.33 m up. */
    p->marker_height = 0.308f;
    p->cluster_dist = 0.3f;
    p->max_dist = 3.0f;
    p->min_lines = 3;
    p->marker_radius = 0.075f;
}

struct point {
    struct cb_vec2 q; /* m, robot frame */
    float dist;       /* m */
    float bearing;    /* rad */
};

struct cluster {
    struct cb_vec2 sum; /* m, of the points near its nearest */
    int n_sum;
    float near;         /* m, its nearest point's distance */
    float bearing;      /* rad, its nearest point's bearing */
    int lines;          /* all its points */
};

/* Whether image point (u, v) lies on one of the ball percepts (within 1.2
 * radii: the ball's shaded rim can take a red marker's class). */
static int on_ball(const struct cb_ball_percept *balls, int n_balls, float u, float v)
{
    for (int i = 0; i < n_balls; i++) {
        float du = u - (float)balls[i].u, dv = v - (float)balls[i].v, r = 1.2f * (float)balls[i].radius + 1.0f;
        if (du * du + dv * dv <= r * r)
            return 1;
    }
    return 0;
}

/* The lowest run of class cls on every scanline (-1: none), runs on a ball
 * percept left out. */
static void lowest_runs(const struct cb_scan *scan, int cls, int16_t *lowest, const struct cb_ball_percept *balls,
                        int n_balls)
{
    for (int i = 0; i < scan->n_lines; i++)
        lowest[i] = -1;
    for (int k = scan->first[cls]; k >= 0; k = scan->runs[k].next) {
        const struct cb_scan_run *r = &scan->runs[k];
        if (on_ball(balls, n_balls, 0.5f * (float)(r->u0 + r->u1), (float)r->v1))
            continue;
        if (r->line < scan->n_lines && (lowest[r->line] < 0 || r->v1 > scan->runs[lowest[r->line]].v1))
            lowest[r->line] = (int16_t)k;
    }
}

/* Insertion sort by distance (at most CB_MAX_SCANLINES points). */
static void sort_by_dist(struct point *pt, int n)
{
    for (int i = 1; i < n; i++) {
        struct point x = pt[i];
        int j = i;
        while (j > 0 && pt[j - 1].dist > x.dist) {
            pt[j] = pt[j - 1];
            j--;
        }
        pt[j] = x;
    }
}

/* Nearest first, a point joins the cluster whose direction it shares
 * (within cluster_dist across at the cluster's distance). Only points
 * within cluster_dist behind the nearest place the robot: a line that saw
 * only a shoulder marker, or a band cut by something in front, lands
 * farther away in the same direction and only counts as a line. */
static int cluster_points(const struct cb_robot_params *p, const struct point *pt, int n, struct cluster *c, int max)
{
    int n_c = 0;
    for (int i = 0; i < n; i++) {
        int k = 0;
        while (k < n_c && fabsf(cb_angle_diff(pt[i].bearing, c[k].bearing)) > atanf(p->cluster_dist / c[k].near))
            k++;
        if (k == n_c) {
            if (n_c >= max)
                continue;
            c[k].sum = cb_vec2_make(0.0f, 0.0f);
            c[k].n_sum = c[k].lines = 0;
            c[k].near = pt[i].dist > 0.05f ? pt[i].dist : 0.05f;
            c[k].bearing = pt[i].bearing;
            n_c++;
        }
        c[k].lines++;
        if (pt[i].dist <= c[k].near + p->cluster_dist) {
            c[k].sum = cb_vec2_add(c[k].sum, pt[i].q);
            c[k].n_sum++;
        }
    }
    return n_c;
}

/* Inserts r into out (n robots, nearest first, at most max); returns the new count. */
static int insert_nearest(struct cb_robot_percept *out, int n, int max, const struct cb_robot_percept *r)
{
    int at = n;
    while (at > 0 && out[at - 1].dist > r->dist)
        at--;
    if (at >= max)
        return n;
    for (int i = (n < max ? n : max - 1); i > at; i--)
        out[i] = out[i - 1];
    out[at] = *r;
    return n < max ? n + 1 : n;
}

static int detect_class(const struct cb_robot_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                        const struct cb_ball_percept *balls, int n_balls, int cls, int team,
                        struct cb_robot_percept *out, int n, int max)
{
    int16_t lowest[CB_MAX_SCANLINES];
    struct point pt[CB_MAX_SCANLINES];
    struct cluster c[CB_MAX_ROBOT_PERCEPTS];
    int n_pt = 0;
    lowest_runs(scan, cls, lowest, balls, n_balls);
    for (int i = 0; i < scan->n_lines; i++) {
        if (lowest[i] < 0)
            continue;
        const struct cb_scan_run *r = &scan->runs[lowest[i]];
        struct cb_vec3 g;
        /* The band's lower edge: the run's last sample and half a step on. */
        float v = (float)r->v1 + 0.5f * (float)r->step, u = 0.5f * (float)(r->u0 + r->u1);
        if (cb_camera_project_to_plane(cam, u, v, p->marker_height, &g) != 0)
            continue;
        struct point *q = &pt[n_pt];
        q->q = cb_vec2_make(g.x, g.y);
        q->dist = cb_vec2_norm(q->q);
        q->bearing = atan2f(g.y, g.x);
        if (q->dist <= p->max_dist)
            n_pt++;
    }
    sort_by_dist(pt, n_pt);
    int n_c = cluster_points(p, pt, n_pt, c, CB_MAX_ROBOT_PERCEPTS);
    for (int i = 0; i < n_c; i++) {
        if (c[i].lines < p->min_lines || c[i].n_sum == 0)
            continue;
        struct cb_robot_percept r;
        struct cb_vec2 front = cb_vec2_scale(c[i].sum, 1.0f / (float)c[i].n_sum);
        float d = cb_vec2_norm(front);
        /* The band's lowest edge seen is its front; the robot's centre lies
         * a band radius farther along the ray. */
        r.pos = d > 1e-6f ? cb_vec2_scale(front, (d + p->marker_radius) / d) : front;
        r.dist = cb_vec2_norm(r.pos);
        r.bearing = atan2f(r.pos.y, r.pos.x);
        r.team = team;
        r.lines = (int16_t)c[i].lines;
        n = insert_nearest(out, n, max, &r);
    }
    return n;
}

int cb_robot_detect(const struct cb_robot_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                    const struct cb_ball_percept *balls, int n_balls, struct cb_robot_percept *out, int max)
{
    if (!cam->valid || max <= 0)
        return 0;
    int n = detect_class(p, scan, cam, balls, n_balls, CB_COLOR_ROBOT_BLUE, CB_TEAM_BLUE, out, 0, max);
    return detect_class(p, scan, cam, balls, n_balls, CB_COLOR_RED, CB_TEAM_RED, out, n, max);
}
