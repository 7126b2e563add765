/* The game state (src/plan/game_state.c): GameController packets in, the
 * mode of each state, the kick-off positions. */
#include "cb_test.h"

#include <string.h>

#include "cb/gc_packet.h"
#include "plan_fixture.h"

/* Team 7 (blue) against team 9 (red), PLAYING, first half; player 2 of team
 * 7 penalized for 20 s. */
static void packet(uint8_t b[CB_GC_PACKET_SIZE], int state)
{
    struct cb_gc_packet pk;
    memset(&pk, 0, sizeof pk);
    pk.version = CB_GC_VERSION;
    pk.players_per_team = 2;
    pk.state = (uint8_t)state;
    pk.first_half = 1;
    pk.kick_off_team = CB_GC_TEAM_BLUE;
    pk.drop_in_time = 0xFFFF;
    pk.secs_remaining = 600;
    pk.teams[0].team_number = 7;
    pk.teams[0].team_colour = CB_GC_TEAM_BLUE;
    pk.teams[0].score = 1;
    pk.teams[0].players[1].penalty = 8; /* leaving the field */
    pk.teams[0].players[1].secs_till_unpenalised = 20;
    pk.teams[1].team_number = 9;
    pk.teams[1].team_colour = CB_GC_TEAM_RED;
    pk.teams[1].goal_colour = CB_GC_GOAL_YELLOW;
    cb_gc_encode(&pk, b);
}

static void test_modes_of_the_states(void **state)
{
    (void)state;
    struct cb_game g;
    memset(&g, 0, sizeof g);
    const int expect[CB_GAME_STATE_NUM] = {CB_GAME_MODE_STAND, CB_GAME_MODE_READY, CB_GAME_MODE_STAND,
                                           CB_GAME_MODE_PLAY, CB_GAME_MODE_FINISHED};
    for (int s = 0; s < CB_GAME_STATE_NUM; s++) {
        g.state = s;
        assert_int_equal(cb_game_state_mode(&g), expect[s]);
    }
    g.state = CB_GAME_PLAYING;
    g.penalized = 1;
    assert_int_equal(cb_game_state_mode(&g), CB_GAME_MODE_PENALIZED);
}

static void test_accepted_packet_sets_the_game_and_counts(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE];
    struct cb_game g;
    memset(&g, 0, sizeof g);
    packet(b, CB_GC_PLAYING);
    assert_int_equal(cb_game_state_packet_in(&g, b, sizeof b, 7, 2, 1000), CB_GC_OK);
    assert_int_equal(g.state, CB_GAME_PLAYING);
    assert_int_equal(g.penalized, 1);
    assert_int_equal(g.penalty_secs, 20);
    assert_int_equal(g.our_kickoff, 1);
    assert_int_equal(g.our_score, 1);
    assert_int_equal(g.packets_received, 1);
    assert_int_equal(g.packets_ignored, 0);
}

static void test_bad_packets_are_ignored_and_counted(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE + 4];
    struct cb_game g;
    memset(&g, 0, sizeof g);
    g.state = CB_GAME_READY;
    packet(b, CB_GC_PLAYING);
    memset(b + CB_GC_PACKET_SIZE, 0, 4);
    assert_int_equal(cb_game_state_packet_in(&g, b, CB_GC_PACKET_SIZE - 1, 7, 2, 0), CB_GC_SHORT);
    assert_int_equal(cb_game_state_packet_in(&g, b, CB_GC_PACKET_SIZE + 4, 7, 2, 0), CB_GC_OVERSIZED);
    assert_int_equal(cb_game_state_packet_in(&g, b, CB_GC_PACKET_SIZE, 8, 2, 0), CB_GC_OTHER_TEAMS);
    b[4] = 6; /* version 6 */
    assert_int_equal(cb_game_state_packet_in(&g, b, CB_GC_PACKET_SIZE, 7, 2, 0), CB_GC_BAD_VERSION);
    b[4] = 7;
    b[0] = 'X';
    assert_int_equal(cb_game_state_packet_in(&g, b, CB_GC_PACKET_SIZE, 7, 2, 0), CB_GC_BAD_HEADER);
    assert_int_equal(g.packets_ignored, 5);
    assert_int_equal(g.packets_received, 0);
    assert_int_equal(g.state, CB_GAME_READY); /* untouched */
}

static void test_kickoff_positions_are_in_the_own_half(void **state)
{
    (void)state;
    for (int n = 1; n <= CB_MAX_TEAM; n++)
        for (int k = 0; k < 2; k++) {
            struct cb_pose2d s = cb_game_state_kickoff_pose(n, k);
            assert_true(s.x < 0.0f);
            assert_true(fabsf(s.y) < 2.0f);
        }
}

static void test_only_the_kicking_team_enters_the_centre_circle(void **state)
{
    (void)state;
    int inside_ours = 0;
    for (int n = 1; n <= CB_MAX_TEAM; n++) {
        struct cb_pose2d theirs = cb_game_state_kickoff_pose(n, 0);
        struct cb_pose2d ours = cb_game_state_kickoff_pose(n, 1);
        assert_true(sqrtf(theirs.x * theirs.x + theirs.y * theirs.y) > cb_field_2008.circle_radius);
        inside_ours += sqrtf(ours.x * ours.x + ours.y * ours.y) < cb_field_2008.circle_radius;
    }
    assert_int_equal(inside_ours, 1); /* the kicker, player 2 */
    struct cb_pose2d keeper = cb_game_state_kickoff_pose(1, 1);
    assert_true(keeper.x < -2.4f); /* in its penalty area */
}

static void test_alive_goes_out_once_a_second(void **state)
{
    (void)state;
    struct cb_gc_return r;
    memset(&r, 0, sizeof r);
    uint32_t msg = 99;
    assert_int_equal(cb_game_state_return_due(&r, 5000000, &msg), 1); /* the first at once */
    assert_int_equal(msg, CB_GC_ALIVE);
    int sent = 1;
    for (cb_time_us t = 5010000; t <= 8000000; t += 10000) /* 3 s of 100 Hz cycles */
        sent += cb_game_state_return_due(&r, t, &msg);
    assert_int_equal(sent, 4); /* at 5, 6, 7 and 8 s */
    assert_int_equal(r.sent, 4);
    assert_int_equal(r.last_sent, 8000000);
}

static void test_button_request_goes_out_before_the_next_alive(void **state)
{
    (void)state;
    struct cb_gc_return r;
    struct cb_game g;
    memset(&r, 0, sizeof r);
    memset(&g, 0, sizeof g);
    uint32_t msg;
    assert_int_equal(cb_game_state_return_due(&r, 0, &msg), 1);
    g.packets_received = 3; /* a GameController is there: it decides */
    cb_game_state_button(&g, &r);
    assert_int_equal(g.penalized, 0);
    assert_int_equal(cb_game_state_return_due(&r, 10000, &msg), 1);
    assert_int_equal(msg, CB_GC_MAN_PENALISE);
    assert_int_equal(cb_game_state_return_due(&r, 20000, &msg), 0); /* sent once */
    g.penalized = 1;
    cb_game_state_button(&g, &r);
    assert_int_equal(cb_game_state_return_due(&r, 30000, &msg), 1);
    assert_int_equal(msg, CB_GC_MAN_UNPENALISE);
}

static void test_button_toggles_the_penalty_without_a_gamecontroller(void **state)
{
    (void)state;
    struct cb_gc_return r;
    struct cb_game g;
    memset(&r, 0, sizeof r);
    memset(&g, 0, sizeof g);
    g.state = CB_GAME_PLAYING;
    cb_game_state_button(&g, &r);
    assert_int_equal(g.penalized, 1);
    assert_int_equal(r.pending, CB_GC_MAN_PENALISE);
    cb_game_state_button(&g, &r);
    assert_int_equal(g.penalized, 0);
    assert_int_equal(r.pending, CB_GC_MAN_UNPENALISE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_modes_of_the_states),
        cmocka_unit_test(test_accepted_packet_sets_the_game_and_counts),
        cmocka_unit_test(test_bad_packets_are_ignored_and_counted),
        cmocka_unit_test(test_kickoff_positions_are_in_the_own_half),
        cmocka_unit_test(test_only_the_kicking_team_enters_the_centre_circle),
        cmocka_unit_test(test_alive_goes_out_once_a_second),
        cmocka_unit_test(test_button_request_goes_out_before_the_next_alive),
        cmocka_unit_test(test_button_toggles_the_penalty_without_a_gamecontroller),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
