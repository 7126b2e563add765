/* The planner's skills (src/plan/skills.c): walking round obstacles, turning,
 * the head. */
#include "cb_test.h"

#include "plan_fixture.h"

static void test_clear_path_heads_straight_for_the_target(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_vec2 off_path = cb_vec2_make(1.0f, 1.0f); /* 1 m beside the path: no matter */
    struct cb_vec2 w = cb_skills_waypoint(&p, cb_vec2_make(0, 0), cb_vec2_make(2, 0), &off_path, 1);
    assert_near(w.x, 2.0, 1e-6);
    assert_near(w.y, 0.0, 1e-6);
}

static void test_obstacle_on_the_path_is_passed_on_its_far_side(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Obstacle at (1, 0.1): 0.1 m left of the path -> pass it on the right,
     * avoid_radius (0.35 m) to the right of its centre: (1, 0.1 - 0.35). */
    struct cb_vec2 o = cb_vec2_make(1.0f, 0.1f);
    struct cb_vec2 w = cb_skills_waypoint(&p, cb_vec2_make(0, 0), cb_vec2_make(2, 0), &o, 1);
    assert_near(w.x, 1.0, 1e-5);
    assert_near(w.y, 0.1 - 0.35, 1e-5);
}

static void test_nearest_of_two_obstacles_is_avoided_first(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_vec2 o[2] = {cb_vec2_make(1.5f, -0.1f), cb_vec2_make(0.7f, -0.1f)};
    struct cb_vec2 w = cb_skills_waypoint(&p, cb_vec2_make(0, 0), cb_vec2_make(2, 0), o, 2);
    assert_near(w.x, 0.7, 1e-5);
    assert_near(w.y, -0.1 + 0.35, 1e-5);
}

static void test_obstacle_at_the_target_is_not_avoided(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_vec2 o = cb_vec2_make(1.95f, 0.0f);
    struct cb_vec2 w = cb_skills_waypoint(&p, cb_vec2_make(0, 0), cb_vec2_make(2, 0), &o, 1);
    assert_near(w.x, 2.0, 1e-6);
}

static void test_walk_to_far_target_walks_forward(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0, 0));
    struct cb_walk_request r;
    assert_int_equal(cb_skills_walk_to(&p, &v, cb_pose2d_make(2, 0, 0), &r), 0);
    assert_true(r.vx > 0.9f);
    assert_near(r.vturn, 0.0, 1e-6);
}

static void test_walk_to_turns_towards_the_detour(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0, 0));
    v.avoid[0] = cb_vec2_make(1.0f, -0.05f); /* slightly right: go left */
    v.n_avoid = 1;
    struct cb_walk_request r;
    assert_int_equal(cb_skills_walk_to(&p, &v, cb_pose2d_make(2, 0, 0), &r), 0);
    assert_true(r.vturn > 0.0f);
}

static void test_walk_to_reports_arrival(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(1, 1, 0.5f), cb_vec2_make(0, 0));
    struct cb_walk_request r;
    assert_int_equal(cb_skills_walk_to(&p, &v, cb_pose2d_make(1, 1, 0.5f), &r), 1);
    assert_near(r.vx, 0.0, 1e-6);
}

static void test_turn_to_turns_the_short_way_and_stops_when_aligned(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_walk_request r;
    /* From 2.9 rad to -2.9 rad: the short way is +0.483 rad (counter-clockwise). */
    assert_int_equal(cb_skills_turn_to(&p, 2.9f, -2.9f, &r), 0);
    assert_near(r.vturn, 1.5 * (2.0 * CB_PI - 5.8), 1e-4);
    assert_int_equal(cb_skills_turn_to(&p, 1.0f, 1.1f, &r), 1);
    assert_near(r.vturn, 0.0, 1e-6);
}

static void test_track_ball_looks_at_the_ball_on_the_carpet(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_head_request h;
    cb_skills_track_ball(&p, cb_vec2_make(1.0f, -0.5f), &h);
    assert_int_equal(h.mode, CB_HEAD_LOOK_AT);
    assert_near(h.target.x, 1.0, 1e-6);
    assert_near(h.target.y, -0.5, 1e-6);
    assert_near(h.target.z, cb_field_2008.ball_radius, 1e-6);
}

static void test_scan_picks_the_goalie_or_field_sweep(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_head_request h;
    cb_skills_scan(&p, 1, &h);
    assert_int_equal(h.mode, CB_HEAD_SCAN_GOALIE);
    cb_skills_scan(&p, 0, &h);
    assert_int_equal(h.mode, CB_HEAD_SCAN_BALL);
}

static void test_envelope_clamps_turn_and_slows_the_walk_while_turning(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_walk_request r = {1.0f, 0.8f, -1.0f};
    cb_skills_envelope(&p, &r);
    assert_near(r.vturn, -0.6, 1e-6);          /* max_turn */
    assert_near(r.vx, 1.0 * (1.0 - 0.7), 1e-6); /* full turn: turn_slowdown given up */
    assert_near(r.vy, 0.5, 1e-6);              /* max_vy */
    struct cb_walk_request s = {1.0f, 0.0f, 0.3f};
    cb_skills_envelope(&p, &s);
    assert_near(s.vx, 1.0 - 0.7 * 0.5, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_clear_path_heads_straight_for_the_target),
        cmocka_unit_test(test_obstacle_on_the_path_is_passed_on_its_far_side),
        cmocka_unit_test(test_nearest_of_two_obstacles_is_avoided_first),
        cmocka_unit_test(test_obstacle_at_the_target_is_not_avoided),
        cmocka_unit_test(test_walk_to_far_target_walks_forward),
        cmocka_unit_test(test_walk_to_turns_towards_the_detour),
        cmocka_unit_test(test_walk_to_reports_arrival),
        cmocka_unit_test(test_turn_to_turns_the_short_way_and_stops_when_aligned),
        cmocka_unit_test(test_track_ball_looks_at_the_ball_on_the_carpet),
        cmocka_unit_test(test_scan_picks_the_goalie_or_field_sweep),
        cmocka_unit_test(test_envelope_clamps_turn_and_slows_the_walk_while_turning),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
