/* The roles (src/plan/roles.c): the factory over plan.ini's chains, the
 * costs a robot broadcasts, the market's leaderless assignment. */
#include "cb_test.h"

#include "plan_fixture.h"

static void test_factory_builds_the_attacker_chain_of_the_config(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_role r;
    assert_int_equal(cb_roles_make(&p, CB_PLAN_ROLE_ATTACKER, &r), 0);
    assert_int_equal(r.role, CB_ROLE_ATTACKER);
    assert_int_equal(r.n_chain, 6);
    assert_int_equal(r.chain[0], CB_ACTION_SHOOT);
    assert_int_equal(r.chain[5], CB_ACTION_SEARCH_BALL);
}

/* The factory's default defender, with a fresh plan. */
static void default_defender(const struct cb_plan_params *p, struct cb_plan_role *r, struct cb_plan *pl)
{
    assert_int_equal(cb_roles_make(p, CB_PLAN_ROLE_DEFENDER, r), 0);
    cb_plan_init(pl, p);
}

/* The default defender: robot 3 at (-1.5, 0) facing +x, the own goal at
 * (-3, 0). The ball 0.8 m ahead at (-0.7, 0) is within near_ball (1 m) with
 * the defender behind it: it lines up to play it (align_to_goal); the ball
 * at (1.0, 0), 2.5 m away, leaves it blocking. */
static void test_default_defender_plays_a_ball_that_comes_to_it(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_role r;
    struct cb_plan pl;
    struct cb_motion_request out;
    default_defender(&p, &r, &pl);
    struct cb_plan_view near = fixture_view(3, cb_pose2d_make(-1.5f, 0, 0), cb_vec2_make(-0.7f, 0));
    near.ball_age_s = 1.0f; /* not fresh enough to push straight away */
    assert_int_equal(cb_actions_run_chain(r.chain, r.n_chain, &p, &near, &pl, &out), CB_ACTION_ALIGN_TO_GOAL);
    struct cb_plan_view far = fixture_view(3, cb_pose2d_make(-1.5f, 0, 0), cb_vec2_make(1.0f, 0));
    assert_int_equal(cb_actions_run_chain(r.chain, r.n_chain, &p, &far, &pl, &out), CB_ACTION_BLOCK);
}

/* What the default defender, robot 3 at me with a fresh plan, does with the
 * ball at ball (field frame); the motion type it asks for in *type. */
static int defender_acts(const struct cb_plan_params *p, struct cb_pose2d me, struct cb_vec2 ball, int *type)
{
    struct cb_plan_role r;
    struct cb_plan pl;
    struct cb_motion_request out;
    default_defender(p, &r, &pl);
    struct cb_plan_view v = fixture_view(3, me, ball);
    int action = cb_actions_run_chain(r.chain, r.n_chain, p, &v, &pl, &out);
    *type = out.type;
    return action;
}

/* The ball in the own penalty area (x < -2.4), the defender beside it,
 * not behind it: it goes to clear it rather than block. */
static void test_default_defender_clears_its_penalty_area(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    int type;
    assert_int_equal(defender_acts(&p, cb_pose2d_make(-2.0f, 1.0f, 0), cb_vec2_make(-2.7f, 0.2f), &type),
                     CB_ACTION_CLEAR_ZONE);
}

/* The default zone reaches zone_margin (1.0 m) beyond the penalty area:
 * 1.6 m out from the goal line, the field's full width. A ball at
 * (-1.5, -1.8) is in it, one at (-1.3, 0) is not: the defender blocks. */
static void test_default_defender_zone_reaches_1_6_m_out_across_the_field(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    int type;
    assert_int_equal(defender_acts(&p, cb_pose2d_make(-1.0f, -1.0f, 0), cb_vec2_make(-1.5f, -1.8f), &type),
                     CB_ACTION_CLEAR_ZONE);
    assert_int_equal(defender_acts(&p, cb_pose2d_make(-2.0f, 1.0f, 0), cb_vec2_make(-1.3f, 0.0f), &type),
                     CB_ACTION_BLOCK);
}

/* The defender's zone is the penalty area widened by zone_margin, apart
 * from the goalkeeper's clear_margin: with 0.6 and 0.2, a ball at
 * (-2.0, 1.4) (0.4 m beyond the area in x and y) is the defender's to
 * clear and not the goalkeeper's, which guards its goal. */
static void test_defender_clears_its_own_wider_zone(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.zone_margin = 0.6f;
    p.clear_margin = 0.2f;
    int type;
    struct cb_pose2d me = cb_pose2d_make(-1.5f, 0.0f, 0);
    struct cb_vec2 ball = cb_vec2_make(-2.0f, 1.4f);
    assert_int_equal(defender_acts(&p, me, ball, &type), CB_ACTION_CLEAR_ZONE);
    assert_int_equal(type, CB_MOTION_WALK);
    struct cb_plan_role k;
    struct cb_plan pl;
    struct cb_motion_request out;
    cb_roles_make(&p, CB_PLAN_ROLE_GOALKEEPER, &k);
    cb_plan_init(&pl, &p);
    struct cb_plan_view g = fixture_view(1, cb_pose2d_make(-2.75f, 0, 0), ball);
    assert_int_equal(cb_actions_run_chain(k.chain, k.n_chain, &p, &g, &pl, &out), CB_ACTION_GUARD_GOAL);
    p.zone_margin = 0.2f;
    assert_int_equal(defender_acts(&p, me, ball, &type), CB_ACTION_BLOCK);
}

static void test_factory_stops_a_chain_at_none(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_config_error err;
    assert_int_equal(cb_config_load_string("[defender]\naction1 = block\naction2 = none\naction3 = search_ball\n",
                                           "plan.ini", &cb_plan_param_table, &p, &err),
                     0);
    struct cb_plan_role r;
    assert_int_equal(cb_roles_make(&p, CB_PLAN_ROLE_DEFENDER, &r), 0);
    assert_int_equal(r.n_chain, 1);
    assert_int_equal(r.chain[0], CB_ACTION_BLOCK);
}

static void test_factory_refuses_an_unknown_role(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_role r;
    r.n_chain = 42;
    assert_int_equal(cb_roles_make(&p, CB_PLAN_ROLE_KIND_NUM, &r), -1);
    assert_int_equal(r.n_chain, 42);
    assert_int_equal(cb_roles_make(&p, -1, &r), -1);
}

static void test_config_refuses_an_unknown_action_name(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_config_error err;
    assert_int_equal(cb_config_load_string("[attacker]\naction1 = juggle\n", "plan.ini", &cb_plan_param_table, &p,
                                           &err),
                     -1);
    assert_string_equal(err.key, "action1");
}

static void test_costs_are_the_market_equations_with_hysteresis(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.market.approach_dist = 0.15f; /* test_market's hand value */
    /* Ball (1, 0), goal (3, 0): approach (0.85, 0); a robot at (0.85, -1.5)
     * facing +y: C_ES = 1.5 / 0.15 + (pi/2) / 0.8 (test_market's hand value). */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0.85f, -1.5f, CB_PI / 2), cb_vec2_make(1, 0));
    float es, def;
    cb_roles_costs(&p, &v, 0, &es, &def);
    assert_near(es, 10.0 + 1.9634954, 1e-3);
    float es_att;
    cb_roles_costs(&p, &v, 1, &es_att, &def);
    assert_near(es_att, es - p.role_hysteresis, 1e-4);
}

static void test_no_ball_means_no_bid(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
    v.ball_known = 0;
    float es, def;
    cb_roles_costs(&p, &v, 0, &es, &def);
    assert_true(es >= 1e4f && def >= 1e4f);
}

/* A team where player `number` hears mates 1..n (except itself) with costs. */
static void team_with(struct cb_team *t, int n, int number, const float *es, const float *def)
{
    memset(t, 0, sizeof *t);
    for (int i = 0; i < n; i++) {
        if (i + 1 == number)
            continue;
        t->mates[i].active = 1;
        t->mates[i].last.player_number = i + 1;
        t->mates[i].last.cost_es = es[i];
        t->mates[i].last.cost_defender = def[i];
    }
}

static void test_every_robot_computes_the_same_assignment(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    float es[4] = {5.0f, 7.0f, 3.0f, 9.0f}, def[4] = {1.0f, 2.0f, 6.0f, 1.5f};
    int expect[4] = {CB_ROLE_GOALKEEPER, CB_ROLE_SUPPORTER, CB_ROLE_ATTACKER, CB_ROLE_DEFENDER};
    for (int me = 1; me <= 4; me++) {
        struct cb_team t;
        team_with(&t, 4, me, es, def);
        struct cb_plan_view v = fixture_view(me, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
        struct cb_market_assignment a;
        int role = cb_roles_assign(&p, &v, &t, es[me - 1], def[me - 1], 0, &a);
        assert_int_equal(role, expect[me - 1]);
        assert_int_equal(a.attacker, 3);
        assert_int_equal(a.defender, 4); /* lowest C_defender among 2 and 4 */
    }
}

static void test_a_silent_teammate_is_not_in_the_market(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    float es[3] = {5.0f, 7.0f, 3.0f}, def[3] = {1.0f, 2.0f, 6.0f};
    struct cb_team t;
    p.keeper_min = 0; /* player 1 keeps goal however few are left */
    team_with(&t, 3, 2, es, def);
    t.mates[2].active = 0; /* player 3, the attacker, dropped out */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
    struct cb_market_assignment a;
    assert_int_equal(cb_roles_assign(&p, &v, &t, es[1], def[1], 0, &a), CB_ROLE_ATTACKER);
}

/* Fewer robots in play than keeper_min (3): player 1 leaves its goal and
 * bids like the others; with three it keeps goal. */
static void test_two_robots_both_play_the_field(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    float es[3] = {5.0f, 7.0f, 3.0f}, def[3] = {1.0f, 2.0f, 6.0f};
    struct cb_team t;
    team_with(&t, 3, 2, es, def);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
    struct cb_market_assignment a;
    cb_roles_assign(&p, &v, &t, es[1], def[1], 0, &a);
    assert_int_equal(a.role[0], CB_ROLE_GOALKEEPER); /* three in play */
    t.mates[2].active = 0;
    cb_roles_assign(&p, &v, &t, es[1], def[1], 0, &a);
    assert_int_equal(a.attacker, 1);                 /* C_ES 5 < 7 */
    assert_int_equal(a.role[1], CB_ROLE_DEFENDER);
}

static void test_a_fallen_robot_gives_its_role_up(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    float es[3] = {5.0f, 1.0f, 3.0f}, def[3] = {1.0f, 2.0f, 6.0f};
    struct cb_team t;
    team_with(&t, 3, 2, es, def);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
    struct cb_market_assignment a;
    cb_roles_assign(&p, &v, &t, es[1], def[1], 1, &a);
    assert_int_equal(a.attacker, 3);
}

static void test_shoot_or_pass_follows_the_report_rule(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Attacker at (0, 0) with the ball; player 3 at (1, 0) facing 0 with
     * C_ES 1: C_bidder = 1/0.15 + 0 + 0 + 1 = 7.667 s. */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0.15f, 0));
    v.n_mates = 1;
    v.mate_number[0] = 3;
    v.mate_pose[0] = cb_pose2d_make(1, 0, 0);
    v.mate_cost_es[0] = 1.0f;
    float below = 7.0f - p.role_hysteresis, above = 8.0f - p.role_hysteresis; /* as broadcast */
    assert_int_equal(cb_roles_shoot_or_pass(&p, &v, above), 0); /* C_auctioneer 8 > 7.667: shoot */
    assert_int_equal(cb_roles_shoot_or_pass(&p, &v, below), 3); /* 7 < 7.667: pass */
    v.mate_number[0] = 1; /* the goalkeeper never bids */
    assert_int_equal(cb_roles_shoot_or_pass(&p, &v, below), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_factory_builds_the_attacker_chain_of_the_config),
        cmocka_unit_test(test_default_defender_plays_a_ball_that_comes_to_it),
        cmocka_unit_test(test_default_defender_clears_its_penalty_area),
        cmocka_unit_test(test_default_defender_zone_reaches_1_6_m_out_across_the_field),
        cmocka_unit_test(test_defender_clears_its_own_wider_zone),
        cmocka_unit_test(test_factory_stops_a_chain_at_none),
        cmocka_unit_test(test_factory_refuses_an_unknown_role),
        cmocka_unit_test(test_config_refuses_an_unknown_action_name),
        cmocka_unit_test(test_costs_are_the_market_equations_with_hysteresis),
        cmocka_unit_test(test_no_ball_means_no_bid),
        cmocka_unit_test(test_every_robot_computes_the_same_assignment),
        cmocka_unit_test(test_a_silent_teammate_is_not_in_the_market),
        cmocka_unit_test(test_two_robots_both_play_the_field),
        cmocka_unit_test(test_a_fallen_robot_gives_its_role_up),
        cmocka_unit_test(test_shoot_or_pass_follows_the_report_rule),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
