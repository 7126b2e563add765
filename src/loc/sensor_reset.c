/* Sensor resetting: poses consistent with the current percepts (see the header). */
#include "cb/sensor_reset.h"

#include <math.h>
#include <string.h>

#include "cb/sloc.h"

static int is_post(int kind)
{
    return kind >= CB_OBJ_POST_BLUE_LEFT && kind <= CB_OBJ_POST_YELLOW_RIGHT;
}

/* The map position of a unique landmark kind; 0 when the map has none. */
static int unique_landmark(const struct cb_landmark_map *map, int kind, struct cb_vec2 *pos)
{
    for (int k = 0; k < map->n_landmarks; k++) {
        if (map->landmarks[k].kind == kind) {
            *pos = map->landmarks[k].pos;
            return 1;
        }
    }
    return 0;
}

/* Whether every two anchors are as far apart as their landmarks (within gate, m). */
static int anchors_agree(const struct cb_sensor_reset *r, float gate)
{
    for (int i = 0; i < r->n_anchors; i++)
        for (int j = i + 1; j < r->n_anchors; j++) {
            const struct cb_sensor_reset_anchor *a = &r->anchors[i], *b = &r->anchors[j];
            float seen = cb_vec2_dist(cb_vec2_polar(a->dist, a->bearing), cb_vec2_polar(b->dist, b->bearing));
            if (fabsf(seen - cb_vec2_dist(a->map, b->map)) > gate)
                return 0;
        }
    return 1;
}

int cb_sensor_reset_prepare(const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            const struct cb_sensor_reset_params *p, struct cb_sensor_reset *r)
{
    memset(r, 0, sizeof *r);
    for (int i = 0; i < obs->n && r->n_anchors < CB_SENSOR_RESET_MAX_ANCHORS; i++) {
        const struct cb_loc_obs *o = &obs->obs[i];
        struct cb_vec2 pos;
        if (o->age > p->max_age || !(is_post(o->kind) || o->kind == CB_OBJ_CIRCLE) || !unique_landmark(map, o->kind, &pos))
            continue;
        /* A far post's distance is too poor to place the robot by (its
         * bearing still counts in the weighting). */
        if (!(o->var_d > 0.0f) || o->var_d > p->max_sd_dist * p->max_sd_dist)
            continue;
        struct cb_sensor_reset_anchor *a = &r->anchors[r->n_anchors++];
        a->map = pos;
        a->dist = o->dist;
        a->bearing = o->bearing;
        a->sd_dist = sqrtf(o->var_d);
        a->sd_bearing = sqrtf(o->var_b);
        a->is_post = is_post(o->kind);
        r->n_posts += a->is_post;
    }
    if (r->n_posts > 0 && r->n_anchors >= 2 && anchors_agree(r, p->pair_gate)) {
        struct cb_sloc_pair pairs[CB_SENSOR_RESET_MAX_ANCHORS];
        for (int i = 0; i < r->n_anchors; i++) {
            const struct cb_sensor_reset_anchor *a = &r->anchors[i];
            pairs[i].robot = cb_vec2_polar(a->dist, a->bearing);
            pairs[i].map = a->map;
            pairs[i].w = 1.0f / (a->sd_dist * a->sd_dist + a->dist * a->dist * a->sd_bearing * a->sd_bearing);
        }
        float res = cb_sloc_align(pairs, r->n_anchors, &r->tri);
        r->triangulated = res >= 0.0f;
        r->tri_residual = res;
    }
    return r->n_posts;
}

static int inside(const float b[4], float x, float y)
{
    return x >= b[0] && x <= b[1] && y >= b[2] && y <= b[3];
}

/* A pose on the circle of one post: the robot at distance d from it in
 * direction phi (field frame), so it sees the post towards phi + pi. */
static struct cb_pose2d on_circle(const struct cb_sensor_reset_anchor *a, struct cb_rng *rng)
{
    float phi = cb_rng_range(rng, -CB_PI, CB_PI);
    float d = fmaxf(cb_rng_gaussian(rng, a->dist, a->sd_dist), 0.1f);
    float b = cb_rng_gaussian(rng, a->bearing, a->sd_bearing);
    return cb_pose2d_make(a->map.x + d * cosf(phi), a->map.y + d * sinf(phi),
                          cb_angle_normalize(phi + CB_PI - b));
}

int cb_sensor_reset_sample(const struct cb_sensor_reset *r, const struct cb_sensor_reset_params *p,
                           const float bounds[4], struct cb_rng *rng, struct cb_pose2d *out)
{
    if (r->n_posts <= 0)
        return -1;
    float sd_theta = p->sd_theta;
    if (r->triangulated) {
        float s = sqrtf(p->sd_xy * p->sd_xy + r->tri_residual * r->tri_residual);
        *out = cb_pose2d_make(cb_rng_gaussian(rng, r->tri.x, s), cb_rng_gaussian(rng, r->tri.y, s),
                              cb_angle_normalize(cb_rng_gaussian(rng, r->tri.theta, sd_theta)));
        return 0;
    }
    const struct cb_sensor_reset_anchor *a = NULL;
    for (int k = 0; k < r->n_anchors; k++)
        if (r->anchors[k].is_post && (!a || r->anchors[k].sd_dist < a->sd_dist))
            a = &r->anchors[k];
    if (!a)
        return -1; /* n_posts counts the posts among the anchors: not reached */
    struct cb_pose2d q = on_circle(a, rng);
    /* Most of a far post's circle lies off the field: a few tries find a part on it. */
    for (int tries = 0; tries < 8 && !inside(bounds, q.x, q.y); tries++)
        q = on_circle(a, rng);
    q.theta = cb_angle_normalize(cb_rng_gaussian(rng, q.theta, sd_theta));
    *out = q;
    return 0;
}
