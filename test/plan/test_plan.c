/* The planner's cycle (src/plan/plan.c): game states, penalties, roles, and
 * the takeover of a silent teammate's role through cb_player. */
#include "cb_test.h"

#include <stdlib.h>

#include "cb/player.h"
#include "plan_fixture.h"

struct cycle {
    struct cb_plan_params p;
    struct cb_plan pl;
    struct cb_game game;
    struct cb_world world;
    struct cb_pose_estimate pose;
    struct cb_motion_status status;
    struct cb_team team;
    struct cb_motion_request out;
};

static void cycle_init(struct cycle *c, int state)
{
    memset(c, 0, sizeof *c);
    c->p = fixture_params();
    cb_plan_init(&c->pl, &c->p);
    c->game.state = state;
    c->pose.valid = 1;
    c->pose.pose = cb_pose2d_make(-1.0f, 0.0f, 0.0f);
}

static void see_ball(struct cycle *c, float dist, float bearing, cb_time_us now)
{
    c->world.ball.known = 1;
    c->world.ball.dist = dist;
    c->world.ball.bearing = bearing;
    c->world.ball.last_seen = now;
}

static void run(struct cycle *c, int number, cb_time_us now)
{
    cb_plan_step(&c->pl, &c->p, number, now, &c->game, NULL, &c->world, &c->pose, &c->status, &c->team, &c->out);
}

static void test_initial_stands_with_the_head_straight(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_INITIAL);
    run(&c, 2, 0);
    assert_int_equal(c.out.type, CB_MOTION_STAND);
    assert_int_equal(c.out.head.mode, CB_HEAD_ANGLES);
}

static void test_finished_limps(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_FINISHED);
    run(&c, 2, 0);
    assert_int_equal(c.out.type, CB_MOTION_LIMP);
    c.p.limp_when_finished = 0;
    run(&c, 2, 0);
    assert_int_equal(c.out.type, CB_MOTION_STAND);
}

static void test_ready_walks_to_the_kickoff_position(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_READY);
    c.pose.pose = cb_pose2d_make(-2.5f, 0.0f, 0.0f);
    run(&c, 2, 0);
    assert_int_equal(c.out.type, CB_MOTION_WALK);
    assert_int_equal(c.pl.action, CB_ACTION_READY_POSITION);
}

static void test_set_stands_and_watches_the_ball(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_SET);
    see_ball(&c, 1.0f, 0.2f, 1000);
    run(&c, 2, 1000);
    assert_int_equal(c.out.type, CB_MOTION_STAND);
    assert_int_equal(c.out.head.mode, CB_HEAD_LOOK_AT);
}

static void test_penalized_stands_still_and_bids_nothing(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    c.game.penalized = 1;
    see_ball(&c, 1.0f, 0.0f, 1000);
    run(&c, 2, 1000);
    assert_int_equal(c.out.type, CB_MOTION_STAND);
    assert_int_equal(c.out.head.mode, CB_HEAD_ANGLES);
    assert_true(c.pl.cost_es >= 1e4f);
}

static void test_playing_alone_the_field_player_attacks(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    see_ball(&c, 1.0f, 0.0f, 1000);
    run(&c, 2, 1000);
    assert_int_equal(c.team.my_role, CB_ROLE_ATTACKER);
    assert_int_equal(c.pl.action, CB_ACTION_GO_TO_BALL);
    assert_int_equal(c.out.type, CB_MOTION_WALK);
}

static void test_player_one_keeps_goal_in_the_market(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    c.p.keeper_min = 1; /* a goalkeeper even alone (the default wants three in play) */
    see_ball(&c, 1.0f, 0.0f, 1000);
    run(&c, 1, 1000);
    assert_int_equal(c.team.my_role, CB_ROLE_GOALKEEPER);
    assert_int_equal(c.pl.action, CB_ACTION_GUARD_GOAL);
}

static void test_player_one_chases_in_the_chaser_team(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    c.p.behaviour = CB_PLAN_CHASER;
    see_ball(&c, 1.0f, 0.0f, 1000);
    run(&c, 1, 1000);
    assert_int_equal(c.pl.action, CB_ACTION_GO_TO_BALL);
}

static void test_role_switches_are_counted(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    see_ball(&c, 1.0f, 0.0f, 1000);
    run(&c, 2, 1000);
    assert_int_equal(c.pl.role, CB_ROLE_ATTACKER);
    /* A teammate much closer to the ball takes the attacker's role. */
    c.team.mates[2].active = 1;
    c.team.mates[2].last.player_number = 3;
    c.team.mates[2].last.cost_es = 0.1f;
    c.team.mates[2].last.cost_defender = 50.0f;
    run(&c, 2, 2000);
    assert_int_equal(c.pl.role, CB_ROLE_DEFENDER);
    assert_int_equal(c.pl.role_switches, 1);
}

/* The attacker that loses the ball (under its feet after a push) keeps its
 * last bid for role_hold_s after its last sighting, then bids nothing. Robot
 * at (-1, 0) facing +x, ball 1 m ahead at (0, 0): approach point (-0.6, 0),
 * C_ES = 0.4 m / 0.15 m/s = 2.667 s (aligned, no obstacles). */
static void test_an_attacker_that_lost_the_ball_holds_its_bid(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    c.p.role_hold_s = 6.0f;
    see_ball(&c, 1.0f, 0.0f, 1000000);
    run(&c, 2, 1000000);
    assert_int_equal(c.pl.role, CB_ROLE_ATTACKER);
    assert_near(c.pl.cost_es, 0.4 / 0.15, 1e-3);
    c.world.ball.known = 0;
    run(&c, 2, 4000000); /* 3 s after the sighting: held */
    assert_near(c.pl.cost_es, 0.4 / 0.15, 1e-3);
    assert_int_equal(c.pl.role, CB_ROLE_ATTACKER);
    run(&c, 2, 7500000); /* 6.5 s: no bid */
    assert_true(c.pl.cost_es >= 1e4f);
}

/* The planner remembers where the ball was last known (field frame) and
 * when, for the defender's watch: robot at (-1, 0) facing +x sees it 1 m
 * ahead, at (0, 0); once nobody sees it, the place and time stay. */
static void test_the_last_known_ball_is_remembered_in_the_field_frame(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    assert_int_equal(c.pl.last_ball_field_at, 0);
    see_ball(&c, 1.0f, 0.0f, 1000000);
    run(&c, 2, 1000000);
    assert_near(c.pl.last_ball_field.x, 0.0, 1e-5);
    assert_near(c.pl.last_ball_field.y, 0.0, 1e-5);
    assert_int_equal(c.pl.last_ball_field_at, 1000000);
    c.world.ball.known = 0;
    run(&c, 2, 5000000);
    assert_near(c.pl.last_ball_field.x, 0.0, 1e-5);
    assert_int_equal(c.pl.last_ball_field_at, 1000000);
}

/* A robot vision saw 1 m ahead of the robot at (-1, 0) is an obstacle at
 * (0, 0) in the field frame for robot_memory_s; seen again nearby it moves
 * and does not double; then it is forgotten. */
static void test_seen_robots_are_remembered_for_robot_memory_s(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    struct cb_percepts pc;
    memset(&pc, 0, sizeof pc);
    pc.n_robots = 1;
    pc.robots[0].pos = cb_vec2_make(1.0f, 0.0f);
    pc.robots[0].dist = 1.0f;
    cb_plan_step(&c.pl, &c.p, 2, 1000000, &c.game, &pc, &c.world, &c.pose, &c.status, &c.team, &c.out);
    assert_int_equal(c.pl.n_seen_robots, 1);
    assert_near(c.pl.seen_robots[0].x, 0.0, 1e-5);
    assert_near(c.pl.seen_robots[0].y, 0.0, 1e-5);
    pc.robots[0].pos = cb_vec2_make(1.2f, 0.1f);
    cb_plan_step(&c.pl, &c.p, 2, 1500000, &c.game, &pc, &c.world, &c.pose, &c.status, &c.team, &c.out);
    assert_int_equal(c.pl.n_seen_robots, 1);
    assert_near(c.pl.seen_robots[0].x, 0.2, 1e-5);
    pc.robots[0].pos = cb_vec2_make(2.5f, 0.0f); /* beyond robot_range (2 m): not kept */
    pc.robots[0].dist = 2.5f;
    cb_plan_step(&c.pl, &c.p, 2, 1600000, &c.game, &pc, &c.world, &c.pose, &c.status, &c.team, &c.out);
    assert_int_equal(c.pl.n_seen_robots, 1);
    cb_plan_step(&c.pl, &c.p, 2, 1500000 + 1600000, &c.game, NULL, &c.world, &c.pose, &c.status, &c.team, &c.out);
    assert_int_equal(c.pl.n_seen_robots, 0);
}

static void test_without_the_hold_a_lost_ball_means_no_bid(void **state)
{
    (void)state;
    struct cycle c;
    cycle_init(&c, CB_GAME_PLAYING);
    c.p.role_hold_s = 0.0f;
    see_ball(&c, 1.0f, 0.0f, 1000000);
    run(&c, 2, 1000000);
    c.world.ball.known = 0;
    run(&c, 2, 1100000);
    assert_true(c.pl.cost_es >= 1e4f);
}

/* Two field players (2 near the ball, 3 farther back) and a spotter 4 that
 * only reports the ball, exchanging messages every 33 ms through cb_player;
 * player 2 goes silent at 3 s: player 3 must be the attacker once 2 is
 * dropped, p.teammate_timeout (1.9 s) later, and within 2 s of 2's last
 * message (the takeover figure). */
static void test_a_silent_attackers_role_is_taken_over_after_the_timeout(void **state)
{
    (void)state;
    struct cb_player_config cfg;
    cb_player_default_config(&cfg);
    cfg.loc.engine = CB_LOC_ODOMETRY;
    struct cb_player *pl = calloc(2, sizeof *pl);
    assert_non_null(pl);
    const float start[2][2] = {{0.0f, 0.0f}, {-1.5f, 0.0f}};
    for (int i = 0; i < 2; i++) {
        cfg.player.player_number = 2 + i;
        cfg.loc.start[0] = start[i][0];
        cfg.loc.start[1] = start[i][1];
        cb_player_init(&pl[i], &cfg, 5u + (uint64_t)i);
        struct cb_game g = pl[i].robot.game;
        g.state = CB_GAME_PLAYING;
        cb_player_game_in(&pl[i], &g, 0);
    }
    struct cb_image none;
    memset(&none, 0, sizeof none);
    cb_time_us silent_at = 3000000, taken = 0, last_sent = 0;
    for (cb_time_us t = 0; t < 7000000 && !taken; t += 33333) {
        struct cb_team_message spotter;
        memset(&spotter, 0, sizeof spotter);
        spotter.team_number = cfg.player.team_number;
        spotter.player_number = 4;
        spotter.ball = cb_vec2_make(1.5f, 0.0f);
        spotter.ball_known = 1;
        spotter.cost_es = spotter.cost_defender = 1e4f;
        struct cb_team_message m[2];
        for (int i = 0; i < 2; i++) {
            cb_player_team_in(&pl[i], &spotter, t);
            none.stamp = t;
            cb_player_cognition(&pl[i], &none, NULL, t);
            cb_player_team_out(&pl[i], t, &m[i]);
        }
        if (t < silent_at) {
            cb_player_team_in(&pl[1], &m[0], t);
            last_sent = t;
        }
        cb_player_team_in(&pl[0], &m[1], t);
        if (t < silent_at) {
            assert_int_equal(pl[0].robot.team.my_role, CB_ROLE_ATTACKER);
            if (t > 0) /* from the second cycle on 3 has heard 2 */
                assert_int_not_equal(pl[1].robot.team.my_role, CB_ROLE_ATTACKER);
        } else if (pl[1].robot.team.my_role == CB_ROLE_ATTACKER) {
            taken = t;
        }
    }
    assert_true(taken > 0);
    double after = (double)(taken - last_sent) * 1e-6; /* since the last message heard */
    print_message("takeover %.4f s after the last message\n", after);
    assert_true(after > cfg.player.teammate_timeout_s && after <= 2.0);
    free(pl);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_initial_stands_with_the_head_straight),
        cmocka_unit_test(test_finished_limps),
        cmocka_unit_test(test_ready_walks_to_the_kickoff_position),
        cmocka_unit_test(test_set_stands_and_watches_the_ball),
        cmocka_unit_test(test_penalized_stands_still_and_bids_nothing),
        cmocka_unit_test(test_playing_alone_the_field_player_attacks),
        cmocka_unit_test(test_player_one_keeps_goal_in_the_market),
        cmocka_unit_test(test_player_one_chases_in_the_chaser_team),
        cmocka_unit_test(test_role_switches_are_counted),
        cmocka_unit_test(test_an_attacker_that_lost_the_ball_holds_its_bid),
        cmocka_unit_test(test_the_last_known_ball_is_remembered_in_the_field_frame),
        cmocka_unit_test(test_seen_robots_are_remembered_for_robot_memory_s),
        cmocka_unit_test(test_without_the_hold_a_lost_ball_means_no_bid),
        cmocka_unit_test(test_a_silent_attackers_role_is_taken_over_after_the_timeout),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
