/* The walk-to-pose controller (include/cb/walk_to.h). */
#include "cb_test.h"

#include "cb/walk_to.h"

static void test_far_target_ahead_walks_forward(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(0, 0, 0), cb_pose2d_make(2, 0, 0), &r), 0);
    assert_near(r.vx, 1.0f, 1e-6); /* 4 * 2 m clipped */
    assert_near(r.vy, 0.0f, 1e-6);
    assert_near(r.vturn, 0.0f, 1e-6);
}

static void test_far_target_behind_turns_on_the_spot(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    /* target to the left, 90 deg off: bearing pi/2 > face_first */
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(0, 0, 0), cb_pose2d_make(0, 1, 0), &r), 0);
    assert_near(r.vx, 0.0f, 1e-6);
    assert_near(r.vturn, 1.0f, 1e-6); /* 1.5 * pi/2 clipped, counter-clockwise */
}

static void test_near_target_walks_sideways_in_the_robot_frame(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    /* robot facing +y; target 0.1 m along +y (ahead) and 0.05 m along +x (its right) */
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(0, 0, CB_PI / 2), cb_pose2d_make(0.05f, 0.1f, CB_PI / 2), &r), 0);
    assert_near(r.vx, 0.4f, 1e-5);   /* 4 * 0.1 */
    assert_near(r.vy, -0.2f, 1e-5);  /* 4 * -0.05 */
    assert_near(r.vturn, 0.0f, 1e-6);
}

static void test_arrival_inside_the_tolerances(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(1, 1, 0.1f), cb_pose2d_make(1.03f, 1, 0), &r), 1);
    assert_near(r.vx, 0.0f, 0);
    /* in place but heading 0.5 rad off: turn only */
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(1, 1, 0.5f), cb_pose2d_make(1, 1, 0), &r), 0);
    assert_near(r.vx, 0.0f, 0);
    assert_near(r.vy, 0.0f, 0);
    assert_near(r.vturn, -0.75f, 1e-5);
}

/* Near, 0.2 m ahead and the heading 0.4 rad off: forward 4 * 0.2 = 0.8
 * leaves 0.2 of max_sum 1, less than near_turn 0.3, so the turn (1.5 * 0.4 =
 * 0.6) is cut to 0.3 and the forward command to the 0.7 left. */
static void test_near_turn_yields_to_the_translation(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(0, 0, 0), cb_pose2d_make(0.2f, 0, 0.4f), &r), 0);
    assert_near(r.vturn, 0.3f, 1e-5);
    assert_near(r.vx, 0.7f, 1e-5);
    assert_near(r.vy, 0.0f, 1e-6);
}

/* Near, 0.075 m ahead (forward 0.3) with the heading 0.4 rad off: the turn
 * fits in the 0.7 left and keeps its 0.6. */
static void test_near_target_turns_fully_once_close(void **state)
{
    (void)state;
    struct cb_walk_to_params p;
    struct cb_walk_request r;
    cb_walk_to_default_params(&p);
    assert_int_equal(cb_walk_to(&p, cb_pose2d_make(0, 0, 0), cb_pose2d_make(0.075f, 0, 0.4f), &r), 0);
    assert_near(r.vturn, 0.6f, 1e-5);
    assert_near(r.vx, 0.3f, 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_far_target_ahead_walks_forward),
        cmocka_unit_test(test_far_target_behind_turns_on_the_spot),
        cmocka_unit_test(test_near_target_walks_sideways_in_the_robot_frame),
        cmocka_unit_test(test_arrival_inside_the_tolerances),
        cmocka_unit_test(test_near_turn_yields_to_the_translation),
        cmocka_unit_test(test_near_target_turns_fully_once_close),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
