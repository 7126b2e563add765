/* The simulator's referee (sim_referee.h). */
#include "sim_referee.h"

#include <math.h>
#include <string.h>

#include "cb/plan_layers.h"

void sim_referee_default_params(struct sim_referee_params *p)
{
    p->half_s = 600.0;
    p->initial_s = 1.0;
    p->ready_s = 20.0;      /* 2008: at most 30 s; our robots need ~15 s across a half */
    p->set_s = 2.0;
    p->halftime_s = 2.0;    /* the 10 min break has nothing to simulate */
    p->getup_start_s = 5.0;   /* 2008: a fallen robot must start getting up within 5 s */
    p->fallen_limit_s = 25.0; /* down this long in all (get-ups failing): picked up */
    p->penalty_s = 30.0;
    p->leave_margin = 0.3;
    p->packet_period_s = 0.5;
    p->touch_dist = 0.25;
}

void sim_referee_init(struct sim_referee *ref, const struct sim_referee_params *p, int n, const int *team,
                      const int *number, int home_number, int away_number)
{
    memset(ref, 0, sizeof *ref);
    ref->params = *p;
    ref->n_robots = n > CB_MAX_ROBOTS ? CB_MAX_ROBOTS : n;
    for (int r = 0; r < ref->n_robots; r++) {
        ref->robots[r].team = team[r];
        ref->robots[r].number = number[r];
    }
    ref->team_number[0] = home_number;
    ref->team_number[1] = away_number;
    ref->colour[0] = CB_GC_TEAM_BLUE;
    ref->colour[1] = CB_GC_TEAM_RED;
    ref->state = CB_GC_INITIAL;
    ref->first_half = 1;
    ref->kickoff_team = 0;
    ref->clock_s = p->half_s;
    ref->last_touch = -1;
}

/* The blue team attacks the yellow goal (+x). */
static int attacks_plus_x(const struct sim_referee *ref, int t)
{
    return ref->colour[t] == CB_GC_TEAM_BLUE;
}

void sim_referee_team_to_world(const struct sim_referee *ref, int t, const double in[3], double out[3])
{
    double s = attacks_plus_x(ref, t) ? 1.0 : -1.0;
    out[0] = s * in[0];
    out[1] = s * in[1];
    out[2] = in[2] + (s > 0 ? 0.0 : M_PI);
}

void sim_referee_kickoff_pose(const struct sim_referee *ref, int r, double out[3])
{
    const struct sim_referee_robot *rr = &ref->robots[r];
    struct cb_pose2d k = cb_game_state_kickoff_pose(rr->number, rr->team == ref->kickoff_team);
    double in[3] = {k.x, k.y, k.theta};
    sim_referee_team_to_world(ref, rr->team, in, out);
}

static void enter(struct sim_referee *ref, int state)
{
    ref->state = state;
    ref->state_s = 0.0;
    ref->next_packet_s = 0.0; /* announce at once */
}

/* Put down standing (and let go, if it was parked), as the handlers do: the
 * robot's motion restarts in its stand (a get-up under way would throw it over
 * again); its odometry runs on from where it was, so localization sees no jump
 * but the carry itself. */
static void place_standing(struct sim_world *w, int r, const double pose[3])
{
    struct cb_player *pl = &w->robots[r].player;
    sim_robot_place(w, r, pose[0], pose[1], pose[2], pl->config.motion.stand_pose, 0.0);
    sim_robot_park(w, r, 0);
    struct cb_odometry odo = pl->motion.odometry;
    cb_motion_init(&pl->motion, &pl->config.motion);
    pl->motion.odometry = odo;
    pl->exchange.odometry = odo;
}

/* Off the field: beyond the border on the side of the robot's own half. */
static void remove_robot(struct sim_referee *ref, struct sim_world *w, int r, int penalty)
{
    struct sim_referee_robot *rr = &ref->robots[r];
    rr->penalty = penalty;
    rr->penalty_left_s = ref->params.penalty_s;
    rr->lying_s = rr->down_s = 0.0;
    double team_pose[3] = {-0.5 - 0.4 * (rr->number - 1), -3.0, M_PI / 2}, world[3];
    sim_referee_team_to_world(ref, rr->team, team_pose, world);
    place_standing(w, r, world);
    sim_robot_park(w, r, 1); /* held there: no physics until it returns */
}

static void return_robot(struct sim_referee *ref, struct sim_world *w, int r)
{
    struct sim_referee_robot *rr = &ref->robots[r];
    struct cb_pose2d e = cb_game_state_reentry_pose(rr->number);
    double in[3] = {e.x, e.y, e.theta}, world[3];
    sim_referee_team_to_world(ref, rr->team, in, world);
    place_standing(w, r, world);
    rr->penalty = 0;
    rr->penalty_left_s = 0.0;
}

static void track_touch(struct sim_referee *ref, const struct sim_world *w, const double ball[2])
{
    double best = ref->params.touch_dist;
    for (int r = 0; r < ref->n_robots; r++) {
        if (ref->robots[r].penalty)
            continue;
        double t[3];
        sim_robot_torso_pose(w, r, t);
        double d = hypot(t[0] - ball[0], t[1] - ball[1]);
        if (d < best) {
            best = d;
            ref->last_touch = r;
        }
    }
}

/* The team defending the goal at world x sign s (+1: yellow). */
static int defender_of(const struct sim_referee *ref, double s)
{
    return attacks_plus_x(ref, 0) == (s < 0) ? 0 : 1;
}

static void kickoff(struct sim_referee *ref, struct sim_world *w, int team)
{
    ref->kickoff_team = team;
    sim_ball_place(w, 0.0, 0.0);
    ref->last_touch = -1;
    enter(ref, CB_GC_READY);
}

/* Goals and balls out, in PLAYING. */
static void ball_rules(struct sim_referee *ref, struct sim_world *w)
{
    const struct cb_field *f = &cb_field_2008;
    double b[2];
    sim_ball_pos(w, b);
    if (!isfinite(b[0]) || !isfinite(b[1]) || fabs(b[0]) > 4.5 || fabs(b[1]) > 3.5) {
        ref->ball_lost++;
        sim_ball_place(w, 0.0, 0.0);
        return;
    }
    track_touch(ref, w, b);
    double hl = 0.5 * f->length, hw = 0.5 * f->width, r = f->ball_radius;
    if (fabs(b[0]) > hl + r) {
        double s = b[0] > 0 ? 1.0 : -1.0;
        if (fabs(b[1]) < 0.5 * f->goal_width - f->post_radius) {
            int scorer = 1 - defender_of(ref, s);
            ref->score[scorer]++;
            ref->goals++;
            if (ref->last_touch >= 0 && ref->robots[ref->last_touch].team == scorer)
                ref->robots[ref->last_touch].goals++;
            else if (ref->last_touch >= 0)
                ref->robots[ref->last_touch].own_goals++;
            kickoff(ref, w, 1 - scorer);
            return;
        }
    } else if (fabs(b[1]) <= hw + r) {
        return; /* in play */
    }
    /* Out: 1 m towards the goal of the team that touched it last. */
    double toward = 0.0;
    if (ref->last_touch >= 0)
        toward = attacks_plus_x(ref, ref->robots[ref->last_touch].team) ? -1.0 : 1.0;
    double x = b[0] + toward, lim = hl - 1.0;
    x = x > lim ? lim : x < -lim ? -lim : x;
    double y = (b[1] > 0 ? 1.0 : -1.0) * (hw - 0.4);
    sim_ball_place(w, x, y);
    ref->outs++;
}

/* Penalties: fallen too long, leaving the field; and their end. */
static void robot_rules(struct sim_referee *ref, struct sim_world *w, double dt)
{
    const struct cb_field *f = &cb_field_2008;
    for (int r = 0; r < ref->n_robots; r++) {
        struct sim_referee_robot *rr = &ref->robots[r];
        if (rr->penalty) {
            rr->penalty_left_s -= dt;
            if (rr->penalty_left_s <= 0.0)
                return_robot(ref, w, r);
            continue;
        }
        if (ref->state != CB_GC_PLAYING)
            continue;
        /* What the referee sees: lying still, or getting up (the key-frame
         * get-up under way counts as getting up). */
        const struct cb_motion *mo = &w->robots[r].player.motion;
        int getting_up = mo->engine == CB_ENGINE_KEYFRAME &&
                         (mo->special == CB_SPECIAL_GETUP_FRONT || mo->special == CB_SPECIAL_GETUP_BACK);
        int fallen = w->robots[r].fallen;
        rr->down_s = fallen ? rr->down_s + dt : 0.0;
        rr->lying_s = fallen && !getting_up ? rr->lying_s + dt : 0.0;
        if (rr->lying_s > ref->params.getup_start_s || rr->down_s > ref->params.fallen_limit_s) {
            rr->removals_fallen++;
            rr->pickup_lying_s = rr->lying_s;
            rr->pickup_down_s = rr->down_s;
            remove_robot(ref, w, r, SIM_PENALTY_PICKUP);
            continue;
        }
        double t[3];
        sim_robot_torso_pose(w, r, t);
        if (fabs(t[0]) > 0.5 * f->length + ref->params.leave_margin ||
            fabs(t[1]) > 0.5 * f->width + ref->params.leave_margin) {
            rr->removals_leaving++;
            remove_robot(ref, w, r, SIM_PENALTY_LEAVING);
        }
    }
}

static void half_time(struct sim_referee *ref, struct sim_world *w)
{
    ref->colour[0] ^= 1;
    ref->colour[1] ^= 1;
    ref->first_half = 0;
    ref->clock_s = ref->params.half_s;
    ref->half_time_done = 1;
    ref->kickoff_team = 1;
    ref->last_touch = -1;
    sim_ball_place(w, 0.0, 0.0);
    for (int r = 0; r < ref->n_robots; r++) {
        double pose[3];
        ref->robots[r].penalty = 0;
        ref->robots[r].penalty_left_s = 0.0;
        ref->robots[r].lying_s = ref->robots[r].down_s = 0.0;
        sim_referee_kickoff_pose(ref, r, pose);
        place_standing(w, r, pose);
    }
    enter(ref, CB_GC_INITIAL);
}

int sim_referee_step(struct sim_referee *ref, struct sim_world *w, double dt)
{
    const struct sim_referee_params *p = &ref->params;
    double now = (double)w->now * 1e-6;
    ref->state_s += dt;
    switch (ref->state) {
    case CB_GC_INITIAL:
        if (ref->state_s >= (ref->first_half ? p->initial_s : p->halftime_s))
            enter(ref, CB_GC_READY);
        break;
    case CB_GC_READY:
        if (ref->state_s >= p->ready_s)
            enter(ref, CB_GC_SET);
        break;
    case CB_GC_SET:
        if (ref->state_s >= p->set_s)
            enter(ref, CB_GC_PLAYING);
        break;
    case CB_GC_PLAYING:
        ref->clock_s -= dt;
        ball_rules(ref, w);
        if (ref->clock_s <= 0.0) {
            ref->clock_s = 0.0;
            if (ref->first_half)
                half_time(ref, w);
            else {
                enter(ref, CB_GC_FINISHED);
                ref->finished = 1;
            }
        }
        break;
    default:
        break;
    }
    robot_rules(ref, w, dt);
    if (ref->state == CB_GC_READY || ref->state == CB_GC_SET) {
        /* The ball waits on the centre spot for the kick-off. */
        double b[2];
        sim_ball_pos(w, b);
        if (hypot(b[0], b[1]) > 0.05)
            sim_ball_place(w, 0.0, 0.0);
    }
    if (ref->next_packet_s <= now) {
        ref->next_packet_s = now + p->packet_period_s;
        ref->packets_sent++;
        return 1;
    }
    return 0;
}

void sim_referee_packet(const struct sim_referee *ref, struct cb_gc_packet *pk)
{
    memset(pk, 0, sizeof *pk);
    pk->version = CB_GC_VERSION;
    int per_team = 0;
    for (int r = 0; r < ref->n_robots; r++)
        per_team += ref->robots[r].team == 0;
    pk->players_per_team = (uint8_t)per_team;
    pk->state = (uint8_t)ref->state;
    pk->first_half = (uint8_t)ref->first_half;
    pk->kick_off_team = (uint8_t)ref->colour[ref->kickoff_team];
    pk->drop_in_time = 0xFFFF;
    pk->secs_remaining = (uint32_t)ceil(ref->clock_s);
    for (int t = 0; t < 2; t++) {
        struct cb_gc_team_info *ti = &pk->teams[t];
        ti->team_number = (uint8_t)ref->team_number[t];
        ti->team_colour = (uint8_t)ref->colour[t];
        ti->goal_colour = ref->colour[t] == CB_GC_TEAM_BLUE ? CB_GC_GOAL_BLUE : CB_GC_GOAL_YELLOW;
        ti->score = (uint8_t)ref->score[t];
    }
    for (int r = 0; r < ref->n_robots; r++) {
        const struct sim_referee_robot *rr = &ref->robots[r];
        if (rr->number < 1 || rr->number > CB_GC_MAX_PLAYERS)
            continue;
        struct cb_gc_robot_info *ri = &pk->teams[rr->team].players[rr->number - 1];
        ri->penalty = (uint16_t)rr->penalty;
        ri->secs_till_unpenalised = (uint16_t)(rr->penalty ? ceil(rr->penalty_left_s) : 0);
    }
}

void sim_referee_remove(struct sim_referee *ref, struct sim_world *w, int r, int penalty)
{
    if (r >= 0 && r < ref->n_robots)
        remove_robot(ref, w, r, penalty);
}

static int robot_of(const struct sim_referee *ref, int team_number, int number)
{
    for (int r = 0; r < ref->n_robots; r++)
        if (ref->team_number[ref->robots[r].team] == team_number && ref->robots[r].number == number)
            return r;
    return -1;
}

int sim_referee_return_in(struct sim_referee *ref, struct sim_world *w, const uint8_t *buf, size_t len,
                          double now_s)
{
    int team = 0, number = 0;
    uint32_t msg = 0;
    int rc = cb_gc_parse_return(buf, len, &team, &number, &msg);
    int r = rc == CB_GC_OK ? robot_of(ref, team, number) : -1;
    if (rc == CB_GC_OK && r < 0)
        rc = CB_GC_OTHER_TEAMS;
    if (rc != CB_GC_OK) {
        ref->returns_ignored++;
        return rc;
    }
    struct sim_referee_robot *rr = &ref->robots[r];
    ref->returns_received++;
    rr->returns++;
    rr->last_return_s = now_s;
    if (msg == CB_GC_MAN_PENALISE && !rr->penalty)
        remove_robot(ref, w, r, SIM_PENALTY_MANUAL);
    else if (msg == CB_GC_MAN_UNPENALISE && rr->penalty == SIM_PENALTY_MANUAL)
        return_robot(ref, w, r);
    return CB_GC_OK;
}

int sim_referee_online(const struct sim_referee *ref, int r, double now_s)
{
    if (r < 0 || r >= ref->n_robots || ref->robots[r].returns == 0)
        return 0;
    return now_s - ref->robots[r].last_return_s <= 2.0;
}
