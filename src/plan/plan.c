/* The planner's interface (cb/plan.h): parameters, and the cycle that ties
 * the layers together (cb/plan_layers.h). */
#include "cb/plan.h"

#include <stddef.h>
#include <string.h>

#include "cb/plan_layers.h"

const char *const cb_action_names[CB_ACTION_NUM + 1] = {
    "none",  "shoot",          "pass",          "dribble",     "align_to_goal", "go_to_ball", "block",
    "position", "search_ball", "return_to_own_half", "ready_position", "guard_goal", "clear_ball", "clear_zone", NULL};

static const char *const behaviour_names[] = {"market", "chaser", NULL};

#define CHAIN(sec, kind)                                                                                          \
    CB_PARAM_E(struct cb_plan_params, sec, "action1", chain[kind][0], cb_action_names),                          \
        CB_PARAM_E(struct cb_plan_params, sec, "action2", chain[kind][1], cb_action_names),                      \
        CB_PARAM_E(struct cb_plan_params, sec, "action3", chain[kind][2], cb_action_names),                      \
        CB_PARAM_E(struct cb_plan_params, sec, "action4", chain[kind][3], cb_action_names),                      \
        CB_PARAM_E(struct cb_plan_params, sec, "action5", chain[kind][4], cb_action_names),                      \
        CB_PARAM_E(struct cb_plan_params, sec, "action6", chain[kind][5], cb_action_names)

static const struct cb_param_desc plan_params[] = {
    CB_PARAM_F(struct cb_plan_params, "head", "speed", head_speed, 0.1, 10.0),
    CB_PARAM_B(struct cb_plan_params, "game", "limp_when_finished", limp_when_finished),
    CB_PARAM_E(struct cb_plan_params, "team", "behaviour", behaviour, behaviour_names),
    CB_PARAM_FA(struct cb_plan_params, "market", "mu", market.mu, 8, 0.0, 100.0),
    CB_PARAM_F(struct cb_plan_params, "market", "walk_speed", market.walk_speed, 0.01, 2.0),
    CB_PARAM_F(struct cb_plan_params, "market", "turn_speed", market.turn_speed, 0.01, 10.0),
    CB_PARAM_F(struct cb_plan_params, "market", "approach_dist", market.approach_dist, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "market", "clear_width", market.clear_width, 0.01, 2.0),
    CB_PARAM_I(struct cb_plan_params, "market", "goalkeeper", market.goalkeeper_number, 0, CB_MAX_TEAM),
    CB_PARAM_F(struct cb_plan_params, "market", "role_hysteresis", role_hysteresis, 0.0, 100.0),
    CB_PARAM_I(struct cb_plan_params, "market", "keeper_min", keeper_min, 0, CB_MAX_TEAM),
    CB_PARAM_F(struct cb_plan_params, "market", "role_hold_s", role_hold_s, 0.0, 60.0),
    CHAIN("goalkeeper", CB_PLAN_ROLE_GOALKEEPER),
    CHAIN("attacker", CB_PLAN_ROLE_ATTACKER),
    CHAIN("defender", CB_PLAN_ROLE_DEFENDER),
    CHAIN("supporter", CB_PLAN_ROLE_SUPPORTER),
    CHAIN("chaser", CB_PLAN_ROLE_CHASER),
    CB_PARAM_F(struct cb_plan_params, "actions", "kick_dist", kick_dist, 0.05, 1.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "kick_width", kick_width, 0.01, 0.5),
    CB_PARAM_F(struct cb_plan_params, "actions", "foot_offset", foot_offset, 0.0, 0.3),
    CB_PARAM_F(struct cb_plan_params, "actions", "align_tol", align_tol, 0.01, 3.2),
    CB_PARAM_F(struct cb_plan_params, "actions", "near_ball", near_ball, 0.05, 3.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "charge_s", charge_s, 0.0, 10.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "charge_bearing", charge_bearing, 0.0, 1.5),
    CB_PARAM_F(struct cb_plan_params, "actions", "charge_reach", charge_reach, 0.0, 2.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "shoot_range", shoot_range, 0.0, 10.0),
    CB_PARAM_B(struct cb_plan_params, "actions", "use_kick", use_kick),
    CB_PARAM_F(struct cb_plan_params, "actions", "ball_timeout", ball_timeout, 0.0, 60.0),
    CB_PARAM_I(struct cb_plan_params, "actions", "goal_seen_frames", goal_seen_frames, 0, 1000),
    CB_PARAM_F(struct cb_plan_params, "actions", "team_ball_timeout", team_ball_timeout, 0.0, 60.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "own_ball_stale", own_ball_stale, 0.0, 60.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "team_ball_near", team_ball_near, 0.0, 10.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "ball_field_margin", ball_field_margin, 0.0, 100.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "support_dist", support_dist, 0.1, 5.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "block_frac", block_frac, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "block_min_dist", block_min_dist, 0.0, 5.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "watch_s", watch_s, 0.0, 120.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "own_half_margin", own_half_margin, -3.0, 3.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "line_margin", line_margin, -1.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "search_turn", search_turn, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "blind_dist", blind_dist, 0.0, 2.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "back_off_s", back_off_s, 0.0, 30.0),
    CB_PARAM_F(struct cb_plan_params, "actions", "search_period", search_period, 1.0, 120.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "avoid_radius", avoid_radius, 0.0, 2.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "robot_memory_s", robot_memory_s, 0.0, 60.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "robot_range", robot_range, 0.0, 10.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "turn_gain", turn_gain, 0.01, 20.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "max_vx", max_vx, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "max_vy", max_vy, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "max_turn", max_turn, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "skills", "turn_slowdown", turn_slowdown, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "goalkeeper", "guard_dist", guard_dist, 0.0, 1.0),
    CB_PARAM_F(struct cb_plan_params, "goalkeeper", "clear_margin", clear_margin, 0.0, 2.0),
    CB_PARAM_F(struct cb_plan_params, "defender", "zone_margin", zone_margin, 0.0, 3.0),
};

const struct cb_param_table cb_plan_param_table = {
    "plan", plan_params, (int)(sizeof plan_params / sizeof plan_params[0]), sizeof(struct cb_plan_params)};

static const int default_chains[CB_PLAN_ROLE_KIND_NUM][CB_PLAN_MAX_CHAIN] = {
    [CB_PLAN_ROLE_GOALKEEPER] = {CB_ACTION_CLEAR_BALL, CB_ACTION_GUARD_GOAL, CB_ACTION_SEARCH_BALL},
    [CB_PLAN_ROLE_ATTACKER] = {CB_ACTION_SHOOT, CB_ACTION_PASS, CB_ACTION_DRIBBLE, CB_ACTION_ALIGN_TO_GOAL,
                               CB_ACTION_GO_TO_BALL, CB_ACTION_SEARCH_BALL},
    [CB_PLAN_ROLE_DEFENDER] = {CB_ACTION_RETURN_TO_OWN_HALF, CB_ACTION_DRIBBLE, CB_ACTION_ALIGN_TO_GOAL,
                               CB_ACTION_CLEAR_ZONE, CB_ACTION_BLOCK, CB_ACTION_SEARCH_BALL},
    [CB_PLAN_ROLE_SUPPORTER] = {CB_ACTION_POSITION, CB_ACTION_SEARCH_BALL},
    [CB_PLAN_ROLE_CHASER] = {CB_ACTION_SHOOT, CB_ACTION_DRIBBLE, CB_ACTION_ALIGN_TO_GOAL, CB_ACTION_GO_TO_BALL,
                             CB_ACTION_SEARCH_BALL},
};

void cb_plan_default_params(struct cb_plan_params *p)
{
    memset(p, 0, sizeof *p);
    p->head_speed = 3.0f;
    p->limp_when_finished = 1;
    p->behaviour = CB_PLAN_MARKET;
    cb_market_default_params(&p->market);
    p->role_hysteresis = 2.0f;
    p->keeper_min = 3;
    p->role_hold_s = 6.0f;
    memcpy(p->chain, default_chains, sizeof p->chain);
    p->kick_dist = 0.25f;
    p->kick_width = 0.07f;
    p->foot_offset = 0.05f;
    p->align_tol = 0.3f;
    p->near_ball = 1.0f;
    p->charge_s = 3.0f;
    p->charge_bearing = 0.25f;
    p->charge_reach = 0.4f;
    p->shoot_range = 2.0f;
    p->use_kick = 0;
    p->ball_timeout = 3.0f;
    p->goal_seen_frames = 15;
    p->team_ball_timeout = 2.0f;
    p->own_ball_stale = 0.5f;
    p->team_ball_near = 0.0f;
    p->ball_field_margin = 1.0f;
    p->support_dist = 1.0f;
    p->block_frac = 0.65f;
    p->block_min_dist = 0.8f;
    p->watch_s = 10.0f;
    p->own_half_margin = 0.3f;
    p->line_margin = 0.2f;
    p->search_turn = 0.6f;
    p->blind_dist = 0.5f;
    p->back_off_s = 2.0f;
    p->search_period = 5.0f;
    p->avoid_radius = 0.35f;
    p->robot_memory_s = 1.5f;
    p->robot_range = 2.0f;
    p->turn_gain = 1.5f;
    p->max_vx = 1.0f;
    p->max_vy = 0.5f;
    p->max_turn = 0.6f;
    p->turn_slowdown = 0.7f;
    p->guard_dist = 0.25f;
    p->clear_margin = 0.2f;
    p->zone_margin = 1.0f;
}

void cb_plan_init(struct cb_plan *pl, const struct cb_plan_params *p)
{
    (void)p;
    memset(pl, 0, sizeof *pl);
    pl->last_state = CB_GAME_INITIAL;
    pl->role = CB_ROLE_NONE;
    pl->role_kind = CB_PLAN_ROLE_SUPPORTER;
    pl->search_dir = 1;
    pl->cost_es = pl->cost_defender = 1e4f;
}

/* The attacker that has just lost sight of the ball (under its feet after a
 * push, or while it steps back to find it) keeps bidding its last C_ES for
 * role_hold_s after its last sighting: the ball is most likely still at its
 * feet, and without the hold every push handed the attack to the teammate
 * farther away (and sent the pusher, now defender, back to its own half). */
static void hold_lost_bid(struct cb_plan *pl, const struct cb_plan_params *p, const struct cb_plan_view *v,
                          float last_es)
{
    if (pl->role != CB_ROLE_ATTACKER || v->ball_known || !pl->last_ball_at || last_es >= 1e4f)
        return;
    if ((float)cb_time_to_s(v->now - pl->last_ball_at) <= p->role_hold_s)
        pl->cost_es = last_es;
}

static void stand(const struct cb_plan_params *p, struct cb_motion_request *out)
{
    out->type = CB_MOTION_STAND;
    out->head.mode = CB_HEAD_ANGLES;
    out->head.speed = p->head_speed;
}

/* The role this robot plays now: the market's answer, or the chaser's. */
static void choose_role(struct cb_plan *pl, const struct cb_plan_params *p, const struct cb_plan_view *v,
                        const struct cb_team *team, int fallen)
{
    int role, kind;
    if (p->behaviour == CB_PLAN_CHASER) {
        kind = cb_chaser_role_kind(v->number);
        role = CB_ROLE_ATTACKER;
    } else {
        struct cb_market_assignment a;
        role = cb_roles_assign(p, v, team, pl->cost_es, pl->cost_defender, fallen, &a);
        kind = cb_roles_kind_of(role);
    }
    if (role != pl->role && pl->role != CB_ROLE_NONE)
        pl->role_switches++;
    pl->role = role;
    pl->role_kind = kind;
}

static void play(struct cb_plan *pl, const struct cb_plan_params *p, struct cb_plan_view *v,
                 const struct cb_motion_status *status, const struct cb_team *team, struct cb_motion_request *out)
{
    choose_role(pl, p, v, team, status->fallen);
    struct cb_plan_role role;
    if (cb_roles_make(p, pl->role_kind, &role) != 0) {
        stand(p, out);
        return;
    }
    pl->pass_to = 0;
    if (p->behaviour == CB_PLAN_MARKET && pl->role == CB_ROLE_ATTACKER)
        pl->pass_to = cb_roles_shoot_or_pass(p, v, pl->cost_es);
    v->pass_to = pl->pass_to;
    pl->action = cb_actions_run_chain(role.chain, role.n_chain, p, v, pl, out);
}

/* Keeps the robots vision saw within robot_range (field frame) for
 * robot_memory_s: one seen again within 0.4 m of where it was is moved
 * there; a full memory gives up its oldest. */
static void remember_robots(struct cb_plan *pl, const struct cb_plan_params *p, const struct cb_plan_view *v,
                            const struct cb_percepts *percepts, cb_time_us now)
{
    int n = 0;
    for (int i = 0; i < pl->n_seen_robots; i++)
        if ((float)cb_time_to_s(now - pl->seen_robots_at[i]) <= p->robot_memory_s) {
            pl->seen_robots[n] = pl->seen_robots[i];
            pl->seen_robots_at[n++] = pl->seen_robots_at[i];
        }
    pl->n_seen_robots = n;
    if (!percepts || !v->me_valid)
        return;
    for (int i = 0; i < percepts->n_robots; i++) {
        if (percepts->robots[i].dist > p->robot_range)
            continue;
        struct cb_vec2 at = cb_pose2d_transform(v->me, percepts->robots[i].pos);
        int k = 0, oldest = 0;
        while (k < pl->n_seen_robots && cb_vec2_dist(pl->seen_robots[k], at) > 0.4f) {
            if (pl->seen_robots_at[k] < pl->seen_robots_at[oldest])
                oldest = k;
            k++;
        }
        if (k == pl->n_seen_robots) {
            if (pl->n_seen_robots < CB_MAX_OBSTACLES)
                pl->n_seen_robots++;
            else
                k = oldest;
        }
        pl->seen_robots[k] = at;
        pl->seen_robots_at[k] = now;
    }
}

static void add_seen_robots(const struct cb_plan *pl, struct cb_plan_view *v)
{
    for (int i = 0; i < pl->n_seen_robots && v->n_avoid < CB_MAX_TEAM + CB_MAX_OBSTACLES; i++)
        v->avoid[v->n_avoid++] = pl->seen_robots[i];
}

void cb_plan_step(struct cb_plan *pl, const struct cb_plan_params *p, int number, cb_time_us now,
                  const struct cb_game *game, const struct cb_percepts *percepts, const struct cb_world *world, const struct cb_pose_estimate *pose,
                  const struct cb_motion_status *status, struct cb_team *team, struct cb_motion_request *out)
{
    struct cb_plan_view v;
    if (game->state != pl->last_state) {
        pl->state_changes++;
        pl->last_state = game->state;
    }
    memset(out, 0, sizeof *out);
    out->stamp = now;
    stand(p, out);
    cb_plan_view_build(p, number, now, game, world, pose, team, &v);
    remember_robots(pl, p, &v, percepts, now);
    add_seen_robots(pl, &v);
    if (game->state != CB_GAME_PLAYING || game->penalized || status->fallen)
        pl->charge_until = 0;
    if (pl->charge_until && now >= pl->charge_until) {
        /* The push is over; what the world model still says of the ball it
         * lost under the camera is odometry on a ball that has moved: search. */
        pl->charge_until = 0;
        pl->ball_void_before = now;
    }
    v.charging = pl->charge_until != 0;
    if (v.ball_own && world->ball.last_seen < pl->ball_void_before) {
        v.ball_own = v.ball_known = 0;
        v.ball_rel = cb_vec2_make(0.0f, 0.0f);
    }
    if (v.ball_known) {
        pl->last_ball_field = v.ball;
        pl->last_ball_field_at = now;
    }
    v.ball_last = pl->last_ball_field;
    v.ball_last_age_s = pl->last_ball_field_at ? (float)cb_time_to_s(now - pl->last_ball_field_at) : -1.0f;
    if (v.ball_own && world->ball.frames_unseen <= 0) {
        /* A lost ball is searched for where it was last seen. */
        pl->search_dir = v.ball_rel.y >= 0.0f ? 1 : -1;
        pl->last_ball_rel = v.ball_rel;
        pl->last_ball_at = now;
    }
    v.on_goal_line = percepts ? percepts->on_goal_line : 0;
    float last_es = pl->cost_es;
    cb_roles_costs(p, &v, pl->role == CB_ROLE_ATTACKER, &pl->cost_es, &pl->cost_defender);
    hold_lost_bid(pl, p, &v, last_es);
    if (game->penalized || status->fallen) {
        /* No bids while out of play: the others take the roles over. */
        pl->cost_es = pl->cost_defender = 1e4f;
    }
    pl->action = CB_ACTION_NONE;
    switch (cb_game_state_mode(game)) {
    case CB_GAME_MODE_FINISHED:
        if (p->limp_when_finished)
            out->type = CB_MOTION_LIMP;
        break;
    case CB_GAME_MODE_READY:
        cb_actions_act(CB_ACTION_READY_POSITION, p, &v, pl, out);
        pl->action = CB_ACTION_READY_POSITION;
        break;
    case CB_GAME_MODE_PLAY:
        play(pl, p, &v, status, team, out);
        break;
    case CB_GAME_MODE_STAND:
        if (game->state == CB_GAME_SET && v.ball_own)
            cb_skills_track_ball(p, v.ball_rel, &out->head);
        break;
    default: /* penalized: stand, head straight */
        break;
    }
    if (out->type == CB_MOTION_WALK)
        cb_skills_envelope(p, &out->walk);
    team->my_role = p->behaviour == CB_PLAN_CHASER ? CB_ROLE_ATTACKER : pl->role;
}
