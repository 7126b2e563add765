/* Synthetic localization input for the loc tests and bench/bench_loc.c:
 * world estimates and percepts generated from a known true pose and the
 * landmark map with noise, and a scenario (random waypoints, scanning head,
 * noisy odometry, a kidnap at half time) run through the real world model.
 * Header-only: every program that includes it gets its own copy. */
#ifndef LOC_SYNTH_H
#define LOC_SYNTH_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cb/field.h"
#include "cb/geometry.h"
#include "cb/loc.h"
#include "cb/percepts.h"
#include "cb/rng.h"
#include "cb/world_model.h"

struct loc_synth_params {
    float fov;          /* rad, half angle of the camera's view around the head direction */
    float max_dist;     /* m, farthest line feature (corners, circle) seen */
    float max_post;     /* m, farthest post seen */
    float sd_dist_rel;  /* distance noise, fraction of the distance */
    float sd_bearing;   /* rad */
    int posts, corners, circle; /* which kinds are seen (0/1) */
};

static inline void loc_synth_default(struct loc_synth_params *s)
{
    s->fov = 0.40f;
    s->max_dist = 3.0f;
    s->max_post = 7.0f;
    s->sd_dist_rel = 0.08f;
    s->sd_bearing = 0.03f;
    s->posts = 1;
    s->corners = 1;
    s->circle = 1;
}

static inline int loc_synth_is_post(int kind)
{
    return kind <= CB_OBJ_POST_YELLOW_RIGHT;
}

/* Visits every landmark the camera sees from truth with the head at head_yaw,
 * calling emit(kind, dist, bearing) with noisy values. */
#define LOC_SYNTH_FOREACH_SEEN(map, truth, head_yaw, s, rng, BODY)                                        \
    for (int li_ = 0; li_ < (map)->n_landmarks; li_++) {                                                 \
        const struct cb_landmark *lm_ = &(map)->landmarks[li_];                                          \
        int post_ = loc_synth_is_post(lm_->kind);                                                        \
        if ((post_ && !(s)->posts) || (lm_->kind == CB_OBJ_CIRCLE && !(s)->circle) ||                    \
            (lm_->kind >= CB_OBJ_CORNER_L && !(s)->corners))                                             \
            continue;                                                                                    \
        struct cb_vec2 rel_ = cb_pose2d_inverse_transform((truth), lm_->pos);                            \
        float d_ = cb_vec2_norm(rel_), b_ = cb_vec2_angle(rel_);                                         \
        if (d_ > (post_ ? (s)->max_post : (s)->max_dist) || d_ < 0.2f ||                                 \
            fabsf(cb_angle_diff(b_, (head_yaw))) > (s)->fov)                                             \
            continue;                                                                                    \
        float dist = d_ * (1.0f + cb_rng_gaussian((rng), 0.0f, (s)->sd_dist_rel));                        \
        float bearing = cb_angle_normalize(b_ + cb_rng_gaussian((rng), 0.0f, (s)->sd_bearing));          \
        int kind = lm_->kind;                                                                            \
        BODY                                                                                             \
    }

/* A cb_world whose known objects are what the camera sees from truth now
 * (no memory): posts and the circle in their slots, corners as tracks. */
static inline void loc_synth_world(const struct cb_landmark_map *map, struct cb_pose2d truth, float head_yaw,
                                   const struct loc_synth_params *s, struct cb_rng *rng, struct cb_world *w)
{
    int corner = CB_WM_FIRST_CORNER;
    memset(w, 0, sizeof *w);
    w->n_objects = CB_MAX_LANDMARKS;
    for (int i = 0; i < CB_MAX_LANDMARKS; i++)
        w->objects[i].kind = i < 4 ? i : (i == 4 ? CB_OBJ_CIRCLE : CB_OBJ_CORNER_L);
    LOC_SYNTH_FOREACH_SEEN(map, truth, head_yaw, s, rng, {
        struct cb_object_estimate *o = NULL;
        if (kind <= CB_OBJ_POST_YELLOW_RIGHT)
            o = &w->objects[kind];
        else if (kind == CB_OBJ_CIRCLE)
            o = &w->objects[CB_WM_SLOT_CIRCLE];
        else if (corner < CB_MAX_LANDMARKS)
            o = &w->objects[corner++];
        if (o) {
            o->kind = kind;
            o->known = 1;
            o->dist = dist;
            o->bearing = bearing;
            o->var_dist = (s->sd_dist_rel * dist) * (s->sd_dist_rel * dist) + 1e-4f;
            o->var_bearing = s->sd_bearing * s->sd_bearing;
        }
    })
}

/* The percepts of one frame seen from truth (posts, corners, circle). */
static inline void loc_synth_percepts(const struct cb_landmark_map *map, struct cb_pose2d truth, float head_yaw,
                                      const struct loc_synth_params *s, struct cb_rng *rng, struct cb_percepts *pc)
{
    cb_time_us stamp = pc->stamp;
    memset(pc, 0, sizeof *pc);
    pc->stamp = stamp;
    LOC_SYNTH_FOREACH_SEEN(map, truth, head_yaw, s, rng, {
        if (kind <= CB_OBJ_POST_YELLOW_RIGHT && pc->n_posts < CB_MAX_POSTS) {
            struct cb_post_percept *q = &pc->posts[pc->n_posts++];
            q->id = kind;
            q->dist = dist;
            q->bearing = bearing;
            q->confidence = 1.0f;
            q->foot_visible = 1; /* distance noise of a post seen whole */
        } else if (kind == CB_OBJ_CIRCLE) {
            pc->circle_seen = 1;
            pc->circle.centre = cb_vec2_polar(dist, bearing);
            pc->circle.confidence = 1.0f;
        } else if (kind >= CB_OBJ_CORNER_L && pc->n_corners < CB_MAX_CORNERS) {
            struct cb_corner_percept *q = &pc->corners[pc->n_corners++];
            q->type = kind == CB_OBJ_CORNER_T ? CB_CORNER_T : CB_CORNER_L;
            q->pos = cb_vec2_polar(dist, bearing);
            q->confidence = 1.0f;
        }
    })
}

/* ------------------------------------------------------------ scenario */

#define LOC_SYNTH_FPS 15
#define LOC_SYNTH_MAX_FRAMES (LOC_SYNTH_FPS * 200)

struct loc_scenario {
    float duration_s;     /* s */
    int kidnap;           /* teleport at half time */
    float speed;          /* m/s walking */
    float turn;           /* rad/s largest turn rate */
    float odo_noise;      /* odometry error, fraction of each step */
    float head_period_s;  /* s per head scan */
    float head_amp;       /* rad, head scan amplitude */
    float lines_only_from_s; /* s, from then on no posts are seen (< 0: never) */
    struct loc_synth_params see;
};

struct loc_result {
    float pos_med, pos_p95;   /* m, over the tracking frames (after convergence and recovery) */
    float head_med, head_p95; /* rad */
    float converge_s;         /* s from start until error < 0.3 m and staying (until the kidnap); -1 never */
    float recover_s;          /* s from the kidnap until error < 0.3 m and staying; -1 never */
    float mirrored_s;         /* s nearer the mirrored pose than the true one (after convergence) */
    int frames;
};

static inline void loc_scenario_default(struct loc_scenario *sc)
{
    sc->duration_s = 60.0f;
    sc->kidnap = 1;
    sc->speed = 0.15f;
    sc->turn = 0.6f;
    sc->odo_noise = 0.1f;
    sc->head_period_s = 3.0f;
    sc->head_amp = 1.6f;
    sc->lines_only_from_s = -1.0f;
    loc_synth_default(&sc->see);
}

static inline float loc_synth_median_sorted(float *a, int n, float q)
{
    if (n <= 0)
        return -1.0f;
    int i = (int)(q * (float)(n - 1) + 0.5f);
    return a[i];
}

static inline int loc_synth_cmp(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static inline struct cb_pose2d loc_synth_random_pose(struct cb_rng *rng, float margin)
{
    return cb_pose2d_make(cb_rng_range(rng, -3.0f + margin, 3.0f - margin),
                          cb_rng_range(rng, -2.0f + margin, 2.0f - margin), cb_rng_range(rng, -CB_PI, CB_PI));
}

/* Runs the scenario with engine params lp; l, wm and world are the caller's storage. */
static inline void loc_scenario_run(const struct loc_scenario *sc, const struct cb_loc_params *lp, uint64_t seed,
                                    struct cb_loc *l, struct loc_result *res)
{
    struct cb_world_model_params wmp;
    struct cb_world_model wm;
    struct cb_world world;
    struct cb_percepts pc;
    struct cb_landmark_map map;
    struct cb_rng rng;
    struct cb_odometry odo;
    struct cb_pose_estimate est;
    struct cb_particles parts;
    float pos_err[LOC_SYNTH_MAX_FRAMES], head_err[LOC_SYNTH_MAX_FRAMES];
    float err_at[LOC_SYNTH_MAX_FRAMES];
    int mirrored[LOC_SYNTH_MAX_FRAMES];
    float dt = 1.0f / (float)LOC_SYNTH_FPS;
    int frames = (int)(sc->duration_s * (float)LOC_SYNTH_FPS);
    frames = frames > LOC_SYNTH_MAX_FRAMES ? LOC_SYNTH_MAX_FRAMES : frames;
    int kidnap_frame = sc->kidnap ? frames / 2 : frames;

    cb_rng_seed(&rng, seed, 77);
    cb_field_landmarks(&cb_field_2008, lp->opponent_goal_yellow, &map);
    cb_world_model_default_params(&wmp);
    cb_world_model_init(&wm, &wmp, &world);
    cb_loc_init(l, lp, seed);
    memset(&pc, 0, sizeof pc);
    memset(&odo, 0, sizeof odo);
    struct cb_pose2d truth = loc_synth_random_pose(&rng, 0.3f);
    struct cb_pose2d goal = loc_synth_random_pose(&rng, 0.4f);
    struct loc_synth_params see = sc->see;
    for (int f = 0; f < frames; f++) {
        float t = (float)f * dt;
        if (f == kidnap_frame && sc->kidnap) {
            struct cb_pose2d k = loc_synth_random_pose(&rng, 0.3f);
            /* Far from where it was, so the kidnap is a real one. */
            for (int tries = 0; tries < 20 && hypotf(k.x - truth.x, k.y - truth.y) < 2.0f; tries++)
                k = loc_synth_random_pose(&rng, 0.3f);
            truth = k;
        }
        /* Walk towards the waypoint: turn towards it, go forward. */
        struct cb_vec2 to = cb_pose2d_inverse_transform(truth, cb_vec2_make(goal.x, goal.y));
        if (cb_vec2_norm(to) < 0.2f)
            goal = loc_synth_random_pose(&rng, 0.4f);
        float ang = cb_vec2_angle(to);
        float w = fmaxf(-sc->turn, fminf(sc->turn, 2.0f * ang));
        float v = fabsf(ang) < 0.8f ? sc->speed : 0.03f;
        struct cb_pose2d move = cb_pose2d_make(v * dt, 0.0f, w * dt);
        truth = cb_pose2d_compose(truth, move);
        truth.x = fmaxf(-3.2f, fminf(3.2f, truth.x));
        truth.y = fmaxf(-2.2f, fminf(2.2f, truth.y));
        /* Odometry: the step as measured, with error. */
        struct cb_pose2d meas = cb_pose2d_make(move.x * (1.0f + cb_rng_gaussian(&rng, 0.0f, sc->odo_noise)),
                                               move.x * cb_rng_gaussian(&rng, 0.0f, sc->odo_noise),
                                               move.theta * (1.0f + cb_rng_gaussian(&rng, 0.0f, sc->odo_noise)));
        odo.pose = cb_pose2d_compose(odo.pose, meas);
        odo.stamp = (cb_time_us)(t * 1e6f);
        float head = sc->head_amp * sinf(2.0f * CB_PI * t / sc->head_period_s);
        see.posts = sc->see.posts && !(sc->lines_only_from_s >= 0.0f && t >= sc->lines_only_from_s);
        pc.stamp = odo.stamp;
        loc_synth_percepts(&map, truth, head, &see, &rng, &pc);
        cb_world_model_step(&wm, &wmp, &pc, &odo, &world);
        cb_loc_step(l, lp, &world, &odo, &est, &parts);
        float e = est.valid ? hypotf(est.pose.x - truth.x, est.pose.y - truth.y) : 99.0f;
        float em = est.valid ? hypotf(est.pose.x + truth.x, est.pose.y + truth.y) : 99.0f;
        err_at[f] = e;
        pos_err[f] = e;
        head_err[f] = est.valid ? fabsf(cb_angle_diff(est.pose.theta, truth.theta)) : CB_PI;
        mirrored[f] = em < e;
    }
    /* Converged: the first frame from which the error stays below 0.3 m up to the kidnap. */
    int conv = -1, rec = -1;
    for (int f = kidnap_frame - 1; f >= 0 && err_at[f] < 0.3f; f--)
        conv = f;
    for (int f = frames - 1; sc->kidnap && f >= kidnap_frame && err_at[f] < 0.3f; f--)
        rec = f;
    res->converge_s = conv >= 0 ? (float)conv * dt : -1.0f;
    res->recover_s = rec >= 0 ? (float)(rec - kidnap_frame) * dt : -1.0f;
    /* Tracking errors: the frames after convergence and after recovery. */
    int n = 0;
    int mir = 0;
    for (int f = 0; f < frames; f++) {
        int tracking = f < kidnap_frame ? (conv >= 0 && f >= conv) : (rec >= 0 && f >= rec);
        int after_start = f >= (conv >= 0 ? conv : frames);
        if (after_start)
            mir += mirrored[f];
        if (!tracking)
            continue;
        pos_err[n] = pos_err[f];
        head_err[n] = head_err[f];
        n++;
    }
    qsort(pos_err, (size_t)n, sizeof pos_err[0], loc_synth_cmp);
    qsort(head_err, (size_t)n, sizeof head_err[0], loc_synth_cmp);
    res->pos_med = loc_synth_median_sorted(pos_err, n, 0.5f);
    res->pos_p95 = loc_synth_median_sorted(pos_err, n, 0.95f);
    res->head_med = loc_synth_median_sorted(head_err, n, 0.5f);
    res->head_p95 = loc_synth_median_sorted(head_err, n, 0.95f);
    res->mirrored_s = (float)mir * dt;
    res->frames = n;
}

#endif
