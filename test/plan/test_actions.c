/* The planner's actions and their chain of responsibility (src/plan/actions.c). */
#include "cb_test.h"

#include "cb/joints.h"
#include "plan_fixture.h"

static struct cb_plan fresh_plan(const struct cb_plan_params *p)
{
    struct cb_plan pl;
    cb_plan_init(&pl, p);
    return pl;
}

static void test_approach_pose_is_behind_the_ball_facing_the_target(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Ball (1, 1), target (3, 1): approach_dist 0.6 m behind = (0.4, 1), heading 0. */
    struct cb_pose2d a = cb_actions_approach_pose(&p, cb_vec2_make(1, 1), cb_vec2_make(3, 1));
    assert_near(a.x, 0.4, 1e-5);
    assert_near(a.y, 1.0, 1e-5);
    assert_near(a.theta, 0.0, 1e-6);
}

static void test_push_in_the_field_goes_at_the_goal(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_vec2 t = cb_actions_push_target(&p, cb_vec2_make(-2.0f, 0.5f), cb_vec2_make(3, 0));
    assert_near(t.x, 3.0, 1e-6);
    assert_near(t.y, 0.0, 1e-6);
}

/* Ball (-2.7, 0.3) by the own end line (-3): lining up 0.6 m behind it on
 * the way to the goal would be at x = -3.3, in the own goal. With
 * line_margin 0.2 the approach pose may lie 0.1 m behind the ball:
 * cos = 0.1 / 0.6, out to the ball's (+y) side, the pose at x = -2.8. */
static void test_push_by_the_own_end_line_goes_out_to_the_side(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.line_margin = 0.2f;
    struct cb_vec2 ball = cb_vec2_make(-2.7f, 0.3f), goal = cb_vec2_make(3, 0);
    struct cb_vec2 t = cb_actions_push_target(&p, ball, goal);
    float h = cb_vec2_angle(cb_vec2_sub(t, ball));
    assert_near(cosf(h), 0.1 / 0.6, 1e-4);
    assert_true(sinf(h) > 0.0f);
    struct cb_pose2d a = cb_actions_approach_pose(&p, ball, t);
    assert_near(a.x, -2.8, 1e-4);
}

/* A ball on the own end line, on the -y side: pushed straight to that side. */
static void test_push_from_the_own_end_line_goes_straight_to_the_side(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_vec2 ball = cb_vec2_make(-3.0f, -0.5f);
    struct cb_vec2 t = cb_actions_push_target(&p, ball, cb_vec2_make(3, 0));
    assert_near(t.x, ball.x, 1e-5);
    assert_true(t.y < ball.y - 1.0f);
}

/* Ball (1.5, 1.67) by the side line (y = 2), 2.24 m from the goal (3, 0):
 * lining up on the way to the goal puts the pose at y = 2.12, off the
 * field. With line_margin 0.2 the pose may lie 0.13 m outwards of the
 * ball: sin = -0.13 / 0.6, the push along the line towards the goal end,
 * the pose at y = 1.8. */
static void test_push_by_a_side_line_goes_along_it(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.line_margin = 0.2f;
    p.shoot_range = 2.0f;
    struct cb_vec2 ball = cb_vec2_make(1.5f, 1.67f);
    struct cb_vec2 t = cb_actions_push_target(&p, ball, cb_vec2_make(3, 0));
    float h = cb_vec2_angle(cb_vec2_sub(t, ball));
    assert_near(sinf(h), -0.13 / 0.6, 1e-4);
    assert_true(cosf(h) > 0.9f);
    struct cb_pose2d a = cb_actions_approach_pose(&p, ball, t);
    assert_near(a.y, 1.8, 1e-4);
}

/* The same by the corner, 1.87 m from the goal (within shoot_range): at the goal. */
static void test_push_by_a_side_line_near_the_goal_goes_at_it(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.shoot_range = 2.0f;
    struct cb_vec2 t = cb_actions_push_target(&p, cb_vec2_make(2.5f, 1.8f), cb_vec2_make(3, 0));
    assert_near(t.x, 3.0, 1e-6);
    assert_near(t.y, 0.0, 1e-6);
}

static void test_approach_pose_stays_on_the_field(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    /* Ball (-2.9, -1.95) near the own corner, target the goal (3, 0): 0.6 m
     * behind, (-3.47, -2.13), is beyond both lines: held at (-3.1, -2.1). */
    struct cb_pose2d a = cb_actions_approach_pose(&p, cb_vec2_make(-2.9f, -1.95f), cb_vec2_make(3, 0));
    assert_near(a.x, -0.5 * cb_field_2008.length - 0.1, 1e-5);
    assert_near(a.y, -0.5 * cb_field_2008.width - 0.1, 1e-5);
}

static void test_ball_at_foot_and_the_leg_on_its_side(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    int leg;
    assert_true(cb_actions_ball_at_foot(&p, cb_vec2_make(0.15f, 0.05f), &leg));
    assert_int_equal(leg, CB_FOOT_LEFT);
    assert_true(cb_actions_ball_at_foot(&p, cb_vec2_make(0.15f, -0.05f), &leg));
    assert_int_equal(leg, CB_FOOT_RIGHT);
    assert_false(cb_actions_ball_at_foot(&p, cb_vec2_make(0.40f, 0.0f), &leg)); /* too far */
    assert_false(cb_actions_ball_at_foot(&p, cb_vec2_make(0.15f, 0.20f), &leg)); /* beside */
    assert_false(cb_actions_ball_at_foot(&p, cb_vec2_make(-0.1f, 0.0f), &leg));  /* behind */
}

static void test_shoot_applies_at_the_ball_facing_the_goal_in_range(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(1.5f, 0, 0), cb_vec2_make(1.65f, 0));
    assert_true(cb_actions_applies(CB_ACTION_SHOOT, &p, &v));
    v.pass_to = 3; /* the market says pass */
    assert_false(cb_actions_applies(CB_ACTION_SHOOT, &p, &v));
}

static void test_shoot_does_not_apply_out_of_range_or_facing_away(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view far = fixture_view(2, cb_pose2d_make(-1.0f, 0, 0), cb_vec2_make(-0.85f, 0));
    assert_false(cb_actions_applies(CB_ACTION_SHOOT, &p, &far)); /* 3.85 m from the goal */
    struct cb_plan_view away = fixture_view(2, cb_pose2d_make(1.5f, 0, CB_PI / 2), cb_vec2_make(1.5f, 0.15f));
    assert_false(cb_actions_applies(CB_ACTION_SHOOT, &p, &away));
}

static void test_shoot_kicks_with_the_foot_on_the_ball_side_when_kicks_are_on(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.use_kick = 1;
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(1.5f, 0, 0), cb_vec2_make(1.65f, -0.04f));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SHOOT, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_KICK);
    assert_int_equal(out.kick_leg, CB_FOOT_RIGHT);
}

static void test_shoot_without_kicks_walks_through_the_ball(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(1.5f, 0, 0), cb_vec2_make(1.65f, 0));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SHOOT, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    assert_near(out.walk.vx, 1.0, 1e-6);
}

static void test_pass_goes_behind_the_ball_on_the_mate_line_then_strikes(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0.15f, 0));
    v.n_mates = 1;
    v.mate_number[0] = 3;
    v.mate_pose[0] = cb_pose2d_make(0.15f, 2.0f, 0); /* straight left of the ball */
    v.pass_to = 3;
    assert_true(cb_actions_applies(CB_ACTION_PASS, &p, &v));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_PASS, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    /* Not a strike yet: it walks to (0.15, -0.15), behind the ball on the mate's line. */
    assert_true(out.walk.vx < 0.99f);
    assert_true(out.walk.vturn < 0.0f); /* that point is to its right */
    v.me.theta = CB_PI / 2; /* now facing the mate with the ball in front */
    v.ball_rel = cb_pose2d_inverse_transform(v.me, v.ball);
    v.me.x = 0.15f;
    v.me.y = -0.15f;
    v.ball_rel = cb_pose2d_inverse_transform(v.me, v.ball);
    cb_actions_act(CB_ACTION_PASS, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 1.0, 1e-6);
}

static void test_dribble_starts_a_push_steering_onto_the_ball_and_the_goal(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    /* At (-1, 0.5) facing 0, the ball 0.5 m straight ahead, just seen; the
     * goal (3, 0) is atan2(-0.5, 4) to the right: 0.3 of it, times turn_gain. */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(-1.0f, 0.5f, 0), cb_vec2_make(-0.5f, 0.5f));
    v.now = 1000000;
    assert_true(cb_actions_applies(CB_ACTION_DRIBBLE, &p, &v));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_DRIBBLE, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    assert_near(out.walk.vx, 1.0, 1e-6);
    assert_near(out.walk.vturn, 1.5 * 0.3 * atan2(-0.5, 4.0), 1e-4);
    assert_true(pl.charge_until == 1000000 + 3000000); /* charge_s 3 s */
    assert_int_equal(pl.charges, 1);
}

static void test_dribble_does_not_start_off_line_or_with_an_old_sighting(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(-1.0f, 0.5f, 0), cb_vec2_make(-0.5f, 0.7f));
    assert_false(cb_actions_applies(CB_ACTION_DRIBBLE, &p, &v)); /* 0.38 rad off the heading */
    v = fixture_view(2, cb_pose2d_make(-1.0f, 0.5f, 0), cb_vec2_make(-0.5f, 0.5f));
    v.ball_age_s = 0.6f;
    assert_false(cb_actions_applies(CB_ACTION_DRIBBLE, &p, &v));
}

static void test_a_push_walks_on_straight_once_the_ball_is_under_the_camera(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    /* The ball 0.2 m ahead (only odometry since it went out of view). */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(-1.0f, 0.5f, 0), cb_vec2_make(-0.8f, 0.55f));
    v.ball_age_s = 1.0f;
    v.charging = 1;
    assert_true(cb_actions_applies(CB_ACTION_DRIBBLE, &p, &v));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_DRIBBLE, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 1.0, 1e-6);
    assert_near(out.walk.vturn, 0.0, 1e-6);
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
    assert_near(out.head.target.x, 0.6, 1e-6); /* down ahead, where the ball shows up again */
}

static void test_go_to_ball_walks_round_a_ball_between_it_and_the_approach(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    /* Robot at (2, 0) facing -x, on the goal side of the ball at (1, 0): the
     * approach point (0.85, 0) is behind the ball, so it must not walk straight. */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(2.0f, 0.0f, CB_PI), cb_vec2_make(1.0f, 0.0f));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_GO_TO_BALL, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    assert_true(fabsf(out.walk.vturn) > 0.05f); /* steers off the straight line */
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
}

static void test_block_stands_on_the_own_goal_ball_segment(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    /* Ball (0, 1), own goal (-3, 0): the block point is 0.65 of the way,
     * (-1.05, 0.65), facing the ball. A robot already there stands. */
    struct cb_vec2 at = cb_vec2_make(-1.05f, 0.65f);
    float face = atan2f(0.35f, 1.05f);
    struct cb_plan_view v = fixture_view(3, cb_pose2d_make(at.x, at.y, face), cb_vec2_make(0, 1));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_BLOCK, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_STAND);
}

/* Ball (-2, 0), 1 m from the own goal (-3, 0): 0.65 of the way would be
 * 0.35 m from the ball, inside the camera's blind ring; the spot is
 * block_min_dist (0.8 m) from the ball instead, (-2.8, 0). */
static void test_block_keeps_block_min_dist_from_the_ball(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(3, cb_pose2d_make(-2.8f, 0.0f, 0.0f), cb_vec2_make(-2.0f, 0));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_BLOCK, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_STAND); /* already there, facing the ball */
    v.me = cb_pose2d_make(-2.35f, 0.0f, 0.0f);   /* at 0.65 of the way: too close */
    cb_actions_act(CB_ACTION_BLOCK, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    assert_true(out.walk.vx < 0.0f || fabsf(out.walk.vturn) > 0.0f);
}

/* Nobody sees the ball: for watch_s the defender still blocks where it was
 * last known, looking at that spot (it sees the ball there from outside
 * the blind ring of the teammate at it); later it does not apply. */
static void test_block_watches_the_spot_a_lost_ball_was_last_known_at(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(3, cb_pose2d_make(-1.05f, 0.65f, atan2f(0.35f, 1.05f)), cb_vec2_make(0, 1));
    v.ball_known = v.ball_own = 0;
    v.ball_last = cb_vec2_make(0.0f, 1.0f);
    v.ball_last_age_s = 4.0f;
    assert_true(cb_actions_applies(CB_ACTION_BLOCK, &p, &v));
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_BLOCK, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_STAND); /* on the spot of test_block_stands_on_... */
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
    struct cb_vec2 rel = cb_pose2d_inverse_transform(v.me, v.ball_last);
    assert_near(out.head.target.x, rel.x, 1e-5);
    assert_near(out.head.target.y, rel.y, 1e-5);
    v.ball_last_age_s = p.watch_s + 0.1f;
    assert_false(cb_actions_applies(CB_ACTION_BLOCK, &p, &v));
    v.ball_last_age_s = -1.0f; /* never known */
    assert_false(cb_actions_applies(CB_ACTION_BLOCK, &p, &v));
}

static void test_return_to_own_half_applies_beyond_the_margin(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(3, cb_pose2d_make(1.0f, 0, 0), cb_vec2_make(0.0f, 0));
    assert_true(cb_actions_applies(CB_ACTION_RETURN_TO_OWN_HALF, &p, &v));
    v.me.x = 0.2f; /* inside the 0.3 m margin */
    assert_false(cb_actions_applies(CB_ACTION_RETURN_TO_OWN_HALF, &p, &v));
}

/* A defender beyond the margin that does not know where the ball is (lost
 * at its feet after a push) searches for it instead of walking away; one
 * with the ball ahead of it stays too. */
static void test_return_to_own_half_does_not_apply_without_a_ball_behind(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan_view v = fixture_view(3, cb_pose2d_make(1.0f, 0, 0), cb_vec2_make(2.0f, 0));
    assert_false(cb_actions_applies(CB_ACTION_RETURN_TO_OWN_HALF, &p, &v)); /* ball ahead */
    v.ball = cb_vec2_make(0.0f, 0.0f);
    v.ball_known = v.ball_own = 0;
    assert_false(cb_actions_applies(CB_ACTION_RETURN_TO_OWN_HALF, &p, &v)); /* ball unknown */
}

static void test_search_turns_and_scans_when_nothing_else_applies(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0, 0));
    v.ball_known = v.ball_own = 0;
    v.now = 3000000; /* 3 s into the search period: turning */
    struct cb_motion_request out;
    int chain[] = {CB_ACTION_SHOOT, CB_ACTION_GO_TO_BALL, CB_ACTION_SEARCH_BALL};
    assert_int_equal(cb_actions_run_chain(chain, 3, &p, &v, &pl, &out), CB_ACTION_SEARCH_BALL);
    assert_near(out.walk.vturn, p.search_turn, 1e-6);
    assert_int_equal(out.head.mode, CB_HEAD_SCAN_BALL);
}

/* Robot 2 at the centre spot facing theta, the ball last seen 0.3 m ahead
 * 1 s ago (in the blind ring round its feet) and not known now. */
static struct cb_plan_view lost_in_blind_ring(float theta, struct cb_plan *pl)
{
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, theta), cb_vec2_make(0, 0));
    v.ball_known = v.ball_own = 0;
    v.now = 2000000;
    pl->last_ball_rel = cb_vec2_make(0.3f, 0.0f);
    pl->last_ball_at = 1000000;
    return v;
}

/* A ball lost within the blind ring round the feet: the robot walks out of
 * the ring, forward when it faces the opponent half, looking where the ball
 * was; long after, it turns and scans, and every search_period moves again. */
static void test_search_walks_out_of_the_blind_ring_facing_the_opponent_half(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = lost_in_blind_ring(0.0f, &pl);
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 1.0, 1e-6);
    assert_near(out.walk.vturn, 0.0, 1e-6);
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
    v.now = 1000000 + 6000000; /* long gone: turn and scan (7 s into the 10 s period) */
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 0.0, 1e-6);
    assert_true(fabsf(out.walk.vturn) > 0.0f);
    v.now = 9500000; /* 9.5 s into the period: the periodic move */
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 1.0, 1e-6);
}

/* Facing its own half, the robot backs out of the ring instead: forward
 * would push a ball still at its feet towards its own goal. */
static void test_search_backs_out_of_the_blind_ring_facing_the_own_half(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = lost_in_blind_ring(2.5f, &pl);
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_true(out.walk.vx < 0.0f);
    assert_int_equal(out.head.mode, CB_HEAD_LOOK_AT);
}

/* With a robot just ahead, walking out of the blind ring forward would
 * run into it: the robot backs out instead. */
/* Facing the opponent half but 0.3 m from the side line, heading out: the
 * walk forward would cross the line, so it backs out instead. */
static void test_search_does_not_walk_out_over_a_line(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = lost_in_blind_ring(1.2f, &pl);
    v.me = cb_pose2d_make(1.0f, 0.5f * cb_field_2008.width - 0.3f, 1.2f);
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_true(out.walk.vx < 0.0f);
}

static void test_search_backs_out_of_the_blind_ring_with_a_robot_ahead(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = lost_in_blind_ring(0.0f, &pl);
    v.avoid[0] = cb_vec2_make(0.5f, 0.1f);
    v.n_avoid = 1;
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_true(out.walk.vx < 0.0f);
    v.avoid[0] = cb_vec2_make(0.5f, 0.9f); /* off to the side: forward again */
    cb_actions_act(CB_ACTION_SEARCH_BALL, &p, &v, &pl, &out);
    assert_near(out.walk.vx, 1.0, 1e-6);
}

static void test_chain_takes_the_first_action_that_applies(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    /* Ball 1 m ahead: shoot and align do not apply, go_to_ball does. */
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(1, 0));
    struct cb_motion_request out;
    int chain[] = {CB_ACTION_SHOOT, CB_ACTION_ALIGN_TO_GOAL, CB_ACTION_GO_TO_BALL, CB_ACTION_SEARCH_BALL};
    assert_int_equal(cb_actions_run_chain(chain, 4, &p, &v, &pl, &out), CB_ACTION_GO_TO_BALL);
}

static void test_chain_where_none_applies_stands(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_plan_view v = fixture_view(2, cb_pose2d_make(0, 0, 0), cb_vec2_make(0, 0));
    v.ball_known = v.ball_own = 0;
    struct cb_motion_request out;
    int chain[] = {CB_ACTION_SHOOT, CB_ACTION_BLOCK};
    assert_int_equal(cb_actions_run_chain(chain, 2, &p, &v, &pl, &out), CB_ACTION_NONE);
    assert_int_equal(out.type, CB_MOTION_STAND);
    assert_false(cb_actions_applies(CB_ACTION_NUM, &p, &v));
}

static void test_ready_position_walks_to_the_kickoff_spot(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct cb_plan pl = fresh_plan(&p);
    struct cb_pose2d spot = cb_game_state_kickoff_pose(2, 1);
    struct cb_plan_view v = fixture_view(2, spot, cb_vec2_make(0, 0));
    v.our_kickoff = 1;
    struct cb_motion_request out;
    cb_actions_act(CB_ACTION_READY_POSITION, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_STAND); /* already there */
    v.me = cb_pose2d_make(-2.0f, 0.0f, 0.0f);
    cb_actions_act(CB_ACTION_READY_POSITION, &p, &v, &pl, &out);
    assert_int_equal(out.type, CB_MOTION_WALK);
    assert_true(out.walk.vx > 0.5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_approach_pose_is_behind_the_ball_facing_the_target),
        cmocka_unit_test(test_approach_pose_stays_on_the_field),
        cmocka_unit_test(test_push_in_the_field_goes_at_the_goal),
        cmocka_unit_test(test_push_by_the_own_end_line_goes_out_to_the_side),
        cmocka_unit_test(test_push_from_the_own_end_line_goes_straight_to_the_side),
        cmocka_unit_test(test_push_by_a_side_line_goes_along_it),
        cmocka_unit_test(test_push_by_a_side_line_near_the_goal_goes_at_it),
        cmocka_unit_test(test_ball_at_foot_and_the_leg_on_its_side),
        cmocka_unit_test(test_shoot_applies_at_the_ball_facing_the_goal_in_range),
        cmocka_unit_test(test_shoot_does_not_apply_out_of_range_or_facing_away),
        cmocka_unit_test(test_shoot_kicks_with_the_foot_on_the_ball_side_when_kicks_are_on),
        cmocka_unit_test(test_shoot_without_kicks_walks_through_the_ball),
        cmocka_unit_test(test_pass_goes_behind_the_ball_on_the_mate_line_then_strikes),
        cmocka_unit_test(test_dribble_starts_a_push_steering_onto_the_ball_and_the_goal),
        cmocka_unit_test(test_dribble_does_not_start_off_line_or_with_an_old_sighting),
        cmocka_unit_test(test_a_push_walks_on_straight_once_the_ball_is_under_the_camera),
        cmocka_unit_test(test_go_to_ball_walks_round_a_ball_between_it_and_the_approach),
        cmocka_unit_test(test_block_stands_on_the_own_goal_ball_segment),
        cmocka_unit_test(test_block_keeps_block_min_dist_from_the_ball),
        cmocka_unit_test(test_block_watches_the_spot_a_lost_ball_was_last_known_at),
        cmocka_unit_test(test_return_to_own_half_applies_beyond_the_margin),
        cmocka_unit_test(test_return_to_own_half_does_not_apply_without_a_ball_behind),
        cmocka_unit_test(test_search_turns_and_scans_when_nothing_else_applies),
        cmocka_unit_test(test_search_walks_out_of_the_blind_ring_facing_the_opponent_half),
        cmocka_unit_test(test_search_backs_out_of_the_blind_ring_facing_the_own_half),
        cmocka_unit_test(test_search_backs_out_of_the_blind_ring_with_a_robot_ahead),
        cmocka_unit_test(test_search_does_not_walk_out_over_a_line),
        cmocka_unit_test(test_chain_takes_the_first_action_that_applies),
        cmocka_unit_test(test_chain_where_none_applies_stands),
        cmocka_unit_test(test_ready_position_walks_to_the_kickoff_spot),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
