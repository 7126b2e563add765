/* cb_player: the shipped config, the wiring between cognition and motion,
 * team messages and game state. */
#include "cb_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cb/player.h"
#include "cb/sensors.h"

static struct cb_player player; /* large: keep it off the test's stack */
static struct cb_player other;

static void init_default(struct cb_player *p, int number)
{
    struct cb_player_config c;
    cb_player_default_config(&c);
    c.player.player_number = number;
    cb_player_init(p, &c, 1234);
}

static struct cb_image no_image(cb_time_us t)
{
    struct cb_image img;
    memset(&img, 0, sizeof img);
    img.stamp = t;
    return img;
}

static void test_shipped_config_equals_the_defaults(void **state)
{
    (void)state;
    struct cb_player_config loaded, defaults;
    struct cb_config_error err;
    char msg[512];
    cb_player_default_config(&defaults);
    cb_player_default_config(&loaded);
    if (cb_player_load_config("config", &loaded, &err) != 0) {
        print_error("%s\n", cb_config_error_format(&err, msg, sizeof msg));
        fail();
    }
    /* The shipped .ini files document the defaults: the two must never drift apart. */
    assert_memory_equal(&loaded.player, &defaults.player, sizeof defaults.player);
    assert_memory_equal(&loaded.camera, &defaults.camera, sizeof defaults.camera);
    assert_memory_equal(&loaded.vision, &defaults.vision, sizeof defaults.vision);
    assert_memory_equal(&loaded.world_model, &defaults.world_model, sizeof defaults.world_model);
    assert_memory_equal(&loaded.loc, &defaults.loc, sizeof defaults.loc);
    assert_memory_equal(&loaded.plan, &defaults.plan, sizeof defaults.plan);
    assert_memory_equal(&loaded.motion, &defaults.motion, sizeof defaults.motion);
    /* The body and the colour table have no defaults: they are the shipped files. */
    static struct cb_body body;
    static struct cb_colortable table;
    assert_int_equal(cb_body_load_file("config/nao_body.ini", &body, &err), 0);
    assert_memory_equal(&loaded.body, &body, sizeof body);
    assert_int_equal(cb_colortable_load_file("config/colortable.bin", &table, &err), 0);
    assert_int_equal(loaded.colortable_set, 1);
    assert_memory_equal(&loaded.colortable, &table, sizeof table);
    assert_int_equal(defaults.colortable_set, 0);
    assert_int_equal(defaults.body.n_links, 0);
}

static void test_cognition_computes_the_camera_matrix(void **state)
{
    (void)state;
    static struct cb_player_config c;
    static uint8_t pixels[320 * 240 * 2];
    struct cb_config_error err;
    struct cb_sensors s;
    cb_player_default_config(&c);
    assert_int_equal(cb_player_load_config("config", &c, &err), 0);
    cb_player_init(&player, &c, 1);
    assert_int_equal(player.vision.table_set, 1);
    memset(&s, 0, sizeof s);
    memcpy(s.joint_angle, c.motion.stand_pose, sizeof s.joint_angle);
    s.joint_angle[CB_HEAD_PITCH] = 0.3f;
    struct cb_image img = {pixels, 320, 240, 5000, 1};
    cb_player_cognition(&player, &img, &s, 5000);
    const struct cb_camera *cam = &player.robot.camera;
    assert_true(cam->valid);
    assert_int_equal(cam->stamp, 5000);
    assert_true(cam->camera_to_robot.trans.z > 0.40f && cam->camera_to_robot.trans.z < 0.55f);
    assert_near(cam->camera_to_robot.rot.m[2][0], -sinf(0.3f), 1e-3); /* looks 0.3 rad down */
    assert_int_equal(player.vision.frames_without_camera, 0);
    /* No frame: no camera matrix; the default config (no body): none either. */
    img.yuyv = NULL;
    cb_player_cognition(&player, &img, &s, 6000);
    assert_false(player.robot.camera.valid);
    init_default(&player, 1);
    img.yuyv = pixels;
    cb_player_cognition(&player, &img, &s, 7000);
    assert_false(player.robot.camera.valid);
    assert_int_equal(player.vision.frames_without_camera, 1);
}

static void write_file(const char *dir, const char *name, const char *text)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_bad_module_file_leaves_whole_config_unchanged(void **state)
{
    (void)state;
    const char *tmp = getenv("CB_TEST_TMP");
    char dir[300], cmd[1400];
    snprintf(dir, sizeof dir, "%s/test_player_config", tmp ? tmp : "/tmp");
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s' && cp config/*.ini '%s'/", dir, dir, dir);
    assert_int_equal(system(cmd), 0);
    /* player.ini is fine and changes a value; plan.ini, read later, is broken. */
    write_file(dir, "player.ini", "[player]\nnumber = 2\n");
    write_file(dir, "plan.ini", "[head]\nspeed = 99\n");
    struct cb_player_config c, before;
    struct cb_config_error err;
    cb_player_default_config(&c);
    before = c;
    assert_int_equal(cb_player_load_config(dir, &c, &err), -1);
    assert_memory_equal(&c, &before, sizeof c);
    assert_non_null(strstr(err.file, "plan.ini"));
    assert_int_equal(err.line, 2);
    assert_string_equal(err.key, "speed");
}

static void test_bad_colour_table_leaves_whole_config_unchanged(void **state)
{
    (void)state;
    const char *tmp = getenv("CB_TEST_TMP");
    char dir[300], cmd[1400];
    snprintf(dir, sizeof dir, "%s/test_player_table", tmp ? tmp : "/tmp");
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s' && cp -r config/. '%s'/", dir, dir, dir);
    assert_int_equal(system(cmd), 0);
    write_file(dir, "player.ini", "[player]\nnumber = 3\n");
    write_file(dir, "colortable.bin", "CBCT"); /* truncated */
    static struct cb_player_config c, before;
    struct cb_config_error err;
    cb_player_default_config(&c);
    before = c;
    assert_int_equal(cb_player_load_config(dir, &c, &err), -1);
    assert_memory_equal(&c, &before, sizeof c);
    assert_non_null(strstr(err.file, "colortable.bin"));
}

static void test_motion_holds_the_stand_pose(void **state)
{
    (void)state;
    struct cb_sensors s;
    struct cb_actuators a;
    memset(&s, 0, sizeof s);
    init_default(&player, 1);
    cb_player_motion(&player, &s, 10000, &a);
    assert_int_equal(a.stamp, 10000);
    assert_near(a.position[CB_L_KNEE_PITCH], player.config.motion.stand_pose[CB_L_KNEE_PITCH], 0);
    assert_near(a.stiffness[CB_L_KNEE_PITCH], 0.8, 1e-6);
    assert_int_equal(player.robot.motion_status.active, CB_MOTION_STAND);
}

static void test_finished_game_makes_motion_limp(void **state)
{
    (void)state;
    struct cb_sensors s;
    struct cb_actuators a;
    struct cb_game g;
    memset(&s, 0, sizeof s);
    memset(&g, 0, sizeof g);
    init_default(&player, 1);
    g.state = CB_GAME_FINISHED;
    cb_player_game_in(&player, &g, 5000);
    struct cb_image img = no_image(6000);
    cb_player_cognition(&player, &img, &s, 6000);
    assert_int_equal(player.robot.motion_request.type, CB_MOTION_LIMP);
    cb_player_motion(&player, &s, 10000, &a);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        assert_near(a.stiffness[j], 0, 0);
}

static void test_team_colour_picks_the_attacked_goal(void **state)
{
    (void)state;
    struct cb_game g;
    memset(&g, 0, sizeof g);
    init_default(&player, 1);
    g.team_color = CB_TEAM_RED; /* red defends yellow: attacks blue */
    cb_player_game_in(&player, &g, 100);
    assert_int_equal(player.loc.opponent_goal_yellow, 0);
    g.team_color = CB_TEAM_BLUE;
    cb_player_game_in(&player, &g, 200);
    assert_int_equal(player.loc.opponent_goal_yellow, 1);
}

static void test_fall_reaches_cognition_and_teammates(void **state)
{
    (void)state;
    struct cb_sensors s;
    struct cb_actuators a;
    struct cb_team_message msg;
    memset(&s, 0, sizeof s);
    init_default(&player, 2);
    s.torso_angle[1] = 1.4f; /* lying on the front */
    cb_player_motion(&player, &s, 10000, &a);
    assert_int_equal(player.exchange.status.fallen, 1);
    cb_player_team_out(&player, 20000, &msg);
    assert_int_equal(msg.fallen, 1);
    assert_int_equal(msg.player_number, 2);
    assert_int_equal(msg.team_number, 1);
}

static void test_cognition_consumes_motion_odometry(void **state)
{
    (void)state;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    init_default(&player, 1);
    struct cb_image img = no_image(0);
    cb_player_cognition(&player, &img, &s, 0);
    /* Motion reports 0.3 m forward and a quarter turn since start. */
    player.exchange.odometry.pose = cb_pose2d_make(0.3f, 0.0f, CB_PI / 2.0f);
    img = no_image(66666);
    cb_player_cognition(&player, &img, &s, 66666);
    /* Start pose (-1, 0, 0) from config/loc.ini: now at (-0.7, 0), turned by
     * the quarter turn times loc.ini's odo_rot_gain 0.85. */
    assert_near(player.robot.pose.pose.x, -0.7, 1e-5);
    assert_near(player.robot.pose.pose.y, 0.0, 1e-5);
    assert_near(player.robot.pose.pose.theta, 0.85 * CB_PI / 2.0, 1e-5);
    assert_null(player.robot.image.yuyv);
}

static struct cb_team_message mate_message(int team, int number)
{
    struct cb_team_message m;
    memset(&m, 0, sizeof m);
    m.team_number = team;
    m.player_number = number;
    m.pose = cb_pose2d_make(1, 2, 0.5f);
    return m;
}

static void test_team_messages_from_others_and_self_are_dropped(void **state)
{
    (void)state;
    init_default(&player, 1);
    struct cb_team_message m = mate_message(2, 2);
    assert_int_equal(cb_player_team_in(&player, &m, 100), -1);   /* other team */
    m = mate_message(1, 1);
    assert_int_equal(cb_player_team_in(&player, &m, 100), -1);   /* myself */
    m = mate_message(1, CB_MAX_TEAM + 1);
    assert_int_equal(cb_player_team_in(&player, &m, 100), -1);   /* no such player */
    m = mate_message(1, 0);
    assert_int_equal(cb_player_team_in(&player, &m, 100), -1);
    assert_int_equal(player.robot.team.messages_dropped, 4);
    m = mate_message(1, 2);
    assert_int_equal(cb_player_team_in(&player, &m, 100), 0);
    assert_int_equal(player.robot.team.messages_received, 1);
    assert_int_equal(player.robot.team.mates[1].active, 1);
    assert_near(player.robot.team.mates[1].last.pose.y, 2, 0);
}

static void test_silent_teammate_drops_out_after_timeout(void **state)
{
    (void)state;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    init_default(&player, 1);
    struct cb_team_message m = mate_message(1, 3);
    cb_player_team_in(&player, &m, 1000000);
    struct cb_image img = no_image(2800000);
    cb_player_cognition(&player, &img, &s, 2800000); /* 1.8 s later: still there */
    assert_int_equal(player.robot.team.mates[2].active, 1);
    img = no_image(2900000);
    cb_player_cognition(&player, &img, &s, 2900000); /* 1.9 s, beyond the 1.85 s timeout: gone */
    assert_int_equal(player.robot.team.mates[2].active, 0);
}

static void test_return_packet_names_this_robot(void **state)
{
    (void)state;
    init_default(&player, 2);
    uint8_t b[CB_GC_RETURN_SIZE];
    int team = -1, number = -1;
    uint32_t msg = 99;
    assert_int_equal(cb_player_gc_return_out(&player, 1000000, b), CB_GC_RETURN_SIZE);
    assert_int_equal(cb_gc_parse_return(b, sizeof b, &team, &number, &msg), CB_GC_OK);
    assert_int_equal(team, player.robot.team_number);
    assert_int_equal(number, 2);
    assert_int_equal(msg, CB_GC_ALIVE);
    assert_int_equal(cb_player_gc_return_out(&player, 1500000, b), 0);
    cb_player_chest_button(&player, 1600000); /* no GameController heard: penalised at once */
    assert_int_equal(player.robot.game.penalized, 1);
    assert_int_equal(cb_player_gc_return_out(&player, 1610000, b), CB_GC_RETURN_SIZE);
    assert_int_equal(cb_gc_parse_return(b, sizeof b, &team, &number, &msg), CB_GC_OK);
    assert_int_equal(msg, CB_GC_MAN_PENALISE);
}

static void test_chest_button_press_penalises_once(void **state)
{
    (void)state;
    struct cb_sensors s;
    memset(&s, 0, sizeof s);
    init_default(&player, 1);
    s.chest_button = 1;
    for (int i = 0; i < 5; i++) { /* held over five frames: one press */
        struct cb_image img = no_image(100000 * (i + 1));
        cb_player_cognition(&player, &img, &s, 100000 * (i + 1));
    }
    assert_int_equal(player.robot.game.penalized, 1);
    s.chest_button = 0;
    struct cb_image img = no_image(700000);
    cb_player_cognition(&player, &img, &s, 700000);
    s.chest_button = 1;
    img = no_image(800000);
    cb_player_cognition(&player, &img, &s, 800000);
    assert_int_equal(player.robot.game.penalized, 0); /* the second press */
}

static void test_two_players_share_no_state(void **state)
{
    (void)state;
    struct cb_sensors s;
    struct cb_actuators a;
    memset(&s, 0, sizeof s);
    init_default(&player, 1);
    init_default(&other, 2);
    s.torso_angle[0] = 1.5f;
    cb_player_motion(&player, &s, 10000, &a);
    assert_int_equal(player.exchange.status.fallen, 1);
    assert_int_equal(other.exchange.status.fallen, 0);
    assert_int_equal(other.motion_cycles, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_config_equals_the_defaults),
        cmocka_unit_test(test_bad_module_file_leaves_whole_config_unchanged),
        cmocka_unit_test(test_bad_colour_table_leaves_whole_config_unchanged),
        cmocka_unit_test(test_cognition_computes_the_camera_matrix),
        cmocka_unit_test(test_motion_holds_the_stand_pose),
        cmocka_unit_test(test_finished_game_makes_motion_limp),
        cmocka_unit_test(test_team_colour_picks_the_attacked_goal),
        cmocka_unit_test(test_fall_reaches_cognition_and_teammates),
        cmocka_unit_test(test_cognition_consumes_motion_odometry),
        cmocka_unit_test(test_team_messages_from_others_and_self_are_dropped),
        cmocka_unit_test(test_silent_teammate_drops_out_after_timeout),
        cmocka_unit_test(test_return_packet_names_this_robot),
        cmocka_unit_test(test_chest_button_press_penalises_once),
        cmocka_unit_test(test_two_players_share_no_state),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
