/* The attack drill (platform/ode_sim/sim_drill.c) with the referee on a world
 * of two robots (home player 2, away player 2), stepped without physics: the
 * ball is put where each case needs it. */
#include "cb_test.h"

#include <string.h>

#include "cb/gc_packet.h"
#include "sim.h"
#include "referee_fixture.h"
#include "sim_drill.h"
#include "sim_referee.h"

static struct sim_world world;
static struct cb_body body;
static struct cb_player_config config;
static struct sim_referee ref;
static const int team[2] = {0, 1};

/* The fixture's world in PLAYING. */
static int setup(void)
{
    if (referee_fixture_setup(&world, &body, &config, &ref) != 0)
        return -1;
    /* INITIAL, READY, SET: to PLAYING. */
    for (int i = 0; i < 2305; i++) {
        sim_referee_step(&ref, &world, 0.01);
        world.now += 10000;
    }
    return ref.state == CB_GC_PLAYING ? 0 : -1;
}

/* s seconds of 10 ms cycles, the drill before the referee as in the match;
 * returns the drill's last answer. */
static int run(struct sim_drill *d, double s)
{
    int done = 0;
    for (int i = 0; i < (int)(s * 100.0 + 0.5); i++) {
        done = sim_drill_step(d, &ref, &world, team, 0, (double)world.now * 1e-6, NULL);
        sim_referee_step(&ref, &world, 0.01);
        world.now += 10000;
    }
    return done;
}

static void test_spots_lie_on_the_drill_area_and_repeat_for_a_seed(void **state)
{
    (void)state;
    uint64_t a = 7, b = 7;
    for (int i = 0; i < 1000; i++) {
        double p[2], q[2];
        sim_drill_next_spot(&a, p);
        sim_drill_next_spot(&b, q);
        assert_true(p[0] >= -2.0 && p[0] <= 2.5 && p[1] >= -1.6 && p[1] <= 1.6);
        assert_true(p[0] == q[0] && p[1] == q[1]);
    }
}

static void test_a_goal_is_the_referees_whole_ball_over_the_line_between_the_posts(void **state)
{
    (void)state;
    double in[2] = {3.05, 0.2}, on_line[2] = {3.03, 0.2}, by_post[2] = {3.1, 0.66}, own[2] = {-3.1, -0.3};
    assert_int_equal(sim_drill_classify(in), SIM_DRILL_GOAL);
    assert_int_equal(sim_drill_classify(on_line), SIM_DRILL_NONE); /* 0.043 m ball: not all over */
    assert_int_equal(sim_drill_classify(by_post), SIM_DRILL_NONE); /* beyond the post's inside, 0.65 m */
    assert_int_equal(sim_drill_classify(own), SIM_DRILL_OWN_GOAL);
}

static void test_a_trial_starts_when_the_robot_is_back_with_the_away_robots_held_off(void **state)
{
    (void)state;
    assert_int_equal(setup(), 0);
    struct sim_drill d;
    sim_drill_init(&d, 5, 3, 10.0);
    run(&d, 0.01);
    assert_true(ref.robots[0].penalty != 0); /* out for its return */
    assert_true(ref.robots[1].penalty != 0); /* held off */
    double b[2];
    sim_ball_pos(&world, b);
    assert_true(b[0] == d.spot[0] && b[1] == d.spot[1]);
    run(&d, 1.6);
    assert_int_equal(ref.robots[0].penalty, 0);
    assert_true(ref.robots[1].penalty != 0);
    sim_world_destroy(&world);
}

static void test_a_goal_ends_the_trial_and_the_referee_never_sees_it(void **state)
{
    (void)state;
    assert_int_equal(setup(), 0);
    struct sim_drill d;
    sim_drill_init(&d, 5, 3, 10.0);
    run(&d, 1.6);
    double back_s = d.start_s; /* the trial's start: the robot back, 1.5 s after its removal */
    assert_true(back_s > 0.0);
    run(&d, 4.0);
    sim_ball_place(&world, 3.1, 0.2);
    double goal_s = (double)world.now * 1e-6;
    run(&d, 0.01);
    struct sim_drill_result r;
    sim_drill_result(&d, &r);
    assert_int_equal(r.trials, 1);
    assert_int_equal(r.goals, 1);
    assert_near(r.goal_s_mean, goal_s - back_s, 1e-9);
    assert_true(goal_s - back_s > 3.99);
    assert_int_equal(ref.score[0], 0);
    assert_int_equal(ref.state, CB_GC_PLAYING);
    double b[2];
    sim_ball_pos(&world, b);
    assert_true(b[0] == d.spot[0] && b[1] == d.spot[1]); /* the next ball */
    sim_world_destroy(&world);
}

static void test_a_timeout_counts_its_whole_time_and_the_drill_ends_after_its_trials(void **state)
{
    (void)state;
    assert_int_equal(setup(), 0);
    struct sim_drill d;
    sim_drill_init(&d, 5, 2, 10.0);
    run(&d, 1.6 + 4.0);
    sim_ball_place(&world, -3.1, -0.3); /* an own goal after 4 s */
    assert_int_equal(run(&d, 0.01), 0);
    assert_int_equal(run(&d, 1.6 + 10.0), 1); /* the second: a timeout */
    struct sim_drill_result r;
    sim_drill_result(&d, &r);
    assert_int_equal(r.trials, 2);
    assert_int_equal(r.goals, 0);
    assert_int_equal(r.own_goals, 1);
    assert_int_equal(r.timeouts, 1);
    assert_near(r.trial_s_mean, 10.0, 1e-9); /* neither scored: each its whole 10 s */
    assert_int_equal(ref.score[1], 0);
    sim_world_destroy(&world);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spots_lie_on_the_drill_area_and_repeat_for_a_seed),
        cmocka_unit_test(test_a_goal_is_the_referees_whole_ball_over_the_line_between_the_posts),
        cmocka_unit_test(test_a_trial_starts_when_the_robot_is_back_with_the_away_robots_held_off),
        cmocka_unit_test(test_a_goal_ends_the_trial_and_the_referee_never_sees_it),
        cmocka_unit_test(test_a_timeout_counts_its_whole_time_and_the_drill_ends_after_its_trials),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
