/* The goalkeeper (cb/plan_layers.h): where it guards and when it clears. */
#include "cb/plan_layers.h"

#include <math.h>

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

struct cb_pose2d cb_goalkeeper_guard_pose(const struct cb_plan_params *p, const struct cb_field *f, struct cb_vec2 ball)
{
    /* On the goal-centre -> ball ray where it crosses x = line + guard_dist,
     * kept between the posts so the goalkeeper never leaves its goal open. */
    float line = -0.5f * f->length, x = line + p->guard_dist;
    struct cb_vec2 goal = cb_vec2_make(line, 0.0f);
    float dx = ball.x - line, y = 0.0f;
    if (dx > 1e-3f)
        y = ball.y * p->guard_dist / dx;
    else
        y = ball.y > 0.0f ? 0.5f * f->goal_width : ball.y < 0.0f ? -0.5f * f->goal_width : 0.0f;
    y = clampf(y, -0.5f * f->goal_width, 0.5f * f->goal_width);
    struct cb_vec2 at = cb_vec2_make(x, y);
    struct cb_vec2 look = cb_vec2_sub(ball, at);
    float heading = cb_vec2_norm(look) > 1e-3f ? cb_vec2_angle(look) : 0.0f;
    (void)goal;
    return cb_pose2d_make(x, y, heading);
}

int cb_goalkeeper_in_area(const struct cb_field *f, struct cb_vec2 ball, float margin)
{
    float line = -0.5f * f->length;
    return ball.x <= line + f->penalty_depth + margin && fabsf(ball.y) <= 0.5f * f->penalty_width + margin;
}

int cb_goalkeeper_should_clear(const struct cb_plan_params *p, const struct cb_field *f, struct cb_vec2 ball)
{
    return cb_goalkeeper_in_area(f, ball, p->clear_margin);
}
