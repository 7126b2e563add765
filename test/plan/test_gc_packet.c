/* GameController v7 packets: the byte layout of the reference, every kind of
 * refusal, and the mapping onto cb_game. */
#include "cb_test.h"

#include <string.h>

#include "cb/gc_packet.h"

/* A hand-made packet: team 5 (red, defends yellow, score 2) against team 9
 * (blue, score 1), PLAYING, second half, 312 s left, red kicks off, player 2
 * of team 5 penalized for 17 s. */
static void hand_packet(uint8_t b[CB_GC_PACKET_SIZE])
{
    memset(b, 0, CB_GC_PACKET_SIZE);
    memcpy(b, "RGme", 4);
    b[4] = 7;             /* version, uint32 LE */
    b[8] = 2;             /* players per team */
    b[9] = 3;             /* PLAYING */
    b[10] = 0;            /* second half */
    b[11] = 1;            /* kick-off: red */
    b[14] = 0xFF;         /* drop-in time: none yet */
    b[15] = 0xFF;
    b[16] = 312 & 0xFF;   /* secs remaining */
    b[17] = 312 >> 8;
    b[20] = 9;            /* team 0: number 9, blue, goal blue, score 1 */
    b[21] = 0;
    b[22] = 0;
    b[23] = 1;
    b[68] = 5;            /* team 1 at 20 + 48: number 5, red, goal yellow, score 2 */
    b[69] = 1;
    b[70] = 1;
    b[71] = 2;
    b[68 + 4 + 4] = 1;    /* player 2: penalty 1 (ball holding), 17 s */
    b[68 + 4 + 6] = 17;
}

static void test_parses_the_reference_layout(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE];
    struct cb_gc_packet p;
    hand_packet(b);
    assert_int_equal(cb_gc_parse(b, sizeof b, &p), CB_GC_OK);
    assert_int_equal(p.version, 7);
    assert_int_equal(p.state, CB_GC_PLAYING);
    assert_int_equal(p.first_half, 0);
    assert_int_equal(p.kick_off_team, CB_GC_TEAM_RED);
    assert_int_equal(p.drop_in_time, 0xFFFF);
    assert_int_equal(p.secs_remaining, 312);
    assert_int_equal(p.teams[1].team_number, 5);
    assert_int_equal(p.teams[1].goal_colour, CB_GC_GOAL_YELLOW);
    assert_int_equal(p.teams[1].score, 2);
    assert_int_equal(p.teams[1].players[1].penalty, 1);
    assert_int_equal(p.teams[1].players[1].secs_till_unpenalised, 17);
}

static void test_encode_reproduces_the_bytes(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE], again[CB_GC_PACKET_SIZE];
    struct cb_gc_packet p;
    hand_packet(b);
    assert_int_equal(cb_gc_parse(b, sizeof b, &p), CB_GC_OK);
    cb_gc_encode(&p, again);
    assert_memory_equal(b, again, sizeof b);
}

static void test_refuses_short_long_header_version_and_fields(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE + 4];
    struct cb_gc_packet p, before;
    memset(&p, 0x5A, sizeof p);
    before = p;
    hand_packet(b);
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE - 1, &p), CB_GC_SHORT);
    assert_int_equal(cb_gc_parse(b, 0, &p), CB_GC_SHORT);
    assert_int_equal(cb_gc_parse(NULL, 116, &p), CB_GC_SHORT);
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE + 1, &p), CB_GC_OVERSIZED);
    b[0] = 'X';
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE, &p), CB_GC_BAD_HEADER);
    hand_packet(b);
    b[4] = 6; /* the 2008 layout has another TeamInfo */
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE, &p), CB_GC_BAD_VERSION);
    hand_packet(b);
    b[9] = 9; /* no such state */
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE, &p), CB_GC_BAD_FIELD);
    hand_packet(b);
    b[69] = 4; /* no such colour */
    assert_int_equal(cb_gc_parse(b, CB_GC_PACKET_SIZE, &p), CB_GC_BAD_FIELD);
    assert_memory_equal(&p, &before, sizeof p);
}

static void test_to_game_finds_our_team_by_number(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE];
    struct cb_gc_packet p;
    struct cb_game g;
    memset(&g, 0, sizeof g);
    g.packets_received = 41;
    hand_packet(b);
    assert_int_equal(cb_gc_parse(b, sizeof b, &p), CB_GC_OK);
    assert_int_equal(cb_gc_to_game(&p, 5, 2, 777, &g), CB_GC_OK);
    assert_int_equal(g.state, CB_GAME_PLAYING);
    assert_int_equal(g.team_color, CB_TEAM_RED);
    assert_int_equal(g.our_kickoff, 1);
    assert_int_equal(g.our_score, 2);
    assert_int_equal(g.their_score, 1);
    assert_int_equal(g.secs_remaining, 312);
    assert_int_equal(g.penalized, 1);
    assert_int_equal(g.penalty_secs, 17);
    assert_int_equal(g.stamp, 777);
    assert_int_equal(g.packets_received, 41); /* counters are the caller's */
    assert_int_equal(cb_gc_to_game(&p, 9, 1, 778, &g), CB_GC_OK);
    assert_int_equal(g.team_color, CB_TEAM_BLUE);
    assert_int_equal(g.our_kickoff, 0);
    assert_int_equal(g.penalized, 0);
}

static void test_packet_for_other_teams_leaves_game(void **state)
{
    (void)state;
    uint8_t b[CB_GC_PACKET_SIZE];
    struct cb_gc_packet p;
    struct cb_game g, before;
    memset(&g, 0, sizeof g);
    before = g;
    hand_packet(b);
    cb_gc_parse(b, sizeof b, &p);
    assert_int_equal(cb_gc_to_game(&p, 12, 1, 5, &g), CB_GC_OTHER_TEAMS);
    assert_memory_equal(&g, &before, sizeof g);
}

static void test_return_packet_round_trip(void **state)
{
    (void)state;
    uint8_t b[CB_GC_RETURN_SIZE];
    int team = 0, player = 0;
    uint32_t msg = 9;
    cb_gc_encode_return(5, 2, CB_GC_MAN_UNPENALISE, b);
    assert_memory_equal(b, "RGrt\x01\x00\x00\x00\x05\x00\x02\x00\x01\x00\x00\x00", 16);
    assert_int_equal(cb_gc_parse_return(b, sizeof b, &team, &player, &msg), CB_GC_OK);
    assert_int_equal(team, 5);
    assert_int_equal(player, 2);
    assert_int_equal(msg, CB_GC_MAN_UNPENALISE);
    assert_int_equal(cb_gc_parse_return(b, 15, &team, &player, &msg), CB_GC_SHORT);
    cb_gc_encode_return(5, 2, CB_GC_ALIVE, b);
    assert_int_equal(cb_gc_parse_return(b, sizeof b, &team, &player, &msg), CB_GC_OK);
    assert_int_equal(msg, CB_GC_ALIVE);
    b[12] = 7;
    assert_int_equal(cb_gc_parse_return(b, 16, &team, &player, &msg), CB_GC_BAD_FIELD);
    assert_string_equal(cb_gc_result_name(CB_GC_OVERSIZED), "oversized");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parses_the_reference_layout),
        cmocka_unit_test(test_encode_reproduces_the_bytes),
        cmocka_unit_test(test_refuses_short_long_header_version_and_fields),
        cmocka_unit_test(test_to_game_finds_our_team_by_number),
        cmocka_unit_test(test_packet_for_other_teams_leaves_game),
        cmocka_unit_test(test_return_packet_round_trip),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
