/* Per-object Kalman filters, robot-relative (report §4.1; see the header). */
#include "cb/world_model.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "cb/geometry.h"
#include "cb/matrix.h"

static const struct cb_param_desc world_model_params[] = {
    CB_PARAM_I(struct cb_world_model_params, "reset", "stationary_frames", stationary_reset_frames, 1, 100000),
    CB_PARAM_I(struct cb_world_model_params, "reset", "dynamic_frames", dynamic_reset_frames, 1, 100000),
    CB_PARAM_F(struct cb_world_model_params, "observation", "dist_rel", obs_dist_rel, 0.001, 1.0),
    CB_PARAM_F(struct cb_world_model_params, "observation", "dist_min", obs_dist_min, 0.001, 1.0),
    CB_PARAM_F(struct cb_world_model_params, "observation", "bearing", obs_bearing, 0.0001, 1.0),
    CB_PARAM_F(struct cb_world_model_params, "observation", "post_no_foot", post_no_foot, 1.0, 100.0),
    CB_PARAM_F(struct cb_world_model_params, "odometry", "trans_rel", odo_trans_rel, 0.0, 2.0),
    CB_PARAM_F(struct cb_world_model_params, "odometry", "rot_rel", odo_rot_rel, 0.0, 2.0),
    CB_PARAM_F(struct cb_world_model_params, "odometry", "rot_gain", odo_rot_gain, 0.0, 2.0),
    CB_PARAM_F(struct cb_world_model_params, "process", "stationary", stationary_q, 0.0, 1.0),
    CB_PARAM_F(struct cb_world_model_params, "process", "ball_pos", ball_q_pos, 0.0, 10.0),
    CB_PARAM_F(struct cb_world_model_params, "process", "ball_vel", ball_q_vel, 0.0, 100.0),
    CB_PARAM_F(struct cb_world_model_params, "process", "ball_init_vel", ball_init_vel_var, 0.0001, 100.0),
    CB_PARAM_F(struct cb_world_model_params, "process", "ball_decel", ball_decel, 0.0, 10.0),
    CB_PARAM_F(struct cb_world_model_params, "tracking", "corner_gate", assoc_gate, 0.01, 5.0),
    CB_PARAM_F(struct cb_world_model_params, "tracking", "reset_gate", reset_gate, 1.0, 10000.0),
    CB_PARAM_F(struct cb_world_model_params, "tracking", "frame_dt", frame_dt, 0.001, 1.0),
    CB_PARAM_I(struct cb_world_model_params, "tracking", "ball_confirm_frames", ball_confirm_frames, 0, 100),
};

const struct cb_param_table cb_world_model_param_table = {
    "world_model", world_model_params, (int)(sizeof world_model_params / sizeof world_model_params[0]),
    sizeof(struct cb_world_model_params)};

void cb_world_model_default_params(struct cb_world_model_params *p)
{
    p->stationary_reset_frames = 270;
    p->dynamic_reset_frames = 90;
    p->obs_dist_rel = 0.10f;
    p->obs_dist_min = 0.03f;
    p->obs_bearing = 0.035f;
    p->post_no_foot = 3.0f;
    p->odo_trans_rel = 0.20f;
    p->odo_rot_rel = 0.50f;
    p->odo_rot_gain = 0.85f;
    p->stationary_q = 0.002f;
    p->ball_q_pos = 0.01f;
    p->ball_q_vel = 0.5f;
    p->ball_init_vel_var = 1.0f;
    p->ball_decel = 0.25f;
    p->assoc_gate = 0.5f;
    p->reset_gate = 25.0f;
    p->frame_dt = 0.0667f;
    p->ball_confirm_frames = 3;
}

void cb_world_model_init(struct cb_world_model *m, const struct cb_world_model_params *p, struct cb_world *out)
{
    (void)p;
    memset(m, 0, sizeof *m);
    memset(out, 0, sizeof *out);
    for (int i = 0; i < 4; i++)
        out->objects[CB_WM_SLOT_POSTS + i].kind = CB_OBJ_POST_BLUE_LEFT + i;
    out->objects[CB_WM_SLOT_CIRCLE].kind = CB_OBJ_CIRCLE;
    for (int i = 0; i < CB_WM_MAX_CORNER_TRACKS; i++)
        out->objects[CB_WM_FIRST_CORNER + i].kind = CB_OBJ_CORNER_L;
    out->n_objects = CB_WM_FIRST_CORNER + CB_WM_MAX_CORNER_TRACKS;
}

struct obs_noise {
    float var_dist, var_bearing;
};

static struct obs_noise noise_for(const struct cb_world_model_params *p, float dist)
{
    struct obs_noise n;
    float sd = fmaxf(p->obs_dist_rel * dist, p->obs_dist_min);
    n.var_dist = sd * sd;
    n.var_bearing = p->obs_bearing * p->obs_bearing;
    return n;
}

/* Re-expresses (d, theta) in the robot frame after the robot moved by step. */
static void move_polar(float *dist, float *bearing, struct cb_pose2d step)
{
    struct cb_vec2 q = cb_pose2d_inverse_transform(step, cb_vec2_polar(*dist, *bearing));
    *dist = cb_vec2_norm(q);
    *bearing = cb_vec2_angle(q);
}

/* Variance the odometry step adds to d and theta of an object at dist. */
static void odometry_noise(const struct cb_world_model_params *p, struct cb_pose2d step, float dist, float *add_d,
                           float *add_b)
{
    float st = p->odo_trans_rel * hypotf(step.x, step.y);
    float sr = p->odo_rot_rel * fabsf(step.theta);
    float r = fmaxf(dist, 0.1f);
    *add_d = st * st;
    *add_b = (st / r) * (st / r) + sr * sr;
}

static void move_objects(const struct cb_world_model_params *p, struct cb_pose2d step, struct cb_world *w)
{
    float ad, ab;
    for (int i = 0; i < w->n_objects; i++) {
        struct cb_object_estimate *o = &w->objects[i];
        if (!o->known)
            continue;
        move_polar(&o->dist, &o->bearing, step);
        odometry_noise(p, step, o->dist, &ad, &ab);
        o->var_dist += ad;
        o->var_bearing += ab;
    }
    if (w->ball.known) {
        move_polar(&w->ball.dist, &w->ball.bearing, step);
        odometry_noise(p, step, w->ball.dist, &ad, &ab);
        w->ball.cov[0] += ad;
        w->ball.cov[5] += ab;
    }
}

/* Identity models: each component is an independent scalar filter. */
static void update_object(const struct cb_world_model_params *p, struct cb_object_estimate *o, float dist,
                          float bearing, float dist_sd_scale)
{
    struct obs_noise n = noise_for(p, dist);
    n.var_dist *= dist_sd_scale * dist_sd_scale;
    if (o->known) {
        float dd = dist - o->dist, db = cb_angle_diff(bearing, o->bearing);
        float m2 = dd * dd / (o->var_dist + n.var_dist) + db * db / (o->var_bearing + n.var_bearing);
        if (m2 > p->reset_gate)
            o->known = 0;
    }
    if (!o->known) {
        o->known = 1;
        o->dist = dist;
        o->bearing = bearing;
        o->var_dist = n.var_dist;
        o->var_bearing = n.var_bearing;
    } else {
        float kd = o->var_dist / (o->var_dist + n.var_dist);
        float kb = o->var_bearing / (o->var_bearing + n.var_bearing);
        o->dist += kd * (dist - o->dist);
        o->bearing = cb_angle_normalize(o->bearing + kb * cb_angle_diff(bearing, o->bearing));
        o->var_dist *= 1.0f - kd;
        o->var_bearing *= 1.0f - kb;
    }
    o->frames_unseen = -1; /* becomes 0 in the aging pass of this frame */
}

static void predict_ball(const struct cb_world_model_params *p, struct cb_ball_estimate *b, float dt)
{
    const float F[16] = {1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1};
    float FP[16], P[16];
    b->dist += dt * b->ddist;
    b->bearing = cb_angle_normalize(b->bearing + dt * b->dbearing);
    /* The carpet slows a rolling ball; without it a velocity the filter
     * took from noise carries an unseen ball metres off the field. */
    float speed = hypotf(b->ddist, b->dist * b->dbearing);
    if (speed > 0.0f) {
        float keep = fmaxf(speed - p->ball_decel * dt, 0.0f) / speed;
        b->ddist *= keep;
        b->dbearing *= keep;
    }
    if (b->dist < 0.0f) {
        /* Through the robot's origin: the ball is now behind it. */
        b->dist = -b->dist;
        b->bearing = cb_angle_normalize(b->bearing + CB_PI);
        b->ddist = -b->ddist;
    }
    cb_matf_mul(F, b->cov, FP, 4, 4, 4);
    cb_matf_mul_bt(FP, F, P, 4, 4, 4);
    P[0] += p->ball_q_pos * dt;
    P[5] += p->ball_q_pos * dt;
    P[10] += p->ball_q_vel * dt;
    P[15] += p->ball_q_vel * dt;
    memcpy(b->cov, P, sizeof P);
}

/* A ball percept that would start a new estimate: whether the waiting candidate
 * agrees with it (both are percepts, so twice the observation variance).
 * If not, it becomes the candidate. */
static int start_confirmed(const struct cb_world_model_params *p, struct cb_ball_candidate *c, float dist,
                           float bearing)
{
    if (p->ball_confirm_frames <= 0)
        return 1;
    if (c->known) {
        struct obs_noise n = noise_for(p, c->dist);
        float dd = dist - c->dist, db = cb_angle_diff(bearing, c->bearing);
        if (dd * dd / (2.0f * n.var_dist) + db * db / (2.0f * n.var_bearing) <= p->reset_gate)
            return 1;
    }
    c->known = 1;
    c->dist = dist;
    c->bearing = bearing;
    c->frames = 0;
    return 0;
}

static void update_ball(const struct cb_world_model_params *p, struct cb_ball_candidate *c, struct cb_ball_estimate *b,
                        float dist, float bearing, cb_time_us stamp)
{
    struct obs_noise n = noise_for(p, dist);
    int was_known = b->known;
    if (b->known) {
        float dd = dist - b->dist, db = cb_angle_diff(bearing, b->bearing);
        float m2 = dd * dd / (b->cov[0] + n.var_dist) + db * db / (b->cov[5] + n.var_bearing);
        if (m2 > p->reset_gate)
            b->known = 0;
    }
    /* A new estimate (none yet, or a percept outside the gate) waits for a
     * second percept that agrees: the one it has keeps predicting. */
    if (!b->known && !start_confirmed(p, c, dist, bearing)) {
        b->known = was_known;
        return;
    }
    c->known = 0;
    if (!b->known) {
        memset(b, 0, sizeof *b);
        b->known = 1;
        b->dist = dist;
        b->bearing = bearing;
        b->cov[0] = n.var_dist;
        b->cov[5] = n.var_bearing;
        b->cov[10] = p->ball_init_vel_var;
        b->cov[15] = p->ball_init_vel_var;
    } else {
        /* H = [I2 0]: H P H^T is P's top-left block, P H^T its first two columns. */
        float S[4] = {b->cov[0] + n.var_dist, b->cov[1], b->cov[4], b->cov[5] + n.var_bearing};
        float Sinv[4], PHt[8], K[8], KH[16], IKH[16], P[16];
        const float y[2] = {dist - b->dist, cb_angle_diff(bearing, b->bearing)};
        if (cb_matf_inverse(S, Sinv, 2) != 0)
            return;
        for (int r = 0; r < 4; r++) {
            PHt[r * 2 + 0] = b->cov[r * 4 + 0];
            PHt[r * 2 + 1] = b->cov[r * 4 + 1];
        }
        cb_matf_mul(PHt, Sinv, K, 4, 2, 2);
        b->dist += K[0] * y[0] + K[1] * y[1];
        b->bearing = cb_angle_normalize(b->bearing + K[2] * y[0] + K[3] * y[1]);
        b->ddist += K[4] * y[0] + K[5] * y[1];
        b->dbearing += K[6] * y[0] + K[7] * y[1];
        memset(KH, 0, sizeof KH);
        for (int r = 0; r < 4; r++) {
            KH[r * 4 + 0] = K[r * 2 + 0];
            KH[r * 4 + 1] = K[r * 2 + 1];
        }
        cb_matf_identity(IKH, 4);
        cb_matf_add_scaled(IKH, KH, -1.0f, IKH, 4, 4);
        cb_matf_mul(IKH, b->cov, P, 4, 4, 4);
        memcpy(b->cov, P, sizeof P);
    }
    b->frames_unseen = -1;
    b->last_seen = stamp;
}

/* The tracked corner of the percept's kind nearest to it within the gate, or
 * a free (or the stalest) track. */
static struct cb_object_estimate *corner_track(const struct cb_world_model_params *p, struct cb_world *w, int kind,
                                               struct cb_vec2 pos)
{
    struct cb_object_estimate *best = NULL, *spare = NULL;
    float best_d = p->assoc_gate;
    for (int i = 0; i < CB_WM_MAX_CORNER_TRACKS; i++) {
        struct cb_object_estimate *o = &w->objects[CB_WM_FIRST_CORNER + i];
        if (!o->known) {
            if (!spare || spare->known)
                spare = o;
            continue;
        }
        if (o->kind == kind) {
            float d = cb_vec2_dist(cb_vec2_polar(o->dist, o->bearing), pos);
            if (d < best_d) {
                best_d = d;
                best = o;
            }
        }
        if (!spare || (spare->known && o->frames_unseen > spare->frames_unseen))
            spare = o;
    }
    if (best)
        return best;
    spare->known = 0;
    spare->kind = kind;
    return spare;
}

static void age(const struct cb_world_model_params *p, struct cb_world *w)
{
    for (int i = 0; i < w->n_objects; i++) {
        struct cb_object_estimate *o = &w->objects[i];
        if (!o->known)
            continue;
        if (++o->frames_unseen >= p->stationary_reset_frames) {
            o->known = 0;
            o->frames_unseen = 0;
        }
    }
    if (w->ball.known && ++w->ball.frames_unseen >= p->dynamic_reset_frames) {
        w->ball.known = 0;
        w->ball.frames_unseen = 0;
    }
}

static void correct(const struct cb_world_model_params *p, const struct cb_percepts *in, struct cb_ball_candidate *c,
                    struct cb_world *w)
{
    for (int i = 0; i < in->n_posts && i < CB_MAX_POSTS; i++) {
        const struct cb_post_percept *s = &in->posts[i];
        if (s->id >= 0 && s->id < CB_POST_ID_NUM)
            /* Without its foot in the image a post's distance comes from its
             * width alone, which a cut-off or merged blob gets badly wrong. */
            update_object(p, &w->objects[CB_WM_SLOT_POSTS + s->id], s->dist, s->bearing,
                          s->foot_visible ? 1.0f : p->post_no_foot);
    }
    if (in->circle_seen) {
        struct cb_vec2 c = in->circle.centre;
        update_object(p, &w->objects[CB_WM_SLOT_CIRCLE], cb_vec2_norm(c), cb_vec2_angle(c), 1.0f);
    }
    for (int i = 0; i < in->n_corners && i < CB_MAX_CORNERS; i++) {
        const struct cb_corner_percept *k = &in->corners[i];
        int kind = k->type == CB_CORNER_T ? CB_OBJ_CORNER_T : CB_OBJ_CORNER_L;
        struct cb_object_estimate *o = corner_track(p, w, kind, k->pos);
        update_object(p, o, cb_vec2_norm(k->pos), cb_vec2_angle(k->pos), 1.0f);
    }
    if (in->n_balls > 0) {
        const struct cb_ball_percept *best = &in->balls[0];
        for (int i = 1; i < in->n_balls && i < CB_MAX_BALLS; i++)
            if (in->balls[i].confidence > best->confidence)
                best = &in->balls[i];
        update_ball(p, c, &w->ball, best->dist, best->bearing, in->stamp);
    }
}

void cb_world_model_step(struct cb_world_model *m, const struct cb_world_model_params *p,
                         const struct cb_percepts *in, const struct cb_odometry *odo, struct cb_world *out)
{
    float dt = p->frame_dt;
    if (m->have_odometry) {
        struct cb_pose2d step = cb_pose2d_between(m->last_odometry.pose, odo->pose);
        step.theta *= p->odo_rot_gain;
        move_objects(p, step, out);
        if (m->candidate.known)
            move_polar(&m->candidate.dist, &m->candidate.bearing, step);
    }
    m->last_odometry = *odo;
    m->have_odometry = 1;
    if (m->have_stamp && in->stamp > m->last_stamp)
        dt = fminf((float)cb_time_to_s(in->stamp - m->last_stamp), 1.0f);
    m->last_stamp = in->stamp;
    m->have_stamp = 1;

    for (int i = 0; i < out->n_objects; i++)
        if (out->objects[i].known) {
            out->objects[i].var_dist += p->stationary_q;
            out->objects[i].var_bearing += p->stationary_q;
        }
    if (out->ball.known)
        predict_ball(p, &out->ball, dt);
    correct(p, in, &m->candidate, out);
    age(p, out);
    if (m->candidate.known && ++m->candidate.frames > p->ball_confirm_frames)
        m->candidate.known = 0;
    out->stamp = in->stamp;
}
