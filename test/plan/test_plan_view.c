/* The planner's view (src/plan/plan_view.c): whose ball, which teammates. */
#include "cb_test.h"

#include "plan_fixture.h"

struct inputs {
    struct cb_game game;
    struct cb_world world;
    struct cb_pose_estimate pose;
    struct cb_team team;
};

static void inputs_init(struct inputs *in)
{
    memset(in, 0, sizeof *in);
    in->pose.valid = 1;
    in->pose.pose = cb_pose2d_make(-1.0f, 0.0f, CB_PI / 2);
}

static void mate(struct inputs *in, int number, float x, float y, int ball_known, float bx, float by, float age)
{
    struct cb_teammate *m = &in->team.mates[number - 1];
    m->active = 1;
    m->last.player_number = number;
    m->last.pose = cb_pose2d_make(x, y, 0);
    m->last.ball_known = ball_known;
    m->last.ball = cb_vec2_make(bx, by);
    m->last.ball_age_s = age;
}

/* The world model's ball, last seen at 0.9 s. */
static void own_ball(struct inputs *in, float dist, float bearing)
{
    in->world.ball.known = 1;
    in->world.ball.dist = dist;
    in->world.ball.bearing = bearing;
    in->world.ball.last_seen = 900000;
}

static void test_own_ball_is_put_in_the_field_frame(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    own_ball(&in, 1.0f, 0.0f); /* straight ahead of a robot facing +y */
    mate(&in, 3, 0, 0, 1, 2.0f, 2.0f, 0.0f);
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_own);
    assert_near(v.ball.x, -1.0, 1e-5);
    assert_near(v.ball.y, 1.0, 1e-5);
    assert_near(v.ball_rel.x, 1.0, 1e-5);
}

static void test_teammate_ball_when_the_own_one_is_old(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    in.world.ball.known = 1;
    in.world.ball.last_seen = 1; /* 3.99 s ago at now = 4 s: older than ball_timeout 3 s */
    mate(&in, 3, 0, 0, 1, 2.0f, 2.0f, 1.5f);
    mate(&in, 4, 0, 1, 1, 0.5f, -1.0f, 0.5f); /* fresher */
    mate(&in, 5, 0, 2, 1, 0.0f, 0.0f, 2.5f);  /* too old */
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 4000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_known);
    assert_false(v.ball_own);
    assert_near(v.ball.x, 0.5, 1e-6);
    assert_near(v.ball.y, -1.0, 1e-6);
    /* robot frame of a robot at (-1, 0) facing +y: (x, y) -> (y, -(x + 1)) */
    assert_near(v.ball_rel.x, -1.0, 1e-5);
    assert_near(v.ball_rel.y, -1.5, 1e-5);
}

/* The own ball last seen 0.1 s ago (own_ball() at now 1.0 s) is mine even
 * with a teammate's of 0.05 s; unseen 1.1 s (now 2.0 s), past
 * own_ball_stale (0.5 s here), a teammate's 0.3 s old one wins; one older
 * than mine does not. */
static void test_stale_own_ball_gives_way_to_a_fresher_teammate_ball(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    p.own_ball_stale = 0.5f;
    struct inputs in;
    inputs_init(&in);
    own_ball(&in, 1.0f, 0.0f);
    mate(&in, 3, 0, 0, 1, 0.5f, -1.0f, 0.05f);
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_own);
    mate(&in, 3, 0, 0, 1, 0.5f, -1.0f, 0.3f);
    cb_plan_view_build(&p, 2, 2000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_known);
    assert_false(v.ball_own);
    assert_near(v.ball.x, 0.5, 1e-6);
    assert_near(v.ball.y, -1.0, 1e-6);
    mate(&in, 3, 0, 0, 1, 0.5f, -1.0f, 1.5f);
    cb_plan_view_build(&p, 2, 2000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_own);
    p.own_ball_stale = 0.0f; /* off: the own ball while younger than ball_timeout */
    mate(&in, 3, 0, 0, 1, 0.5f, -1.0f, 0.3f);
    cb_plan_view_build(&p, 2, 2000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_own);
}

/* By default a teammate's ball at my feet is taken (it is most often in
 * the blind ring round them, where I cannot see it); with team_ball_near
 * set, one closer than that is searched for instead. */
static void test_teammate_ball_close_by_is_used_by_default(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    mate(&in, 3, 0, 0, 1, -1.0f, 0.6f, 0.1f); /* 0.6 m from me (at (-1, 0)) */
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_known);
    assert_false(v.ball_own);
    assert_near(cb_vec2_norm(v.ball_rel), 0.6, 1e-5);
    p.team_ball_near = 1.0f;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_false(v.ball_known);
}

/* The field is 6 x 4 m; a ball more than ball_field_margin (1 m) beyond
 * its lines is an estimate run away, own or a teammate's. */
static void test_ball_far_beyond_the_field_is_not_used(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    own_ball(&in, 3.5f, 0.0f); /* ahead of a robot at (-1, 0) facing +y: y = 3.5, 1.5 m beyond the line */
    mate(&in, 3, 0, 0, 1, 4.5f, 0.0f, 0.1f); /* x = 4.5: 1.5 m beyond the goal line */
    mate(&in, 4, 0, 1, 1, 3.8f, 0.0f, 0.5f); /* 0.8 m beyond: a ball just out, used */
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_known);
    assert_false(v.ball_own);
    assert_near(v.ball.x, 3.8, 1e-6);
    in.world.ball.dist = 2.5f; /* y = 2.5: 0.5 m beyond the side line, own */
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.ball_own);
    assert_near(v.ball.y, 2.5, 1e-5);
}

static void test_no_ball_anywhere(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    mate(&in, 3, 0, 0, 0, 0, 0, -1.0f);
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_false(v.ball_known);
}

static void test_fallen_teammates_are_obstacles_but_not_mates(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    mate(&in, 1, -2.7f, 0, 0, 0, 0, -1);
    mate(&in, 3, 1.0f, 1.0f, 0, 0, 0, -1);
    in.team.mates[2].last.fallen = 1;
    in.team.mates[3].last.player_number = 4; /* silent: not active */
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_int_equal(v.n_obstacles, 2);
    assert_int_equal(v.n_mates, 1);
    assert_int_equal(v.mate_number[0], 1);
}

static void test_goals_are_in_the_team_frame(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 0, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_near(v.goal_opp.x, 3.0, 1e-6);
    assert_near(v.goal_own.x, -3.0, 1e-6);
}

/* Both posts of the attacked goal (yellow for the blue team) seen just now
 * put the goal where they are: the robot at (-1, 0) facing +y sees them at
 * (2, -0.7) and (2, 0.7) in its frame, so the goal centre is 2 m ahead of
 * it, (-1, 2), whatever the field's goal says. One post is not enough. */
static void test_the_goal_is_where_both_its_posts_were_just_seen(void **state)
{
    (void)state;
    struct cb_plan_params p = fixture_params();
    struct inputs in;
    inputs_init(&in);
    in.game.team_color = CB_TEAM_BLUE;
    const int kinds[2] = {CB_OBJ_POST_YELLOW_LEFT, CB_OBJ_POST_YELLOW_RIGHT};
    const float y[2] = {0.7f, -0.7f};
    for (int i = 0; i < 2; i++) {
        struct cb_object_estimate *o = &in.world.objects[i];
        o->kind = kinds[i];
        o->known = 1;
        o->dist = hypotf(2.0f, y[i]);
        o->bearing = atan2f(y[i], 2.0f);
        o->frames_unseen = 3;
    }
    in.world.n_objects = 2;
    struct cb_plan_view v;
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_true(v.goal_seen);
    assert_near(v.goal_opp.x, -1.0, 1e-4);
    assert_near(v.goal_opp.y, 2.0, 1e-4);
    in.world.objects[1].frames_unseen = p.goal_seen_frames + 1; /* the right post seen too long ago */
    cb_plan_view_build(&p, 2, 1000000, &in.game, &in.world, &in.pose, &in.team, &v);
    assert_false(v.goal_seen);
    assert_near(v.goal_opp.x, 0.5f * cb_field_2008.length, 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_own_ball_is_put_in_the_field_frame),
        cmocka_unit_test(test_teammate_ball_when_the_own_one_is_old),
        cmocka_unit_test(test_stale_own_ball_gives_way_to_a_fresher_teammate_ball),
        cmocka_unit_test(test_teammate_ball_close_by_is_used_by_default),
        cmocka_unit_test(test_the_goal_is_where_both_its_posts_were_just_seen),
        cmocka_unit_test(test_ball_far_beyond_the_field_is_not_used),
        cmocka_unit_test(test_no_ball_anywhere),
        cmocka_unit_test(test_fallen_teammates_are_obstacles_but_not_mates),
        cmocka_unit_test(test_goals_are_in_the_team_frame),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
