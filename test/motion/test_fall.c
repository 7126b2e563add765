/* Fall detection, the safe fall and gyro balance. */
#include "cb_test.h"

#include <string.h>

#include "cb/motion.h"

static struct cb_motion_params mp;

static void test_tipping_fast_is_falling_and_far_is_fallen(void **state)
{
    (void)state;
    struct cb_fall f;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    cb_motion_default_params(&mp);
    cb_fall_init(&f);
    s.torso_angle[0] = 0.6f;             /* leaning left ... */
    s.gyro[0] = 0.5f;                    /* ... slowly: not yet */
    assert_int_equal(cb_fall_step(&f, &mp.fall, &s, 0.01f), CB_FALL_UPRIGHT);
    s.gyro[0] = 2.0f;                    /* tipping further fast */
    assert_int_equal(cb_fall_step(&f, &mp.fall, &s, 0.01f), CB_FALL_FALLING);
    s.torso_angle[0] = 1.5f;
    assert_int_equal(cb_fall_step(&f, &mp.fall, &s, 0.01f), CB_FALL_FALLEN);
    s.torso_angle[0] = 0.0f;
    s.gyro[0] = 0.0f;
    assert_int_equal(cb_fall_step(&f, &mp.fall, &s, 0.01f), CB_FALL_UPRIGHT);
}

static void test_lying_on_the_front_or_back_is_told_apart(void **state)
{
    (void)state;
    struct cb_fall f;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    cb_motion_default_params(&mp);
    cb_fall_init(&f);
    s.torso_angle[1] = 1.4f;
    cb_fall_step(&f, &mp.fall, &s, 0.01f);
    assert_int_equal(f.lying_front, 1);
    cb_fall_init(&f);
    s.torso_angle[1] = -1.4f;
    cb_fall_step(&f, &mp.fall, &s, 0.01f);
    assert_int_equal(f.lying_front, 0);
}

/* Face down with the head lower than the hips: the fused roll reads near pi,
 * pitch stays positive (torso x axis pointing down): still the front. */
static void test_lying_front_is_kept_when_the_roll_reads_near_pi(void **state)
{
    (void)state;
    struct cb_fall f;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    cb_motion_default_params(&mp);
    cb_fall_init(&f);
    s.torso_angle[0] = 3.0f;
    s.torso_angle[1] = 1.2f;
    cb_fall_step(&f, &mp.fall, &s, 0.01f);
    assert_int_equal(f.state, CB_FALL_FALLEN);
    assert_int_equal(f.lying_front, 1);
    s.torso_angle[0] = -3.0f;
    s.torso_angle[1] = -1.2f;
    cb_fall_step(&f, &mp.fall, &s, 0.01f);
    assert_int_equal(f.lying_front, 0);
}

/* A safe fall begun from the stand pose, sensors at rest, 10 ms cycles. */
struct safe_fall_rig {
    struct cb_safe_fall sf;
    struct cb_sensors s;
    struct cb_engine_input in;
    struct cb_engine_output out;
};

static void safe_fall_rig_init(struct safe_fall_rig *r)
{
    memset(r, 0, sizeof *r);
    r->in.sensors = &r->s;
    r->in.dt = 0.01f;
    cb_motion_default_params(&mp);
    cb_safe_fall_engine.init(&r->sf, &mp.fall, mp.stand_pose);
}

static void safe_fall_step(struct safe_fall_rig *r)
{
    cb_safe_fall_engine.step(&r->sf, &mp.fall, &r->in, &r->out);
}

static void test_safe_fall_lowers_stiffness_and_brings_the_arms_in(void **state)
{
    (void)state;
    struct safe_fall_rig r;
    safe_fall_rig_init(&r);
    r.s.gyro[1] = 3.0f; /* still moving */
    safe_fall_step(&r);
    assert_false(cb_safe_fall_engine.is_done(&r.sf, &mp.fall));
    assert_near(r.out.stiffness[CB_L_HIP_PITCH], mp.fall.safe_stiffness, 0);
    assert_near(r.out.position[CB_L_ELBOW_ROLL], mp.fall.arms_in[3], 0);
    assert_near(r.out.position[CB_R_ELBOW_ROLL], -mp.fall.arms_in[3], 0);
    r.s.gyro[1] = 0.0f;
    for (int i = 0; i < 60; i++)
        safe_fall_step(&r);
    assert_true(cb_safe_fall_engine.is_done(&r.sf, &mp.fall));
}

/* Lying but jittering above rest_rate (a limb on the carpet): the get-up
 * still starts rest_max after the fall began. */
static void test_safe_fall_ends_at_rest_max_while_jittering(void **state)
{
    (void)state;
    struct safe_fall_rig r;
    safe_fall_rig_init(&r);
    int cycles = (int)lroundf(mp.fall.rest_max * 100.0f);
    for (int i = 0; i < cycles + 2; i++) {
        if (i == cycles - 2)
            assert_false(cb_safe_fall_engine.is_done(&r.sf, &mp.fall));
        r.s.gyro[2] = i % 20 == 0 ? 0.5f : 0.1f; /* a spike above rest_rate every 0.2 s */
        safe_fall_step(&r);
    }
    assert_true(cb_safe_fall_engine.is_done(&r.sf, &mp.fall));
}

/* A forward pitch rate of 1 rad/s, fully filtered: ankles +k_ankle_pitch, hips +k_hip_pitch. */
static void test_balance_feeds_the_gyro_into_ankles_and_hips(void **state)
{
    (void)state;
    struct cb_balance b;
    struct cb_balance_params p;
    struct cb_sensors s;
    float q[CB_JOINT_COUNT] = {0};
    memset(&s, 0, sizeof s);
    cb_motion_default_params(&mp);
    p = mp.balance;
    p.filter = 1.0f;
    cb_balance_init(&b);
    s.gyro[1] = 1.0f;
    s.gyro[0] = -10.0f; /* large: clipped */
    cb_balance_apply(&b, &p, &s, q);
    assert_near(q[CB_L_ANKLE_PITCH], p.k_ankle_pitch, 1e-7);
    assert_near(q[CB_R_HIP_PITCH], p.k_hip_pitch, 1e-7);
    assert_near(q[CB_L_ANKLE_ROLL], -p.max_correction, 1e-7); /* -10 * 0.05 clipped to -0.15 */
    assert_near(q[CB_L_KNEE_PITCH], 0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tipping_fast_is_falling_and_far_is_fallen),
        cmocka_unit_test(test_lying_on_the_front_or_back_is_told_apart),
        cmocka_unit_test(test_lying_front_is_kept_when_the_roll_reads_near_pi),
        cmocka_unit_test(test_safe_fall_lowers_stiffness_and_brings_the_arms_in),
        cmocka_unit_test(test_safe_fall_ends_at_rest_max_while_jittering),
        cmocka_unit_test(test_balance_feeds_the_gyro_into_ankles_and_hips),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
