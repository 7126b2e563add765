/* Leg kinematics: foot poses against hand-computed ones and against
 * cb_body_forward, inverse kinematics round trips, reach, the shared
 * HipYawPitch. */
#include "cb_test.h"

#include <string.h>

#include "cb/kinematics.h"
#include "cb/rng.h"

static struct cb_body body; /* large: keep it off the test's stack */

static void load_body(void)
{
    struct cb_config_error err;
    char msg[400];
    if (cb_body_load_file("config/nao_body.ini", &body, &err) != 0) {
        print_error("%s\n", cb_config_error_format(&err, msg, sizeof msg));
        fail();
    }
}

static struct cb_leg_geometry geom(void)
{
    struct cb_leg_geometry g;
    cb_leg_geometry_default(&g);
    return g;
}

static void assert_vec_near(struct cb_vec3 a, struct cb_vec3 b, double tol)
{
    assert_near(a.x, b.x, tol);
    assert_near(a.y, b.y, tol);
    assert_near(a.z, b.z, tol);
}

static void assert_tf_near(const struct cb_transform3 *a, const struct cb_transform3 *b, double tol_m, double tol_rot)
{
    assert_vec_near(a->trans, b->trans, tol_m);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            assert_near(a->rot.m[i][j], b->rot.m[i][j], tol_rot);
}

static void test_default_geometry_equals_the_body_file(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom(), b;
    load_body();
    assert_int_equal(cb_leg_geometry_from_body(&body, &b), 0);
    assert_near(b.hip_y, g.hip_y, 1e-6);
    assert_near(b.hip_z, g.hip_z, 1e-6);
    assert_near(b.thigh, g.thigh, 1e-6);
    assert_near(b.tibia, g.tibia, 1e-6);
    assert_near(b.foot_height, g.foot_height, 1e-6);
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < 2 * CB_FSR_PER_FOOT; i++)
            assert_near(b.fsr[f][i], g.fsr[f][i], 1e-6);
}

/* Straight legs: the sole lies 85 + 100 + 102.9 + 45.11 = 333.01 mm below the torso. */
static void test_zero_pose_puts_soles_under_the_hips(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    float q[CB_JOINT_COUNT] = {0};
    struct cb_transform3 l = cb_kin_foot_pose(&g, q, CB_FOOT_LEFT), r = cb_kin_foot_pose(&g, q, CB_FOOT_RIGHT);
    assert_vec_near(l.trans, cb_vec3_make(0, 0.05f, -0.33301f), 1e-6);
    assert_vec_near(r.trans, cb_vec3_make(0, -0.05f, -0.33301f), 1e-6);
    assert_near(l.rot.m[0][0], 1, 1e-6);
    assert_near(l.rot.m[2][2], 1, 1e-6);
}

/* Hip -a, knee 2a, ankle -a keeps the foot flat: x = (l1 - l2) sin a, z = -(l1 + l2) cos a - fh. */
static void test_bent_knee_keeps_the_foot_flat(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    float a = 0.5f, leg[CB_LEG_JOINTS] = {0, 0, -a, 2 * a, -a, 0};
    struct cb_transform3 t = cb_kin_leg_forward(&g, CB_FOOT_LEFT, leg);
    assert_near(t.trans.x, (0.1 - 0.1029) * sin(0.5), 1e-6);
    assert_near(t.trans.y, 0, 1e-6);
    assert_near(t.trans.z, -(0.2029) * cos(0.5) - 0.04511, 1e-6);
    assert_near(t.rot.m[0][0], 1, 1e-6);
    assert_near(t.rot.m[0][2], 0, 1e-6);
}

/* Hip roll r swings the straight leg sideways: y = L sin r, z = -L cos r (L = 0.24801 m). */
static void test_hip_roll_swings_the_leg_sideways(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    float leg[CB_LEG_JOINTS] = {0, 0.2f, 0, 0, 0, 0};
    struct cb_transform3 t = cb_kin_leg_forward(&g, CB_FOOT_LEFT, leg);
    assert_near(t.trans.x, 0, 1e-6);
    assert_near(t.trans.y, 0.24801 * sin(0.2), 1e-6);
    assert_near(t.trans.z, -0.24801 * cos(0.2), 1e-6);
}

/* HipYawPitch about (0, 1/sqrt2, -/+1/sqrt2): a straight leg's sole point
 * (0, 0, -L) goes to (-L s / sqrt2, L (1 - c) / 2, -L (1 + c) / 2) for the left leg. */
static void test_hip_yaw_pitch_turns_about_the_oblique_axis(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    float a = 0.3f, leg[CB_LEG_JOINTS] = {a, 0, 0, 0, 0, 0};
    double L = 0.24801, s = sin(a), c = cos(a);
    struct cb_transform3 l = cb_kin_leg_forward(&g, CB_FOOT_LEFT, leg);
    struct cb_transform3 r = cb_kin_leg_forward(&g, CB_FOOT_RIGHT, leg);
    assert_near(l.trans.x, -L * s / sqrt(2.0), 1e-6);
    assert_near(l.trans.y, L * (1 - c) / 2, 1e-6);
    assert_near(l.trans.z, -L * (1 + c) / 2, 1e-6);
    /* The right leg mirrors it. */
    assert_near(r.trans.x, l.trans.x, 1e-6);
    assert_near(r.trans.y, -l.trans.y, 1e-6);
    assert_near(r.trans.z, l.trans.z, 1e-6);
}

/* Random leg angles in the joint ranges, keeping the hip above the sole
 * plane (the hip-ankle line within 1.2 rad of the foot's z axis): the one
 * branch the inverse kinematics solves for. */
static void random_leg(struct cb_rng *rng, float leg[CB_LEG_JOINTS])
{
    do {
        leg[CB_LEG_HYP] = cb_rng_range(rng, -0.6f, 0.5f);
        leg[CB_LEG_HIP_ROLL] = cb_rng_range(rng, -0.3f, 0.3f);
        leg[CB_LEG_HIP_PITCH] = cb_rng_range(rng, -1.0f, 0.4f);
        leg[CB_LEG_KNEE] = cb_rng_range(rng, 0.1f, 2.0f);
        leg[CB_LEG_ANKLE_PITCH] = cb_rng_range(rng, -1.0f, 0.8f);
        leg[CB_LEG_ANKLE_ROLL] = cb_rng_range(rng, -0.35f, 0.35f);
    } while (fabs(atan2(-0.1 * sin(leg[CB_LEG_KNEE]), 0.1029 + 0.1 * cos(leg[CB_LEG_KNEE])) - leg[CB_LEG_ANKLE_PITCH]) > 1.2);
}

static void test_analytic_forward_equals_body_forward(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_rng rng;
    load_body();
    cb_rng_seed(&rng, 11, 1);
    for (int n = 0; n < 200; n++) {
        float q[CB_JOINT_COUNT] = {0}, leg[CB_LEG_JOINTS];
        for (int f = 0; f < 2; f++) {
            random_leg(&rng, leg);
            for (int i = 0; i < CB_LEG_JOINTS; i++)
                q[cb_kin_leg_base(f) + i] = leg[i];
        }
        q[CB_R_HIP_YAW_PITCH] = q[CB_L_HIP_YAW_PITCH];
        for (int f = 0; f < 2; f++) {
            struct cb_transform3 a = cb_kin_foot_pose(&g, q, f), b = cb_kin_foot_pose_body(&body, q, f);
            assert_tf_near(&a, &b, 1e-5, 1e-5);
        }
    }
}

static void test_inverse_of_forward_gives_the_angles_back(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_rng rng;
    cb_rng_seed(&rng, 12, 1);
    for (int n = 0; n < 500; n++) {
        int f = n & 1;
        float leg[CB_LEG_JOINTS], back[CB_LEG_JOINTS];
        random_leg(&rng, leg);
        struct cb_transform3 t = cb_kin_leg_forward(&g, f, leg);
        assert_int_equal(cb_kin_leg_inverse(&g, f, &t, back), 0);
        for (int i = 0; i < CB_LEG_JOINTS; i++) {
            if (fabs(back[i] - leg[i]) > 2e-3)
                print_error("n=%d joint %d: %g %g %g %g %g %g\n", n, i, leg[0], leg[1], leg[2], leg[3], leg[4], leg[5]);
            assert_near(back[i], leg[i], 2e-3);
        }
        struct cb_transform3 again = cb_kin_leg_forward(&g, f, back);
        assert_tf_near(&again, &t, 1e-5, 1e-4);
    }
}

/* A foot 5 cm forward and 2 cm up from the bent stance, flat: IK, then FK gives it back. */
static void test_inverse_reaches_a_chosen_foot_pose(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_transform3 t = cb_transform3_make(cb_mat3_rot_z(0.2f), cb_vec3_make(0.05f, 0.01f, -0.21f));
    float leg[CB_LEG_JOINTS];
    assert_int_equal(cb_kin_leg_inverse(&g, CB_FOOT_RIGHT, &t, leg), 0);
    struct cb_transform3 back = cb_kin_leg_forward(&g, CB_FOOT_RIGHT, leg);
    assert_tf_near(&back, &t, 1e-5, 1e-5);
    assert_true(leg[CB_LEG_KNEE] > 0); /* the knee bends forwards, never backwards */
}

static void test_out_of_reach_foot_stretches_the_leg(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_transform3 t = cb_transform3_make(cb_mat3_identity(), cb_vec3_make(0, 0, -0.40f));
    float leg[CB_LEG_JOINTS];
    assert_int_equal(cb_kin_leg_inverse(&g, CB_FOOT_LEFT, &t, leg), -1);
    assert_near(leg[CB_LEG_KNEE], 0, 1e-3);
    assert_near(leg[CB_LEG_HIP_PITCH], 0, 1e-3);
}

/* With HipYawPitch forced, the ankle still lands exactly where asked. */
static void test_fixed_hip_yaw_pitch_still_places_the_ankle(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_transform3 t = cb_transform3_make(cb_mat3_rot_z(0.3f), cb_vec3_make(0.02f, 0.0f, -0.22f));
    float leg[CB_LEG_JOINTS];
    assert_int_equal(cb_kin_leg_inverse_fixed_hyp(&g, CB_FOOT_LEFT, &t, -0.1f, leg), 0);
    assert_near(leg[CB_LEG_HYP], -0.1, 1e-7);
    struct cb_transform3 back = cb_kin_leg_forward(&g, CB_FOOT_LEFT, leg);
    struct cb_vec3 up = cb_vec3_make(0, 0, g.foot_height);
    assert_vec_near(cb_transform3_apply(&back, up), cb_transform3_apply(&t, up), 1e-5);
}

/* Mirror-image feet (toes turned in by the same angle) need the same
 * HipYawPitch on both sides, so the shared motor meets both exactly. */
static void test_mirrored_feet_share_one_hip_yaw_pitch(void **state)
{
    (void)state;
    struct cb_leg_geometry g = geom();
    struct cb_transform3 l = cb_transform3_make(cb_mat3_rot_z(-0.25f), cb_vec3_make(0.03f, 0.06f, -0.30f));
    struct cb_transform3 r = cb_transform3_make(cb_mat3_rot_z(0.25f), cb_vec3_make(0.03f, -0.06f, -0.30f));
    float q[CB_JOINT_COUNT] = {0};
    assert_int_equal(cb_kin_legs_inverse(&g, &l, &r, q), 0);
    assert_near(q[CB_L_HIP_YAW_PITCH], q[CB_R_HIP_YAW_PITCH], 0);
    assert_true(q[CB_L_HIP_YAW_PITCH] > 0.1f);
    struct cb_transform3 lb = cb_kin_foot_pose(&g, q, CB_FOOT_LEFT), rb = cb_kin_foot_pose(&g, q, CB_FOOT_RIGHT);
    assert_tf_near(&lb, &l, 1e-5, 1e-4);
    assert_tf_near(&rb, &r, 1e-5, 1e-4);
    assert_near(q[CB_L_HIP_ROLL], -q[CB_R_HIP_ROLL], 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_geometry_equals_the_body_file),
        cmocka_unit_test(test_zero_pose_puts_soles_under_the_hips),
        cmocka_unit_test(test_bent_knee_keeps_the_foot_flat),
        cmocka_unit_test(test_hip_roll_swings_the_leg_sideways),
        cmocka_unit_test(test_hip_yaw_pitch_turns_about_the_oblique_axis),
        cmocka_unit_test(test_analytic_forward_equals_body_forward),
        cmocka_unit_test(test_inverse_of_forward_gives_the_angles_back),
        cmocka_unit_test(test_inverse_reaches_a_chosen_foot_pose),
        cmocka_unit_test(test_out_of_reach_foot_stretches_the_leg),
        cmocka_unit_test(test_fixed_hip_yaw_pitch_still_places_the_ankle),
        cmocka_unit_test(test_mirrored_feet_share_one_hip_yaw_pitch),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
