/* The planner's view of one cycle (cb/plan_layers.h): this robot's pose, the
 * ball from its own world model or its teammates, the goals, the teammates. */
#include "cb/plan_layers.h"

#include <math.h>
#include <string.h>

static float age_s(cb_time_us now, cb_time_us then)
{
    return (float)cb_time_to_s(now - then);
}

/* A ball at most margin beyond the field's lines: one farther off is an
 * estimate run away (a velocity taken from distance noise, a false percept
 * confirmed), since the referee puts a ball that leaves the field back. */
static int ball_plausible(const struct cb_plan_params *p, struct cb_vec2 ball)
{
    const struct cb_field *f = &cb_field_2008;
    return fabsf(ball.x) <= 0.5f * f->length + p->ball_field_margin &&
           fabsf(ball.y) <= 0.5f * f->width + p->ball_field_margin;
}

/* The freshest plausible teammate ball younger than the timeout; returns 0 when none. */
static int team_ball(const struct cb_plan_params *p, int number, const struct cb_team *team, struct cb_vec2 *ball,
                     float *age)
{
    float best = -1.0f;
    for (int i = 0; i < CB_MAX_TEAM; i++) {
        const struct cb_teammate *m = &team->mates[i];
        if (!m->active || i + 1 == number || !m->last.ball_known || m->last.ball_age_s < 0.0f)
            continue;
        if (m->last.ball_age_s > p->team_ball_timeout || !ball_plausible(p, m->last.ball))
            continue;
        if (best < 0.0f || m->last.ball_age_s < best) {
            best = m->last.ball_age_s;
            *ball = m->last.ball;
        }
    }
    *age = best;
    return best >= 0.0f;
}

static void mates(int number, const struct cb_team *team, struct cb_plan_view *v)
{
    v->n_mates = v->n_obstacles = v->n_avoid = 0;
    for (int i = 0; i < CB_MAX_TEAM; i++) {
        const struct cb_teammate *m = &team->mates[i];
        if (!m->active || i + 1 == number)
            continue;
        v->obstacles[v->n_obstacles++] = cb_vec2_make(m->last.pose.x, m->last.pose.y);
        v->avoid[v->n_avoid++] = cb_vec2_make(m->last.pose.x, m->last.pose.y);
        if (m->last.penalized || m->last.fallen)
            continue;
        v->mate_number[v->n_mates] = i + 1;
        v->mate_pose[v->n_mates] = m->last.pose;
        v->mate_cost_es[v->n_mates] = m->last.cost_es;
        v->n_mates++;
    }
}

/* The opponent goal's centre in the robot frame from both its posts in the
 * world model, each seen within p->goal_seen_frames; returns 0 when not. */
static int seen_goal(const struct cb_plan_params *p, const struct cb_game *game, const struct cb_world *world,
                     struct cb_vec2 *rel)
{
    int yellow = game->team_color == CB_TEAM_BLUE; /* 2008: blue attacks the yellow goal */
    int left = yellow ? CB_OBJ_POST_YELLOW_LEFT : CB_OBJ_POST_BLUE_LEFT;
    int right = yellow ? CB_OBJ_POST_YELLOW_RIGHT : CB_OBJ_POST_BLUE_RIGHT;
    int found = 0;
    struct cb_vec2 sum = cb_vec2_make(0.0f, 0.0f);
    for (int i = 0; i < world->n_objects; i++) {
        const struct cb_object_estimate *o = &world->objects[i];
        if (!o->known || o->frames_unseen > p->goal_seen_frames || (o->kind != left && o->kind != right))
            continue;
        sum = cb_vec2_add(sum, cb_vec2_polar(o->dist, o->bearing));
        found |= o->kind == left ? 1 : 2;
    }
    if (found != 3)
        return 0;
    *rel = cb_vec2_scale(sum, 0.5f);
    return 1;
}

void cb_plan_view_build(const struct cb_plan_params *p, int number, cb_time_us now, const struct cb_game *game,
                        const struct cb_world *world, const struct cb_pose_estimate *pose,
                        const struct cb_team *team, struct cb_plan_view *v)
{
    const struct cb_field *f = &cb_field_2008;
    memset(v, 0, sizeof *v);
    v->ball_last_age_s = -1.0f; /* the planner fills the last known ball in */
    v->now = now;
    v->number = number;
    v->me = pose->pose;
    v->me_valid = pose->valid;
    v->goal_opp = cb_vec2_make(0.5f * f->length, 0.0f);
    v->goal_own = cb_vec2_make(-0.5f * f->length, 0.0f);
    v->our_kickoff = game->our_kickoff;
    struct cb_vec2 goal_rel;
    if (p->goal_seen_frames > 0 && seen_goal(p, game, world, &goal_rel)) {
        /* The goal where the robot sees it: its heading may be off, what it
         * saw a moment ago is not, and lining up needs only the direction. */
        v->goal_opp = cb_pose2d_transform(v->me, goal_rel);
        v->goal_seen = 1;
    }
    const struct cb_ball_estimate *b = &world->ball;
    struct cb_vec2 own_rel = cb_vec2_polar(b->dist, b->bearing), mate_ball = cb_vec2_make(0.0f, 0.0f);
    float own_age = b->last_seen ? age_s(now, b->last_seen) : -1.0f, mate_age = -1.0f;
    int own = b->known && b->last_seen && own_age <= p->ball_timeout &&
              ball_plausible(p, cb_pose2d_transform(v->me, own_rel));
    int mate = team_ball(p, number, team, &mate_ball, &mate_age);
    /* An own ball unseen for own_ball_stale is odometry's guess, most often
     * of a ball in the blind ring that the feet have moved since: a
     * teammate's fresher sighting is better. */
    if (own && mate && p->own_ball_stale > 0.0f && own_age > p->own_ball_stale && mate_age < own_age)
        own = 0;
    if (own) {
        v->ball_own = v->ball_known = 1;
        v->ball_age_s = own_age;
        v->ball_rel = own_rel;
        v->ball = cb_pose2d_transform(v->me, v->ball_rel);
    } else if (mate) {
        v->ball = mate_ball;
        v->ball_rel = cb_pose2d_inverse_transform(v->me, v->ball);
        /* A teammate's ball close to me that I do not see is most often in
         * the blind ring round my feet; team_ball_near > 0 searches for it
         * instead (when poses are poor, it says more of mine than of it). */
        v->ball_known = cb_vec2_norm(v->ball_rel) > p->team_ball_near;
    }
    mates(number, team, v);
}
