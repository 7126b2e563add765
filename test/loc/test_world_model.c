/* The world model's Kalman filters against hand-computed steps (report §4.1). */
#include "cb_test.h"

#include <string.h>

#include "cb/world_model.h"

static struct cb_world_model_params params;
static struct cb_world_model model;
static struct cb_world world;
static struct cb_percepts percepts;
static struct cb_odometry odo;

static int setup(void **state)
{
    (void)state;
    cb_world_model_default_params(&params);
    params.stationary_q = 0.0f; /* keep the hand computations short */
    cb_world_model_init(&model, &params, &world);
    memset(&percepts, 0, sizeof percepts);
    memset(&odo, 0, sizeof odo);
    return 0;
}

static void see_post(int id, float dist, float bearing)
{
    percepts.n_posts = 1;
    percepts.posts[0].id = id;
    percepts.posts[0].dist = dist;
    percepts.posts[0].bearing = bearing;
    percepts.posts[0].confidence = 1.0f;
    percepts.posts[0].foot_visible = 1;
}

static void see_ball(float dist, float bearing)
{
    percepts.n_balls = 1;
    percepts.balls[0].dist = dist;
    percepts.balls[0].bearing = bearing;
    percepts.balls[0].confidence = 1.0f;
}

static void step(cb_time_us t)
{
    percepts.stamp = t;
    cb_world_model_step(&model, &params, &percepts, &odo, &world);
    memset(&percepts, 0, sizeof percepts);
}

static const struct cb_object_estimate *post(int id)
{
    return &world.objects[CB_WM_SLOT_POSTS + id];
}

static void test_defaults_are_the_reports_frame_counts(void **state)
{
    (void)state;
    struct cb_world_model_params p;
    cb_world_model_default_params(&p);
    assert_int_equal(p.stationary_reset_frames, 270);
    assert_int_equal(p.dynamic_reset_frames, 90);
    for (int i = 0; i < world.n_objects; i++)
        assert_int_equal(world.objects[i].known, 0);
    assert_int_equal(world.ball.known, 0);
}

static void test_post_without_its_foot_gets_a_wider_distance_sigma(void **state)
{
    (void)state;
    see_post(CB_POST_YELLOW_LEFT, 2.0f, 0.3f);
    percepts.posts[0].foot_visible = 0;
    step(0);
    const struct cb_object_estimate *o = post(CB_POST_YELLOW_LEFT);
    /* (0.10 * 2 m * post_no_foot 3)^2; the bearing keeps its sigma */
    assert_near(o->var_dist, 0.36, 1e-6);
    assert_near(o->var_bearing, 0.035 * 0.035, 1e-8);
}

static void test_first_observation_initialises_with_observation_noise(void **state)
{
    (void)state;
    see_post(CB_POST_YELLOW_LEFT, 2.0f, 0.3f);
    step(0);
    const struct cb_object_estimate *o = post(CB_POST_YELLOW_LEFT);
    assert_int_equal(o->known, 1);
    assert_int_equal(o->kind, CB_OBJ_POST_YELLOW_LEFT);
    assert_near(o->dist, 2.0, 1e-6);
    assert_near(o->bearing, 0.3, 1e-6);
    assert_near(o->var_dist, 0.04, 1e-7);              /* (0.10 * 2 m)^2 */
    assert_near(o->var_bearing, 0.035 * 0.035, 1e-8);
    assert_int_equal(o->frames_unseen, 0);
}

static void test_second_observation_fuses_by_hand(void **state)
{
    (void)state;
    see_post(CB_POST_BLUE_RIGHT, 2.0f, 0.0f);
    step(0);
    see_post(CB_POST_BLUE_RIGHT, 2.2f, 0.0f);
    step(66667);
    /* K = 0.04 / (0.04 + 0.22^2) = 0.452489; d = 2 + K * 0.2; P = 0.04 (1 - K). */
    const struct cb_object_estimate *o = post(CB_POST_BLUE_RIGHT);
    assert_near(o->dist, 2.0904977, 1e-5);
    assert_near(o->var_dist, 0.0219005, 1e-6);
    /* Equal bearings: the bearing variance halves. */
    assert_near(o->var_bearing, 0.035 * 0.035 / 2.0, 1e-8);
}

static void test_walking_towards_object_shortens_its_distance(void **state)
{
    (void)state;
    see_post(CB_POST_YELLOW_RIGHT, 2.0f, 0.0f);
    step(0);
    odo.pose = cb_pose2d_make(1.0f, 0.0f, 0.0f);
    step(66667);
    const struct cb_object_estimate *o = post(CB_POST_YELLOW_RIGHT);
    assert_near(o->dist, 1.0, 1e-5);
    assert_near(o->bearing, 0.0, 1e-5);
    /* 1 m walked adds (0.20 * 1 m)^2 to the distance variance (trans_rel). */
    assert_near(o->var_dist, 0.04 + 0.04, 1e-6);
}

static void test_turning_left_moves_bearings_right(void **state)
{
    (void)state;
    params.odo_rot_gain = 1.0f; /* the geometry alone */
    see_post(CB_POST_BLUE_LEFT, 1.5f, 0.2f);
    step(0);
    odo.pose = cb_pose2d_make(0.0f, 0.0f, CB_PI / 2.0f);
    step(66667);
    const struct cb_object_estimate *o = post(CB_POST_BLUE_LEFT);
    assert_near(o->dist, 1.5, 1e-5);
    assert_near(o->bearing, 0.2 - CB_PI / 2.0, 1e-5);
}

static void test_rot_gain_scales_the_odometry_turn(void **state)
{
    (void)state;
    params.odo_rot_gain = 0.8f;
    see_post(CB_POST_BLUE_LEFT, 1.5f, 0.2f);
    step(0);
    odo.pose = cb_pose2d_make(0.0f, 0.0f, 0.5f);
    step(66667);
    /* The walk reports 0.5 rad; the model turns 0.8 * 0.5 = 0.4 rad. */
    const struct cb_object_estimate *o = post(CB_POST_BLUE_LEFT);
    assert_near(o->dist, 1.5, 1e-5);
    assert_near(o->bearing, 0.2 - 0.4, 1e-5);
}

static void test_far_percept_restarts_the_estimate(void **state)
{
    (void)state;
    for (int f = 0; f < 10; f++) {
        see_post(CB_POST_YELLOW_LEFT, 2.0f, 0.0f);
        step(f * 66667);
    }
    /* Kidnapped: the post is suddenly 4 m away, 20 std devs off. */
    see_post(CB_POST_YELLOW_LEFT, 4.0f, 0.5f);
    step(10 * 66667);
    assert_near(post(CB_POST_YELLOW_LEFT)->dist, 4.0, 1e-6);
    assert_near(post(CB_POST_YELLOW_LEFT)->bearing, 0.5, 1e-6);
    assert_near(post(CB_POST_YELLOW_LEFT)->var_dist, 0.16, 1e-6);
}

static void test_bearing_innovation_wraps_around_pi(void **state)
{
    (void)state;
    see_post(CB_POST_BLUE_LEFT, 1.0f, 3.1f);
    step(0);
    see_post(CB_POST_BLUE_LEFT, 1.0f, -3.1f);
    step(66667);
    /* The two bearings are 0.083 rad apart across pi, not 6.2 rad apart. */
    assert_true(fabsf(post(CB_POST_BLUE_LEFT)->bearing) > 3.1f);
}

/* Two agreeing percepts start the ball (ball_confirm_frames). */
static void start_ball(float dist, float bearing, cb_time_us t)
{
    see_ball(dist, bearing);
    step(t);
    see_ball(dist, bearing);
    step(t);
}

static void test_ball_prediction_step_by_hand(void **state)
{
    (void)state;
    params.ball_decel = 0.0f; /* the report's constant velocity */
    start_ball(1.0f, 0.0f, 0);
    world.ball.ddist = 0.3f;
    step(100000); /* dt = 0.1 s, nothing seen */
    assert_near(world.ball.dist, 1.03, 1e-6);
    /* P00' = P00 + dt^2 P22 + q_pos dt = 0.01 + 0.01 * 1.0 + 0.01 * 0.1 */
    assert_near(world.ball.cov[0], 0.01 + 0.01 + 0.001, 1e-6);
    /* P02' = P02 + dt P22 = 0.1; P22' = P22 + q_vel dt = 1.05 */
    assert_near(world.ball.cov[2], 0.1, 1e-6);
    assert_near(world.ball.cov[10], 1.05, 1e-6);
    assert_int_equal(world.ball.frames_unseen, 1);
}

static void test_ball_velocity_converges_on_constant_approach(void **state)
{
    (void)state;
    params.ball_decel = 0.0f; /* the report's constant velocity */
    cb_time_us t = 0;
    for (int f = 0; f < 45; f++) {
        see_ball(3.0f - 0.5f * (float)cb_time_to_s(t), 0.1f);
        step(t);
        t += 66667;
    }
    assert_near(world.ball.ddist, -0.5, 0.05);
    assert_near(world.ball.dbearing, 0.0, 0.02);
    /* Unseen for half a second, it keeps rolling towards the robot. */
    float before = world.ball.dist;
    for (int f = 0; f < 7; f++) {
        step(t);
        t += 66667;
    }
    assert_near(world.ball.dist, before - 0.5 * 7 * 0.066667, 0.03);
}

/* Friction: 0.25 m/s^2 off a ball rolling away at 0.5 m/s stops it in 2 s,
 * after v^2 / 2a = 0.5 m; unseen for 5 s it stays there. */
static void test_ball_decelerates_to_a_stop(void **state)
{
    (void)state;
    start_ball(1.0f, 0.0f, 0);
    world.ball.ddist = 0.5f;
    for (int f = 1; f <= 75; f++)
        step(f * 66667);
    assert_near(world.ball.ddist, 0.0, 1e-6);
    assert_near(world.ball.dist, 1.5, 0.02);
}

static void test_lone_ball_percept_does_not_start_the_ball(void **state)
{
    (void)state;
    see_ball(6.0f, 0.3f);
    step(0);
    assert_int_equal(world.ball.known, 0);
    for (int f = 1; f <= 4; f++)
        step(f * 66667);
    /* Seen again after the candidate expired: still only a candidate. */
    see_ball(6.0f, 0.3f);
    step(5 * 66667);
    assert_int_equal(world.ball.known, 0);
}

static void test_second_agreeing_percept_starts_the_ball(void **state)
{
    (void)state;
    see_ball(2.0f, 0.3f);
    step(0);
    step(66667); /* a frame without the ball between */
    see_ball(2.05f, 0.31f);
    step(2 * 66667);
    assert_int_equal(world.ball.known, 1);
    assert_near(world.ball.dist, 2.05, 1e-6);
    assert_near(world.ball.bearing, 0.31, 1e-6);
}

static void test_lone_outlier_does_not_move_the_ball(void **state)
{
    (void)state;
    start_ball(1.0f, 0.0f, 0);
    see_ball(6.0f, 0.5f);
    step(66667);
    assert_int_equal(world.ball.known, 1);
    assert_near(world.ball.dist, 1.0, 0.01);
    see_ball(1.0f, 0.0f);
    step(2 * 66667);
    assert_near(world.ball.dist, 1.0, 0.01);
}

static void test_confirmed_outlier_restarts_the_ball(void **state)
{
    (void)state;
    start_ball(1.0f, 0.0f, 0);
    see_ball(3.0f, 0.5f);
    step(66667);
    see_ball(3.0f, 0.5f);
    step(2 * 66667);
    assert_near(world.ball.dist, 3.0, 1e-6);
    assert_near(world.ball.bearing, 0.5, 1e-6);
}

static void test_confirm_frames_zero_starts_on_the_first_percept(void **state)
{
    (void)state;
    params.ball_confirm_frames = 0;
    see_ball(6.0f, 0.3f);
    step(0);
    assert_int_equal(world.ball.known, 1);
}

static void test_ball_unseen_for_90_frames_is_reset(void **state)
{
    (void)state;
    start_ball(1.0f, 0.0f, 0);
    for (int f = 1; f < 90; f++) {
        step(f * 66667);
        assert_int_equal(world.ball.known, 1);
    }
    step(90 * 66667);
    assert_int_equal(world.ball.known, 0);
}

static void test_stationary_object_unseen_for_270_frames_is_reset(void **state)
{
    (void)state;
    see_post(CB_POST_BLUE_LEFT, 2.0f, 0.0f);
    step(0);
    for (int f = 1; f < 270; f++)
        step(f * 66667);
    assert_int_equal(post(CB_POST_BLUE_LEFT)->known, 1);
    step(270 * 66667);
    assert_int_equal(post(CB_POST_BLUE_LEFT)->known, 0);
}

static int known_corners(int kind)
{
    int n = 0;
    for (int i = CB_WM_FIRST_CORNER; i < world.n_objects; i++)
        n += world.objects[i].known && world.objects[i].kind == kind;
    return n;
}

static void see_corner(int type, float x, float y)
{
    int n = percepts.n_corners++;
    percepts.corners[n].type = type;
    percepts.corners[n].pos = cb_vec2_make(x, y);
    percepts.corners[n].confidence = 1.0f;
}

static void test_corners_associate_by_distance_and_type(void **state)
{
    (void)state;
    see_corner(CB_CORNER_L, 2.0f, 1.0f);
    see_corner(CB_CORNER_L, 2.0f, -1.0f);
    step(0);
    assert_int_equal(known_corners(CB_OBJ_CORNER_L), 2);
    see_corner(CB_CORNER_L, 2.1f, 1.1f);   /* the first again, 0.14 m off */
    see_corner(CB_CORNER_T, 2.0f, -1.0f);  /* a T where an L is tracked: another object */
    step(66667);
    assert_int_equal(known_corners(CB_OBJ_CORNER_L), 2);
    assert_int_equal(known_corners(CB_OBJ_CORNER_T), 1);
}

static void test_circle_percept_updates_circle_slot(void **state)
{
    (void)state;
    percepts.circle_seen = 1;
    percepts.circle.centre = cb_vec2_make(0.0f, 1.5f);
    step(0);
    const struct cb_object_estimate *c = &world.objects[CB_WM_SLOT_CIRCLE];
    assert_int_equal(c->known, 1);
    assert_int_equal(c->kind, CB_OBJ_CIRCLE);
    assert_near(c->dist, 1.5, 1e-6);
    assert_near(c->bearing, CB_PI / 2.0, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_defaults_are_the_reports_frame_counts, setup),
        cmocka_unit_test_setup(test_first_observation_initialises_with_observation_noise, setup),
        cmocka_unit_test_setup(test_post_without_its_foot_gets_a_wider_distance_sigma, setup),
        cmocka_unit_test_setup(test_second_observation_fuses_by_hand, setup),
        cmocka_unit_test_setup(test_walking_towards_object_shortens_its_distance, setup),
        cmocka_unit_test_setup(test_turning_left_moves_bearings_right, setup),
        cmocka_unit_test_setup(test_rot_gain_scales_the_odometry_turn, setup),
        cmocka_unit_test_setup(test_far_percept_restarts_the_estimate, setup),
        cmocka_unit_test_setup(test_bearing_innovation_wraps_around_pi, setup),
        cmocka_unit_test_setup(test_ball_prediction_step_by_hand, setup),
        cmocka_unit_test_setup(test_ball_velocity_converges_on_constant_approach, setup),
        cmocka_unit_test_setup(test_ball_decelerates_to_a_stop, setup),
        cmocka_unit_test_setup(test_lone_ball_percept_does_not_start_the_ball, setup),
        cmocka_unit_test_setup(test_second_agreeing_percept_starts_the_ball, setup),
        cmocka_unit_test_setup(test_lone_outlier_does_not_move_the_ball, setup),
        cmocka_unit_test_setup(test_confirmed_outlier_restarts_the_ball, setup),
        cmocka_unit_test_setup(test_confirm_frames_zero_starts_on_the_first_percept, setup),
        cmocka_unit_test_setup(test_ball_unseen_for_90_frames_is_reset, setup),
        cmocka_unit_test_setup(test_stationary_object_unseen_for_270_frames_is_reset, setup),
        cmocka_unit_test_setup(test_corners_associate_by_distance_and_type, setup),
        cmocka_unit_test_setup(test_circle_percept_updates_circle_slot, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
