/* The robots' cameras inside sim_world_cycle (platform/ode_sim/sim_camera.c). */
#include "cb_test.h"

#include <math.h>
#include <string.h>

#include "sim_camera.h"
#include "sim_test_world.h"

static struct sim_world world;
static struct cb_body body;
static struct cb_player_config config;
static struct sim_camera camera;

/* Robot 0 standing at (-1, 0) facing +x, the ball 2 m ahead of it (the head
 * engine holds the head level: a nearer ball leaves the view). */
static void make_world(int with_camera)
{
    sim_test_world_create(&world, &body, &config, NULL, 1, 1);
    sim_robot_place(&world, 0, -1.0, 0.0, 0.0, config.motion.stand_pose, 0.0);
    sim_ball_place(&world, 1.0, 0.0);
    assert_int_equal(sim_camera_init(&camera, 320, NULL, 7), 0);
    sim_world_set_camera(&world, with_camera ? &camera : NULL);
}

static void test_frames_arrive_at_15_per_second(void **state)
{
    (void)state;
    int n = 0;
    for (long c = 0; c < 200; c++)
        n += sim_world_frame_cycle(c);
    assert_int_equal(n, 30); /* 2 s */
    /* Spaced 7, 7, 6 cycles (70, 70, 60 ms). */
    assert_true(sim_world_frame_cycle(0) && sim_world_frame_cycle(7) && sim_world_frame_cycle(14));
    assert_true(sim_world_frame_cycle(20) && !sim_world_frame_cycle(6) && !sim_world_frame_cycle(19));
}

static void test_cognition_sees_the_ball_in_the_rendered_frame(void **state)
{
    (void)state;
    make_world(1);
    for (int c = 0; c < 20; c++)
        sim_world_cycle(&world);
    assert_int_equal(camera.rendered, 3);
    assert_int_equal(camera.frames[0], 3);
    const struct cb_percepts *pc = &world.robots[0].player.robot.percepts;
    assert_int_equal(pc->frame, 3);
    assert_int_equal(pc->n_balls, 1);
    assert_true(fabsf(pc->balls[0].dist - 2.0f) < 0.2f);
    assert_true(fabsf(pc->balls[0].bearing) < 0.05f);
    sim_world_destroy(&world);
}

static void test_without_a_camera_cognition_gets_no_frame(void **state)
{
    (void)state;
    make_world(0);
    for (int c = 0; c < 20; c++)
        sim_world_cycle(&world);
    assert_int_equal(camera.rendered, 0);
    assert_int_equal(world.robots[0].player.robot.percepts.n_balls, 0);
    sim_world_destroy(&world);
}

static int robot_off(const void *ctx, int r)
{
    return r == *(const int *)ctx;
}

/* The match's camera: robot 1's camera is off, so it gets no frame and sees
 * no ball; robot 0 sees the ball 2 m ahead as with the full bodies, its
 * frame without the ground truth; the frames are counted, and the world's
 * profile charges rendering, cognition and physics. */
static void test_match_camera_off_robot_and_no_truth(void **state)
{
    (void)state;
    sim_test_world_create(&world, &body, &config, NULL, 2, 1);
    sim_robot_place(&world, 0, -1.0, 0.0, 0.0, config.motion.stand_pose, 0.0);
    sim_robot_place(&world, 1, -1.0, 1.5, 0.0, config.motion.stand_pose, 0.0);
    sim_ball_place(&world, 1.0, 0.0);
    int off = 1;
    assert_int_equal(sim_camera_init_match(&camera, 320, NULL, 7, 0, robot_off, &off), 0);
    assert_int_equal(sim_camera_init_match(&camera, 300, NULL, 7, 0, robot_off, &off), -1);
    assert_int_equal(sim_camera_init_match(&camera, 320, NULL, 7, 0, robot_off, &off), 0);
    sim_world_set_camera(&world, &camera);
    world.profile = 1;
    for (int c = 0; c < 20; c++)
        sim_world_cycle(&world);
    assert_int_equal(camera.frames[0], 3);
    assert_int_equal(camera.frames[1], 0);
    assert_int_equal(camera.rendered, 3);
    assert_int_equal(camera.frame.n_objects, 0);
    assert_true(world.cpu_camera_s > 0.0 && world.cpu_cognition_s > 0.0 && world.cpu_physics_s > 0.0);
    const struct cb_percepts *pc = &world.robots[0].player.robot.percepts;
    assert_int_equal(pc->n_balls, 1);
    assert_true(fabsf(pc->balls[0].dist - 2.0f) < 0.2f);
    assert_int_equal(world.robots[1].player.robot.percepts.n_balls, 0);
    sim_world_destroy(&world);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frames_arrive_at_15_per_second),
        cmocka_unit_test(test_cognition_sees_the_ball_in_the_rendered_frame),
        cmocka_unit_test(test_without_a_camera_cognition_gets_no_frame),
        cmocka_unit_test(test_match_camera_off_robot_and_no_truth),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
