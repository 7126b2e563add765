/* The motion scenarios of platform/ode_sim/sim_motion.c: get-up and kick
 * set-up (short runs; the figures come from cerberus-sim on other seeds). */
#include "cb_test.h"

#include <string.h>

#include "sim_run.h"

static void run(int scenario, double duration, uint64_t seed, struct sim_run_result *r)
{
    struct sim_run_args a;
    char err[400];
    sim_run_default_args(&a);
    a.scenario = scenario;
    a.duration = duration;
    a.seed = seed;
    a.quiet = 1;
    if (sim_run(&a, r, NULL, err, sizeof err) != 0) {
        print_error("%s\n", err);
        fail();
    }
}

/* Pushed onto the front, then (from a fresh stand) onto the back: the fall
 * detection picks the matching get-up and each ends standing within 10 s. */
static void test_getup_stands_up_from_the_front_and_from_the_back(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_GETUP, -1, 7, &r);
    assert_int_equal(r.getups, 2);
    assert_int_equal(r.falls, 2);
    assert_int_equal(r.failures, 0);
    assert_true(r.upright_side_s[0] > 1.0 && r.upright_side_s[0] < 10.0);
    assert_true(r.upright_side_s[1] > 1.0 && r.upright_side_s[1] < 10.0);
    assert_near(r.upright_s, r.upright_side_s[0] > r.upright_side_s[1] ? r.upright_side_s[0] : r.upright_side_s[1],
                1e-9);
}

/* The back get-up rolls over and turns the robot by more than a right
 * angle; the odometry, off the feet meanwhile, follows it by the gyro. */
static void test_getup_turn_is_in_the_odometry(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_GETUP, -1, 7, &r);
    assert_true(fabs(r.turn_side[1]) > 1.5);
    assert_true(r.odo_turn_err_side[0] < 0.05);
    assert_true(r.odo_turn_err_side[1] < 0.05);
}

/* The ball starts 0.12 m beyond the toe, clear of the foot: in the first
 * 0.5 s (weight shift, before any swing) it does not move. With the old
 * placement (0.12 m from the ankle, inside the toe) it was shot ~0.3 m. */
static void test_kick_ball_starts_clear_of_the_foot(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_KICK, 0.5, 7, &r);
    assert_true(r.ball_travel_m < 0.005);
    assert_int_equal(r.falls, 0);
}

/* The kick hits the ball (at about 3.3 s) forward and the robot stays up
 * through the swing (4.5 s: the ball still rolling). */
static void test_kick_sends_the_ball_forward_without_falling(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_KICK, 4.5, 7, &r);
    assert_true(r.ball_travel_m > 0.5);
    assert_int_equal(r.falls, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_getup_stands_up_from_the_front_and_from_the_back),
        cmocka_unit_test(test_getup_turn_is_in_the_odometry),
        cmocka_unit_test(test_kick_ball_starts_clear_of_the_foot),
        cmocka_unit_test(test_kick_sends_the_ball_forward_without_falling),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
