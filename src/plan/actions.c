/* The planner's actions (cb/plan_layers.h) and their chain of
 * responsibility: each action says whether it applies to the cycle's view;
 * the first in a role's chain that does writes the motion request. */
#include "cb/plan_layers.h"

#include <math.h>

#include "cb/joints.h"

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

static struct cb_vec2 me_xy(const struct cb_plan_view *v)
{
    return cb_vec2_make(v->me.x, v->me.y);
}

/* Whether the robot faces target (field frame) within tol. */
static int facing(const struct cb_plan_view *v, struct cb_vec2 target, float tol)
{
    float want = cb_vec2_angle(cb_vec2_sub(target, me_xy(v)));
    return fabsf(cb_angle_diff(want, v->me.theta)) <= tol;
}

static void walk(struct cb_motion_request *out)
{
    out->type = CB_MOTION_WALK;
}

static void head_on_ball(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_motion_request *out)
{
    if (v->ball_known)
        cb_skills_track_ball(p, v->ball_rel, &out->head);
    else
        cb_skills_scan(p, 0, &out->head);
}

/* Walks to pose, standing once there. */
static void go(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_pose2d pose,
               struct cb_motion_request *out)
{
    if (!cb_skills_walk_to(p, v, pose, &out->walk))
        walk(out);
}

/* A point kept on the field: at most FIELD_MARGIN beyond the lines (the
 * referee penalises a robot 0.3 m beyond them for leaving the field). */
#define FIELD_MARGIN 0.1f
static struct cb_vec2 on_field(struct cb_vec2 at)
{
    const struct cb_field *f = &cb_field_2008;
    float hx = 0.5f * f->length + FIELD_MARGIN, hy = 0.5f * f->width + FIELD_MARGIN;
    return cb_vec2_make(clampf(at.x, -hx, hx), clampf(at.y, -hy, hy));
}

struct cb_pose2d cb_actions_approach_pose(const struct cb_plan_params *p, struct cb_vec2 ball, struct cb_vec2 target)
{
    float heading = cb_vec2_angle(cb_vec2_sub(target, ball));
    struct cb_vec2 at = on_field(cb_vec2_sub(ball, cb_vec2_polar(p->market.approach_dist, heading)));
    return cb_pose2d_make(at.x, at.y, heading);
}

struct cb_vec2 cb_actions_push_target(const struct cb_plan_params *p, struct cb_vec2 ball, struct cb_vec2 goal_opp)
{
    const struct cb_field *f = &cb_field_2008;
    float d = p->market.approach_dist, m = p->line_margin;
    struct cb_vec2 u = cb_vec2_sub(goal_opp, ball);
    float n = cb_vec2_norm(u);
    if (d <= 0.0f || n < 1e-6f)
        return goal_opp;
    /* The push's direction (c, s); the approach pose is d behind the ball on it. */
    float c = u.x / n, s = u.y / n;
    int turned = 0;
    float room_x = ball.x + 0.5f * f->length - m; /* m the pose may lie behind the ball in x */
    if (d * c > room_x) {
        c = clampf(room_x / d, 0.0f, 1.0f);
        s = (ball.y >= 0.0f ? 1.0f : -1.0f) * sqrtf(1.0f - c * c);
        turned = 1;
    }
    /* Beside a side line: along it (as far towards the goal as the margin
     * allows), but within shoot_range of the goal still at it: along the
     * line there the ball would go out over the end line. */
    float hy = 0.5f * f->width - m;
    if ((ball.y - d * s > hy || ball.y - d * s < -hy) && n > p->shoot_range) {
        float bound = ball.y - d * s > hy ? ball.y - hy : ball.y + hy;
        s = clampf(bound / d, -1.0f, 1.0f);
        c = sqrtf(1.0f - s * s);
        turned = 1;
    }
    return turned ? cb_vec2_add(ball, cb_vec2_make(n * c, n * s)) : goal_opp;
}

static struct cb_vec2 push_to(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return cb_actions_push_target(p, v->ball, v->goal_opp);
}

int cb_actions_ball_at_foot(const struct cb_plan_params *p, struct cb_vec2 ball_rel, int *leg)
{
    *leg = ball_rel.y >= 0.0f ? CB_FOOT_LEFT : CB_FOOT_RIGHT;
    return ball_rel.x > 0.0f && ball_rel.x < p->kick_dist && fabsf(ball_rel.y) < p->foot_offset + p->kick_width;
}

/* Kicks the ball at the foot, or (use_kick off) walks through it. */
static void strike(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                   struct cb_motion_request *out)
{
    int leg;
    cb_actions_ball_at_foot(p, v->ball_rel, &leg);
    if (p->use_kick) {
        out->type = CB_MOTION_KICK;
        out->kick_leg = leg;
        if (!pl->kick_since)
            pl->kick_since = v->now;
    } else {
        /* Without sideways steps the ball is kept in front by turning onto it. */
        walk(out);
        out->walk.vx = 1.0f;
        out->walk.vy = clampf(4.0f * v->ball_rel.y, -0.5f, 0.5f);
        out->walk.vturn = clampf(p->turn_gain * atan2f(v->ball_rel.y, v->ball_rel.x), -0.5f, 0.5f);
    }
    cb_skills_track_ball(p, v->ball_rel, &out->head);
}

static int mate_index(const struct cb_plan_view *v, int number)
{
    for (int i = 0; i < v->n_mates; i++)
        if (v->mate_number[i] == number)
            return i;
    return -1;
}

/* ---------------------------------------------------------------- applies */

static int own_ball_at_foot(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    int leg;
    return v->ball_own && cb_actions_ball_at_foot(p, v->ball_rel, &leg);
}

static int applies_shoot(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return own_ball_at_foot(p, v) && v->pass_to == 0 && facing(v, v->goal_opp, p->align_tol) &&
           cb_vec2_dist(v->ball, v->goal_opp) <= p->shoot_range;
}

static int applies_pass(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return own_ball_at_foot(p, v) && v->pass_to != 0 && mate_index(v, v->pass_to) >= 0;
}

/* A push can start: the ball seen just now, straight ahead within the
 * approach distance (and a little), the robot facing the goal. */
static int push_ready(const struct cb_plan_params *p, const struct cb_plan_view *v, float face_tol)
{
    float d = cb_vec2_norm(v->ball_rel);
    return v->ball_own && v->ball_age_s < 0.5f && v->ball_rel.x > 0.0f &&
           d < p->market.approach_dist + p->charge_reach &&
           fabsf(atan2f(v->ball_rel.y, v->ball_rel.x)) < p->charge_bearing && facing(v, push_to(p, v), face_tol);
}

static int applies_dribble(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->charging || push_ready(p, v, p->align_tol);
}

/* The robot is behind the ball (the ball between it and the goal, roughly). */
static int behind_ball(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    struct cb_vec2 to_goal = cb_vec2_sub(push_to(p, v), v->ball), from_ball = cb_vec2_sub(me_xy(v), v->ball);
    return cb_vec2_dot(from_ball, to_goal) < 0.0f;
}

static int applies_near_ball(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->ball_known && cb_vec2_dist(me_xy(v), v->ball) < p->near_ball && behind_ball(p, v);
}

static int applies_ball_known(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    (void)p;
    return v->ball_known;
}

static int applies_always(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    (void)p;
    (void)v;
    return 1;
}

/* Beyond the margin with the ball behind: back to the own half. A ball not
 * known is searched for where it was lost (most often at the feet of a
 * robot that just pushed it) rather than walked away from. */
static int applies_return(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->me_valid && v->me.x > p->own_half_margin && v->ball_known && v->ball.x < v->me.x;
}

static int applies_clear(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->ball_known && cb_goalkeeper_should_clear(p, &cb_field_2008, v->ball);
}

static int applies_clear_zone(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->ball_known && cb_goalkeeper_in_area(&cb_field_2008, v->ball, p->zone_margin);
}

/* ---------------------------------------------------------------- acts */

static void act_shoot(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    strike(p, v, pl, out);
}

static void act_pass(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                     struct cb_motion_request *out)
{
    int i = mate_index(v, v->pass_to);
    struct cb_vec2 mate = cb_vec2_make(v->mate_pose[i].x, v->mate_pose[i].y);
    if (facing(v, mate, p->align_tol))
        strike(p, v, pl, out);
    else {
        go(p, v, cb_actions_approach_pose(p, v->ball, mate), out);
        cb_skills_track_ball(p, v->ball_rel, &out->head);
    }
}

/* The push: the ball is under the camera for its last half metre, so once
 * lined up the robot walks on through it for charge_s, steering onto the
 * ball (and a little towards the goal) only while it still sees it ahead. */
static void push(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                 struct cb_motion_request *out, float face_tol)
{
    if (push_ready(p, v, face_tol)) {
        if (!pl->charge_until)
            pl->charges++;
        pl->charge_until = v->now + cb_time_from_s(p->charge_s);
    }
    walk(out);
    out->walk.vx = 1.0f;
    if (v->ball_own && v->ball_age_s < 0.5f && v->ball_rel.x > 0.3f) {
        float to_goal = cb_angle_diff(cb_vec2_angle(cb_vec2_sub(push_to(p, v), me_xy(v))), v->me.theta);
        float on_ball = atan2f(v->ball_rel.y, v->ball_rel.x);
        out->walk.vturn = clampf(p->turn_gain * (on_ball + 0.3f * to_goal), -0.3f, 0.3f);
        cb_skills_track_ball(p, v->ball_rel, &out->head);
    } else {
        /* Look down ahead, where the pushed ball shows up again. */
        cb_skills_track_ball(p, cb_vec2_make(0.6f, 0.0f), &out->head);
    }
}

static void act_dribble(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                        struct cb_motion_request *out)
{
    push(p, v, pl, out, p->align_tol);
}

/* Walks to pose with the ball as one more obstacle (never through it). */
static void go_round_ball(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_pose2d pose,
                          struct cb_motion_request *out)
{
    struct cb_plan_view w = *v;
    if (w.n_avoid < CB_MAX_TEAM + CB_MAX_OBSTACLES + 1)
        w.avoid[w.n_avoid++] = v->ball;
    go(p, &w, pose, out);
}

static void act_go_to_ball(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                           struct cb_motion_request *out)
{
    (void)pl;
    struct cb_vec2 aim = push_to(p, v);
    struct cb_pose2d target = cb_actions_approach_pose(p, v->ball, aim);
    struct cb_vec2 to_goal = cb_vec2_sub(aim, v->ball), from_ball = cb_vec2_sub(me_xy(v), v->ball);
    /* On the goal side of the ball the straight way pushes it home: first to
     * a point beside the ball, on the robot's side of the ball-goal line, as
     * far from it as the approach point (where the camera still sees it). */
    if (cb_vec2_dot(from_ball, to_goal) > 0.0f) {
        float n = cb_vec2_norm(to_goal);
        struct cb_vec2 u = n > 1e-6f ? cb_vec2_scale(to_goal, 1.0f / n) : cb_vec2_make(1.0f, 0.0f);
        float side = cb_vec2_cross(u, from_ball) >= 0.0f ? 1.0f : -1.0f;
        float off = p->market.approach_dist > p->avoid_radius ? p->market.approach_dist : p->avoid_radius;
        struct cb_vec2 beside = on_field(cb_vec2_add(v->ball, cb_vec2_scale(cb_vec2_make(-u.y, u.x), side * off)));
        target = cb_pose2d_make(beside.x, beside.y, cb_vec2_angle(cb_vec2_sub(beside, me_xy(v))));
    }
    go_round_ball(p, v, target, out);
    head_on_ball(p, v, out);
}

static void act_align(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    (void)pl;
    go_round_ball(p, v, cb_actions_approach_pose(p, v->ball, push_to(p, v)), out);
    head_on_ball(p, v, out);
}

/* The defender's spot: block_frac of the way from the own goal to the
 * ball, but block_min_dist from the ball at least, where its camera sees
 * the ball even when the attacker, at the ball, does not. */
static struct cb_vec2 block_spot(const struct cb_plan_params *p, struct cb_vec2 goal, struct cb_vec2 ball)
{
    struct cb_vec2 d = cb_vec2_sub(ball, goal);
    float len = cb_vec2_norm(d);
    float back = (1.0f - p->block_frac) * len;
    if (back < p->block_min_dist)
        back = p->block_min_dist < len ? p->block_min_dist : len;
    return len > 1e-6f ? cb_vec2_sub(ball, cb_vec2_scale(d, back / len)) : goal;
}

/* A ball nobody sees any more was last known within watch_s. */
static int watching(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return !v->ball_known && v->ball_last_age_s >= 0.0f && v->ball_last_age_s <= p->watch_s;
}

static int applies_block(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    return v->ball_known || watching(p, v);
}

static void act_block(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    (void)pl;
    struct cb_vec2 ball = v->ball_known ? v->ball : v->ball_last;
    struct cb_vec2 at = block_spot(p, v->goal_own, ball);
    go(p, v, cb_pose2d_make(at.x, at.y, cb_vec2_angle(cb_vec2_sub(ball, at))), out);
    if (v->ball_known)
        cb_skills_track_ball(p, v->ball_rel, &out->head);
    else
        cb_skills_track_ball(p, cb_pose2d_inverse_transform(v->me, ball), &out->head);
}

/* The supporter's spot: support_dist from the ball towards the own goal and
 * to the side with more field, facing the ball. */
static void act_position(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                         struct cb_motion_request *out)
{
    (void)pl;
    const struct cb_field *f = &cb_field_2008;
    float side = v->ball.y > 0.0f ? -1.0f : 1.0f;
    float x = clampf(v->ball.x - 0.5f * p->support_dist, -0.5f * f->length + 0.5f, 0.5f * f->length - 0.5f);
    float y = clampf(v->ball.y + side * 0.8f * p->support_dist, -0.5f * f->width, 0.5f * f->width);
    struct cb_vec2 at = cb_vec2_make(x, y);
    go(p, v, cb_pose2d_make(x, y, cb_vec2_angle(cb_vec2_sub(v->ball, at))), out);
    head_on_ball(p, v, out);
}

/* A robot to avoid within two avoid radii ahead, 45 degrees either side:
 * walking forward would run into it (every fall in a match is two robots
 * walking into each other). */
static int robot_ahead(const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    for (int i = 0; i < v->n_avoid; i++) {
        struct cb_vec2 rel = cb_pose2d_inverse_transform(v->me, v->avoid[i]);
        if (rel.x > 0.0f && cb_vec2_norm(rel) < 2.0f * p->avoid_radius && fabsf(rel.y) < rel.x)
            return 1;
    }
    return 0;
}

/* Whether walking dir (+1 forward, -1 back) for ESCAPE_LOOK m stays inside the lines. */
#define ESCAPE_LOOK 0.5f
static int stays_on_field(const struct cb_plan_view *v, float dir)
{
    const struct cb_field *f = &cb_field_2008;
    struct cb_vec2 to = cb_pose2d_transform(v->me, cb_vec2_make(dir * ESCAPE_LOOK, 0.0f));
    return fabsf(to.x) <= 0.5f * f->length && fabsf(to.y) <= 0.5f * f->width;
}

/* Away from a ball lost within the camera's blind ring: forward when the
 * robot faces the opponent half with no robot ahead (fast, and a ball
 * still at its feet goes the right way), else back (the CPG walk's backward
 * steps are 5x slower). Never over a line: the referee takes off a robot
 * that walks out, and a search has no reason to. */
static void escape(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_motion_request *out)
{
    float dir = v->me_valid && fabsf(v->me.theta) < 0.5f * CB_PI && !robot_ahead(p, v) ? 1.0f : -1.0f;
    if (v->me_valid && !stays_on_field(v, dir))
        dir = stays_on_field(v, -dir) ? -dir : 0.0f;
    out->walk.vx = dir > 0.0f ? 1.0f : dir < 0.0f ? -0.6f : 0.0f;
}

static void act_search(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                       struct cb_motion_request *out)
{
    walk(out);
    /* Lost within the blind ring round the feet, where no head angle sees
     * it: get out of the ring, looking where it was. */
    if (pl->last_ball_at && cb_vec2_norm(pl->last_ball_rel) < p->blind_dist &&
        (float)cb_time_to_s(v->now - pl->last_ball_at) < p->back_off_s + p->ball_timeout) {
        escape(p, v, out);
        cb_skills_track_ball(p, pl->last_ball_rel, &out->head);
        return;
    }
    /* Turning on the spot never finds a ball closer than the camera sees:
     * every search_period the robot also moves for a while. */
    float phase = fmodf((float)cb_time_to_s(v->now), p->search_period);
    if (phase > p->search_period - p->back_off_s) {
        escape(p, v, out);
        cb_skills_scan(p, 0, &out->head);
        return;
    }
    out->walk.vturn = (float)pl->search_dir * p->search_turn;
    cb_skills_scan(p, 0, &out->head);
}

static void act_return(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                       struct cb_motion_request *out)
{
    (void)pl;
    go(p, v, cb_pose2d_make(-1.0f, v->me.y, 0.0f), out);
    head_on_ball(p, v, out);
}

static void act_ready(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    (void)pl;
    go(p, v, cb_game_state_kickoff_pose(v->number, v->our_kickoff), out);
    cb_skills_scan(p, v->number == p->market.goalkeeper_number, &out->head);
}

static void act_guard(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    (void)pl;
    struct cb_vec2 ball = v->ball_known ? v->ball : cb_vec2_make(0.0f, 0.0f);
    struct cb_pose2d at = cb_goalkeeper_guard_pose(p, &cb_field_2008, ball);
    /* On its line (the percept says so) the goalkeeper only moves sideways. */
    if (v->on_goal_line)
        at.x = v->me.x;
    go(p, v, at, out);
    if (v->ball_known)
        cb_skills_track_ball(p, v->ball_rel, &out->head);
    else
        cb_skills_scan(p, 1, &out->head);
}

static void act_clear(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                      struct cb_motion_request *out)
{
    /* Any way forward will do: the goalkeeper pushes with twice the tolerance. */
    if (v->charging || push_ready(p, v, 2.0f * p->align_tol))
        push(p, v, pl, out, 2.0f * p->align_tol);
    else if (cb_vec2_dist(me_xy(v), v->ball) < p->near_ball && behind_ball(p, v))
        act_align(p, v, pl, out);
    else
        act_go_to_ball(p, v, pl, out);
}

/* ---------------------------------------------------------------- the chain */

struct action {
    int (*applies)(const struct cb_plan_params *p, const struct cb_plan_view *v);
    void (*act)(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                struct cb_motion_request *out);
};

static const struct action actions[CB_ACTION_NUM] = {
    [CB_ACTION_NONE] = {NULL, NULL},
    [CB_ACTION_SHOOT] = {applies_shoot, act_shoot},
    [CB_ACTION_PASS] = {applies_pass, act_pass},
    [CB_ACTION_DRIBBLE] = {applies_dribble, act_dribble},
    [CB_ACTION_ALIGN_TO_GOAL] = {applies_near_ball, act_align},
    [CB_ACTION_GO_TO_BALL] = {applies_ball_known, act_go_to_ball},
    [CB_ACTION_BLOCK] = {applies_block, act_block},
    [CB_ACTION_POSITION] = {applies_ball_known, act_position},
    [CB_ACTION_SEARCH_BALL] = {applies_always, act_search},
    [CB_ACTION_RETURN_TO_OWN_HALF] = {applies_return, act_return},
    [CB_ACTION_READY_POSITION] = {applies_always, act_ready},
    [CB_ACTION_GUARD_GOAL] = {applies_always, act_guard},
    [CB_ACTION_CLEAR_BALL] = {applies_clear, act_clear},
    [CB_ACTION_CLEAR_ZONE] = {applies_clear_zone, act_clear},
};

int cb_actions_applies(int id, const struct cb_plan_params *p, const struct cb_plan_view *v)
{
    if (id <= CB_ACTION_NONE || id >= CB_ACTION_NUM)
        return 0;
    return actions[id].applies(p, v);
}

void cb_actions_act(int id, const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_plan *pl,
                    struct cb_motion_request *out)
{
    out->type = CB_MOTION_STAND;
    out->walk.vx = out->walk.vy = out->walk.vturn = 0.0f;
    out->head.mode = CB_HEAD_ANGLES;
    out->head.speed = p->head_speed;
    if (id <= CB_ACTION_NONE || id >= CB_ACTION_NUM)
        return;
    int clear = id == CB_ACTION_CLEAR_BALL || id == CB_ACTION_CLEAR_ZONE;
    if (id != CB_ACTION_SHOOT && id != CB_ACTION_PASS && !clear)
        pl->kick_since = 0;
    if (id != CB_ACTION_DRIBBLE && !clear)
        pl->charge_until = 0; /* another action took over: the push is off */
    actions[id].act(p, v, pl, out);
}

int cb_actions_run_chain(const int *chain, int n, const struct cb_plan_params *p, const struct cb_plan_view *v,
                         struct cb_plan *pl, struct cb_motion_request *out)
{
    for (int i = 0; i < n; i++) {
        if (cb_actions_applies(chain[i], p, v)) {
            cb_actions_act(chain[i], p, v, pl, out);
            return chain[i];
        }
    }
    cb_actions_act(CB_ACTION_NONE, p, v, pl, out);
    cb_skills_scan(p, 0, &out->head);
    return CB_ACTION_NONE;
}
