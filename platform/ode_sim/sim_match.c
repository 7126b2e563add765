/* The match (sim_match.h): world, referee, network and camera put together. */
#define _POSIX_C_SOURCE 199309L
#include "sim_match.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cb/gc_packet.h"
#include "cb/plan_layers.h"
#include "cb/team_packet.h"
#include "cblcm_match_t.h"
#include "sim_camera.h"
#include "sim_network.h"
#include "sim_referee.h"

#define ERR_BINS 1000     /* loc error histogram: 1 cm bins up to 10 m */
#define STUCK_WINDOW_S 30.0

struct match {
    struct sim_world world;
    struct sim_referee ref;
    struct sim_network net;
    struct sim_camera camera; /* the robots' cameras (sim_camera.h) */
    struct cb_player_config config;
    uint32_t err_hist[CB_MAX_ROBOTS][ERR_BINS];
    uint32_t last_cognition[CB_MAX_ROBOTS];
    cb_time_us last_sent[CB_MAX_ROBOTS]; /* its last team message */
    double stuck_from[CB_MAX_ROBOTS][2];
    double stuck_walk_s[CB_MAX_ROBOTS];
    int team[CB_MAX_ROBOTS], number[CB_MAX_ROBOTS];
    int was_fallen[CB_MAX_ROBOTS]; /* CB_MATCH_FALLS trace */
    int was_removed[CB_MAX_ROBOTS]; /* ... its removals so far */
    uint32_t ball_frame[CB_MAX_ROBOTS]; /* CB_MATCH_BALLS trace */
    int trace_balls;
    int trace_every;
    int trace_falls, trace_state;
};

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void sim_match_default_args(struct sim_match_args *a)
{
    memset(a, 0, sizeof *a);
    a->seed = 1;
    a->per_team = 2;
    a->half_s = 600.0;
    a->home = CB_PLAN_MARKET;
    a->away = CB_PLAN_CHASER;
    a->width = 320;
    a->remove_number = 2;
    a->drill_trial_s = 60.0; /* used only with drill_trials > 0 */
    a->config_dir = "config";
    a->body_file = "config/nao_body.ini";
}

/* sim_camera's off: a removed robot's camera is off (it stands off the field). */
static int camera_off(const void *ctx, int r)
{
    const struct sim_referee *ref = ctx;
    return ref->robots[r].penalty != 0;
}

/* Robot r's true pose in its team's field frame. */
static void truth_in_team_frame(const struct match *m, int r, double out[3])
{
    double t[3];
    sim_robot_torso_pose(&m->world, r, t);
    int plus_x = m->ref.colour[m->team[r]] == CB_GC_TEAM_BLUE;
    out[0] = plus_x ? t[0] : -t[0];
    out[1] = plus_x ? t[1] : -t[1];
    out[2] = plus_x ? t[2] : t[2] + M_PI;
}

static double hist_median(const uint32_t *h, int n)
{
    uint64_t total = 0, acc = 0;
    for (int i = 0; i < n; i++)
        total += h[i];
    if (!total)
        return -1.0;
    for (int i = 0; i < n; i++) {
        acc += h[i];
        if (2 * acc >= total)
            return (i + 0.5) * 0.01;
    }
    return (n - 0.5) * 0.01;
}

static int setup(struct match *m, const struct sim_match_args *a, char *err, size_t n)
{
    struct cb_body body;
    struct cb_config_error cerr;
    char msg[400];
    if (cb_body_load_file(a->body_file, &body, &cerr) != 0) {
        snprintf(err, n, "%s", cb_config_error_format(&cerr, msg, sizeof msg));
        return -1;
    }
    cb_player_default_config(&m->config);
    if (cb_player_load_config(a->config_dir, &m->config, &cerr) != 0) {
        snprintf(err, n, "%s", cb_config_error_format(&cerr, msg, sizeof msg));
        return -1;
    }
    int robots = 2 * a->per_team;
    struct sim_params p;
    sim_default_params(&p);
    if (sim_world_create(&m->world, &p, &body, &m->config, robots, a->seed, err, n) != 0)
        return -1;
    int home_number = m->config.player.team_number, away_number = home_number + 1;
    for (int r = 0; r < robots; r++) {
        m->team[r] = r / a->per_team;
        m->number[r] = r % a->per_team + 1;
    }
    struct sim_referee_params rp;
    sim_referee_default_params(&rp);
    rp.half_s = a->half_s;
    if (a->ready_s > 0)
        rp.ready_s = a->ready_s;
    sim_referee_init(&m->ref, &rp, robots, m->team, m->number, home_number, away_number);
    struct sim_network_params np;
    sim_network_default_params(&np);
    np.loss = a->loss;
    sim_network_init(&m->net, &np, a->seed);
    /* Each robot: its team, number, colour and behaviour, and localization
     * started where it is put: its kick-off position. */
    struct cb_player_config *c = malloc(sizeof *c);
    if (!c) {
        snprintf(err, n, "out of memory");
        return -1;
    }
    struct cb_player_config *away = NULL; /* NULL: the away team plays m->config too */
    if (a->away_config_dir) {
        if (!(away = malloc(sizeof *away))) {
            free(c);
            snprintf(err, n, "out of memory");
            return -1;
        }
        cb_player_default_config(away);
        if (cb_player_load_config(a->away_config_dir, away, &cerr) != 0) {
            snprintf(err, n, "away team: %s", cb_config_error_format(&cerr, msg, sizeof msg));
            free(away);
            free(c);
            return -1;
        }
    }
    for (int r = 0; r < robots; r++) {
        *c = m->team[r] && away ? *away : m->config;
        c->player.team_number = m->team[r] ? away_number : home_number;
        c->player.player_number = m->number[r];
        c->player.team_color = m->ref.colour[m->team[r]] == CB_GC_TEAM_BLUE ? CB_TEAM_BLUE : CB_TEAM_RED;
        c->plan.behaviour = m->team[r] ? a->away : a->home;
        struct cb_pose2d k = cb_game_state_kickoff_pose(m->number[r], m->team[r] == m->ref.kickoff_team);
        c->loc.start[0] = k.x;
        c->loc.start[1] = k.y;
        c->loc.start[2] = k.theta;
        c->loc.init = CB_LOC_INIT_START;
        c->loc.opponent_goal_yellow = c->player.team_color == CB_TEAM_BLUE;
        cb_player_init(&m->world.robots[r].player, c, a->seed * 1000003u + (uint64_t)r);
        double pose[3];
        sim_referee_kickoff_pose(&m->ref, r, pose);
        sim_robot_place(&m->world, r, pose[0], pose[1], pose[2], c->motion.stand_pose, 0.0);
        truth_in_team_frame(m, r, m->stuck_from[r]);
    }
    free(away);
    free(c);
    struct render_realism real;
    render_realism_default(&real);
    /* The renderer's motion blur averages up to 24 taps per pixel and plane
     * (render.c): 10x the rest of the frame while walking. Off unless asked. */
    if (!a->blur)
        real.exposure = 0.0f;
    if (sim_camera_init_match(&m->camera, a->width, &real, a->seed, a->bodies, camera_off, &m->ref) != 0) {
        snprintf(err, n, "camera width %d: must be 320 or 640", a->width);
        return -1;
    }
    sim_world_set_camera(&m->world, &m->camera);
    m->world.profile = 1;
    m->trace_falls = getenv("CB_MATCH_FALLS") != NULL;
    const char *debug = getenv("CB_MATCH_DEBUG");
    m->trace_state = debug != NULL;
    m->trace_every = debug && debug[0] == '2' ? 10 : 100; /* cycles: 1 s, or 0.1 s with CB_MATCH_DEBUG=2 */
    m->trace_balls = getenv("CB_MATCH_BALLS") != NULL;
    return 0;
}

/* The referee's packet to every robot, through the core's parser; now and
 * then a packet for other teams and a truncated one, which they must ignore. */
static void send_gc(struct match *m, cb_time_us now)
{
    struct cb_gc_packet pk;
    uint8_t buf[CB_GC_PACKET_SIZE], junk[CB_GC_PACKET_SIZE];
    sim_referee_packet(&m->ref, &pk);
    cb_gc_encode(&pk, buf);
    int extra = m->ref.packets_sent % 20 == 0;
    if (extra) {
        struct cb_gc_packet other = pk;
        other.teams[0].team_number = 50;
        other.teams[1].team_number = 51;
        cb_gc_encode(&other, junk);
    }
    for (int r = 0; r < m->world.n_robots; r++) {
        struct cb_player *pl = &m->world.robots[r].player;
        struct cb_game g = pl->robot.game;
        int team = pl->robot.team_number, number = pl->robot.player_number;
        if (extra) {
            cb_game_state_packet_in(&g, junk, sizeof junk, team, number, now);
            cb_game_state_packet_in(&g, buf, CB_GC_PACKET_SIZE - 10, team, number, now);
        }
        cb_game_state_packet_in(&g, buf, sizeof buf, team, number, now);
        cb_player_game_in(pl, &g, now);
    }
}

/* Every robot's GameController return packets (ALIVE once a second, the
 * chest button's requests) to the referee; the link is lossless, like the
 * GameController's own packets to the robots. */
static void gc_returns(struct match *m, cb_time_us now)
{
    for (int r = 0; r < m->world.n_robots; r++) {
        uint8_t buf[CB_GC_RETURN_SIZE];
        size_t len = cb_player_gc_return_out(&m->world.robots[r].player, now, buf);
        if (len)
            sim_referee_return_in(&m->ref, &m->world, buf, len, (double)now * 1e-6);
    }
}

/* Removal for the takeover figure: the home attacker goes off; the time
 * until a teammate plays its role. With silence_at_s the attacker stays on
 * and only its messages stop (a dead radio): the time counts from its last
 * message. */
struct takeover {
    int robot, role, done, silent;
    cb_time_us at;
};

static void network(struct match *m, const struct sim_match_args *a, struct sim_match_result *res, cb_time_us now,
                    struct takeover *tk)
{
    struct sim_world *w = &m->world;
    for (int r = 0; r < w->n_robots; r++) {
        struct cb_player *pl = &w->robots[r].player;
        if (pl->cognition_cycles == m->last_cognition[r])
            continue;
        m->last_cognition[r] = pl->cognition_cycles;
        int behaviour = m->team[r] ? a->away : a->home;
        if (behaviour == CB_PLAN_CHASER)
            continue; /* the baseline does not talk */
        if (tk->silent && r == tk->robot)
            continue; /* its radio is dead */
        struct cb_team_message msg;
        uint8_t buf[CB_TEAM_PACKET_SIZE];
        cb_player_team_out(pl, now, &msg);
        size_t len = cb_team_packet_encode(&msg, buf, sizeof buf);
        sim_network_send(&m->net, r, w->n_robots, buf, len, now);
        res->robot[r].msgs_sent++;
        m->last_sent[r] = now;
    }
    struct sim_net_packet pk;
    while (sim_network_poll(&m->net, now, &pk)) {
        struct cb_team_message msg;
        struct cb_player *pl = &w->robots[pk.receiver].player;
        if (cb_team_packet_parse(pk.data, (size_t)pk.len, &msg) != CB_TEAM_PACKET_OK) {
            pl->robot.team.messages_dropped++; /* malformed or foreign code */
            continue;
        }
        cb_player_team_in(pl, &msg, now); /* drops other teams' and its own */
    }
}

/* Localization error and stuck robots, once per cognition cycle in play. */
static void watch(struct match *m, struct sim_match_result *res, int r)
{
    struct sim_world *w = &m->world;
    struct cb_player *pl = &w->robots[r].player;
    if (m->ref.state != CB_GC_PLAYING || m->ref.robots[r].penalty)
        return;
    double t[3];
    truth_in_team_frame(m, r, t);
    double e = hypot(pl->robot.pose.pose.x - t[0], pl->robot.pose.pose.y - t[1]);
    int bin = (int)(e / 0.01);
    m->err_hist[r][bin < 0 ? 0 : bin >= ERR_BINS ? ERR_BINS - 1 : bin]++;
    const struct cb_motion_request *q = &pl->exchange.request;
    int walking = q->type == CB_MOTION_WALK && fabsf(q->walk.vx) + fabsf(q->walk.vy) > 0.3f && !w->robots[r].fallen;
    double dt = 0.07; /* watch() runs every 7th 10 ms cycle */
    if (!walking) {
        m->stuck_walk_s[r] = 0.0;
        memcpy(m->stuck_from[r], t, sizeof m->stuck_from[r]);
        return;
    }
    m->stuck_walk_s[r] += dt;
    if (m->stuck_walk_s[r] >= STUCK_WINDOW_S) {
        if (hypot(t[0] - m->stuck_from[r][0], t[1] - m->stuck_from[r][1]) < 0.05)
            res->robot[r].stuck++;
        m->stuck_walk_s[r] = 0.0;
        memcpy(m->stuck_from[r], t, sizeof m->stuck_from[r]);
    }
}

/* CB_MATCH_FALLS: every fall, with what the robot was doing and how near
 * the nearest other robot was; every removal, with the rule that took it. */
static void trace_falls(struct match *m)
{
    struct sim_world *w = &m->world;
    for (int r = 0; r < w->n_robots; r++) {
        const struct cb_player *pl = &w->robots[r].player;
        if (w->robots[r].fallen && !m->was_fallen[r]) {
            double b[2], t[3];
            sim_ball_pos(w, b);
            sim_robot_torso_pose(w, r, t);
            fprintf(stderr, "fall t=%.1f r%d action=%s req=%d v=%.2f,%.2f,%.2f ball_d=%.2f nearest_robot=",
                    (double)w->now * 1e-6, r, cb_action_names[pl->plan.action], pl->exchange.request.type,
                    pl->exchange.request.walk.vx, pl->exchange.request.walk.vy, pl->exchange.request.walk.vturn,
                    hypot(b[0] - t[0], b[1] - t[1]));
            double best = 99, bearing = 0;
            int nearest = -1;
            for (int k = 0; k < w->n_robots; k++) {
                double u[3];
                sim_robot_torso_pose(w, k, u);
                if (k != r && hypot(u[0] - t[0], u[1] - t[1]) < best) {
                    best = hypot(u[0] - t[0], u[1] - t[1]);
                    bearing = cb_angle_normalize((float)(atan2(u[1] - t[1], u[0] - t[0]) - t[2]));
                    nearest = k;
                }
            }
            fprintf(stderr, "%.2f r%d bearing=%.0f %s\n", best, nearest, bearing * 180.0 / M_PI,
                    nearest >= 0 && w->robots[nearest].fallen ? "lying" : "up");
        }
        m->was_fallen[r] = w->robots[r].fallen;
        const struct sim_referee_robot *rr = &m->ref.robots[r];
        int removed = rr->removals_fallen + rr->removals_leaving;
        if (removed != m->was_removed[r]) {
            if (rr->penalty == SIM_PENALTY_LEAVING)
                fprintf(stderr, "removal t=%.1f r%d leaving the field\n", (double)w->now * 1e-6, r);
            else
                fprintf(stderr, "removal t=%.1f r%d fallen: %.1f s lying without a get-up, %.1f s down\n",
                        (double)w->now * 1e-6, r, rr->pickup_lying_s, rr->pickup_down_s);
            m->was_removed[r] = removed;
        }
    }
}

/* CB_MATCH_BALLS: every ball percept (each new frame) more than 1 m from
 * the true ball, put on the field with the true torso pose. */
static void trace_ball_percepts(struct match *m)
{
    struct sim_world *w = &m->world;
    for (int r = 0; r < w->n_robots; r++) {
        const struct cb_percepts *pc = &w->robots[r].player.robot.percepts;
        if (pc->frame == m->ball_frame[r])
            continue;
        m->ball_frame[r] = pc->frame;
        double b[2], t[3];
        sim_ball_pos(w, b);
        sim_robot_torso_pose(w, r, t);
        for (int i = 0; i < pc->n_balls; i++) {
            const struct cb_ball_percept *bp = &pc->balls[i];
            double a = t[2] + bp->bearing, x = t[0] + bp->dist * cos(a), y = t[1] + bp->dist * sin(a);
            double err = hypot(x - b[0], y - b[1]);
            if (err > 1.0)
                fprintf(stderr,
                        "falseball t=%.2f r%d dist=%.2f bearing=%.2f u=%d v=%d rad=%d conf=%.2f true_d=%.2f "
                        "at=%.2f,%.2f err=%.2f\n",
                        (double)w->now * 1e-6, r, bp->dist, bp->bearing, bp->u, bp->v, bp->radius, bp->confidence,
                        hypot(b[0] - t[0], b[1] - t[1]), x, y, err);
        }
    }
}

/* CB_MATCH_DEBUG: every robot's action, role, ball (world model: d,
 * bearing, d', frames unseen; planner: its last field position), pose
 * estimate and truth, each second (=2: every 0.1 s). */
static void trace_state(struct match *m)
{
    struct sim_world *w = &m->world;
    double b[2];
    sim_ball_pos(w, b);
    fprintf(stderr, "t=%.0f st=%d ball=%.2f,%.2f", (double)w->now * 1e-6, m->ref.state, b[0], b[1]);
    for (int r = 0; r < w->n_robots; r++) {
        const struct cb_player *pl = &w->robots[r].player;
        const struct cb_ball_estimate *wb = &pl->robot.world.ball;
        double t[3];
        truth_in_team_frame(m, r, t);
        fprintf(stderr,
                " | r%d %s a=%d bk=%d wb=%.2f,%.2f,%.2f,%d lb=%.2f,%.2f est=%.2f,%.2f,%.1f tru=%.2f,%.2f,%.1f f=%d "
                "v=%.1f,%.1f,%.1f",
                r, cb_action_names[pl->plan.action], pl->robot.team.my_role, wb->known, wb->dist, wb->bearing,
                wb->ddist, wb->frames_unseen, pl->plan.last_ball_field.x, pl->plan.last_ball_field.y,
                pl->robot.pose.pose.x, pl->robot.pose.pose.y, pl->robot.pose.pose.theta, t[0], t[1],
                cb_angle_normalize((float)t[2]), w->robots[r].fallen, pl->exchange.request.walk.vx,
                pl->exchange.request.walk.vy, pl->exchange.request.walk.vturn);
    }
    fprintf(stderr, "\n");
}

/* Debugging traces on stderr, chosen by the environment (see each). */
static void trace(struct match *m)
{
    if (m->trace_falls)
        trace_falls(m);
    if (m->trace_balls)
        trace_ball_percepts(m);
    if (m->trace_state && m->world.cycles % m->trace_every == 0)
        trace_state(m);
}

static int blown_up(const struct sim_world *w)
{
    double b[2];
    sim_ball_pos(w, b);
    if (!isfinite(b[0]) || !isfinite(b[1]))
        return 1;
    for (int r = 0; r < w->n_robots; r++) {
        double t[3];
        sim_robot_torso_pose(w, r, t);
        if (!isfinite(t[0]) || !isfinite(t[1]) || fabs(t[0]) > 20 || fabs(t[1]) > 20)
            return 1;
    }
    return 0;
}

static void publish_match(struct match *m, struct cb_telemetry_out *out)
{
    cblcm_match_t mm;
    memset(&mm, 0, sizeof mm);
    mm.stamp_us = m->world.now;
    mm.game_state = m->ref.state;
    mm.first_half = (int8_t)m->ref.first_half;
    mm.secs_remaining = (int32_t)ceil(m->ref.clock_s);
    mm.kickoff_team = m->ref.team_number[m->ref.kickoff_team];
    for (int t = 0; t < 2; t++) {
        int c = m->ref.colour[t];
        mm.team_numbers[c] = m->ref.team_number[t];
        mm.score[c] = m->ref.score[t];
    }
    for (int r = 0; r < m->world.n_robots && r < 12; r++) {
        int slot = m->ref.colour[m->team[r]] * CB_MAX_TEAM + m->number[r] - 1;
        if (slot >= 0 && slot < 12)
            mm.penalized_secs[slot] = (int32_t)ceil(m->ref.robots[r].penalty_left_s);
    }
    char event[32];
    snprintf(event, sizeof event, "goals %d outs %d", m->ref.goals, m->ref.outs);
    mm.event = event;
    CB_TELEMETRY_SEND(out, CB_CH_MATCH, cblcm_match_t, &mm);
}

static void takeover_step(struct match *m, const struct sim_match_args *a, struct takeover *tk,
                          struct sim_match_result *res)
{
    struct sim_world *w = &m->world;
    double played = a->half_s - m->ref.clock_s;
    if (tk->robot < 0 && !tk->done && a->silence_at_s > 0 && m->ref.first_half && m->ref.state == CB_GC_PLAYING &&
        played >= a->silence_at_s) {
        for (int r = 0; r < w->n_robots; r++)
            if (m->team[r] == 0 && w->robots[r].player.robot.team.my_role == CB_ROLE_ATTACKER)
                tk->robot = r;
        if (tk->robot >= 0) {
            tk->role = CB_ROLE_ATTACKER;
            tk->silent = 1;
            tk->at = m->last_sent[tk->robot]; /* from its last message */
        }
    } else if (tk->robot < 0 && !tk->done && a->remove_at_s > 0 && m->ref.first_half &&
               m->ref.state == CB_GC_PLAYING && played >= a->remove_at_s) {
        for (int r = 0; r < w->n_robots; r++)
            if (m->team[r] == 0 && w->robots[r].player.robot.team.my_role == CB_ROLE_ATTACKER)
                tk->robot = r;
        if (tk->robot < 0)
            for (int r = 0; r < w->n_robots; r++)
                if (m->team[r] == 0 && m->number[r] == a->remove_number)
                    tk->robot = r;
        if (tk->robot >= 0) {
            tk->role = w->robots[tk->robot].player.robot.team.my_role;
            tk->at = w->now;
            sim_referee_remove(&m->ref, w, tk->robot, SIM_PENALTY_PICKUP);
        }
    } else if (tk->robot >= 0 && !tk->done) {
        for (int r = 0; r < w->n_robots; r++)
            if (r != tk->robot && m->team[r] == 0 && w->robots[r].player.robot.team.my_role == tk->role) {
                res->takeover_s = (double)(w->now - tk->at) * 1e-6;
                tk->done = 1;
            }
    }
}

/* The play figures of this cycle (sim_play_stats.h). */
static void play_stats(struct match *m, struct sim_match_result *res)
{
    struct sim_world *w = &m->world;
    double err[CB_MAX_ROBOTS];
    int kick[CB_MAX_ROBOTS], action[CB_MAX_ROBOTS];
    for (int r = 0; r < w->n_robots; r++) {
        const struct cb_player *pl = &w->robots[r].player;
        double t[3];
        truth_in_team_frame(m, r, t);
        err[r] = hypot(pl->robot.pose.pose.x - t[0], pl->robot.pose.pose.y - t[1]);
        kick[r] = pl->exchange.request.type == CB_MOTION_KICK;
        action[r] = pl->plan.action;
    }
    sim_play_stats_step(&res->play, w, &m->ref, m->team, err, kick, action, SIM_CYCLE_US * 1e-6);
}

static void finish(struct match *m, struct sim_match_result *res)
{
    struct sim_world *w = &m->world;
    uint32_t all[ERR_BINS];
    memset(all, 0, sizeof all);
    res->robots = w->n_robots;
    res->score[0] = m->ref.score[0];
    res->score[1] = m->ref.score[1];
    res->ball_lost = m->ref.ball_lost;
    res->outs = m->ref.outs;
    res->finished = m->ref.finished;
    for (int r = 0; r < w->n_robots; r++) {
        struct sim_match_robot *o = &res->robot[r];
        const struct cb_player *pl = &w->robots[r].player;
        o->team = m->team[r];
        o->number = m->number[r];
        o->goals = m->ref.robots[r].goals;
        o->own_goals = m->ref.robots[r].own_goals;
        res->own_goals[o->team] += o->own_goals;
        o->falls = w->robots[r].falls;
        o->role_switches = pl->plan.role_switches;
        o->removals = m->ref.robots[r].removals_fallen + m->ref.robots[r].removals_leaving;
        o->removals_leaving = m->ref.robots[r].removals_leaving;
        o->loc_err_med = hist_median(m->err_hist[r], ERR_BINS);
        o->msgs_received = pl->robot.team.messages_received;
        o->msgs_dropped = pl->robot.team.messages_dropped;
        o->gc_received = pl->robot.game.packets_received;
        o->gc_ignored = pl->robot.game.packets_ignored;
        o->gc_returns = m->ref.robots[r].returns;
        for (int i = 0; i < ERR_BINS; i++)
            all[i] += m->err_hist[r][i];
        res->falls += o->falls;
        if (o->team == 0)
            res->falls_home += o->falls;
        res->stuck += o->stuck;
        res->removals += o->removals;
        res->msgs_sent += o->msgs_sent;
        res->msgs_dropped += o->msgs_dropped;
    }
    res->loc_err_med = hist_median(all, ERR_BINS);
}

int sim_match_run(const struct sim_match_args *a, struct sim_match_result *res, FILE *progress, char *err,
                  size_t err_size)
{
    memset(res, 0, sizeof *res);
    res->takeover_s = -1.0;
    sim_play_stats_init(&res->play);
    if (a->per_team < 1 || a->per_team > CB_MAX_TEAM) {
        snprintf(err, err_size, "robots per team %d: must be 1..%d", a->per_team, CB_MAX_TEAM);
        return -1;
    }
    if (a->drill_trials > 0 && (a->per_team != 1 || !(a->drill_trial_s > 0) ||
                                a->half_s < a->drill_trials * (a->drill_trial_s + 2.0))) {
        snprintf(err, err_size, "the drill plays one robot a team, trials of > 0 s, in a first half long enough for them");
        return -1;
    }
    struct match *m = calloc(1, sizeof *m);
    if (!m) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    int rc = -1;
    lcm_eventlog_t *log = NULL;
    struct cb_telemetry_out out;
    memset(&out, 0, sizeof out);
    if (setup(m, a, err, err_size) != 0)
        goto done;
    if (a->log) {
        log = lcm_eventlog_create(a->log, "w");
        if (!log) {
            snprintf(err, err_size, "cannot write the log %s", a->log);
            goto done;
        }
        out.log = log;
    }
    struct sim_world *w = &m->world;
    struct takeover tk = {-1, 0, 0, 0, 0};
    struct sim_drill drill;
    sim_drill_init(&drill, a->seed, a->drill_trials, a->drill_trial_s);
    double t0 = wall_now(), c0 = cpu_now(), next_progress = t0 + 2.0;
    for (;;) {
        if (m->ref.finished || (a->max_s > 0 && (double)w->now * 1e-6 >= a->max_s))
            break;
        /* Before the referee: a drill ball that went in is moved on unseen. */
        if (a->drill_trials > 0 && sim_drill_step(&drill, &m->ref, w, m->team, 0, (double)w->now * 1e-6, progress))
            break;
        if (sim_referee_step(&m->ref, w, SIM_CYCLE_US * 1e-6)) {
            send_gc(m, w->now);
            if (log) {
                out.time_us = w->now;
                publish_match(m, &out);
            }
        }
        takeover_step(m, a, &tk, res);
        sim_world_cycle(w);
        if (blown_up(w)) {
            res->crashes++;
            break;
        }
        network(m, a, res, w->now, &tk);
        gc_returns(m, w->now);
        play_stats(m, res);
        for (int r = 0; r < w->n_robots; r++)
            if (w->robots[r].player.cognition_cycles != 0 && m->camera.frames[r] &&
                (w->cycles % 7 == 0))
                watch(m, res, r);
        if (log) {
            out.time_us = w->now;
            int mask = (w->cycles % 3 == 0 ? CB_TELEM_JOINTS : 0) | (w->cycles % 7 == 0 ? CB_TELEM_COGNITION : 0);
            if (mask)
                for (int r = 0; r < w->n_robots; r++)
                    cb_telemetry_publish_robot(&out, &w->robots[r].player.robot, mask);
            if (w->cycles % 3 == 0)
                sim_world_publish_truth(w, &out);
        }
        if (m->trace_falls || m->trace_state || m->trace_balls)
            trace(m);
        if (progress) {
            double now = wall_now();
            if (now >= next_progress) {
                double sim_s = (double)w->now * 1e-6;
                fprintf(progress, "progress: sim_s=%.0f half=%d clock_s=%.0f state=%d score=%d-%d rtf=%.1f\n", sim_s,
                        m->ref.first_half ? 1 : 2, m->ref.clock_s, m->ref.state, m->ref.score[0], m->ref.score[1],
                        sim_s / (now - t0));
                fflush(progress);
                next_progress = now + 2.0;
            }
        }
    }
    res->wall_s = wall_now() - t0;
    res->cpu_s = cpu_now() - c0;
    res->sim_s = (double)w->now * 1e-6;
    res->rtf = res->wall_s > 0 ? res->sim_s / res->wall_s : 0;
    res->cpu_rtf = res->cpu_s > 0 ? res->sim_s / res->cpu_s : 0;
    if (res->cpu_s > 0) {
        /* Disjoint parts: sim_world_cycle charges each at its end (sim.h). */
        res->render_share = w->cpu_camera_s / res->cpu_s;
        res->physics_share = w->cpu_physics_s / res->cpu_s;
        res->cognition_share = w->cpu_cognition_s / res->cpu_s;
        res->motion_share = w->cpu_motion_s / res->cpu_s;
    }
    finish(m, res);
    sim_drill_result(&drill, &res->drill);
    rc = 0;
done:
    if (log)
        lcm_eventlog_destroy(log);
    cb_telemetry_out_release(&out);
    sim_world_destroy(&m->world);
    free(m);
    return rc;
}

void sim_match_print_json(FILE *f, const struct sim_match_args *a, const struct sim_match_result *res)
{
    fprintf(f,
            "{\"seed\":%llu,\"goals_home\":%d,\"goals_away\":%d,\"falls\":%d,\"falls_home\":%d,\"removals\":%d,"
            "\"crashes\":%d,\"stuck\":%d,\"own_goals_home\":%d,\"own_goals_away\":%d,\"mouth_home_s\":%.0f,"
            "\"ball_lost\":%d,\"loc_err_med\":%.3f,\"msgs_sent\":%llu,\"loss\":%.2f,\"sim_s\":%.1f,\"cpu_s\":%.1f,"
            "\"finished\":%d}\n",
            (unsigned long long)a->seed, res->score[0], res->score[1], res->falls, res->falls_home, res->removals,
            res->crashes, res->stuck, res->own_goals[0], res->own_goals[1], res->play.ball_home_mouth_s, res->ball_lost,
            res->loc_err_med, (unsigned long long)res->msgs_sent, a->loss, res->sim_s, res->cpu_s, res->finished);
}

static const char *behaviour_name(int b)
{
    return b == CB_PLAN_CHASER ? "chaser" : "market";
}

void sim_match_print(FILE *f, const char *scenario, const struct sim_match_args *a,
                     const struct sim_match_result *res)
{
    double cog = res->cognition_share;
    fprintf(f,
            "result: scenario=%s seed=%llu robots=%d home=%s away=%s score=%d-%d goals_home=%d goals_away=%d "
            "falls=%d loc_err_med=%.3f msgs_sent=%llu crashes=%d stuck=%d ball_lost=%d outs=%d removals=%d "
            "loss=%.2f blur=%d bodies=%d sim_s=%.1f wall_s=%.1f rtf=%.1f cpu_s=%.1f cpu_rtf=%.1f physics_share=%.3f "
            "render_share=%.3f cognition_share=%.3f motion_share=%.3f finished=%d",
            scenario, (unsigned long long)a->seed, res->robots, behaviour_name(a->home), behaviour_name(a->away),
            res->score[0], res->score[1], res->score[0], res->score[1], res->falls, res->loc_err_med,
            (unsigned long long)res->msgs_sent, res->crashes, res->stuck, res->ball_lost, res->outs, res->removals,
            a->loss, a->blur, a->bodies, res->sim_s, res->wall_s, res->rtf, res->cpu_s, res->cpu_rtf, res->physics_share,
            res->render_share, cog, res->motion_share, res->finished);
    if (res->takeover_s >= 0 || a->remove_at_s > 0 || a->silence_at_s > 0)
        fprintf(f, " takeover_s=%.3f", res->takeover_s);
    fprintf(f, "\n");
    if (a->drill_trials > 0)
        fprintf(f, "drill: trials=%d goals=%d own_goals=%d timeouts=%d goal_rate=%.3f goal_s_mean=%.1f trial_s_mean=%.1f "
                "trial_s=%g\n",
                res->drill.trials, res->drill.goals, res->drill.own_goals, res->drill.timeouts,
                res->drill.trials ? (double)res->drill.goals / res->drill.trials : 0.0, res->drill.goal_s_mean,
                res->drill.trial_s_mean, a->drill_trial_s);
    for (int r = 0; r < res->robots; r++) {
        const struct sim_match_robot *o = &res->robot[r];
        fprintf(f,
                "robot: team=%s number=%d goals=%d own_goals=%d falls=%d loc_err_med=%.3f role_switches=%d msgs_sent=%llu "
                "msgs_received=%llu msgs_dropped=%llu removals=%d removals_leaving=%d stuck=%d gc_received=%u gc_ignored=%u "
                "gc_returns=%u\n",
                o->team ? "away" : "home", o->number, o->goals, o->own_goals, o->falls, o->loc_err_med, o->role_switches,
                (unsigned long long)o->msgs_sent, (unsigned long long)o->msgs_received,
                (unsigned long long)o->msgs_dropped, o->removals, o->removals_leaving, o->stuck, o->gc_received,
                o->gc_ignored, o->gc_returns);
    }
    int team[CB_MAX_ROBOTS], number[CB_MAX_ROBOTS];
    for (int r = 0; r < res->robots; r++) {
        team[r] = res->robot[r].team;
        number[r] = res->robot[r].number;
    }
    sim_play_stats_print(f, &res->play, res->robots, team, number);
}
