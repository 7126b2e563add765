/* The planner's skills (cb/plan_layers.h): walk to a pose round obstacles,
 * turn to a heading, track the ball with the head, scan for landmarks. */
#include "cb/plan_layers.h"

#include <math.h>

#include "cb/walk_to.h"

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

struct cb_vec2 cb_skills_waypoint(const struct cb_plan_params *p, struct cb_vec2 from, struct cb_vec2 target,
                                  const struct cb_vec2 *obstacles, int n_obstacles)
{
    struct cb_vec2 d = cb_vec2_sub(target, from);
    float len = cb_vec2_norm(d);
    if (len < 1e-6f || p->avoid_radius <= 0.0f)
        return target;
    struct cb_vec2 u = cb_vec2_scale(d, 1.0f / len);
    int nearest = -1;
    float nearest_t = 0.0f, nearest_side = 0.0f;
    for (int i = 0; i < n_obstacles; i++) {
        struct cb_vec2 o = cb_vec2_sub(obstacles[i], from);
        float t = cb_vec2_dot(o, u);    /* along the path */
        float side = cb_vec2_cross(u, o); /* left of the path > 0 */
        /* Only obstacles between here and short of the target matter: one at
         * the target is where we are going (the ball under a teammate's feet). */
        if (t <= 0.0f || t >= len - 0.5f * p->avoid_radius || fabsf(side) >= p->avoid_radius)
            continue;
        if (nearest < 0 || t < nearest_t) {
            nearest = i;
            nearest_t = t;
            nearest_side = side;
        }
    }
    if (nearest < 0)
        return target;
    /* Pass on the side with more room: away from the obstacle's offset. */
    float s = nearest_side > 0.0f ? -1.0f : 1.0f;
    struct cb_vec2 left = cb_vec2_make(-u.y, u.x);
    return cb_vec2_add(obstacles[nearest], cb_vec2_scale(left, s * p->avoid_radius));
}

void cb_skills_envelope(const struct cb_plan_params *p, struct cb_walk_request *req)
{
    req->vturn = clampf(req->vturn, -p->max_turn, p->max_turn);
    float turn = p->max_turn > 0.0f ? fabsf(req->vturn) / p->max_turn : 0.0f;
    float vx_max = p->max_vx * (1.0f - p->turn_slowdown * turn);
    req->vx = clampf(req->vx, -vx_max, vx_max);
    req->vy = clampf(req->vy, -p->max_vy, p->max_vy);
}

int cb_skills_walk_to(const struct cb_plan_params *p, const struct cb_plan_view *v, struct cb_pose2d target,
                      struct cb_walk_request *req)
{
    struct cb_walk_to_params wp;
    cb_walk_to_default_params(&wp);
    if (p->max_vy <= 0.0f) {
        /* No sideways walk: face the target and walk until close, then turn. */
        wp.tol_dist = 0.1f;
        wp.far = 0.15f;
    }
    struct cb_vec2 from = cb_vec2_make(v->me.x, v->me.y), to = cb_vec2_make(target.x, target.y);
    struct cb_vec2 w = cb_skills_waypoint(p, from, to, v->avoid, v->n_avoid);
    if (w.x != to.x || w.y != to.y) {
        /* Head for the waypoint facing along the way; never "arrived" there. */
        struct cb_pose2d via = cb_pose2d_make(w.x, w.y, cb_vec2_angle(cb_vec2_sub(w, from)));
        cb_walk_to(&wp, v->me, via, req);
        return 0;
    }
    return cb_walk_to(&wp, v->me, target, req);
}

int cb_skills_turn_to(const struct cb_plan_params *p, float from, float to, struct cb_walk_request *req)
{
    float e = cb_angle_diff(to, from);
    req->vx = req->vy = 0.0f;
    req->vturn = 0.0f;
    if (fabsf(e) <= p->align_tol)
        return 1;
    req->vturn = clampf(p->turn_gain * e, -1.0f, 1.0f);
    return 0;
}

void cb_skills_track_ball(const struct cb_plan_params *p, struct cb_vec2 ball_rel, struct cb_head_request *head)
{
    head->mode = CB_HEAD_LOOK_AT;
    head->speed = p->head_speed;
    head->target = cb_vec3_make(ball_rel.x, ball_rel.y, cb_field_2008.ball_radius);
}

void cb_skills_scan(const struct cb_plan_params *p, int goalie, struct cb_head_request *head)
{
    head->mode = goalie ? CB_HEAD_SCAN_GOALIE : CB_HEAD_SCAN_BALL;
    head->speed = p->head_speed;
}
