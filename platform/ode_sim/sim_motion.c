/* The motion scenarios (issue 6): walk, getup, kick, targets, optimize-walk.
 *
 * The scenario talks to the robot only as the planner would: it writes the
 * motion request (sim_robot.request, copied into player.exchange.request
 * before every cb_player_motion) and reads ground truth from ODE and the
 * core's own outputs (odometry, motion status).
 *
 * walk     one robot on an open carpet (no goals, no border, the ball far
 *          away) walks with --vx --vy --vturn for the duration; the first
 *          2 s (start-up) are not measured. speed_x / speed_y: the true torso
 *          displacement over each 0.5 s window in the robot frame at the
 *          window's start, summed, over the measured time; turn_dps: the true
 *          yaw change over time; odo_err_rel: |cb_odometry displacement - true
 *          displacement| (both in the frame of the measurement's start) over
 *          the path length; odo_err_seg: the same over each 10 s segment
 *          (each in its own start frame), summed errors over summed paths -
 *          the increments a localisation consumes. --change-every S: a new random command (seeded)
 *          every S s, each component in [-1, 1].
 * getup    the robot stands, gets pushed over onto its front (a seeded impulse
 *          at the torso of 3-4 N s forward, +-0.3 N s sideways: it falls
 *          freely, lands and lies where it landed, as on the field), gets up,
 *          then is put back standing and pushed onto its back; upright_s: the
 *          longest time from the push until status.fallen == 0 with the stand
 *          engine running and the torso within 0.3 rad of upright
 *          (upright_front_s, upright_back_s: each fall's); failures: falls
 *          not recovered within 10 s. Each fall starts from a fresh stand so a
 *          failed first get-up does not spoil the second. turn_front/back: the
 *          torso's true heading change over each fall and get-up;
 *          odo_turn_err_front/back: the odometry's error on it.
 * kick     the ball's centre 0.12 m in front of the kicking foot's toe (the
 *          sole box's front edge); CB_MOTION_KICK; the default 12 s lets the ball
 *          come to rest;
 *          ball_travel_m: the ball's distance from its start at the end.
 * targets  walks to n random poses in turn with cb_walk_to (src/motion/walk_to.c).
 * optimize-walk  CMA-ES (sim_cmaes.c) over the CPG walk's parameters
 *          (opt_params below), each candidate scored on 3 seeds; see
 *          evaluate() and optimize() below. */
#define _POSIX_C_SOURCE 199309L
#include "sim_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cb/walk_to.h"
#include "sim_cmaes.h"

#define MEASURE_FROM 2.0   /* s: walk start-up not measured */
#define WINDOW_CYCLES 50   /* 0.5 s speed windows */
#define GETUP_LIMIT 10.0   /* s */

static double wrap(double a)
{
    while (a > M_PI)
        a -= 2 * M_PI;
    while (a < -M_PI)
        a += 2 * M_PI;
    return a;
}

#define SEGMENT_CYCLES 1000 /* 10 s odometry segments */

struct walk_meter {
    int started;
    double p0[3], win[3], odo0[3];
    double sum_fwd, sum_side, yaw_sum, path, t;
    int64_t win_c;
    double seg_true[3], seg_odo[3]; /* poses at the segment's start */
    double seg_path, seg_err, seg_path_sum; /* m: this segment's path; error and path summed over segments */
};

static void odo_pose(const struct sim_world *w, double o[3])
{
    const struct cb_pose2d *p = &w->robots[0].player.exchange.odometry.pose;
    o[0] = p->x;
    o[1] = p->y;
    o[2] = p->theta;
}

static void meter_start(struct walk_meter *m, const struct sim_world *w)
{
    memset(m, 0, sizeof *m);
    m->started = 1;
    sim_robot_torso_pose(w, 0, m->p0);
    memcpy(m->win, m->p0, sizeof m->win);
    odo_pose(w, m->odo0);
    memcpy(m->seg_true, m->p0, sizeof m->seg_true);
    memcpy(m->seg_odo, m->odo0, sizeof m->seg_odo);
}

/* |odometry displacement - true displacement| from a to b, each in the frame
 * of its own start pose. */
static double odo_error(const double true_a[3], const double true_b[3], const double odo_a[3], const double odo_b[3])
{
    double tx = true_b[0] - true_a[0], ty = true_b[1] - true_a[1];
    double c = cos(true_a[2]), s = sin(true_a[2]);
    double tfx = c * tx + s * ty, tfy = -s * tx + c * ty;
    double ox = odo_b[0] - odo_a[0], oy = odo_b[1] - odo_a[1];
    c = cos(odo_a[2]);
    s = sin(odo_a[2]);
    return hypot(c * ox + s * oy - tfx, -s * ox + c * oy - tfy);
}

/* Closes the odometry segment that ends at the current poses. */
static void meter_segment(struct walk_meter *m, const struct sim_world *w)
{
    double now[3], odo[3];
    sim_robot_torso_pose(w, 0, now);
    odo_pose(w, odo);
    if (m->seg_path > 0.05) {
        m->seg_err += odo_error(m->seg_true, now, m->seg_odo, odo);
        m->seg_path_sum += m->seg_path;
    }
    m->seg_path = 0;
    memcpy(m->seg_true, now, sizeof now);
    memcpy(m->seg_odo, odo, sizeof odo);
}

static void meter_window(struct walk_meter *m, const double now[3])
{
    double dx = now[0] - m->win[0], dy = now[1] - m->win[1];
    double c = cos(m->win[2]), s = sin(m->win[2]);
    m->sum_fwd += c * dx + s * dy;
    m->sum_side += -s * dx + c * dy;
    m->yaw_sum += wrap(now[2] - m->win[2]);
    m->path += sqrt(dx * dx + dy * dy);
    m->seg_path += sqrt(dx * dx + dy * dy);
    memcpy(m->win, now, sizeof m->win);
}

static void meter_cycle(struct walk_meter *m, const struct sim_world *w)
{
    m->t += SIM_CYCLE_US * 1e-6;
    if (++m->win_c % WINDOW_CYCLES == 0) {
        double now[3];
        sim_robot_torso_pose(w, 0, now);
        meter_window(m, now);
    }
    if (m->win_c % SEGMENT_CYCLES == 0)
        meter_segment(m, w);
}

static void meter_end(struct walk_meter *m, const struct sim_world *w, struct sim_run_result *res)
{
    double now[3], odo[3];
    sim_robot_torso_pose(w, 0, now);
    meter_window(m, now);
    odo_pose(w, odo);
    double t = m->t > 0 ? m->t : 1;
    res->speed_x = m->sum_fwd / t;
    res->speed_y = m->sum_side / t;
    res->turn_dps = m->yaw_sum / t * 180.0 / M_PI;
    res->distance = m->path;
    res->odo_err_rel = m->path > 0.05 ? odo_error(m->p0, now, m->odo0, odo) / m->path : 0;
    if (m->win_c % SEGMENT_CYCLES != 0)
        meter_segment(m, w);
    res->odo_err_seg = m->seg_path_sum > 0 ? m->seg_err / m->seg_path_sum : 0;
}

static void set_walk(struct sim_robot *rb, double vx, double vy, double vturn)
{
    memset(&rb->request, 0, sizeof rb->request);
    rb->request_on = 1;
    rb->request.type = CB_MOTION_WALK;
    rb->request.walk.vx = (float)vx;
    rb->request.walk.vy = (float)vy;
    rb->request.walk.vturn = (float)vturn;
    rb->request.head.mode = CB_HEAD_ANGLES;
}

static void set_type(struct sim_robot *rb, int type)
{
    memset(&rb->request, 0, sizeof rb->request);
    rb->request_on = 1;
    rb->request.type = type;
    rb->request.head.mode = CB_HEAD_ANGLES;
}

static FILE *dump_open(const char *path, char *err, size_t n)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, n, "cannot write %s", path);
        return NULL;
    }
    fprintf(f, "t_s");
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        fprintf(f, ",%s", cb_joint_name(j));
    fprintf(f, "\n");
    return f;
}

static void dump_row(FILE *f, const struct sim_world *w)
{
    fprintf(f, "%.2f", (double)w->now * 1e-6);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        fprintf(f, ",%.5f", (double)w->robots[0].act.position[j]);
    fprintf(f, "\n");
}

static int make_world(struct sim_world **wp, const struct sim_params *p, const struct cb_body *body,
                      const struct cb_player_config *config, uint64_t seed, char *err, size_t n)
{
    struct sim_world *w = malloc(sizeof *w);
    if (!w) {
        snprintf(err, n, "out of memory");
        return -1;
    }
    if (sim_world_create(w, p, body, config, 1, seed, err, n) != 0) {
        sim_world_destroy(w);
        free(w);
        return -1;
    }
    sim_world_open_field(w);
    sim_ball_place(w, 0, 50); /* out of the way */
    sim_robot_place(w, 0, 0, 0, 0, config->motion.stand_pose, 0);
    *wp = w;
    return 0;
}

static void free_world(struct sim_world *w)
{
    sim_world_destroy(w);
    free(w);
}

/* ---------------------------------------------------------------- walk */

static int run_walk(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                    const struct cb_player_config *config, uint64_t seed, double duration, struct sim_run_result *res,
                    char *err, size_t n)
{
    struct sim_world *w;
    FILE *dump = NULL;
    if (make_world(&w, p, body, config, seed, err, n) != 0)
        return -1;
    if (a->dump_joints && !(dump = dump_open(a->dump_joints, err, n))) {
        free_world(w);
        return -1;
    }
    struct cb_rng rng;
    cb_rng_seed(&rng, seed, 0x5eedc0deULL);
    struct sim_robot *rb = &w->robots[0];
    double cmd[3] = {a->vx, a->vy, a->vturn};
    set_walk(rb, cmd[0], cmd[1], cmd[2]);
    struct walk_meter m;
    memset(&m, 0, sizeof m);
    int64_t cycles = (int64_t)llround(duration * 1e6 / SIM_CYCLE_US);
    int64_t from = (int64_t)llround(MEASURE_FROM * 1e6 / SIM_CYCLE_US);
    int64_t every = a->change_every > 0 ? (int64_t)llround(a->change_every * 1e6 / SIM_CYCLE_US) : 0;
    if (from >= cycles)
        from = 0;
    for (int64_t c = 0; c < cycles; c++) {
        if (every && c > 0 && c % every == 0) {
            for (int k = 0; k < 3; k++)
                cmd[k] = cb_rng_range(&rng, -1.0f, 1.0f);
            set_walk(rb, cmd[0], cmd[1], cmd[2]);
        }
        if (c == from)
            meter_start(&m, w);
        sim_world_cycle(w);
        if (m.started)
            meter_cycle(&m, w);
        if (dump)
            dump_row(dump, w);
    }
    meter_end(&m, w, res);
    res->falls = rb->falls;
    res->fallen[0] = rb->falls > 0;
    res->sim_s = (double)w->now * 1e-6;
    res->mass = sim_robot_mass(w, 0);
    if (dump)
        fclose(dump);
    free_world(w);
    return 0;
}

/* ---------------------------------------------------------------- getup */

static int run_getup(const struct sim_params *p, const struct cb_body *body, const struct cb_player_config *config,
                     uint64_t seed, struct sim_run_result *res, char *err, size_t n)
{
    struct sim_world *w;
    if (make_world(&w, p, body, config, seed, err, n) != 0)
        return -1;
    struct cb_rng rng;
    cb_rng_seed(&rng, seed, 0x9e7a11ULL);
    struct sim_robot *rb = &w->robots[0];
    set_type(rb, CB_MOTION_STAND);
    for (int side = 0; side < 2; side++) { /* 0: onto the front (pushed from behind), 1: onto the back */
        if (side == 1) {
            sim_robot_place(w, 0, 0, 0, 0, config->motion.stand_pose, 0);
            cb_motion_init(&rb->player.motion, &rb->player.config.motion);
        }
        for (int c = 0; c < 150; c++)
            sim_world_cycle(w);
        double before[3];
        sim_robot_torso_pose(w, 0, before);
        float odo_before = rb->player.motion.odometry.pose.theta;
        double imp[3] = {(side == 0 ? 1 : -1) * cb_rng_range(&rng, 3.0f, 4.0f), cb_rng_range(&rng, -0.3f, 0.3f), 0};
        sim_robot_push(w, 0, imp);
        int64_t limit = (int64_t)llround(GETUP_LIMIT * 1e6 / SIM_CYCLE_US);
        int64_t c;
        int fell = 0, up = 0;
        for (c = 0; c < limit; c++) {
            sim_world_cycle(w);
            const struct cb_motion_status *st = &rb->player.exchange.status;
            if (rb->fallen || st->fallen)
                fell = 1;
            if (fell && !st->fallen && rb->player.motion.engine == CB_ENGINE_STAND && !rb->fallen &&
                sim_robot_tilt(w, 0) < 0.3) {
                up = 1;
                break;
            }
        }
        double t = (double)(c + 1) * SIM_CYCLE_US * 1e-6;
        res->getups++;
        if (!up || !fell) {
            res->failures++;
            t = GETUP_LIMIT;
        }
        if (t > res->upright_s)
            res->upright_s = t;
        res->upright_side_s[side] = t;
        /* stand still a moment */
        for (c = 0; c < 100; c++)
            sim_world_cycle(w);
        double after[3];
        sim_robot_torso_pose(w, 0, after);
        res->turn_side[side] = cb_angle_diff((float)after[2], (float)before[2]);
        float odo_turn = cb_angle_diff(rb->player.motion.odometry.pose.theta, odo_before);
        res->odo_turn_err_side[side] = fabs(cb_angle_diff(odo_turn, (float)res->turn_side[side]));
    }
    res->falls = rb->falls;
    res->sim_s = (double)w->now * 1e-6;
    res->mass = sim_robot_mass(w, 0);
    free_world(w);
    return 0;
}

/* ---------------------------------------------------------------- kick */

static int run_kick(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                    const struct cb_player_config *config, uint64_t seed, double duration,
                    struct sim_run_result *res, char *err, size_t n)
{
    struct sim_world *w;
    FILE *dump = NULL;
    if (make_world(&w, p, body, config, seed, err, n) != 0)
        return -1;
    if (a->dump_joints && !(dump = dump_open(a->dump_joints, err, n))) {
        free_world(w);
        return -1;
    }
    struct sim_robot *rb = &w->robots[0];
    set_type(rb, CB_MOTION_STAND);
    for (int c = 0; c < 100; c++)
        sim_world_cycle(w);
    double foot[3], ball0[2], ball1[2];
    sim_robot_foot_pos(w, 0, a->kick_leg, foot);
    /* The toe: the front edge of the foot's sole box, ahead of the ankle
     * (0.095 m for the Nao); the ball's centre 0.12 m beyond it. At 0.12 m
     * from the ankle the ball would sit inside the toe and be shot out. */
    const struct cb_body_link *fl = &body->links[body->foot_link[a->kick_leg]];
    double toe = fl->shape_pos.x + 0.5 * fl->shape_size[0];
    sim_ball_place(w, foot[0] + toe + 0.12, foot[1]);
    sim_ball_pos(w, ball0);
    set_type(rb, CB_MOTION_KICK);
    rb->request.kick_leg = a->kick_leg;
    int64_t cycles = (int64_t)llround(duration * 1e6 / SIM_CYCLE_US);
    for (int64_t c = 0; c < cycles; c++) {
        if (rb->player.exchange.status.done && rb->player.motion.engine != CB_ENGINE_KEYFRAME && c > 100)
            set_type(rb, CB_MOTION_STAND);
        sim_world_cycle(w);
        if (dump)
            dump_row(dump, w);
    }
    sim_ball_pos(w, ball1);
    res->ball_travel_m = hypot(ball1[0] - ball0[0], ball1[1] - ball0[1]);
    res->falls = rb->falls;
    res->sim_s = (double)w->now * 1e-6;
    res->mass = sim_robot_mass(w, 0);
    if (dump)
        fclose(dump);
    free_world(w);
    return 0;
}

/* ---------------------------------------------------------------- targets */

static int run_targets(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                       const struct cb_player_config *config, uint64_t seed, double duration,
                       struct sim_run_result *res, char *err, size_t n)
{
    struct sim_world *w;
    if (make_world(&w, p, body, config, seed, err, n) != 0)
        return -1;
    struct cb_rng rng;
    cb_rng_seed(&rng, seed, 0x7a59e7ULL);
    struct sim_robot *rb = &w->robots[0];
    struct cb_walk_to_params wp;
    cb_walk_to_default_params(&wp);
    int of = a->n_targets > 0 ? a->n_targets : 10;
    int64_t limit = (int64_t)llround(duration * 1e6 / SIM_CYCLE_US); /* per target */
    res->of = of;
    for (int i = 0; i < of; i++) {
        double here[3];
        sim_robot_torso_pose(w, 0, here);
        /* a target 0.5 .. 2 m away in a random direction, random heading */
        double dir = cb_rng_range(&rng, -CB_PI, CB_PI), dist = cb_rng_range(&rng, 0.5f, 2.0f);
        struct cb_pose2d target = cb_pose2d_make((float)(here[0] + dist * cos(dir)), (float)(here[1] + dist * sin(dir)),
                                                 cb_rng_range(&rng, -CB_PI, CB_PI));
        int64_t c;
        int arrived = 0;
        for (c = 0; c < limit; c++) {
            double now[3];
            sim_robot_torso_pose(w, 0, now);
            struct cb_pose2d pose = cb_pose2d_make((float)now[0], (float)now[1], (float)now[2]);
            struct cb_walk_request wr;
            int at = cb_walk_to(&wp, pose, target, &wr);
            if (at) {
                arrived = 1;
                break;
            }
            set_walk(rb, wr.vx, wr.vy, wr.vturn);
            sim_world_cycle(w);
        }
        set_type(rb, CB_MOTION_STAND);
        for (c = 0; c < 100; c++)
            sim_world_cycle(w);
        double now[3];
        sim_robot_torso_pose(w, 0, now);
        double miss = hypot(now[0] - target.x, now[1] - target.y);
        if (miss > res->max_miss_m)
            res->max_miss_m = miss;
        if (arrived && miss <= 0.1)
            res->reached++;
    }
    res->falls = rb->falls;
    res->sim_s = (double)w->now * 1e-6;
    res->mass = sim_robot_mass(w, 0);
    free_world(w);
    return 0;
}

/* ---------------------------------------------------------------- optimize-walk */

/* The parameters the optimiser tunes, with their search scale. */
struct opt_param {
    const char *name;
    size_t offset;  /* into struct cb_cpg_params */
    float lo, hi;
};

#define CPG_OFF(f) offsetof(struct cb_cpg_params, f)
static const struct opt_param opt_params[] = {
    {"frequency", CPG_OFF(frequency), 1.2f, 3.0f},
    {"v_max[0]", CPG_OFF(v_max[0]), 0.04f, 0.25f},
    {"v_max[1]", CPG_OFF(v_max[1]), 0.1f, 0.6f},
    {"v_max[2]", CPG_OFF(v_max[2]), 0.1f, 0.6f},
    {"accel", CPG_OFF(accel), 0.5f, 4.0f},
    {"a_shift", CPG_OFF(a_shift), -0.15f, 0.0f},
    {"o_short", CPG_OFF(o_short), -2.0f, 0.5f},
    {"a_short", CPG_OFF(a_short), 0.1f, 1.0f},
    {"a_foot_short", CPG_OFF(a_foot_short), -0.2f, 0.4f},
    {"a_load", CPG_OFF(a_load), 0.0f, 0.3f},
    {"a_load_speed", CPG_OFF(a_load_speed), 0.0f, 0.5f},
    {"foot_swing", CPG_OFF(foot_swing), -0.5f, 1.0f},
    {"fb_pitch[0]", CPG_OFF(fb_pitch[0]), -0.15f, 0.15f},
    {"fb_pitch[1]", CPG_OFF(fb_pitch[1]), -0.3f, 0.3f},
    {"lb_roll[0]", CPG_OFF(lb_roll[0]), -0.1f, 0.1f},
    {"lb_roll[1]", CPG_OFF(lb_roll[1]), 0.0f, 1.5f},
    {"lb_roll[2]", CPG_OFF(lb_roll[2]), 0.0f, 1.5f},
    {"gamma0", CPG_OFF(gamma0), -0.8f, -0.1f},
    {"arm_swing", CPG_OFF(arm_swing), -1.0f, 2.0f},
    {"stiffness", CPG_OFF(stiffness), 0.6f, 1.0f},
};
#define N_OPT ((int)(sizeof opt_params / sizeof opt_params[0]))

static float *opt_field(struct cb_cpg_params *c, int i)
{
    return (float *)(void *)((char *)c + opt_params[i].offset);
}

/* One walk of the evaluation: command (vx, vy, vturn), or random commands
 * every change_every s when change_every > 0. */
static int eval_walk(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                     const struct cb_player_config *config, uint64_t seed, double duration, double vx, double vy,
                     double vturn, double change_every, struct sim_run_result *r, char *err, size_t n)
{
    struct sim_run_args wa = *a;
    wa.vx = vx;
    wa.vy = vy;
    wa.vturn = vturn;
    wa.dump_joints = NULL;
    wa.change_every = change_every;
    memset(r, 0, sizeof *r);
    return run_walk(&wa, p, body, config, seed, duration, r, err, n);
}

/* The optimiser's score, the mean over the seeds of
 *   forward at full command (duration):  speed_x - 0.5 |speed_y| - 0.005 |turn_dps|
 *   sideways at full command (duration / 2, left on even seeds, right on odd):
 *                                          + min(speed_y toward the command, 0.12)
 *   turning at full command (duration / 2, alternating likewise):
 *                                          + 0.001 min(turn_dps toward the command, 70)
 *   random commands every 2 s (duration): stability only,
 * minus 0.3 per fall in any of them (--opt-score forward: the forward walk's
 * terms only). speed: the mean forward speed. */
static double evaluate(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                       const struct cb_player_config *config, double duration, int n_seeds, double *speed,
                       char *err, size_t n)
{
    double score = 0, sp = 0;
    for (int s = 0; s < n_seeds; s++) {
        uint64_t seed = 1000 + a->seed * 100 + (uint64_t)s;
        double sign = s % 2 ? -1 : 1;
        struct sim_run_result f, y, t, c;
        if (a->opt_forward) {
            if (eval_walk(a, p, body, config, seed, duration, 1, 0, 0, 0, &f, err, n) != 0)
                return -1e9;
            sp += f.speed_x / n_seeds;
            score += (f.speed_x - 0.5 * fabs(f.speed_y) - 0.005 * fabs(f.turn_dps) - 0.3 * f.falls) / n_seeds;
            continue;
        }
        if (eval_walk(a, p, body, config, seed, duration, 1, 0, 0, 0, &f, err, n) != 0 ||
            eval_walk(a, p, body, config, seed, duration / 2, 0, sign, 0, 0, &y, err, n) != 0 ||
            eval_walk(a, p, body, config, seed, duration / 2, 0, 0, sign, 0, &t, err, n) != 0 ||
            eval_walk(a, p, body, config, seed, duration, 0, 0, 0, 2.0, &c, err, n) != 0)
            return -1e9;
        sp += f.speed_x / n_seeds;
        score += (f.speed_x - 0.5 * fabs(f.speed_y) - 0.005 * fabs(f.turn_dps) + fmin(sign * y.speed_y, 0.12) +
                  0.001 * fmin(sign * t.turn_dps, 70) - 0.3 * (f.falls + y.falls + t.falls + c.falls)) /
                 n_seeds;
    }
    *speed = sp;
    return score;
}

/* Prints the best [cpg] section of walk.ini for w (every key of the loader's table), ready for --walk-config. */
static void print_cpg_ini(const struct cb_walk_params *w)
{
    printf("[cpg]\n");
    for (int i = 0; i < cb_walk_param_table.n_params; i++) {
        const struct cb_param_desc *d = &cb_walk_param_table.params[i];
        if (strcmp(d->section, "cpg") != 0)
            continue;
        const float *v = (const float *)(const void *)((const char *)w + d->offset);
        int count = d->type == CB_PARAM_FLOATS ? d->count : 1;
        printf("%s =", d->key);
        for (int k = 0; k < count; k++)
            printf(" %.4g", (double)v[k]);
        printf("\n");
    }
}

/* Candidate x (normalised: 0..1 over each parameter's range, clipped) into
 * the walk parameters; returns the squared distance x lay outside the box. */
static double opt_apply(struct cb_cpg_params *c, const double *x)
{
    double out = 0;
    for (int i = 0; i < N_OPT; i++) {
        double u = x[i] < 0 ? 0 : x[i] > 1 ? 1 : x[i];
        out += (x[i] - u) * (x[i] - u);
        *opt_field(c, i) = (float)(opt_params[i].lo + u * (opt_params[i].hi - opt_params[i].lo));
    }
    return out;
}

static int optimize(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                    const struct cb_player_config *config, struct sim_run_result *res, FILE *progress, char *err,
                    size_t n)
{
    struct cb_player_config best = *config, cand;
    double duration = a->duration > 0 ? a->duration : 20.0;
    const int seeds = 3;
    int evals = a->iterations_opt > 0 ? a->iterations_opt : 360;
    struct cb_rng rng;
    cb_rng_seed(&rng, a->seed, 0x0b71ULL);
    best.motion.walk.engine = CB_WALK_CPG;
    double sp;
    double fbest = evaluate(a, p, body, &best, duration, seeds, &sp, err, n);
    res->speed_before = sp;
    res->score_before = fbest;
    res->speed_after = sp;
    if (progress)
        fprintf(progress, "optimize: start score=%.4f speed=%.4f\n", fbest, sp);
    double m0[SIM_CMAES_MAX_N];
    for (int i = 0; i < N_OPT; i++)
        m0[i] = (*opt_field(&best.motion.walk.cpg, i) - opt_params[i].lo) / (opt_params[i].hi - opt_params[i].lo);
    struct sim_cmaes *es = malloc(sizeof *es);
    if (!es || sim_cmaes_init(es, N_OPT, m0, 0.1) != 0) {
        free(es);
        snprintf(err, n, "optimize: cannot set up CMA-ES");
        return -1;
    }
    for (int done = 0, gen = 1; done + es->lambda <= evals; done += es->lambda, gen++) {
        double score[SIM_CMAES_MAX_LAMBDA], gen_best = -1e9;
        sim_cmaes_ask(es, &rng);
        for (int k = 0; k < es->lambda; k++) {
            cand = best;
            double outside = opt_apply(&cand.motion.walk.cpg, es->x[k]);
            double csp;
            score[k] = evaluate(a, p, body, &cand, duration, seeds, &csp, err, n) - outside;
            if (score[k] > gen_best)
                gen_best = score[k];
            if (score[k] > fbest) {
                best = cand;
                fbest = score[k];
                res->speed_after = csp;
            }
        }
        sim_cmaes_tell(es, score);
        if (progress) {
            fprintf(progress, "optimize: generation %d evals %d gen_best=%.4f best=%.4f speed=%.4f sigma=%.4f\n", gen,
                    done + es->lambda, gen_best, fbest, res->speed_after, es->sigma);
            fflush(progress);
        }
    }
    free(es);
    res->score_after = fbest;
    print_cpg_ini(&best.motion.walk);
    return 0;
}

int sim_run_motion(const struct sim_run_args *a, const struct sim_params *p, const struct cb_body *body,
                   struct cb_player_config *config, double duration, struct sim_run_result *res, FILE *progress,
                   char *err, size_t n)
{
    if (a->engine >= 0)
        config->motion.walk.engine = a->engine;
    res->robots = 1;
    switch (a->scenario) {
    case SIM_SCENARIO_WALK:
        return run_walk(a, p, body, config, a->seed, duration, res, err, n);
    case SIM_SCENARIO_GETUP:
        return run_getup(p, body, config, a->seed, res, err, n);
    case SIM_SCENARIO_KICK:
        return run_kick(a, p, body, config, a->seed, duration, res, err, n);
    case SIM_SCENARIO_TARGETS:
        return run_targets(a, p, body, config, a->seed, duration, res, err, n);
    case SIM_SCENARIO_OPTIMIZE_WALK:
        return optimize(a, p, body, config, res, progress, err, n);
    default:
        snprintf(err, n, "not a motion scenario");
        return -1;
    }
}
