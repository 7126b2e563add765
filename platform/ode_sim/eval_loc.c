/* cerberus-eval loc: one robot walks a route of random waypoints across the
 * 2008 field while its head scans side to side, through the real simulator:
 * ODE physics, its camera rendered at 15 fps, the player's vision, world
 * model, odometry and the chosen localization engine (cb_player_cognition,
 * unchanged). At half time it stands, is teleported to a random pose
 * (kidnapped) and walks on. The estimate is compared with the true pose at
 * every camera frame.
 *
 * The route is the evaluation's, not the robot's: waypoints are steered to
 * with cb_walk_to from the true pose, so a bad estimate cannot bend the path
 * (the planner is not under test). Figures:
 *   pos_err_med/p95, head_err_med/p95_deg: over every frame except the
 *     first 10 s after the start and after the kidnap (the convergence
 *     budgets of the issue), so a filter that never converges shows up here;
 *   converge_s: from the start until the position error falls below 0.3 m
 *     and stays there until the kidnap (-1: never);
 *   kidnap_recover_s: likewise from the teleport to the end (-1: never);
 *   mirrored_s: time the estimate was nearer the mirrored pose
 *     (-x, -y, theta + pi) than the true one, while more than 0.3 m off. */
#include "eval_loc.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cb/loc.h"
#include "cb/player.h"
#include "cb/rng.h"
#include "cb/walk_to.h"
#include "sim.h"
#include "sim_camera.h"

static const char usage[] =
    "usage: cerberus-eval loc [--engine mcl|xmcl|sloc|rmcl|odometry] [--seed N] [--duration S]\n"
    "                         [--config DIR] [--body FILE] [--trace FILE.csv] [--stand] [--quiet]\n"
    "One robot walks random waypoints on the 2008 field with its head scanning, through the simulator,\n"
    "its rendered camera, the player's vision, world model and the chosen localization engine (default:\n"
    "DIR/loc.ini's), from an unknown start; kidnapped (teleported) at half time. Prints\n"
    "  loc: engine=NAME seed=N pos_err_med=... pos_err_p95=... head_err_med_deg=... head_err_p95_deg=...\n"
    "       converge_s=... kidnap_recover_s=... mirrored_s=... walk_head_err_med_deg=... frames=... falls=...\n"
    "       sim_s=... wall_s=... (walk_head_err: against the feet's mean heading instead of the torso's)\n"
    "Errors skip the first 10 s after the start and after the kidnap; converge_s and kidnap_recover_s\n"
    "are the times until the error stays below 0.3 m (-1: never). Defaults: --seed 1 --duration 120\n"
    "--config config --body DIR/nao_body.ini. --trace writes truth and estimate per frame (field frame of\n"
    "the yellow goal at +x); --stand keeps the robot standing (head scanning) instead of walking.\n"
    "Exit status: 0 done, 1 a file failed, 2 bad arguments.\n";

#define CONVERGED_M 0.3   /* m: "found" */
#define SETTLE_S 10.0     /* s: errors counted from this long after the start and the kidnap */
#define MAX_FRAMES 20000  /* 22 simulated minutes at 15 fps */

struct loc_eval_args {
    int engine;           /* enum cb_loc_engine_id, -1: loc.ini's */
    uint64_t seed;
    double duration;      /* s */
    const char *config_dir;
    const char *body_file;
    const char *trace;    /* CSV of truth and estimate per frame, or NULL */
    int stand;            /* 1: stand with the head scanning instead of walking the route */
    int quiet;
};

struct loc_sample {
    double t;             /* s */
    float pos_err;        /* m */
    float head_err;       /* rad, absolute, against the torso's heading */
    float walk_head_err;  /* rad, absolute, against the feet's mean heading */
    int mirrored;
};

struct loc_eval {
    struct sim_world world;
    struct sim_camera camera;
    struct cb_body body;
    struct cb_player_config config;
    struct loc_sample s[MAX_FRAMES];
    int n;
    FILE *trace;
    float pos[MAX_FRAMES], head[MAX_FRAMES], walk_head[MAX_FRAMES]; /* report's working copies */
};

static int bad(const char *what, const char *arg)
{
    fprintf(stderr, "cerberus-eval loc: %s: '%s' (see --help)\n", what, arg ? arg : "");
    return 2;
}

static int parse_args(int argc, char **argv, struct loc_eval_args *a)
{
    a->engine = -1;
    a->seed = 1;
    a->duration = 120.0;
    a->config_dir = "config";
    a->body_file = NULL;
    a->trace = NULL;
    a->stand = 0;
    a->quiet = 0;
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end;
        if (strcmp(o, "--help") == 0 || strcmp(o, "-h") == 0) {
            fputs(usage, stdout);
            return 1;
        } else if (strcmp(o, "--quiet") == 0) {
            a->quiet = 1;
            continue;
        } else if (strcmp(o, "--stand") == 0) {
            a->stand = 1;
            continue;
        }
        if (!v)
            return bad("missing value after", o);
        i++;
        errno = 0;
        if (strcmp(o, "--engine") == 0) {
            a->engine = cb_loc_engine_from_name(v);
            if (a->engine < 0)
                return bad("--engine: expected mcl, xmcl, sloc, rmcl or odometry, got", v);
        } else if (strcmp(o, "--seed") == 0) {
            unsigned long long s = strtoull(v, &end, 10);
            if (end == v || *end || errno || v[0] == '-')
                return bad("--seed: expected a non-negative integer, got", v);
            a->seed = s;
        } else if (strcmp(o, "--duration") == 0) {
            double d = strtod(v, &end);
            if (end == v || *end || errno || !(d >= 2.0 && d <= MAX_FRAMES / 15.0))
                return bad("--duration: expected seconds in 2..1333, got", v);
            a->duration = d;
        } else if (strcmp(o, "--config") == 0) {
            a->config_dir = v;
        } else if (strcmp(o, "--body") == 0) {
            a->body_file = v;
        } else if (strcmp(o, "--trace") == 0) {
            a->trace = v;
        } else {
            return bad("unknown option", o);
        }
    }
    return 0;
}

static int load(struct loc_eval *e, const struct loc_eval_args *a)
{
    struct cb_config_error err;
    char body[1024];
    cb_player_default_config(&e->config);
    if (cb_player_load_config(a->config_dir, &e->config, &err) != 0) {
        fprintf(stderr, "cerberus-eval loc: %s\n", err.message);
        return -1;
    }
    snprintf(body, sizeof body, "%s/nao_body.ini", a->config_dir);
    if (cb_body_load_file(a->body_file ? a->body_file : body, &e->body, &err) != 0) {
        fprintf(stderr, "cerberus-eval loc: %s\n", err.message);
        return -1;
    }
    if (a->engine >= 0)
        e->config.loc.engine = a->engine;
    e->config.loc.init = CB_LOC_INIT_UNKNOWN;
    return 0;
}

static struct cb_pose2d random_pose(struct cb_rng *rng)
{
    const struct cb_field *f = &cb_field_2008;
    float mx = 0.5f * f->length - 0.4f, my = 0.5f * f->width - 0.4f;
    return cb_pose2d_make(cb_rng_range(rng, -mx, mx), cb_rng_range(rng, -my, my), cb_rng_range(rng, -CB_PI, CB_PI));
}

static struct cb_pose2d true_pose(const struct sim_world *w)
{
    double p[3];
    sim_robot_torso_pose(w, 0, p);
    return cb_pose2d_make((float)p[0], (float)p[1], (float)p[2]);
}

/* The walking frame's heading: the circular mean of both feet's yaw. The
 * torso (the robot frame of the percepts, cb/camera_matrix.h) yaws about it
 * with every step; this is the heading the gait averages to. */
static float walk_heading(const struct sim_world *w, const struct cb_body *b)
{
    double c = 0, s = 0;
    for (int f = 0; f < 2; f++) {
        const dReal *R = dBodyGetRotation(w->robots[0].body[b->foot_link[f]]);
        double yaw = atan2(R[4], R[0]);
        c += cos(yaw);
        s += sin(yaw);
    }
    return (float)atan2(s, c);
}

static void request(struct sim_robot *rb, int type, const struct cb_walk_request *walk)
{
    memset(&rb->request, 0, sizeof rb->request);
    rb->request_on = 1;
    rb->request.type = type;
    if (walk)
        rb->request.walk = *walk;
    rb->request.head.mode = CB_HEAD_SCAN_GOALIE;
}

/* The estimate against the truth, both in the world frame (x towards the
 * yellow goal); the player's field frame has x towards the goal it attacks. */
static void record(struct loc_eval *e, double t)
{
    const struct cb_player *p = &e->world.robots[0].player;
    const struct cb_pose_estimate *est = &p->robot.pose;
    if (e->n >= MAX_FRAMES)
        return;
    struct cb_pose2d truth = true_pose(&e->world), q = est->pose;
    if (!p->loc.opponent_goal_yellow)
        q = cb_pose2d_make(-q.x, -q.y, cb_angle_normalize(q.theta + CB_PI));
    struct loc_sample *s = &e->s[e->n++];
    s->t = t;
    if (!est->valid) {
        s->pos_err = 1e3f;
        s->head_err = CB_PI;
        s->walk_head_err = CB_PI;
        s->mirrored = 0;
        if (e->trace)
            fprintf(e->trace, "%.3f,%.3f,%.3f,%.4f,,,,,%d,%d\n", t, truth.x, truth.y, truth.theta,
                    p->robot.percepts.n_posts, p->robot.world.n_objects);
        return;
    }
    s->pos_err = hypotf(q.x - truth.x, q.y - truth.y);
    s->head_err = fabsf(cb_angle_diff(q.theta, truth.theta));
    s->walk_head_err = fabsf(cb_angle_diff(q.theta, walk_heading(&e->world, &e->body)));
    float mirror = hypotf(q.x + truth.x, q.y + truth.y);
    s->mirrored = s->pos_err > CONVERGED_M && mirror < s->pos_err;
    if (e->trace)
        fprintf(e->trace, "%.3f,%.3f,%.3f,%.4f,%.3f,%.3f,%.4f,%.3f,%d,%d\n", t, truth.x, truth.y, truth.theta, q.x, q.y,
                q.theta, est->confidence, p->robot.percepts.n_posts, p->robot.world.n_objects);
}

/* Seconds from t0 until the error stays below CONVERGED_M up to t1; -1 never. */
static double settle_time(const struct loc_eval *e, double t0, double t1)
{
    double since = -1;
    for (int k = 0; k < e->n; k++) {
        const struct loc_sample *s = &e->s[k];
        if (s->t < t0 || s->t >= t1)
            continue;
        if (s->pos_err >= CONVERGED_M)
            since = -1;
        else if (since < 0)
            since = s->t;
    }
    return since < 0 ? -1 : since - t0;
}

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static float quantile(float *v, int n, float q)
{
    if (n == 0)
        return -1;
    qsort(v, (size_t)n, sizeof *v, cmp_float);
    int k = (int)floorf(q * (float)(n - 1) + 0.5f);
    return v[k];
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void report(struct loc_eval *e, const struct loc_eval_args *a, double kidnap_t, double end_t, double wall)
{
    float *pos = e->pos, *head = e->head, *walk_head = e->walk_head;
    int m = 0, mirrored = 0;
    for (int k = 0; k < e->n; k++) {
        const struct loc_sample *s = &e->s[k];
        mirrored += s->mirrored;
        int settling = s->t < SETTLE_S || (s->t >= kidnap_t && s->t < kidnap_t + SETTLE_S);
        if (settling)
            continue;
        pos[m] = s->pos_err;
        head[m] = s->head_err * (180.0f / CB_PI);
        walk_head[m] = s->walk_head_err * (180.0f / CB_PI);
        m++;
    }
    float pm = quantile(pos, m, 0.5f), p95 = quantile(pos, m, 0.95f);
    float hm = quantile(head, m, 0.5f), h95 = quantile(head, m, 0.95f);
    float wm = quantile(walk_head, m, 0.5f);
    printf("loc: engine=%s seed=%llu pos_err_med=%.3f pos_err_p95=%.3f head_err_med_deg=%.2f head_err_p95_deg=%.2f "
           "converge_s=%.2f kidnap_recover_s=%.2f mirrored_s=%.2f walk_head_err_med_deg=%.2f frames=%d falls=%d "
           "sim_s=%.1f wall_s=%.1f\n",
           cb_loc_engine_name(e->config.loc.engine), (unsigned long long)a->seed, pm, p95, hm, h95,
           settle_time(e, 0, kidnap_t), settle_time(e, kidnap_t, end_t + 1), mirrored / 15.0, wm, e->n,
           e->world.robots[0].falls, end_t, wall);
}

static int run(struct loc_eval *e, const struct loc_eval_args *a)
{
    char err[256];
    struct sim_params sp;
    sim_default_params(&sp);
    if (sim_world_create(&e->world, &sp, &e->body, &e->config, 1, a->seed, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-eval loc: %s\n", err);
        return 1;
    }
    struct sim_world *w = &e->world;
    struct sim_robot *rb = &w->robots[0];
    struct cb_rng rng;
    cb_rng_seed(&rng, a->seed, 0x10cULL);
    struct cb_pose2d start = random_pose(&rng), target = random_pose(&rng);
    sim_robot_place(w, 0, start.x, start.y, start.theta, e->config.motion.stand_pose, 0);
    struct cb_pose2d b = random_pose(&rng);
    sim_ball_place(w, b.x, b.y);
    sim_camera_init(&e->camera, 320, NULL, a->seed);
    sim_world_set_camera(w, &e->camera);
    struct cb_walk_to_params wp;
    cb_walk_to_default_params(&wp);
    wp.tol_angle = CB_PI; /* waypoints: any heading */
    const double kidnap_t = 0.5 * a->duration, stand_s = 1.0;
    const long cycles = lround(a->duration * 1e6 / SIM_CYCLE_US);
    int kidnapped = 0;
    double t0 = wall_now(), next_progress = t0 + 2.0;
    for (long c = 0; c < cycles; c++) {
        double t = (double)w->now * 1e-6;
        if (!kidnapped && t >= kidnap_t - stand_s && t < kidnap_t) {
            request(rb, CB_MOTION_STAND, NULL);
        } else if (!kidnapped && t >= kidnap_t) {
            struct cb_pose2d k = random_pose(&rng);
            sim_robot_place(w, 0, k.x, k.y, k.theta, e->config.motion.stand_pose, 0);
            kidnapped = 1;
        } else {
            struct cb_walk_request wr;
            if (cb_walk_to(&wp, true_pose(w), target, &wr))
                target = random_pose(&rng);
            request(rb, a->stand ? CB_MOTION_STAND : CB_MOTION_WALK, a->stand ? NULL : &wr);
        }
        sim_world_cycle(w);
        if (sim_world_frame_cycle(c))
            record(e, t);
        if (!a->quiet && wall_now() >= next_progress) {
            next_progress += 2.0;
            fprintf(stderr, "progress: sim_s=%.1f of %.1f frames=%d falls=%d\n", t, a->duration, e->n, rb->falls);
        }
    }
    report(e, a, kidnap_t, (double)w->now * 1e-6, wall_now() - t0);
    sim_world_destroy(w);
    return 0;
}

int eval_loc_main(int argc, char **argv)
{
    struct loc_eval_args a;
    int r = parse_args(argc, argv, &a);
    if (r != 0)
        return r == 1 ? 0 : r;
    struct loc_eval *e = calloc(1, sizeof *e);
    if (!e) {
        fprintf(stderr, "cerberus-eval loc: out of memory\n");
        return 1;
    }
    if (a.trace) {
        e->trace = fopen(a.trace, "w");
        if (!e->trace) {
            fprintf(stderr, "cerberus-eval loc: %s: cannot write\n", a.trace);
            free(e);
            return 1;
        }
        fprintf(e->trace, "t_s,true_x,true_y,true_theta,est_x,est_y,est_theta,confidence,posts_seen,world_objects\n");
    }
    int status = load(e, &a) != 0 ? 1 : run(e, &a);
    if (e->trace)
        fclose(e->trace);
    free(e);
    return status;
}
