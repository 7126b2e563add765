/* Shared by the planner tests: a view built by hand. */
#ifndef CB_TEST_PLAN_FIXTURE_H
#define CB_TEST_PLAN_FIXTURE_H

#include <string.h>

#include "cb/plan_layers.h"

static inline struct cb_plan_params fixture_params(void)
{
    struct cb_plan_params p;
    cb_plan_default_params(&p);
    return p;
}

/* Robot `number` at me (valid), ball at ball in the field frame (seen by
 * itself), goals of the 2008 field, no teammates. */
static inline struct cb_plan_view fixture_view(int number, struct cb_pose2d me, struct cb_vec2 ball)
{
    struct cb_plan_view v;
    memset(&v, 0, sizeof v);
    v.number = number;
    v.me = me;
    v.me_valid = 1;
    v.ball = ball;
    v.ball_known = v.ball_own = 1;
    v.ball_rel = cb_pose2d_inverse_transform(me, ball);
    v.ball_last_age_s = -1.0f;
    v.goal_opp = cb_vec2_make(3.0f, 0.0f);
    v.goal_own = cb_vec2_make(-3.0f, 0.0f);
    return v;
}

#endif
