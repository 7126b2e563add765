/* The CPG walk's equations (report 5.1-5.26) against values computed by hand
 * at chosen phases, and the engine's start, alternation and stop. */
#include "cb_test.h"

#include <string.h>

#include "cb/walk.h"

/* The hand computations below use these constants (the report's and the
 * first starting values), not the shipped optimised walk.ini. */
static struct cb_cpg_params params(void)
{
    struct cb_walk_params w;
    cb_walk_default_params(&w);
    struct cb_cpg_params p = w.cpg;
    p.frequency = 1.8f;
    p.v_max[1] = 0.25f;
    p.a_shift = -0.10f;
    p.o_short = -0.785f;
    p.a_short = 0.6f;
    p.a_foot_short = 0.1f;
    p.a_load = 0.05f;
    p.foot_swing = 0.25f;
    p.fb_pitch[0] = 0.02f;
    p.fb_pitch[1] = 0.08f;
    p.lb_roll[0] = 0.01f;
    p.lb_roll[1] = 1.0f;
    p.lb_roll[2] = 1.0f;
    p.lb_roll[3] = 0.1f;
    p.fb_pitch[2] = 0.04f;
    p.fb_pitch[3] = 2.0f;
    p.fb_pitch[4] = 0.7f;
    p.gamma0 = -0.4f;
    p.arm_swing = 1.0f;
    p.stiffness = 0.9f;
    return p;
}

static void test_picut_maps_into_minus_pi_to_pi(void **state)
{
    (void)state;
    assert_near(cb_cpg_picut(CB_PI), -CB_PI, 1e-6);
    assert_near(cb_cpg_picut(-CB_PI), -CB_PI, 1e-6);
    assert_near(cb_cpg_picut(1.5f * CB_PI), -0.5 * CB_PI, 1e-5);
    assert_near(cb_cpg_picut(-2.5f * CB_PI), -0.5 * CB_PI, 1e-5);
    assert_near(cb_cpg_picut(0.3f), 0.3, 1e-7);
}

/* Left leg (ls = -1) at phi_trunk = 0: phi_leg = -pi/2. By hand with the defaults
 * (a_shift -0.1, v_short 3, o_short -0.785, a_short 0.6, a_foot_short 0.1,
 * v_swing 2, o_swing 0) at full amplitude and v = (0.05, 0.2, 0.1):
 *   shift = -1 * -0.1 * sin(-pi/2) = -0.1                               (5.1)
 *   phi_short = 3 (-pi/2 + pi/2 - 0.785) = -2.355                       (5.4)
 *   gamma_short = -0.6 * 0.5 (cos(-2.355) + 1) = -0.0881215             (5.5)
 *   phi_swing = 2 (-pi/2) + pi/2 = -pi/2, swing = sin(-pi/2) = -1       (5.9, 5.10)
 *   leg_r = ls v0 swing + shift + (0.01 + ls v0 + |v0| + 0.1 v2)
 *         = 0.05 - 0.1 + 0.02 = -0.03                                   (5.11, 5.18, 5.19)
 *   leg_p = v1 swing = -0.2, leg_y = ls v2 swing = 0.1                  (5.12, 5.13)
 *   foot_r = 0.25 ls v0 swing - 0.5 shift + ls 0.5 v0 cos(-pi/2 + 0.35)
 *          = 0.0125 + 0.05 - 0.025 * 0.342898 = 0.0539276               (5.14, 5.16, 5.22) */
static void test_left_leg_features_at_trunk_phase_zero(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    float v[3] = {0.05f, 0.2f, 0.1f};
    struct cb_cpg_features f;
    cb_cpg_features(&p, 0.0f, -1.0f, v, 1.0f, &f);
    assert_near(f.phi_leg, -CB_PI / 2, 1e-6);
    assert_near(f.shift, -0.1, 1e-6);
    assert_near(f.phi_short, -2.355, 1e-5);
    assert_near(f.gamma_short, -0.0881215, 1e-6);
    assert_near(f.foot_short, 0.0146869, 1e-6);
    assert_near(f.phi_swing, -CB_PI / 2, 1e-6);
    assert_near(f.swing, -1.0, 1e-6);
    assert_near(f.leg_r, -0.03, 1e-6);
    assert_near(f.leg_p, -0.2, 1e-6);
    assert_near(f.leg_y, 0.1, 1e-6);
    assert_near(f.foot_r, 0.0539276, 1e-5);
    /* 5.17 + 5.15 + 5.6: 0.25 * 0.2 * -1 + 0.0146869 + 0.02 + 0.016 - 0.008 cos(-pi + 0.7) */
    assert_near(f.foot_p, -0.05 + 0.0146869 + 0.036 - 0.008 * cos(-CB_PI + 0.7), 1e-5);
}

/* Right leg (ls = +1) at phi_trunk = -pi: phi_leg = -pi/2, swing = -1 as for
 * the left leg above. v = (0.05, 0, 0):
 *   shift = 1 * -0.1 * sin(-pi/2) = 0.1                                  (5.1)
 *   leg swing roll = -v0 swing = 0.05   (5.11 read with ls = -1: the same
 *                                        law as the left leg's)
 *   leg balance roll = 0.01 + v0 + ls |v0| + 0.1 v2 = 0.11              (5.18 read)
 *   leg_r = 0.05 + 0.1 + 0.11 = 0.26                                     (5.19) */
static void test_right_leg_roll_swing_and_balance_by_hand(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    float v[3] = {0.05f, 0.0f, 0.0f};
    struct cb_cpg_features f;
    cb_cpg_features(&p, -CB_PI, 1.0f, v, 1.0f, &f);
    assert_near(f.phi_leg, -CB_PI / 2, 1e-6);
    assert_near(f.swing, -1.0, 1e-6);
    assert_near(f.shift, 0.1, 1e-6);
    assert_near(f.leg_r, 0.26, 1e-6);
}

/* Walking left and walking right are mirror images in the legs' roll:
 * without the shift and the constant and turn balance terms, the left leg's
 * roll at v0 is minus the right leg's at -v0 at the same leg phase, at every
 * phase (5.11 and 5.18 as read; 5.16's foot roll balance is kept as written,
 * which walked best sideways). */
static void test_sideways_walk_is_mirror_symmetric(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    p.a_shift = 0.0f;
    p.lb_roll[0] = 0.0f;
    float vl[3] = {0.08f, 0.0f, 0.0f}, vr[3] = {-0.08f, 0.0f, 0.0f};
    for (int i = 0; i < 16; i++) {
        float phi = -CB_PI + (float)i * CB_PI / 8.0f;
        struct cb_cpg_features l, r;
        cb_cpg_features(&p, phi + CB_PI / 2, -1.0f, vl, 1.0f, &l);
        cb_cpg_features(&p, phi - CB_PI / 2, 1.0f, vr, 1.0f, &r);
        assert_near(l.phi_leg, r.phi_leg, 1e-5);
        assert_near(l.leg_r, -r.leg_r, 1e-5);
    }
}

/* Right leg at phi_trunk = 0: phi_leg = pi/2, phi_swing = 3 pi/2 is on the
 * return branch: b (3pi/2 - pi/2) + 1 with b = -2 / (4 pi - pi): 1/3. */
static void test_swing_returns_linearly_outside_the_sine(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    float v[3] = {0, 0, 0};
    struct cb_cpg_features f;
    cb_cpg_features(&p, 0.0f, 1.0f, v, 1.0f, &f);
    assert_near(f.phi_swing, 1.5 * CB_PI, 1e-5);
    assert_near(f.swing, 1.0 / 3.0, 1e-5);
    /* Below the window: phi_leg = -pi gives phi_swing = -3pi/2, b (-pi) - 1 = -1/3. */
    cb_cpg_features(&p, CB_PI / 2, 1.0f, v, 1.0f, &f);
    assert_near(f.swing, -1.0 / 3.0, 1e-5);
}

static void test_swing_is_continuous_over_the_cycle(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    float v[3] = {0, 0, 0};
    struct cb_cpg_features a, b;
    for (int i = 0; i < 1000; i++) {
        float phi = -CB_PI + 2 * CB_PI * i / 1000.0f;
        cb_cpg_features(&p, phi, -1.0f, v, 1.0f, &a);
        cb_cpg_features(&p, phi + 2 * CB_PI / 1000.0f, -1.0f, v, 1.0f, &b);
        assert_true(fabsf(a.swing - b.swing) < 0.02f);
        assert_true(a.swing >= -1.0f && a.swing <= 1.0f);
    }
}

/* Rules 1-4 on chosen features of leg ls: gamma -1, leg angles (0.1, 0.2,
 * 0.3) rad, foot angles (0.05, 0.1) rad. */
static void leg_joints_of_chosen_features(float ls, struct cb_cpg_leg_joints *j)
{
    struct cb_cpg_params p = params();
    struct cb_cpg_features f;
    memset(&f, 0, sizeof f);
    f.ls = ls;
    f.gamma = -1.0f;
    f.leg_r = 0.1f;
    f.leg_p = 0.2f;
    f.leg_y = 0.3f;
    f.foot_r = 0.05f;
    f.foot_p = 0.1f;
    cb_cpg_leg_joints(&p, &f, j);
}

/* Rules 1-4 with gamma = -1 (n = 0.875): knee = -2 acos(0.875) = -1.0107210;
 * the right leg (ls 0 counts as right) with hip yaw 0.3: the leg angles are
 * turned into the yawed frame of the hip roll and pitch joints, the half knee
 * (0.5053605) added to the pitch (rule 3 for the Nao's chain). */
static void test_leg_joints_follow_rules_one_to_four(void **state)
{
    (void)state;
    struct cb_cpg_leg_joints j;
    leg_joints_of_chosen_features(0.0f, &j);
    double k = acos(0.875); /* -0.5 * knee */
    assert_near(j.knee, -2 * k, 1e-5);
    assert_near(j.hip_y, 0.3, 1e-7);
    assert_near(j.hip_r, cos(0.3) * 0.1 + sin(0.3) * 0.2, 1e-5);         /* rule 3 */
    assert_near(j.hip_p, -sin(0.3) * 0.1 + cos(0.3) * 0.2 + k, 1e-5);
    assert_near(j.ankle_r, cos(0.3) * -0.05 + sin(0.3) * -0.1, 1e-5);     /* 5.26 */
    assert_near(j.ankle_p, k - sin(0.3) * -0.05 + cos(0.3) * -0.1, 1e-5);
}

/* The left leg's hip yaw is mirrored (5.13's ls): rules 3 and 4 turn its
 * angles by -hip_y, so the same features give the mirrored roll terms. */
static void test_left_leg_turns_by_its_mirrored_yaw(void **state)
{
    (void)state;
    struct cb_cpg_leg_joints j;
    leg_joints_of_chosen_features(-1.0f, &j);
    double k = acos(0.875);
    assert_near(j.hip_y, 0.3, 1e-7);
    assert_near(j.hip_r, cos(0.3) * 0.1 - sin(0.3) * 0.2, 1e-5);
    assert_near(j.hip_p, sin(0.3) * 0.1 + cos(0.3) * 0.2 + k, 1e-5);
    assert_near(j.ankle_r, cos(0.3) * -0.05 - sin(0.3) * -0.1, 1e-5);
    assert_near(j.ankle_p, k + sin(0.3) * -0.05 + cos(0.3) * -0.1, 1e-5);
}

/* At rest (amplitude 0) both legs stand on the stance extension: n = 1 + 0.125 * -0.4,
 * Aldebaran knee 2 acos(0.95), hip and ankle pitch -acos(0.95), no roll, no yaw. */
static void test_rest_pose_is_the_stance_extension(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    float v[3] = {0, 0, 0}, q[CB_JOINT_COUNT] = {0};
    struct cb_cpg_features fl, fr;
    struct cb_cpg_leg_joints jl, jr;
    cb_cpg_features(&p, 0.7f, -1.0f, v, 0.0f, &fl);
    cb_cpg_features(&p, 0.7f, 1.0f, v, 0.0f, &fr);
    cb_cpg_leg_joints(&p, &fl, &jl);
    cb_cpg_leg_joints(&p, &fr, &jr);
    cb_cpg_to_joints(&p, &jl, &jr, q);
    double a = acos(0.95);
    for (int base = CB_L_HIP_YAW_PITCH; base <= CB_R_HIP_YAW_PITCH; base += 6) {
        assert_near(q[base], 0, 1e-6);
        assert_near(q[base + 1], 0, 1e-6);
        assert_near(q[base + 2], -a, 1e-5);
        assert_near(q[base + 3], 2 * a, 1e-5);
        assert_near(q[base + 4], -a, 1e-5);
        assert_near(q[base + 5], 0, 1e-6);
    }
}

static void test_hip_yaw_pitch_is_the_least_squares_of_both_yaws(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    struct cb_cpg_leg_joints l, r;
    float q[CB_JOINT_COUNT] = {0};
    memset(&l, 0, sizeof l);
    memset(&r, 0, sizeof r);
    l.hip_y = -0.1f;
    r.hip_y = 0.2f;
    cb_cpg_to_joints(&p, &l, &r, q);
    assert_near(q[CB_L_HIP_YAW_PITCH], 0.1 / sqrt(2.0), 1e-6); /* mirrored left yaw */
    assert_near(q[CB_R_HIP_YAW_PITCH], q[CB_L_HIP_YAW_PITCH], 0);
}

static void run(struct cb_cpg_walk *w, const struct cb_cpg_params *p, float vx, int stop, int cycles, float *knee_l,
                float *knee_r)
{
    struct cb_walk_request req = {vx, 0, 0};
    struct cb_sensors s;
    struct cb_engine_input in = {&req, stop, &s, 0.01f};
    struct cb_engine_output out;
    memset(&s, 0, sizeof s);
    for (int i = 0; i < cycles; i++) {
        cb_cpg_engine.step(w, p, &in, &out);
        if (knee_l) {
            knee_l[i] = out.position[CB_L_KNEE_PITCH];
            knee_r[i] = out.position[CB_R_KNEE_PITCH];
        }
    }
}

/* The legs lift half a period apart: the right knee's signal is the left's
 * shifted by pi in trunk phase (1 / (2 * 1.8 Hz) = 0.2778 s, 28 cycles). */
static void test_legs_alternate_half_a_period_apart(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    struct cb_cpg_walk w;
    float stand[CB_JOINT_COUNT] = {0}, kl[300], kr[300];
    cb_cpg_engine.init(&w, &p, stand);
    run(&w, &p, 1.0f, 0, 200, NULL, NULL); /* ramped up */
    run(&w, &p, 1.0f, 0, 300, kl, kr);
    for (int i = 0; i + 28 < 300; i++)
        assert_near(kr[i + 28], kl[i], 0.06);
    float lo = 10, hi = -10;
    for (int i = 0; i < 300; i++) {
        lo = kl[i] < lo ? kl[i] : lo;
        hi = kl[i] > hi ? kl[i] : hi;
    }
    assert_true(hi - lo > 0.2f); /* the knee shortens the swinging leg */
}

/* The commands share one budget: (vx, vy, vturn) = (1, 0.5, -0.5) sums to 2,
 * so with cmd_limit 1 each is halved: v = (0.25 v_max0, 0.5 v_max1,
 * -0.25 v_max2) once the acceleration limits are through (2 s); the rates
 * the odometry reads scale the same way. */
static void test_command_sum_is_limited(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    p.cmd_limit = 1.0f;
    struct cb_cpg_walk w;
    float stand[CB_JOINT_COUNT] = {0};
    struct cb_walk_request req = {1.0f, 0.5f, -0.5f};
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    struct cb_engine_input in = {&req, 0, &s, 0.01f};
    struct cb_engine_output out;
    cb_cpg_engine.init(&w, &p, stand);
    for (int i = 0; i < 200; i++)
        cb_cpg_engine.step(&w, &p, &in, &out);
    assert_near(w.v[0], 0.25 * p.v_max[0], 1e-6);
    assert_near(w.v[1], 0.5 * p.v_max[1], 1e-6);
    assert_near(w.v[2], -0.25 * p.v_max[2], 1e-6);
    assert_int_equal(out.has_rate, 1);
    assert_near(out.rate[0], 0.5 * p.step_rate[0], 1e-6);
    assert_near(out.rate[1], 0.25 * p.step_rate[1], 1e-6);
    assert_near(out.rate[2], -0.25 * p.step_rate[2], 1e-6);
}

static void test_stop_ramps_down_to_a_safe_point(void **state)
{
    (void)state;
    struct cb_cpg_params p = params();
    struct cb_cpg_walk w;
    float stand[CB_JOINT_COUNT] = {0};
    cb_cpg_engine.init(&w, &p, stand);
    run(&w, &p, 1.0f, 0, 200, NULL, NULL);
    assert_false(cb_cpg_engine.can_stop(&w, &p));
    run(&w, &p, 1.0f, 1, 40, NULL, NULL);
    assert_false(cb_cpg_engine.can_stop(&w, &p)); /* still decelerating */
    run(&w, &p, 1.0f, 1, 200, NULL, NULL);
    assert_true(cb_cpg_engine.can_stop(&w, &p));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_picut_maps_into_minus_pi_to_pi),
        cmocka_unit_test(test_left_leg_features_at_trunk_phase_zero),
        cmocka_unit_test(test_right_leg_roll_swing_and_balance_by_hand),
        cmocka_unit_test(test_sideways_walk_is_mirror_symmetric),
        cmocka_unit_test(test_swing_returns_linearly_outside_the_sine),
        cmocka_unit_test(test_swing_is_continuous_over_the_cycle),
        cmocka_unit_test(test_leg_joints_follow_rules_one_to_four),
        cmocka_unit_test(test_rest_pose_is_the_stance_extension),
        cmocka_unit_test(test_left_leg_turns_by_its_mirrored_yaw),
        cmocka_unit_test(test_hip_yaw_pitch_is_the_least_squares_of_both_yaws),
        cmocka_unit_test(test_legs_alternate_half_a_period_apart),
        cmocka_unit_test(test_stop_ramps_down_to_a_safe_point),
        cmocka_unit_test(test_command_sum_is_limited),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
