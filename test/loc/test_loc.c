/* The localization interface (src/loc/loc.c): the odometry engine, every
 * engine through cb_loc_step on the synthetic scenario (test/loc/loc_synth.h),
 * and the field symmetry: never settling on the mirrored pose on lines alone. */
#include "cb_test.h"

#include <string.h>

#include "cb/loc.h"
#include "loc_synth.h"

static void test_odometry_steps_compose_from_start_pose(void **state)
{
    (void)state;
    struct cb_loc_params p;
    struct cb_loc l;
    struct cb_world w;
    struct cb_odometry odo;
    struct cb_pose_estimate est;
    struct cb_particles parts;
    cb_loc_default_params(&p);
    p.engine = CB_LOC_ODOMETRY;
    p.start[0] = 1.0f;
    p.start[1] = 1.0f;
    p.start[2] = CB_PI / 2.0f; /* facing +y */
    cb_loc_init(&l, &p, 1);
    memset(&w, 0, sizeof w);
    memset(&odo, 0, sizeof odo);
    /* The odometry frame starts somewhere arbitrary: only differences count. */
    odo.pose = cb_pose2d_make(5, 5, 1);
    cb_loc_step(&l, &p, &w, &odo, &est, &parts);
    assert_near(est.pose.x, 1, 1e-5);
    assert_near(est.pose.y, 1, 1e-5);
    /* 0.5 m forward in the odometry frame's heading. */
    odo.pose = cb_pose2d_compose(odo.pose, cb_pose2d_make(0.5f, 0, 0));
    cb_loc_step(&l, &p, &w, &odo, &est, &parts);
    assert_near(est.pose.x, 1.0, 1e-5);
    assert_near(est.pose.y, 1.5, 1e-5);
    assert_near(est.pose.theta, CB_PI / 2.0, 1e-5);
    assert_int_equal(est.valid, 1);
    assert_int_equal(parts.n_particles, 1);
}

static void test_known_ball_is_placed_on_the_field(void **state)
{
    (void)state;
    struct cb_loc_params p;
    struct cb_loc l;
    struct cb_world w;
    struct cb_odometry odo;
    struct cb_pose_estimate est;
    struct cb_particles parts;
    cb_loc_default_params(&p); /* (-1, 0, 0) */
    p.engine = CB_LOC_ODOMETRY;
    cb_loc_init(&l, &p, 1);
    memset(&w, 0, sizeof w);
    memset(&odo, 0, sizeof odo);
    w.ball.known = 1;
    w.ball.dist = 2.0f;
    w.ball.bearing = CB_PI / 2.0f; /* 2 m to the left */
    cb_loc_step(&l, &p, &w, &odo, &est, &parts);
    assert_int_equal(est.ball_known, 1);
    assert_near(est.ball.x, -1.0, 1e-5);
    assert_near(est.ball.y, 2.0, 1e-5);
}

static struct cb_loc loc; /* large: keep it off the stack */

static void run(int engine, uint64_t seed, struct loc_scenario *sc, struct loc_result *r)
{
    struct cb_loc_params p;
    cb_loc_default_params(&p);
    p.engine = engine;
    loc_scenario_run(sc, &p, seed, &loc, r);
}

static void test_default_engine_is_rmcl_and_xmcl_extensions_are_on(void **state)
{
    (void)state;
    struct cb_loc_params p;
    cb_loc_default_params(&p);
    assert_int_equal(p.engine, CB_LOC_RMCL);
    assert_true(p.xmcl.inter_percept && p.xmcl.count_scaling && p.xmcl.adaptive_count && p.xmcl.adaptive_spread);
    assert_true(p.mcl.n_particles <= CB_MAX_PARTICLES);
}

static void test_every_particle_engine_converges_and_recovers_from_a_kidnap(void **state)
{
    (void)state;
    const int engines[3] = {CB_LOC_MCL, CB_LOC_XMCL, CB_LOC_RMCL};
    struct loc_scenario sc;
    struct loc_result r;
    loc_scenario_default(&sc);
    sc.duration_s = 50.0f;
    for (int i = 0; i < 3; i++) {
        run(engines[i], 101, &sc, &r);
        assert_true(r.converge_s >= 0.0f && r.converge_s < 10.0f);
        assert_true(r.recover_s >= 0.0f && r.recover_s < 20.0f);
        assert_true(r.pos_med < 0.12f);
        assert_true(r.head_med < CB_DEG2RAD(4.0f));
    }
}

static void test_sloc_converges_through_the_interface(void **state)
{
    (void)state;
    struct loc_scenario sc;
    struct loc_result r;
    loc_scenario_default(&sc);
    sc.duration_s = 30.0f;
    run(CB_LOC_SLOC, 102, &sc, &r);
    assert_true(r.converge_s >= 0.0f && r.converge_s < 10.0f);
    assert_true(r.pos_med < 0.12f);
}

static void test_estimate_never_settles_on_the_mirrored_pose_with_lines_only(void **state)
{
    (void)state;
    const int engines[3] = {CB_LOC_MCL, CB_LOC_XMCL, CB_LOC_RMCL};
    struct loc_scenario sc;
    struct loc_result r;
    loc_scenario_default(&sc);
    sc.duration_s = 60.0f;
    sc.kidnap = 0;
    sc.lines_only_from_s = 8.0f; /* then 52 s of lines and the circle only, posts forgotten after 18 s */
    for (int i = 0; i < 3; i++)
        for (uint64_t seed = 103; seed < 105; seed++) {
            run(engines[i], seed, &sc, &r);
            print_message("engine %d seed %d: converge %.2f s, mirrored %.2f s, p95 %.3f m\n", engines[i], (int)seed,
                          r.converge_s, r.mirrored_s, r.pos_p95);
            /* Localized at the end; lines alone may let it slip for a while, never to the mirror. */
            assert_true(r.converge_s >= 0.0f);
            assert_near(r.mirrored_s, 0.0, 1e-6);
            assert_true(r.pos_p95 < 0.5f);
        }
}

static void test_opponent_goal_colour_turns_the_estimate_half_round(void **state)
{
    (void)state;
    struct cb_loc_params p;
    struct cb_landmark_map yellow;
    struct cb_world w;
    struct cb_odometry odo;
    struct cb_pose_estimate est;
    struct cb_particles parts;
    struct cb_rng rng;
    struct loc_synth_params s;
    struct cb_pose2d truth = cb_pose2d_make(-1.0f, 0.5f, 0.3f);
    cb_field_landmarks(&cb_field_2008, 1, &yellow);
    loc_synth_default(&s);
    s.fov = CB_PI;
    memset(&odo, 0, sizeof odo);
    for (int goal = 1; goal >= 0; goal--) {
        cb_loc_default_params(&p);
        p.opponent_goal_yellow = goal;
        cb_loc_init(&loc, &p, 7);
        cb_rng_seed(&rng, 7, 9);
        for (int f = 0; f < 100; f++) {
            loc_synth_world(&yellow, truth, 0.0f, &s, &rng, &w);
            cb_loc_step(&loc, &p, &w, &odo, &est, &parts);
        }
        /* Attacking blue, the same view is the mirrored pose. */
        float sx = goal ? 1.0f : -1.0f;
        assert_near(est.pose.x, sx * truth.x, 0.25);
        assert_near(est.pose.y, sx * truth.y, 0.25);
        assert_true(fabsf(cb_angle_diff(est.pose.theta, truth.theta + (goal ? 0.0f : CB_PI))) < 0.15f);
        assert_int_equal(est.valid, 1);
        assert_true(parts.n_particles > 1 && parts.n_particles <= CB_MAX_SHOWN_PARTICLES);
    }
}

static void test_same_seed_gives_the_same_estimates(void **state)
{
    (void)state;
    struct loc_scenario sc;
    struct loc_result a, b;
    loc_scenario_default(&sc);
    sc.duration_s = 10.0f;
    run(CB_LOC_RMCL, 9, &sc, &a);
    run(CB_LOC_RMCL, 9, &sc, &b);
    assert_memory_equal(&a, &b, sizeof a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_odometry_steps_compose_from_start_pose),
        cmocka_unit_test(test_known_ball_is_placed_on_the_field),
        cmocka_unit_test(test_default_engine_is_rmcl_and_xmcl_extensions_are_on),
        cmocka_unit_test(test_every_particle_engine_converges_and_recovers_from_a_kidnap),
        cmocka_unit_test(test_sloc_converges_through_the_interface),
        cmocka_unit_test(test_estimate_never_settles_on_the_mirrored_pose_with_lines_only),
        cmocka_unit_test(test_opponent_goal_colour_turns_the_estimate_half_round),
        cmocka_unit_test(test_same_seed_gives_the_same_estimates),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
