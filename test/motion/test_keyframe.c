/* The pose-file parser (format and errors with file:line) and the player. */
#include "cb_test.h"

#include <string.h>

#include "cb/keyframe.h"
#include "cb/motion.h"

static const char *const STAND = "0 0 80 11 -69 -29 0 0 -26 52 -26 0 0 0 -26 52 -26 0 80 -11 69 29";

static struct cb_keyframe_motion motion; /* large: off the stack */

static int parse(const char *text, struct cb_config_error *err)
{
    return cb_keyframe_parse_string(text, "t.pose", &motion, err);
}

static void expect_error(const char *text, int line, const char *needle)
{
    struct cb_config_error err;
    char msg[400];
    memset(&motion, 0x5a, sizeof motion);
    struct cb_keyframe_motion before = motion;
    assert_int_equal(parse(text, &err), -1);
    assert_memory_equal(&motion, &before, sizeof motion); /* untouched */
    assert_string_equal(err.file, "t.pose");
    assert_int_equal(err.line, line);
    cb_config_error_format(&err, msg, sizeof msg);
    if (!strstr(msg, needle)) {
        print_error("message '%s' lacks '%s'\n", msg, needle);
        fail();
    }
}

static void test_shipped_motions_parse(void **state)
{
    (void)state;
    struct cb_config_error err;
    char path[128], msg[400];
    for (int i = 0; i < CB_SPECIAL_NUM; i++) {
        snprintf(path, sizeof path, "config/motions/%s.pose", cb_motion_special_name(i));
        if (cb_keyframe_load_file(path, &motion, &err) != 0) {
            print_error("%s\n", cb_config_error_format(&err, msg, sizeof msg));
            fail();
        }
        assert_string_equal(motion.name, cb_motion_special_name(i));
        assert_true(motion.n_frames >= 3);
        assert_true(cb_keyframe_duration(&motion) < 10.0f); /* upright within 10 s */
    }
}

static void test_frame_holds_angles_in_radians_and_stiffness(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text, "cerberus-pose 1\nname x\nstiffness 0.5\nframe 0.25 %s ; comment\n", STAND);
    assert_int_equal(parse(text, NULL), 0);
    assert_int_equal(motion.n_frames, 1);
    assert_string_equal(motion.name, "x");
    assert_near(motion.frames[0].duration, 0.25, 1e-7);
    assert_near(motion.frames[0].angle[CB_L_KNEE_PITCH], 52 * CB_PI / 180, 1e-6);
    assert_near(motion.frames[0].stiffness[CB_HEAD_YAW], 0.5, 0);
}

static void test_missing_header_is_line_one(void **state)
{
    (void)state;
    expect_error("frame 1 0\n", 1, "cerberus-pose 1");
}

static void test_wrong_value_count_names_the_line(void **state)
{
    (void)state;
    expect_error("cerberus-pose 1\n\n# c\nframe 0.5 1 2 3\n", 4, "22 angles");
}

static void test_angle_outside_its_joint_range_is_rejected(void **state)
{
    (void)state;
    char text[512];
    /* LKneePitch 130 deg > 121.04 */
    snprintf(text, sizeof text, "cerberus-pose 1\nframe 0.5 0 0 80 11 -69 -29 0 0 -26 130 -26 0 0 0 -26 52 -26 0 80 -11 69 29\n");
    expect_error(text, 2, "LKneePitch");
}

static void test_bad_duration_is_rejected(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text, "cerberus-pose 1\nframe 0 %s\n", STAND);
    expect_error(text, 2, "duration");
    snprintf(text, sizeof text, "cerberus-pose 1\nframe abc %s\n", STAND);
    expect_error(text, 2, "duration");
}

static void test_unequal_hip_yaw_pitch_is_rejected(void **state)
{
    (void)state;
    expect_error("cerberus-pose 1\nframe 0.5 0 0 80 11 -69 -29 -10 0 -26 52 -26 0 0 0 -26 52 -26 0 80 -11 69 29\n", 2,
                 "one motor");
}

static void test_unknown_statement_and_bad_stiffness_are_rejected(void **state)
{
    (void)state;
    expect_error("cerberus-pose 1\njump 3\n", 2, "unknown statement");
    expect_error("cerberus-pose 1\nstiffness 1.5\n", 2, "stiffness");
}

static void test_no_frames_and_too_many_frames_are_rejected(void **state)
{
    (void)state;
    char text[4096];
    expect_error("cerberus-pose 1\nname empty\n", 2, "no frames");
    int n = snprintf(text, sizeof text, "cerberus-pose 1\n");
    for (int i = 0; i < CB_KEYFRAME_MAX_FRAMES + 1; i++)
        n += snprintf(text + n, sizeof text - (size_t)n, "frame 0.1 %s\n", STAND);
    expect_error(text, CB_KEYFRAME_MAX_FRAMES + 2, "too many frames");
}

static void test_missing_file_is_an_error(void **state)
{
    (void)state;
    struct cb_config_error err;
    assert_int_equal(cb_keyframe_load_file("config/motions/no_such.pose", &motion, &err), -1);
    assert_non_null(strstr(err.message, "cannot open"));
}

/* motion's player started from all joints at 0, 0.1 s steps. */
static void start_player(struct cb_keyframe_player *k, struct cb_sensors *s, struct cb_engine_input *in)
{
    float start[CB_JOINT_COUNT] = {0};
    memset(s, 0, sizeof *s);
    memset(in, 0, sizeof *in);
    in->sensors = s;
    in->dt = 0.1f;
    cb_keyframe_engine.init(k, &motion, start);
}

/* Half-way through a frame the smooth blend is at 0.5; after it, the frame's pose holds. */
static void test_player_interpolates_and_finishes(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text, "cerberus-pose 1\nframe 1.0 %s\n", STAND);
    assert_int_equal(parse(text, NULL), 0);
    struct cb_keyframe_player k;
    struct cb_sensors s;
    struct cb_engine_input in;
    struct cb_engine_output out;
    start_player(&k, &s, &in);
    for (int i = 0; i < 5; i++)
        cb_keyframe_engine.step(&k, &motion, &in, &out);
    assert_near(out.position[CB_L_KNEE_PITCH], 0.5 * 52 * CB_PI / 180, 1e-5);
    assert_false(cb_keyframe_engine.is_done(&k, &motion));
    for (int i = 0; i < 6; i++)
        cb_keyframe_engine.step(&k, &motion, &in, &out);
    assert_true(cb_keyframe_engine.is_done(&k, &motion));
    assert_near(out.position[CB_L_KNEE_PITCH], 52 * CB_PI / 180, 1e-6);
}

/* Left and right change places; rolls and yaws turn sign, pitches do not. */
static void test_mirror_swaps_the_sides_and_turns_rolls_and_yaws(void **state)
{
    (void)state;
    float a[CB_JOINT_COUNT], b[CB_JOINT_COUNT];
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        a[j] = 0.01f * (float)(j + 1);
    cb_keyframe_mirror(a, b);
    assert_near(b[CB_HEAD_YAW], -a[CB_HEAD_YAW], 0);
    assert_near(b[CB_HEAD_PITCH], a[CB_HEAD_PITCH], 0);
    assert_near(b[CB_L_SHOULDER_PITCH], a[CB_R_SHOULDER_PITCH], 0);
    assert_near(b[CB_R_SHOULDER_ROLL], -a[CB_L_SHOULDER_ROLL], 0);
    assert_near(b[CB_L_ELBOW_YAW], -a[CB_R_ELBOW_YAW], 0);
    assert_near(b[CB_L_HIP_YAW_PITCH], a[CB_R_HIP_YAW_PITCH], 0);
    assert_near(b[CB_R_HIP_ROLL], -a[CB_L_HIP_ROLL], 0);
    assert_near(b[CB_L_KNEE_PITCH], a[CB_R_KNEE_PITCH], 0);
    assert_near(b[CB_R_ANKLE_ROLL], -a[CB_L_ANKLE_ROLL], 0);
    cb_keyframe_mirror(b, b);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        assert_near(b[j], a[j], 0);
}

/* Every shipped pose, mirrored, is inside the joint ranges (they are symmetric). */
static void test_mirrored_shipped_motions_stay_in_range(void **state)
{
    (void)state;
    struct cb_config_error err;
    for (int i = 0; i < CB_SPECIAL_NUM; i++) {
        char path[128];
        snprintf(path, sizeof path, "config/motions/%s.pose", cb_motion_special_name(i));
        assert_int_equal(cb_keyframe_load_file(path, &motion, &err), 0);
        for (int f = 0; f < motion.n_frames; f++) {
            float m[CB_JOINT_COUNT];
            cb_keyframe_mirror(motion.frames[f].angle, m);
            for (int j = 0; j < CB_JOINT_COUNT; j++) {
                float lo, hi;
                cb_motion_joint_range(j, &lo, &hi);
                assert_true(m[j] >= lo - 0.01f && m[j] <= hi + 0.01f);
            }
        }
    }
}

/* A mirrored player reaches the mirrored frame: a left hip roll becomes the
 * right one, turned. */
static void test_mirrored_player_plays_the_other_side(void **state)
{
    (void)state;
    char text[512];
    snprintf(text, sizeof text, "cerberus-pose 1\nframe 0.1 %s\n", STAND);
    assert_int_equal(parse(text, NULL), 0);
    motion.frames[0].angle[CB_L_HIP_ROLL] = 0.2f;
    motion.frames[0].stiffness[CB_L_HIP_ROLL] = 0.5f;
    struct cb_keyframe_player k;
    struct cb_sensors s;
    struct cb_engine_input in;
    struct cb_engine_output out;
    start_player(&k, &s, &in);
    k.mirror = 1;
    cb_keyframe_engine.step(&k, &motion, &in, &out);
    assert_true(cb_keyframe_engine.is_done(&k, &motion));
    assert_near(out.position[CB_R_HIP_ROLL], -0.2, 1e-6);
    assert_near(out.stiffness[CB_R_HIP_ROLL], 0.5, 1e-6);
    assert_near(out.position[CB_L_HIP_ROLL], -motion.frames[0].angle[CB_R_HIP_ROLL], 1e-6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_motions_parse),
        cmocka_unit_test(test_frame_holds_angles_in_radians_and_stiffness),
        cmocka_unit_test(test_missing_header_is_line_one),
        cmocka_unit_test(test_wrong_value_count_names_the_line),
        cmocka_unit_test(test_angle_outside_its_joint_range_is_rejected),
        cmocka_unit_test(test_bad_duration_is_rejected),
        cmocka_unit_test(test_unequal_hip_yaw_pitch_is_rejected),
        cmocka_unit_test(test_unknown_statement_and_bad_stiffness_are_rejected),
        cmocka_unit_test(test_no_frames_and_too_many_frames_are_rejected),
        cmocka_unit_test(test_missing_file_is_an_error),
        cmocka_unit_test(test_player_interpolates_and_finishes),
        cmocka_unit_test(test_mirror_swaps_the_sides_and_turns_rolls_and_yaws),
        cmocka_unit_test(test_mirrored_shipped_motions_stay_in_range),
        cmocka_unit_test(test_mirrored_player_plays_the_other_side),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
