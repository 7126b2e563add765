/* Market-driven task allocation: the report's cost equations by hand, and the
 * leaderless assignment. */
#include "cb_test.h"

#include <string.h>

#include "cb/market.h"

static struct cb_market_params params(void)
{
    struct cb_market_params p;
    cb_market_default_params(&p);
    return p;
}

static void test_cost_es_by_hand(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    p.approach_dist = 0.15f; /* the hand values below */
    /* Ball at (1, 0), goal at (3, 0): the approach point is (0.85, 0), facing 0 rad.
     * A robot at (0.85, -1.5) facing +y walks 1.5 m (10 s at 0.15 m/s) and turns
     * pi/2 (1.9635 s at 0.8 rad/s); nothing blocks the goal. */
    struct cb_pose2d robot = cb_pose2d_make(0.85f, -1.5f, CB_PI / 2.0f);
    float c = cb_market_cost_es(&p, robot, cb_vec2_make(1, 0), cb_vec2_make(3, 0), NULL, 0);
    assert_near(c, 10.0 + 1.9634954, 1e-4);
}

static void test_blocked_goal_costs_more(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    p.approach_dist = 0.15f; /* the robot below stands on the approach point */
    struct cb_pose2d robot = cb_pose2d_make(0.85f, 0.0f, 0.0f);
    struct cb_vec2 blocker = cb_vec2_make(2.0f, 0.0f); /* on the ball-goal line: clearance term 1 */
    float free_cost = cb_market_cost_es(&p, robot, cb_vec2_make(1, 0), cb_vec2_make(3, 0), NULL, 0);
    float blocked = cb_market_cost_es(&p, robot, cb_vec2_make(1, 0), cb_vec2_make(3, 0), &blocker, 1);
    assert_near(free_cost, 0.0, 1e-5);
    assert_near(blocked, p.mu[3] * 1.0, 1e-5);
}

static void test_clearance_falls_off_as_gaussian(void **state)
{
    (void)state;
    struct cb_vec2 o = cb_vec2_make(1.0f, 0.25f); /* 0.25 m off the segment */
    float c = cb_market_clearance(cb_vec2_make(0, 0), cb_vec2_make(2, 0), &o, 1, 0.25f);
    assert_near(c, exp(-0.5), 1e-6);
    struct cb_vec2 beyond = cb_vec2_make(3.0f, 0.0f); /* 1 m past the end */
    c = cb_market_clearance(cb_vec2_make(0, 0), cb_vec2_make(2, 0), &beyond, 1, 0.25f);
    assert_near(c, exp(-8.0), 1e-7);
}

static void test_cost_defender_by_hand(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    /* Own goal (-3, 0), ball (1, 0): the spot is (-1, 0), facing the ball (0 rad).
     * A robot at (-1, 0.3) facing 0 walks 0.3 m: 2 s. */
    float c = cb_market_cost_defender(&p, cb_pose2d_make(-1.0f, 0.3f, 0.0f), cb_vec2_make(1, 0),
                                      cb_vec2_make(-3, 0), NULL, 0);
    assert_near(c, 2.0, 1e-4);
}

static void test_cost_bidder_adds_the_mates_cost_es(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    /* From (0, 0) facing 0 to a mate at (0.3, 0): 2 s of walking, no turn, plus C_ES 4. */
    float c = cb_market_cost_bidder(&p, cb_pose2d_make(0, 0, 0), cb_pose2d_make(0.3f, 0, 1), 4.0f, NULL, 0);
    assert_near(c, 6.0, 1e-4);
}

static void test_assignment_picks_attacker_then_defender(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    struct cb_market_robot r[4] = {
        {1, 1, {-2.8f, 0, 0}, 1.0f, 0.5f},  /* goalkeeper, whatever its costs */
        {2, 1, {0, 0, 0}, 5.0f, 3.0f},
        {3, 1, {0, 0, 0}, 2.0f, 1.0f},      /* cheapest C_ES: attacker */
        {4, 1, {0, 0, 0}, 6.0f, 2.0f},      /* cheapest C_defender among the rest */
    };
    struct cb_market_assignment a;
    cb_market_assign(&p, r, 4, &a);
    assert_int_equal(a.attacker, 3);
    assert_int_equal(a.defender, 4);
    assert_int_equal(a.role[0], CB_ROLE_GOALKEEPER);
    assert_int_equal(a.role[1], CB_ROLE_SUPPORTER);
    assert_int_equal(a.role[2], CB_ROLE_ATTACKER);
    assert_int_equal(a.role[3], CB_ROLE_DEFENDER);
}

static void test_every_robot_computes_the_same_assignment(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    struct cb_market_robot r[3] = {{2, 1, {0, 0, 0}, 3.0f, 3.0f}, {3, 1, {0, 0, 0}, 3.0f, 3.0f}, {4, 1, {0, 0, 0}, 9.0f, 1.0f}};
    struct cb_market_robot shuffled[3] = {r[2], r[0], r[1]};
    struct cb_market_assignment a, b;
    cb_market_assign(&p, r, 3, &a);
    cb_market_assign(&p, shuffled, 3, &b);
    assert_memory_equal(&a, &b, sizeof a);
    assert_int_equal(a.attacker, 2); /* tie on C_ES: the lower number */
    assert_int_equal(a.defender, 4);
}

static void test_unavailable_robot_loses_its_task(void **state)
{
    (void)state;
    struct cb_market_params p = params();
    struct cb_market_robot r[3] = {{2, 1, {0, 0, 0}, 1.0f, 5.0f}, {3, 1, {0, 0, 0}, 2.0f, 1.0f}, {4, 1, {0, 0, 0}, 3.0f, 2.0f}};
    struct cb_market_assignment a;
    r[0].available = 0; /* the attacker fell silent */
    cb_market_assign(&p, r, 3, &a);
    assert_int_equal(a.attacker, 3);
    assert_int_equal(a.defender, 4);
    assert_int_equal(a.role[1], CB_ROLE_NONE);
}

static void test_shoot_or_pass_follows_the_report(void **state)
{
    (void)state;
    const float bidders[2] = {4.0f, 3.0f};
    const int numbers[2] = {2, 4};
    /* C_auctioneer above every passing cost: shoot. */
    assert_int_equal(cb_market_shoot_or_pass(5.0f, bidders, numbers, 2), 0);
    /* Otherwise pass to the lowest bidder. */
    assert_int_equal(cb_market_shoot_or_pass(3.5f, bidders, numbers, 2), 4);
    assert_int_equal(cb_market_shoot_or_pass(1.0f, bidders, numbers, 2), 4);
    assert_int_equal(cb_market_shoot_or_pass(1.0f, bidders, numbers, 0), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cost_es_by_hand),
        cmocka_unit_test(test_blocked_goal_costs_more),
        cmocka_unit_test(test_clearance_falls_off_as_gaussian),
        cmocka_unit_test(test_cost_defender_by_hand),
        cmocka_unit_test(test_cost_bidder_adds_the_mates_cost_es),
        cmocka_unit_test(test_assignment_picks_attacker_then_defender),
        cmocka_unit_test(test_every_robot_computes_the_same_assignment),
        cmocka_unit_test(test_unavailable_robot_loses_its_task),
        cmocka_unit_test(test_shoot_or_pass_follows_the_report),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
