/* The motion manager: shipped config equals the defaults, engine switching at
 * safe points without joint jumps, fall -> safe fall -> get-up, limp, head
 * limits, odometry (kinematics, the toe or heel it stands on, the yaw gyro). The body tracks the targets perfectly here
 * (sensors.joint_angle = last targets) and the IMU is set by hand. */
#include "cb_test.h"

#include <math.h>
#include <string.h>

#include "cb/motion.h"

static struct cb_motion_params params, loaded; /* large: off the stack */
static struct cb_motion motion;

struct rig {
    struct cb_sensors s;
    struct cb_actuators a;
    struct cb_odometry o;
    struct cb_motion_status st;
    struct cb_motion_request req;
    cb_time_us now;
    float max_jump; /* rad, the largest change of any joint target in one cycle */
};

static void rig_init(struct rig *r)
{
    memset(r, 0, sizeof *r);
    cb_motion_default_params(&params);
    cb_motion_init(&motion, &params);
    r->req.type = CB_MOTION_STAND;
    memcpy(r->s.joint_angle, params.stand_pose, sizeof r->s.joint_angle);
    memcpy(r->a.position, params.stand_pose, sizeof r->a.position);
}

static void run(struct rig *r, int cycles)
{
    for (int i = 0; i < cycles; i++) {
        float before[CB_JOINT_COUNT];
        memcpy(before, r->a.position, sizeof before);
        r->now += 10000;
        cb_motion_step(&motion, &params, &r->req, &r->s, r->now, &r->a, &r->o, &r->st);
        for (int j = 0; j < CB_JOINT_COUNT; j++) {
            float d = fabsf(r->a.position[j] - before[j]);
            if (d > r->max_jump)
                r->max_jump = d;
        }
        memcpy(r->s.joint_angle, r->a.position, sizeof r->s.joint_angle);
    }
}

static void test_shipped_motion_and_walk_config_equal_the_defaults(void **state)
{
    (void)state;
    struct cb_config_error err;
    char msg[400];
    cb_motion_default_params(&params);
    cb_motion_default_params(&loaded);
    if (cb_config_load_file("config/motion.ini", &cb_motion_param_table, &loaded, &err) != 0 ||
        cb_config_load_file("config/walk.ini", &cb_walk_param_table, &loaded.walk, &err) != 0 ||
        cb_motion_load_motions("config/motions", &loaded, &err) != 0) {
        print_error("%s\n", cb_config_error_format(&err, msg, sizeof msg));
        fail();
    }
    assert_memory_equal(&loaded, &params, sizeof params);
}

static void test_walk_request_starts_the_walk_without_jumps(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.type = CB_MOTION_WALK;
    r.req.walk.vx = 1.0f;
    run(&r, 60); /* the blend (0.3 s) and the start of the gait ramp */
    float start = r.max_jump;
    r.max_jump = 0.0f;
    run(&r, 240);
    assert_int_equal(r.st.active, CB_MOTION_WALK);
    assert_int_equal(motion.engine, CB_ENGINE_CPG);
    /* No target moves faster in the switch than the walk's own fastest (a
     * jump would); the shipped gait changes its targets by up to ~0.17 rad a cycle. */
    assert_true(start <= r.max_jump + 1e-3f);
    assert_true(start < 0.2f);
}

/* Walk -> kick goes through the stand: the walk ramps down, the stand is
 * reached, the kick plays and reports done, then the robot stands. */
static void test_kick_waits_for_the_walk_to_stop_and_the_stand(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.type = CB_MOTION_WALK;
    r.req.walk.vx = 1.0f;
    run(&r, 300);
    /* The walk's own fastest change of a target per cycle bounds the stop and
     * the switches below, with the kick's steepest key frame (see the end). */
    float gait = r.max_jump;
    r.max_jump = 0.0f;
    r.req.type = CB_MOTION_KICK;
    r.req.kick_leg = CB_FOOT_LEFT;
    run(&r, 10);
    assert_int_equal(motion.engine, CB_ENGINE_CPG); /* still stopping */
    int seen_stand = 0, seen_kick = 0, steps = 0;
    while (!r.st.done && steps++ < 2000) {
        run(&r, 1);
        seen_stand |= motion.engine == CB_ENGINE_STAND && !seen_kick;
        seen_kick |= r.st.active == CB_MOTION_KICK;
    }
    assert_true(seen_stand);
    assert_true(seen_kick);
    assert_int_equal(r.st.done, 1);
    assert_int_equal(motion.engine, CB_ENGINE_STAND);
    /* No target moves faster than the steepest key frame asks: the smooth
     * blend's peak rate is 1.5 x (change / duration), here the kick swing
     * (the ankle, 82 deg in 0.12 s: ~0.18 rad a cycle); a jump at a switch
     * would be far larger. */
    const struct cb_keyframe_motion *k = &params.motions[CB_SPECIAL_KICK_LEFT];
    float steepest = 0.0f;
    for (int f = 1; f < k->n_frames; f++)
        for (int j = 0; j < CB_JOINT_COUNT; j++) {
            float rate = 1.5f * fabsf(k->frames[f].angle[j] - k->frames[f - 1].angle[j]) / k->frames[f].duration * 0.01f;
            steepest = rate > steepest ? rate : steepest;
        }
    assert_true(steepest > 0.1f);
    assert_true(r.max_jump < (gait > steepest ? gait : steepest) + 0.01f);
}

static void test_limp_drops_stiffness_at_once(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.type = CB_MOTION_WALK;
    run(&r, 50);
    r.req.type = CB_MOTION_LIMP;
    run(&r, 1);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        assert_near(r.a.stiffness[j], 0, 0);
}

/* Tipping forward fast: safe fall (low stiffness); lying still on the front:
 * the front get-up; upright again: stand. */
static void test_fall_runs_safe_fall_then_the_matching_get_up(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.type = CB_MOTION_WALK;
    run(&r, 100);
    r.s.torso_angle[1] = 0.6f;
    r.s.gyro[1] = 2.0f;
    run(&r, 1);
    assert_int_equal(motion.engine, CB_ENGINE_SAFE_FALL);
    assert_near(r.a.stiffness[CB_L_KNEE_PITCH], params.fall.safe_stiffness, 1e-6);
    r.s.torso_angle[1] = 1.5f; /* lying on the front */
    r.s.gyro[1] = 0.0f;
    run(&r, 10);
    assert_int_equal(r.st.fallen, 1);
    run(&r, 60);
    assert_int_equal(motion.engine, CB_ENGINE_KEYFRAME);
    assert_int_equal(motion.special, CB_SPECIAL_GETUP_FRONT);
    r.s.torso_angle[1] = 0.0f; /* it worked */
    r.req.type = CB_MOTION_STAND;
    run(&r, 1000);
    assert_int_equal(motion.engine, CB_ENGINE_STAND);
    assert_int_equal(r.st.fallen, 0);
}

static void test_lying_on_the_back_picks_the_back_get_up(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.s.torso_angle[1] = -1.5f;
    run(&r, 100);
    assert_int_equal(motion.engine, CB_ENGINE_KEYFRAME);
    assert_int_equal(motion.special, CB_SPECIAL_GETUP_BACK);
}

/* Runs until the back get-up has been under way for s seconds. */
static void run_into_back_getup(struct rig *r, float s)
{
    int guard = 0;
    while (!(motion.engine == CB_ENGINE_KEYFRAME && motion.special == CB_SPECIAL_GETUP_BACK) && guard++ < 1000)
        run(r, 1);
    run(r, (int)lroundf(s * 100.0f));
}

/* Still on the back when the roll should be over (the shipped
 * roll_check_frame 4 begins 1.6 s in): abandoned at once for the safe fall,
 * and the next try rolls to the other side. */
static void test_back_getup_left_on_the_back_starts_over_mirrored(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.s.torso_angle[1] = -1.5f;
    run_into_back_getup(&r, 1.5f);
    assert_int_equal(motion.engine, CB_ENGINE_KEYFRAME);
    assert_int_equal(motion.keyframe.mirror, 0);
    run(&r, 20);
    assert_int_equal(motion.engine, CB_ENGINE_SAFE_FALL);
    run_into_back_getup(&r, 0.1f);
    assert_int_equal(motion.keyframe.mirror, 1);
}

/* On the front after the roll: the get-up plays on to its end. */
static void test_back_getup_that_rolled_over_plays_on(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.s.torso_angle[1] = -1.5f;
    run_into_back_getup(&r, 1.2f);
    r.s.torso_angle[1] = 1.4f;
    run(&r, 100);
    assert_int_equal(motion.engine, CB_ENGINE_KEYFRAME);
    assert_int_equal(motion.special, CB_SPECIAL_GETUP_BACK);
    assert_true(motion.keyframe.frame > params.fall.roll_check_frame);
}

/* Walking forward with perfect tracking: the odometry moves forward, not sideways. */
static void test_forward_walk_odometry_moves_forward(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.type = CB_MOTION_WALK;
    r.req.walk.vx = 1.0f;
    run(&r, 500);
    assert_true(r.o.pose.x > 0.3f);
    assert_true(fabsf(r.o.pose.y) < 0.2f * r.o.pose.x);
    assert_true(fabsf(r.o.pose.theta) < 0.2f);
}

/* Without the yaw gyro the legs' kinematics turn the odometry. */
static void test_turn_command_turns_the_kinematic_odometry(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    params.odometry_gyro_yaw = 0.0f;
    r.req.type = CB_MOTION_WALK;
    r.req.walk.vturn = 1.0f;
    run(&r, 150);
    assert_true(r.o.pose.theta > 0.3f); /* counter-clockwise, well before it could wrap */
}

/* Standing still, the yaw gyro alone turns the odometry: 0.5 rad/s for 2 s
 * is 1 rad; with the torso pitched 0.3 rad the heading turns 1 / cos 0.3 times
 * as fast (the gyro's z leans with the torso). */
static void test_yaw_gyro_turns_the_odometry(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    run(&r, 10);
    float t0 = r.o.pose.theta;
    r.s.gyro[2] = 0.5f;
    run(&r, 200);
    assert_near(r.o.pose.theta - t0, 1.0, 1e-3);
    r.s.torso_angle[1] = 0.3f;
    run(&r, 1); /* the tilt changes: the legs' toe point moves, the heading does not care */
    float t1 = r.o.pose.theta;
    run(&r, 100);
    assert_near(r.o.pose.theta - t1, 0.5 / cos(0.3), 1e-3);
}

/* Runs until the engine runs, at most limit cycles. */
static void run_until_engine(struct rig *r, int engine, int limit)
{
    for (int guard = 0; motion.engine != engine && guard < limit; guard++)
        run(r, 1);
}

/* Runs n cycles with the gyro reading (x, y, z) rad/s. */
static void spin(struct rig *r, float x, float y, float z, int n)
{
    r->s.gyro[0] = x;
    r->s.gyro[1] = y;
    r->s.gyro[2] = z;
    run(r, n);
    r->s.gyro[0] = r->s.gyro[1] = r->s.gyro[2] = 0.0f;
}

/* A fall onto the front (pi/2 about the torso's y in 0.5 s), a turn of
 * 0.8 rad about the vertical while lying (the torso's -x points up then),
 * and the get-up back (-pi/2 about y): the odometry's heading turns by the
 * 0.8 rad, which the legs, off the ground, cannot see. */
static void test_turn_while_fallen_turns_the_odometry(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    run(&r, 10);
    float t0 = r.o.pose.theta;
    for (int i = 1; i <= 50; i++) {
        r.s.torso_angle[1] = 0.5f * (float)CB_PI * (float)i / 50.0f;
        spin(&r, 0.0f, (float)CB_PI, 0.0f, 1);
    }
    spin(&r, -0.8f, 0.0f, 0.0f, 100);
    run(&r, 300);
    assert_int_equal(r.st.fallen, 1);
    assert_near(r.o.pose.theta, t0, 1e-6); /* nothing while off the feet */
    float x0 = r.o.pose.x, y0 = r.o.pose.y; /* the tipping before the safe fall has moved it */
    run_until_engine(&r, CB_ENGINE_KEYFRAME, 1000);
    for (int i = 49; i >= 0; i--) {
        r.s.torso_angle[1] = 0.5f * (float)CB_PI * (float)i / 50.0f;
        spin(&r, 0.0f, -(float)CB_PI, 0.0f, 1);
    }
    run_until_engine(&r, CB_ENGINE_STAND, 3000);
    run(&r, 10);
    assert_int_equal(r.st.fallen, 0);
    assert_near(cb_angle_diff(r.o.pose.theta, t0), 0.8, 0.01);
    assert_near(r.o.pose.x, x0, 0.01); /* standing up, the legs' chain starts afresh: no jump */
    assert_near(r.o.pose.y, y0, 0.01);
}

/* Without a yaw gyro a turn while fallen is not guessed at. */
static void test_turn_while_fallen_needs_the_yaw_gyro(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    params.odometry_gyro_yaw = 0.0f;
    run(&r, 10);
    float t0 = r.o.pose.theta;
    r.s.torso_angle[1] = 1.5f;
    spin(&r, -0.8f, 0.0f, 0.0f, 100);
    run(&r, 300);
    run_until_engine(&r, CB_ENGINE_KEYFRAME, 1000);
    r.s.torso_angle[1] = 0.0f;
    run_until_engine(&r, CB_ENGINE_STAND, 3000);
    run(&r, 10);
    assert_near(cb_angle_diff(r.o.pose.theta, t0), 0.0, 0.05);
}

/* The robot tips forward rigidly about its loaded left toe (joints still,
 * the board's pitch 0 -> 0.1 rad): the torso moves so the toe stays where it
 * was. */
static void test_tipping_about_the_toe_keeps_the_toe_still(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    params.odometry_gain[0] = 1.0f; /* the measurement itself */
    r.s.fsr[CB_FOOT_LEFT][CB_FSR_FRONT_LEFT] = 20.0f;
    run(&r, 10);
    struct cb_transform3 sole = cb_kin_foot_pose(&params.legs, r.s.joint_angle, CB_FOOT_LEFT);
    struct cb_vec3 toe = cb_transform3_apply(
        &sole, cb_vec3_make(params.legs.fsr[0][2 * CB_FSR_FRONT_LEFT], params.legs.fsr[0][2 * CB_FSR_FRONT_LEFT + 1], 0.0f));
    struct cb_pose2d before = r.o.pose;
    r.s.torso_angle[1] = 0.1f;
    run(&r, 1);
    /* where the toe is now: odometry pose, then the pitched torso */
    struct cb_mat3 pitch = cb_mat3_rot_y(0.1f);
    struct cb_vec3 t1 = cb_mat3_apply(&pitch, toe);
    struct cb_vec2 w0 = cb_pose2d_transform(before, cb_vec2_make(toe.x, toe.y));
    struct cb_vec2 w1 = cb_pose2d_transform(r.o.pose, cb_vec2_make(t1.x, t1.y));
    assert_near(w1.x, w0.x, 1e-5);
    assert_near(w1.y, w0.y, 1e-5);
    /* the torso went forward: the toe is ~0.3 m below it, 0.1 rad of pitch swings it back ~3 cm */
    assert_true(r.o.pose.x - before.x > 0.02f);
}

/* The shipped odometry uses the yaw gyro only on a body that has one. */
static void test_shipped_gyro_yaw_needs_a_three_axis_gyro(void **state)
{
    (void)state;
    static struct cb_body body;
    struct cb_config_error err;
    assert_int_equal(cb_body_load_file("config/nao_body.ini", &body, &err), 0);
    cb_motion_default_params(&params);
    assert_true(params.odometry_gyro_yaw == 0.0f || body.gyro_axes == 3);
}

/* With the model weight 1 on every axis the odometry is the CPG walk's own
 * executed-step rate: once the gait is at full amplitude (level 1 after the
 * 0.5 s ramp, v1 at v_max after 1 / accel = 0.5 s) 3 s of full forward
 * command add step_rate[0] * 3 s forward, nothing sideways, no turn. */
static void test_model_odometry_is_the_executed_step_rate(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    params.odometry_model[0] = params.odometry_model[1] = params.odometry_model[2] = 1.0f;
    r.req.type = CB_MOTION_WALK;
    r.req.walk.vx = 1.0f;
    run(&r, 200);
    assert_int_equal(motion.engine, CB_ENGINE_CPG);
    struct cb_pose2d before = r.o.pose;
    run(&r, 300);
    assert_near(r.o.pose.x - before.x, params.walk.cpg.step_rate[0] * 3.0f, 1e-3);
    assert_near(r.o.pose.y, before.y, 1e-6);
    assert_near(r.o.pose.theta, before.theta, 1e-6);
}

/* The head obeys the yaw-dependent pitch limit: at yaw 1.5 rad (86 deg) the
 * lowest pitch is about 11.6 deg, not 29.5. */
static void test_head_request_respects_the_shell(void **state)
{
    (void)state;
    struct rig r;
    rig_init(&r);
    r.req.head.mode = CB_HEAD_ANGLES;
    r.req.head.yaw = 1.5f;
    r.req.head.pitch = 0.5f;
    run(&r, 200);
    float lo, hi;
    cb_head_pitch_limits(1.5f, &lo, &hi);
    assert_near(r.a.position[CB_HEAD_YAW], 1.5, 1e-5);
    assert_true(r.a.position[CB_HEAD_PITCH] <= hi);
    assert_true(hi < CB_DEG2RAD(12.0f));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_motion_and_walk_config_equal_the_defaults),
        cmocka_unit_test(test_walk_request_starts_the_walk_without_jumps),
        cmocka_unit_test(test_kick_waits_for_the_walk_to_stop_and_the_stand),
        cmocka_unit_test(test_limp_drops_stiffness_at_once),
        cmocka_unit_test(test_fall_runs_safe_fall_then_the_matching_get_up),
        cmocka_unit_test(test_lying_on_the_back_picks_the_back_get_up),
        cmocka_unit_test(test_back_getup_left_on_the_back_starts_over_mirrored),
        cmocka_unit_test(test_back_getup_that_rolled_over_plays_on),
        cmocka_unit_test(test_forward_walk_odometry_moves_forward),
        cmocka_unit_test(test_turn_command_turns_the_kinematic_odometry),
        cmocka_unit_test(test_yaw_gyro_turns_the_odometry),
        cmocka_unit_test(test_turn_while_fallen_turns_the_odometry),
        cmocka_unit_test(test_turn_while_fallen_needs_the_yaw_gyro),
        cmocka_unit_test(test_tipping_about_the_toe_keeps_the_toe_still),
        cmocka_unit_test(test_shipped_gyro_yaw_needs_a_three_axis_gyro),
        cmocka_unit_test(test_model_odometry_is_the_executed_step_rate),
        cmocka_unit_test(test_head_request_respects_the_shell),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
