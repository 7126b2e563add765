/* Walk to a pose (include/cb/walk_to.h). */
#include "cb/walk_to.h"

#include <math.h>

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

static float wrapf(float a)
{
    while (a > CB_PI)
        a -= 2.0f * CB_PI;
    while (a < -CB_PI)
        a += 2.0f * CB_PI;
    return a;
}

void cb_walk_to_default_params(struct cb_walk_to_params *p)
{
    p->k_dist = 4.0f;
    p->k_turn = 1.5f;
    p->far = 0.4f;
    p->face_first = 0.5f;
    p->tol_dist = 0.05f;
    p->tol_angle = 0.2f;
    p->min_cmd = 0.15f;
    p->max_sum = 1.0f;
    p->near_turn = 0.3f;
}

/* Scales (vx, vy) down so |vx| + |vy| + |vturn| <= max_sum (the turn first). */
static void limit_sum(const struct cb_walk_to_params *p, struct cb_walk_request *req)
{
    float room = p->max_sum - fabsf(req->vturn);
    float t = fabsf(req->vx) + fabsf(req->vy);
    if (room < 0.0f)
        room = 0.0f;
    if (t > room && t > 0.0f) {
        req->vx *= room / t;
        req->vy *= room / t;
    }
}

int cb_walk_to(const struct cb_walk_to_params *p, struct cb_pose2d pose, struct cb_pose2d target,
               struct cb_walk_request *req)
{
    float dx = target.x - pose.x, dy = target.y - pose.y;
    float c = cosf(pose.theta), s = sinf(pose.theta);
    float fx = c * dx + s * dy, fy = -s * dx + c * dy; /* target in the robot frame */
    float dist = sqrtf(fx * fx + fy * fy);
    float heading_err = wrapf(target.theta - pose.theta);
    req->vx = req->vy = req->vturn = 0.0f;
    if (dist <= p->tol_dist && fabsf(heading_err) <= p->tol_angle)
        return 1;
    if (dist > p->far) {
        float bearing = atan2f(fy, fx);
        req->vturn = clampf(p->k_turn * bearing, -1.0f, 1.0f);
        if (fabsf(bearing) < p->face_first)
            req->vx = clampf(p->k_dist * dist, 0.0f, 1.0f) * (1.0f - fabsf(bearing) / p->face_first);
        limit_sum(p, req);
        return 0;
    }
    /* near: omnidirectional, the translation scaled so neither axis saturates */
    float vx = p->k_dist * fx, vy = p->k_dist * fy;
    float m = fabsf(vx) > fabsf(vy) ? fabsf(vx) : fabsf(vy);
    if (m > 1.0f) {
        vx /= m;
        vy /= m;
    }
    if (dist > p->tol_dist && m < p->min_cmd && m > 0.0f) {
        vx *= p->min_cmd / m;
        vy *= p->min_cmd / m;
    }
    if (dist <= p->tol_dist)
        vx = vy = 0.0f;
    req->vx = vx;
    req->vy = vy;
    /* The translation first: a turn that took the whole budget would stand
     * still turning at the edge of the near zone and drift out of it, and the
     * far mode would turn back to face the target, forever. */
    float room = p->max_sum - fabsf(vx) - fabsf(vy);
    float turn_cap = room > p->near_turn ? room : p->near_turn;
    req->vturn = clampf(p->k_turn * heading_err, -turn_cap, turn_cap);
    limit_sum(p, req);
    return 0;
}
