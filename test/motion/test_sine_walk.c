/* The custom sinusoidal CPG walk: the report's equations at a chosen period, stop. */
#include "cb_test.h"

#include <string.h>

#include "cb/walk.h"

/* One 10 ms step at forward 1 and full amplitude from where it lands the
 * left leg's phase on `phase` (rad), with the FSRs of s. */
static void step_to_phase(const struct cb_sine_params *p, float phase, const struct cb_sensors *s,
                          struct cb_sine_walk *w, struct cb_engine_output *out)
{
    struct cb_walk_request req = {1.0f, 0, 0};
    float q[CB_JOINT_COUNT] = {0};
    cb_sine_engine.init(w, p, q);
    w->level = 1.0f;
    w->v[0] = 1.0f;
    w->period = phase - 2 * CB_PI * p->frequency * 0.01f;
    struct cb_engine_input in = {&req, 0, s, 0.01f};
    cb_sine_engine.step(w, p, &in, out);
}

/* After a quarter period at full amplitude and forward 1 (sin = 1 on the left,
 * -1 on the right): left hip pitch rest + A_pitch, knee rest - 2 A_pitch, ankle
 * rest + A_pitch; hip roll A_hip_roll, ankle roll -A_ankle_roll. */
static void test_quarter_period_matches_the_equations(void **state)
{
    (void)state;
    struct cb_walk_params wp;
    struct cb_sine_walk w;
    struct cb_sensors s;
    struct cb_engine_output out;
    memset(&s, 0, sizeof s);
    cb_walk_default_params(&wp);
    const struct cb_sine_params *p = &wp.sine;
    step_to_phase(p, CB_PI / 2, &s, &w, &out);
    assert_near(w.period, CB_PI / 2, 1e-5);
    assert_near(out.position[CB_L_HIP_PITCH], p->rest_hip + p->a_pitch, 1e-5);
    assert_near(out.position[CB_L_KNEE_PITCH], p->rest_knee - 2 * p->a_pitch, 1e-5);
    assert_near(out.position[CB_L_ANKLE_PITCH], p->rest_ankle + p->a_pitch, 1e-5);
    assert_near(out.position[CB_L_HIP_ROLL], p->a_hip_roll, 1e-5);
    assert_near(out.position[CB_L_ANKLE_ROLL], -p->a_ankle_roll, 1e-5);
    /* The right leg is half a period behind, and shortened (it swings). */
    assert_near(out.position[CB_R_HIP_PITCH], p->rest_hip - p->a_pitch - p->a_lift, 1e-5);
    assert_near(out.position[CB_R_KNEE_PITCH], p->rest_knee + 2 * p->a_pitch + 2 * p->a_lift, 1e-5);
}

/* Half a period (sin 0, cos -1 on the left; cos 1 on the right) at forward 1:
 * the step's swing alone, the left foot a_swing behind (hip rest + a_swing),
 * the right a_swing ahead, both soles level (the ankle takes it back). */
static void test_half_period_swings_the_feet_apart(void **state)
{
    (void)state;
    struct cb_walk_params wp;
    struct cb_sine_walk w;
    struct cb_sensors s;
    struct cb_engine_output out;
    memset(&s, 0, sizeof s);
    cb_walk_default_params(&wp);
    const struct cb_sine_params *p = &wp.sine;
    step_to_phase(p, CB_PI, &s, &w, &out);
    assert_near(out.position[CB_L_HIP_PITCH], p->rest_hip + p->a_swing, 1e-5);
    assert_near(out.position[CB_L_ANKLE_PITCH], p->rest_ankle - p->a_swing, 1e-5);
    assert_near(out.position[CB_L_KNEE_PITCH], p->rest_knee, 1e-5);
    assert_near(out.position[CB_R_HIP_PITCH], p->rest_hip - p->a_swing, 1e-5);
    assert_near(out.position[CB_R_ANKLE_PITCH], p->rest_ankle + p->a_swing, 1e-5);
}

/* The same quarter period with the weight still on the right (swing) foot:
 * its FSR gate holds the right leg down (no lift, no shortening); with
 * three quarters on the left (share 0.75, gate (0.75 - 0.5) / 0.4) the lift
 * and the swing leg's pitch are scaled by 0.625. */
static void test_swing_leg_lifts_only_as_the_fsrs_show_the_weight_moved(void **state)
{
    (void)state;
    struct cb_walk_params wp;
    struct cb_sine_walk w;
    struct cb_sensors s;
    struct cb_engine_output out;
    memset(&s, 0, sizeof s);
    cb_walk_default_params(&wp);
    const struct cb_sine_params *p = &wp.sine;
    for (int i = 0; i < CB_FSR_PER_FOOT; i++)
        s.fsr[CB_FOOT_RIGHT][i] = 10.0f;
    step_to_phase(p, CB_PI / 2, &s, &w, &out);
    assert_near(out.position[CB_R_HIP_PITCH], p->rest_hip, 1e-5);
    assert_near(out.position[CB_R_KNEE_PITCH], p->rest_knee, 1e-5);
    for (int i = 0; i < CB_FSR_PER_FOOT; i++) {
        s.fsr[CB_FOOT_LEFT][i] = 7.5f;
        s.fsr[CB_FOOT_RIGHT][i] = 2.5f;
    }
    step_to_phase(p, CB_PI / 2, &s, &w, &out);
    assert_near(out.position[CB_R_KNEE_PITCH], p->rest_knee + 0.625f * (2 * p->a_pitch + 2 * p->a_lift), 1e-5);
    /* The support (left) leg is not gated. */
    assert_near(out.position[CB_L_HIP_PITCH], p->rest_hip + p->a_pitch, 1e-5);
}

static void test_stop_ends_at_rest(void **state)
{
    (void)state;
    struct cb_walk_params wp;
    struct cb_sine_walk w;
    struct cb_sensors s;
    struct cb_engine_output out;
    struct cb_walk_request req = {1.0f, 0.5f, 0.5f};
    float q[CB_JOINT_COUNT] = {0};
    memset(&s, 0, sizeof s);
    cb_walk_default_params(&wp);
    cb_sine_engine.init(&w, &wp.sine, q);
    struct cb_engine_input in = {&req, 0, &s, 0.01f};
    for (int i = 0; i < 300; i++)
        cb_sine_engine.step(&w, &wp.sine, &in, &out);
    assert_false(cb_sine_engine.can_stop(&w, &wp.sine));
    in.stop = 1;
    for (int i = 0; i < 400; i++)
        cb_sine_engine.step(&w, &wp.sine, &in, &out);
    assert_true(cb_sine_engine.can_stop(&w, &wp.sine));
    assert_near(out.position[CB_L_KNEE_PITCH], wp.sine.rest_knee, 1e-6);
    assert_near(out.position[CB_L_HIP_YAW_PITCH], 0, 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quarter_period_matches_the_equations),
        cmocka_unit_test(test_half_period_swings_the_feet_apart),
        cmocka_unit_test(test_swing_leg_lifts_only_as_the_fsrs_show_the_weight_moved),
        cmocka_unit_test(test_stop_ends_at_rest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
