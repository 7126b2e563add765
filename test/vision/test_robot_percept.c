/* The robot perceptor (src/vision/robot_percept.c) on ray-cast scenes: the
 * camera 0.45 m up (synth_scene.h), robots as their waist bands (0.308 to
 * 0.352 m up, 0.075 m radius, the simulator's). */
#include "cb_test.h"

#include <string.h>

#include "synth_scene.h"
#include "cb/game.h"
#include "cb/robot_percept.h"

static uint8_t pixels[320 * 240 * 2];
static struct cb_vision vision;
static struct cb_colortable table;
static struct synth_scene scene;

static void band(float x, float y, int cls)
{
    synth_scene_rod(&scene, cb_vec3_make(x, y, 0.308f), cb_vec3_make(x, y, 0.352f), 0.075f, cls);
}

static void see(float pitch, struct cb_percepts *out)
{
    synth_scene_vision(&scene, pitch, pixels, &vision, &table, out);
}

static void test_a_blue_band_is_one_blue_robot_at_its_centre(void **state)
{
    (void)state;
    struct cb_percepts pc;
    synth_scene_init(&scene);
    band(1.5f, 0.3f, CB_COLOR_ROBOT_BLUE);
    see(0.25f, &pc);
    assert_int_equal(pc.n_robots, 1);
    assert_int_equal(pc.robots[0].team, CB_TEAM_BLUE);
    assert_near(pc.robots[0].pos.x, 1.5, 0.06);
    assert_near(pc.robots[0].pos.y, 0.3, 0.04);
    assert_near(pc.robots[0].dist, hypotf(1.5f, 0.3f), 0.06);
    assert_true(pc.robots[0].lines >= 3);
}

static void test_two_robots_come_nearest_first_with_their_teams(void **state)
{
    (void)state;
    struct cb_percepts pc;
    synth_scene_init(&scene);
    band(2.0f, -0.5f, CB_COLOR_ROBOT_BLUE);
    band(1.0f, 0.4f, CB_COLOR_RED);
    see(0.25f, &pc);
    assert_int_equal(pc.n_robots, 2);
    assert_int_equal(pc.robots[0].team, CB_TEAM_RED);
    assert_near(pc.robots[0].pos.x, 1.0, 0.06);
    assert_near(pc.robots[0].pos.y, 0.4, 0.04);
    assert_int_equal(pc.robots[1].team, CB_TEAM_BLUE);
    assert_near(pc.robots[1].pos.x, 2.0, 0.1);
    assert_near(pc.robots[1].pos.y, -0.5, 0.06);
}

/* A marker at shoulder height (0.47 m, above the 0.45 m camera's plane at
 * the band) never meets the band's plane in front: no robot. */
static void test_a_marker_above_the_band_alone_is_no_robot(void **state)
{
    (void)state;
    struct cb_percepts pc;
    synth_scene_init(&scene);
    synth_scene_rod(&scene, cb_vec3_make(1.5f, 0.0f, 0.46f), cb_vec3_make(1.5f, 0.0f, 0.48f), 0.03f,
                    CB_COLOR_ROBOT_BLUE);
    see(0.1f, &pc);
    assert_int_equal(pc.n_robots, 0);
}

/* Runs lying on a ball percept are the ball's: the same red band with a
 * ball percept over it in the image gives no robot. */
static void test_runs_on_a_ball_percept_are_no_robot(void **state)
{
    (void)state;
    struct cb_percepts pc;
    synth_scene_init(&scene);
    band(1.2f, 0.0f, CB_COLOR_RED);
    see(0.25f, &pc);
    assert_int_equal(pc.n_robots, 1);
    struct cb_camera cam;
    synth_scene_camera(0.25f, 0.0f, 0.0f, 320, 240, &cam);
    struct cb_vision_params vp;
    cb_vision_default_params(&vp);
    struct cb_ball_percept ball;
    memset(&ball, 0, sizeof ball);
    float u, v;
    assert_int_equal(cb_camera_project_point(&cam, cb_vec3_make(1.125f, 0.0f, 0.33f), &u, &v), 0);
    ball.u = (int16_t)u;
    ball.v = (int16_t)v;
    ball.radius = 40;
    struct cb_robot_percept out[CB_MAX_ROBOT_PERCEPTS];
    assert_int_equal(cb_robot_detect(&vp.robot, &vision.scan, &cam, &ball, 1, out, CB_MAX_ROBOT_PERCEPTS), 0);
    assert_int_equal(cb_robot_detect(&vp.robot, &vision.scan, &cam, &ball, 0, out, CB_MAX_ROBOT_PERCEPTS), 1);
}

static void test_no_camera_or_no_room_finds_nothing(void **state)
{
    (void)state;
    struct cb_percepts pc;
    synth_scene_init(&scene);
    band(1.5f, 0.0f, CB_COLOR_ROBOT_BLUE);
    see(0.25f, &pc);
    struct cb_camera cam;
    synth_scene_camera(0.25f, 0.0f, 0.0f, 320, 240, &cam);
    struct cb_vision_params vp;
    cb_vision_default_params(&vp);
    struct cb_robot_percept out[1];
    assert_int_equal(cb_robot_detect(&vp.robot, &vision.scan, &cam, NULL, 0, out, 0), 0);
    cam.valid = 0;
    assert_int_equal(cb_robot_detect(&vp.robot, &vision.scan, &cam, NULL, 0, out, 1), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_a_blue_band_is_one_blue_robot_at_its_centre),
        cmocka_unit_test(test_two_robots_come_nearest_first_with_their_teams),
        cmocka_unit_test(test_a_marker_above_the_band_alone_is_no_robot),
        cmocka_unit_test(test_runs_on_a_ball_percept_are_no_robot),
        cmocka_unit_test(test_no_camera_or_no_room_finds_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
