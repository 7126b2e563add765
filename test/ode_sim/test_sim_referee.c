/* The simulator's referee (platform/ode_sim/sim_referee.c) on a world of
 * two robots (home player 2, away player 2), stepped without physics: the
 * ball and robots are put where each rule applies. */
#include "cb_test.h"

#include <math.h>
#include <string.h>

#include "cb/gc_packet.h"
#include "sim.h"
#include "referee_fixture.h"
#include "sim_referee.h"

static struct sim_world world;
static struct cb_body body;
static struct cb_player_config config;
static struct sim_referee ref;

static int setup(void **state)
{
    (void)state;
    return referee_fixture_setup(&world, &body, &config, &ref);
}

static int teardown(void **state)
{
    (void)state;
    sim_world_destroy(&world);
    return 0;
}

/* Steps the referee for s seconds of 10 ms cycles (the world's clock too). */
static void run(double s)
{
    for (int i = 0; i < (int)(s * 100.0 + 0.5); i++) {
        sim_referee_step(&ref, &world, 0.01);
        world.now += 10000;
    }
}

static void to_playing(void)
{
    setup(NULL);
    run(1.0 + 20.0 + 2.0 + 0.05); /* INITIAL, READY, SET */
}

static void test_states_run_initial_ready_set_playing(void **state)
{
    (void)state;
    setup(NULL);
    assert_int_equal(ref.state, CB_GC_INITIAL);
    run(1.05);
    assert_int_equal(ref.state, CB_GC_READY);
    run(20.0);
    assert_int_equal(ref.state, CB_GC_SET);
    run(2.0);
    assert_int_equal(ref.state, CB_GC_PLAYING);
    teardown(NULL);
}

static void test_kickoff_poses_are_in_each_teams_half(void **state)
{
    (void)state;
    setup(NULL);
    double home[3], away[3];
    sim_referee_kickoff_pose(&ref, 0, home); /* blue attacks +x: its half is x < 0 */
    sim_referee_kickoff_pose(&ref, 1, away);
    assert_true(home[0] < 0.0 && home[0] > -0.65); /* the kicker, at the circle */
    assert_true(away[0] > 0.65);                   /* outside the circle */
    assert_near(away[2], M_PI, 1e-6);              /* facing -x */
    teardown(NULL);
}

static void test_goal_scores_and_restarts_with_the_other_kickoff(void **state)
{
    (void)state;
    to_playing();
    sim_ball_place(&world, 3.1, 0.2); /* past the yellow goal line, between the posts */
    run(0.01);
    assert_int_equal(ref.score[0], 1); /* blue (home) attacks yellow */
    assert_int_equal(ref.score[1], 0);
    assert_int_equal(ref.state, CB_GC_READY);
    assert_int_equal(ref.kickoff_team, 1);
    double b[2];
    sim_ball_pos(&world, b);
    assert_near(b[0], 0.0, 1e-6);
    assert_near(b[1], 0.0, 1e-6);
    teardown(NULL);
}

static void test_ball_over_the_goal_line_beside_the_posts_is_out(void **state)
{
    (void)state;
    to_playing();
    sim_ball_place(&world, -3.1, 1.2);
    run(0.01);
    assert_int_equal(ref.score[0] + ref.score[1], 0);
    assert_int_equal(ref.outs, 1);
    double b[2];
    sim_ball_pos(&world, b);
    assert_near(b[0], -2.0, 1e-5); /* nobody touched it: clamped to L/2 - 1 */
    assert_near(b[1], 1.6, 1e-5);  /* the throw-in line, 0.4 m inside */
    teardown(NULL);
}

static void test_throw_in_goes_towards_the_goal_of_the_last_toucher(void **state)
{
    (void)state;
    to_playing();
    double t[3];
    sim_robot_torso_pose(&world, 0, t);
    sim_ball_place(&world, t[0] + 0.1, t[1]); /* home robot touches it */
    run(0.01);
    assert_int_equal(ref.last_touch, 0);
    sim_ball_place(&world, 1.0, -2.2);
    run(0.01);
    double b[2];
    sim_ball_pos(&world, b);
    assert_near(b[0], 0.0, 1e-5); /* 1 m towards the blue goal (-x) that home defends */
    assert_near(b[1], -1.6, 1e-5);
    teardown(NULL);
}

static void test_a_robot_lying_too_long_is_removed_for_30_s(void **state)
{
    (void)state;
    to_playing();
    world.robots[1].fallen = 1;
    run(5.0);
    assert_int_equal(ref.robots[1].penalty, 0); /* 2008: 5 s to start getting up */
    run(0.05);
    assert_int_equal(ref.robots[1].penalty, SIM_PENALTY_PICKUP);
    double t[3];
    sim_robot_torso_pose(&world, 1, t);
    assert_true(t[1] > 2.5); /* off the field (the away team's right side line is +y) */
    struct cb_gc_packet pk;
    sim_referee_packet(&ref, &pk);
    assert_int_equal(pk.teams[1].players[1].penalty, SIM_PENALTY_PICKUP);
    assert_int_equal(pk.teams[1].players[1].secs_till_unpenalised, 30);
    world.robots[1].fallen = 0;
    run(30.0);
    assert_int_equal(ref.robots[1].penalty, 0);
    sim_robot_torso_pose(&world, 1, t);
    assert_near(t[1], 2.0, 0.05); /* back on the side line */
    assert_true(t[0] > 0.0);      /* of its own half */
    teardown(NULL);
}

/* A robot that is getting up (its key-frame get-up running) is not lying
 * idle: it may take its time, up to fallen_limit_s (25 s) down in all. */
static void test_a_robot_getting_up_is_left_until_the_limit(void **state)
{
    (void)state;
    to_playing();
    world.robots[1].fallen = 1;
    run(4.0);
    struct cb_motion *mo = &world.robots[1].player.motion;
    int engine = mo->engine, special = mo->special;
    mo->engine = CB_ENGINE_KEYFRAME;
    mo->special = CB_SPECIAL_GETUP_BACK;
    run(20.0); /* 24 s down, getting up since 4 s */
    assert_int_equal(ref.robots[1].penalty, 0);
    run(1.05);
    assert_int_equal(ref.robots[1].penalty, SIM_PENALTY_PICKUP);
    mo->engine = engine;
    mo->special = special;
    world.robots[1].fallen = 0;
    teardown(NULL);
}

static void test_leaving_the_field_is_penalised(void **state)
{
    (void)state;
    to_playing();
    sim_robot_place(&world, 0, -1.0, -2.4, 0.0, config.motion.stand_pose, 0.0);
    run(0.01);
    assert_int_equal(ref.robots[0].penalty, SIM_PENALTY_LEAVING);
    assert_int_equal(ref.robots[0].removals_leaving, 1);
    teardown(NULL);
}

static void test_half_time_swaps_sides_and_colours(void **state)
{
    (void)state;
    to_playing();
    run(600.05);
    assert_int_equal(ref.first_half, 0);
    assert_int_equal(ref.state, CB_GC_INITIAL);
    assert_int_equal(ref.colour[0], CB_GC_TEAM_RED);
    assert_int_equal(ref.kickoff_team, 1);
    double t[3];
    sim_robot_torso_pose(&world, 0, t);
    assert_true(t[0] > 0.65); /* home now defends +x, not kicking off */
    run(2.0 + 20.0 + 2.0 + 600.05);
    assert_int_equal(ref.state, CB_GC_FINISHED);
    assert_true(ref.finished);
    teardown(NULL);
}

static void test_packets_at_2_hz_parse_with_the_core(void **state)
{
    (void)state;
    setup(NULL);
    run(10.0);
    assert_int_equal(ref.packets_sent, 20);
    struct cb_gc_packet pk, back;
    uint8_t b[CB_GC_PACKET_SIZE];
    sim_referee_packet(&ref, &pk);
    cb_gc_encode(&pk, b);
    assert_int_equal(cb_gc_parse(b, sizeof b, &back), CB_GC_OK);
    assert_int_equal(back.state, CB_GC_READY);
    assert_int_equal(back.players_per_team, 1);
    assert_int_equal(back.teams[0].team_number, 1);
    assert_int_equal(back.teams[0].goal_colour, CB_GC_GOAL_BLUE);
    assert_int_equal(back.teams[1].team_colour, CB_GC_TEAM_RED);
    assert_int_equal(back.secs_remaining, 600);
    teardown(NULL);
}

static void test_return_packets_mark_robots_online_and_refuse_strangers(void **state)
{
    (void)state;
    setup(NULL);
    uint8_t b[CB_GC_RETURN_SIZE];
    cb_gc_encode_return(2, 2, CB_GC_ALIVE, b); /* away (team 2) player 2 */
    assert_int_equal(sim_referee_return_in(&ref, &world, b, sizeof b, 3.0), CB_GC_OK);
    assert_int_equal(ref.robots[1].returns, 1);
    assert_int_equal(ref.robots[0].returns, 0);
    assert_int_equal(sim_referee_online(&ref, 1, 4.9), 1);
    assert_int_equal(sim_referee_online(&ref, 1, 5.1), 0); /* silent for more than 2 s */
    assert_int_equal(sim_referee_online(&ref, 0, 3.0), 0);
    cb_gc_encode_return(3, 2, CB_GC_ALIVE, b); /* no team 3 in this game */
    assert_int_equal(sim_referee_return_in(&ref, &world, b, sizeof b, 3.0), CB_GC_OTHER_TEAMS);
    assert_int_equal(sim_referee_return_in(&ref, &world, b, 10, 3.0), CB_GC_SHORT);
    assert_int_equal(ref.returns_ignored, 2);
    assert_int_equal(ref.returns_received, 1);
    teardown(NULL);
}

static void test_manual_penalise_removes_until_unpenalised(void **state)
{
    (void)state;
    to_playing();
    uint8_t b[CB_GC_RETURN_SIZE];
    cb_gc_encode_return(1, 2, CB_GC_MAN_PENALISE, b); /* home (team 1) player 2 */
    sim_referee_return_in(&ref, &world, b, sizeof b, 30.0);
    assert_int_equal(ref.robots[0].penalty, SIM_PENALTY_MANUAL);
    struct cb_gc_packet pk;
    sim_referee_packet(&ref, &pk);
    assert_int_equal(pk.teams[0].players[1].penalty, SIM_PENALTY_MANUAL);
    run(5.0);
    cb_gc_encode_return(1, 2, CB_GC_MAN_UNPENALISE, b);
    sim_referee_return_in(&ref, &world, b, sizeof b, 35.0);
    assert_int_equal(ref.robots[0].penalty, 0);
    double t[3];
    sim_robot_torso_pose(&world, 0, t);
    assert_true(fabs(fabs(t[1]) - 0.5 * cb_field_2008.width) < 0.05); /* back on the side line */
    teardown(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_states_run_initial_ready_set_playing),
        cmocka_unit_test(test_kickoff_poses_are_in_each_teams_half),
        cmocka_unit_test(test_goal_scores_and_restarts_with_the_other_kickoff),
        cmocka_unit_test(test_ball_over_the_goal_line_beside_the_posts_is_out),
        cmocka_unit_test(test_throw_in_goes_towards_the_goal_of_the_last_toucher),
        cmocka_unit_test(test_a_robot_lying_too_long_is_removed_for_30_s),
        cmocka_unit_test(test_a_robot_getting_up_is_left_until_the_limit),
        cmocka_unit_test(test_leaving_the_field_is_penalised),
        cmocka_unit_test(test_half_time_swaps_sides_and_colours),
        cmocka_unit_test(test_packets_at_2_hz_parse_with_the_core),
        cmocka_unit_test(test_return_packets_mark_robots_online_and_refuse_strangers),
        cmocka_unit_test(test_manual_penalise_removes_until_unpenalised),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
