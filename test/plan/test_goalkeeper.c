/* The goalkeeper (src/plan/goalkeeper.c, its actions in src/plan/actions.c). */
#include "cb_test.h"

#include "plan_fixture.h"

static void test_guard_pose_is_on_the_goal_ball_line(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Goal line x = -3, guard line x = -2.75; ball (-1, 1): the ray from
     * (-3, 0) crosses x = -2.75 at y = 1 * 0.25 / 2 = 0.125. */
    struct cb_pose2d g = cb_goalkeeper_guard_pose(&p, &cb_field_2008, cb_vec2_make(-1, 1));
    assert_near(g.x, -2.75, 1e-5);
    assert_near(g.y, 0.125, 1e-5);
    assert_near(g.theta, atan2(1.0 - 0.125, -1.0 + 2.75), 1e-5);
}

static void test_guard_pose_stays_between_the_posts(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Ball almost on the goal line far left: y would be large; clamp to 0.7. */
    struct cb_pose2d g = cb_goalkeeper_guard_pose(&p, &cb_field_2008, cb_vec2_make(-2.9f, 1.9f));
    assert_near(g.y, 0.7, 1e-5);
}

static void test_clears_only_in_its_area(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Penalty area: x <= -2.4, |y| <= 1.0, widened by 0.2 m. */
    assert_true(cb_goalkeeper_should_clear(&p, &cb_field_2008, cb_vec2_make(-2.5f, 0.5f)));
    assert_true(cb_goalkeeper_should_clear(&p, &cb_field_2008, cb_vec2_make(-2.25f, 1.15f)));
    assert_false(cb_goalkeeper_should_clear(&p, &cb_field_2008, cb_vec2_make(-2.1f, 0.0f)));
    assert_false(cb_goalkeeper_should_clear(&p, &cb_field_2008, cb_vec2_make(-2.8f, 1.3f)));
}

/* The area widened by a margin on its three open sides: x <= -2.4 + m,
 * |y| <= 1.0 + m. */
static void test_area_widens_by_the_margin(void **state)
{
    (void)state;
    const struct cb_field *f = &cb_field_2008;
    assert_true(cb_goalkeeper_in_area(f, cb_vec2_make(-2.4f, 1.0f), 0.0f));
    assert_false(cb_goalkeeper_in_area(f, cb_vec2_make(-2.3f, 0.0f), 0.0f));
    assert_true(cb_goalkeeper_in_area(f, cb_vec2_make(-1.85f, 1.55f), 0.6f));
    assert_false(cb_goalkeeper_in_area(f, cb_vec2_make(-1.75f, 0.0f), 0.6f));
    assert_false(cb_goalkeeper_in_area(f, cb_vec2_make(-2.9f, 1.65f), 0.6f));
}

static void test_goalkeeper_chain_guards_when_the_ball_is_far(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl;
    cb_plan_init(&pl, &p);
    struct cb_plan_role r;
    cb_roles_make(&p, CB_PLAN_ROLE_GOALKEEPER, &r);
    struct cb_plan_view v = fixture_view(1, cb_pose2d_make(-2.75f, 0, 0), cb_vec2_make(0.5f, 0));
    struct cb_motion_request out;
    assert_int_equal(cb_actions_run_chain(r.chain, r.n_chain, &p, &v, &pl, &out), CB_ACTION_GUARD_GOAL);
    assert_int_equal(out.type, CB_MOTION_STAND); /* already on its guard pose */
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
}

static void test_goalkeeper_clears_a_ball_in_its_area(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl;
    cb_plan_init(&pl, &p);
    struct cb_plan_role r;
    cb_roles_make(&p, CB_PLAN_ROLE_GOALKEEPER, &r);
    struct cb_plan_view v = fixture_view(1, cb_pose2d_make(-2.75f, 0, 0), cb_vec2_make(-2.3f, 0.3f));
    struct cb_motion_request out;
    assert_int_equal(cb_actions_run_chain(r.chain, r.n_chain, &p, &v, &pl, &out), CB_ACTION_CLEAR_BALL);
    assert_int_equal(out.type, CB_MOTION_WALK);
}

static void test_goalkeeper_scans_wide_without_a_ball(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl;
    cb_plan_init(&pl, &p);
    struct cb_plan_view v = fixture_view(1, cb_pose2d_make(-2.0f, 0, 0), cb_vec2_make(0, 0));
    v.ball_known = v.ball_own = 0;
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_GUARD_GOAL, &p, &v, &pl, &out);
    assert_int_equal(out.head.mode, CB_HEAD_SCAN_GOALIE);
    assert_int_equal(out.type, CB_MOTION_WALK); /* back to (-2.75, 0) */
}

static void test_on_goal_line_percept_keeps_it_on_its_line(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl;
    cb_plan_init(&pl, &p);
    /* Localization thinks it is 0.3 m in front of the guard line, but the
     * percept says it stands on its line: no forward/backward walk. */
    struct cb_pose2d guard = cb_goalkeeper_guard_pose(&p, &cb_field_2008, cb_vec2_make(0, 0));
    struct cb_plan_view v = fixture_view(1, cb_pose2d_make(guard.x + 0.3f, 0, 0), cb_vec2_make(0, 0));
    v.on_goal_line = 1;
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_GUARD_GOAL, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_STAND);
    v.on_goal_line = 0;
    cb_actions_act(CB_ACTION_GUARD_GOAL, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_guard_pose_is_on_the_goal_ball_line),
        cmocka_unit_test(test_guard_pose_stays_between_the_posts),
        cmocka_unit_test(test_clears_only_in_its_area),
        cmocka_unit_test(test_area_widens_by_the_margin),
        cmocka_unit_test(test_goalkeeper_chain_guards_when_the_ball_is_far),
        cmocka_unit_test(test_goalkeeper_clears_a_ball_in_its_area),
        cmocka_unit_test(test_goalkeeper_scans_wide_without_a_ball),
        cmocka_unit_test(test_on_goal_line_percept_keeps_it_on_its_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
