/* The ODE simulator: the model against the body config, joint limits, FSRs,
 * the scenarios and the deterministic log. Short runs only. */
#include "cb_test.h"

#include <stdlib.h>
#include <string.h>

#include "sim.h"
#include "sim_test_world.h"
#include "sim_run.h"

static struct sim_world world; /* large: off the stack */
static struct cb_body body;
static struct cb_player_config config;

static void make_world_armature(int n_robots, uint64_t seed, double armature_cap)
{
    struct sim_params p;
    sim_default_params(&p);
    p.armature_cap = armature_cap;
    sim_test_world_create(&world, &body, &config, &p, n_robots, seed);
}

static void make_world(int n_robots, uint64_t seed)
{
    make_world_armature(n_robots, seed, 0.0);
}

static void run_cycles(int n)
{
    for (int i = 0; i < n; i++)
        sim_world_cycle(&world);
}

static void test_model_matches_body(void **state)
{
    (void)state;
    make_world(1, 1);
    assert_near(sim_robot_mass(&world, 0), cb_body_total_mass(&body), 1e-6);
    sim_robot_place(&world, 0, 0.5, 0.0, 0.0, config.motion.stand_pose, 0.0);
    /* Placing sets the hinge angles: the model's joints read the pose back. */
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        assert_near(sim_robot_joint(&world, 0, j), config.motion.stand_pose[j], 1e-4);
    run_cycles(100);
    /* The servos hold the pose under gravity (stiffness 0.8). */
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        if (fabs(sim_robot_joint(&world, 0, j) - config.motion.stand_pose[j]) > 0.05) {
            print_error("%s at %g, commanded %g\n", cb_joint_name(j), sim_robot_joint(&world, 0, j),
                        config.motion.stand_pose[j]);
            fail();
        }
    /* The coupled hip: RHipYawPitch reads what LHipYawPitch does. */
    const struct cb_sensors *s = &world.robots[0].sensors;
    assert_near(s->joint_angle[CB_R_HIP_YAW_PITCH], s->joint_angle[CB_L_HIP_YAW_PITCH], 1e-6);
    /* Standing still: gravity on the accelerometer's z, no rotation. */
    assert_near(s->accel[2], 9.81, 1.0); /* the solver leaves some jitter in a standing torso */
    assert_near(s->gyro[0], 0.0, 0.3); /* solver jitter, see accel */
    assert_near(s->gyro[2], 0.0, 0.3); /* nao_body.ini gyro_axes 3 (the V6 gyro): no yaw, solver jitter */
    sim_world_destroy(&world);
}

/* Joint stops: limp joints pushed by external torques (10 % of stall) stop at
 * their configured ranges: within 0.1 rad once resting on the stop (a limp head rocks on its yaw stop by about 0.07 rad: known), within
 * 0.35 rad during the impact (a light link hits the stop at speed). */
static void test_joint_limits_enforced(void **state)
{
    (void)state;
    const int joints[] = {CB_L_KNEE_PITCH, CB_L_ELBOW_ROLL, CB_HEAD_YAW};
    for (int dir = -1; dir <= 1; dir += 2) {
        make_world(1, 1);
        float zero[CB_JOINT_COUNT] = {0};
        /* Hung in the air by the torso, so that no limb meets the carpet. */
        sim_robot_place(&world, 0, 0.0, 0.0, 0.0, zero, 1.0);
        struct sim_robot *rb = &world.robots[0];
        dJointID hang = dJointCreateFixed(world.world, 0);
        dJointAttach(hang, rb->body[0], 0);
        dJointSetFixed(hang);
        rb->override_on = 1;
        memcpy(rb->override_pos, zero, sizeof zero);
        rb->override_stiffness = 0.0f;
        double lo[CB_JOINT_COUNT], hi[CB_JOINT_COUNT];
        for (int j = 0; j < CB_JOINT_COUNT; j++) {
            lo[j] = 1e9;
            hi[j] = -1e9;
        }
        double last_lo[CB_JOINT_COUNT], last_hi[CB_JOINT_COUNT];
        for (int c = 0; c < 150; c++) {
            if (c == 120)
                for (int j = 0; j < CB_JOINT_COUNT; j++) {
                    last_lo[j] = 1e9;
                    last_hi[j] = -1e9;
                }
            for (size_t k = 0; k < sizeof joints / sizeof joints[0]; k++)
                sim_robot_add_joint_torque(&world, 0, joints[k],
                                           dir * 0.1 * body.links[body.joint_link[joints[k]]].max_torque);
            sim_world_cycle(&world);
            for (int j = 0; j < CB_JOINT_COUNT; j++) {
                double a = sim_robot_joint(&world, 0, j);
                lo[j] = a < lo[j] ? a : lo[j];
                hi[j] = a > hi[j] ? a : hi[j];
                if (c >= 120) {
                    last_lo[j] = a < last_lo[j] ? a : last_lo[j];
                    last_hi[j] = a > last_hi[j] ? a : last_hi[j];
                }
            }
        }
        for (int j = 0; j < CB_JOINT_COUNT; j++) {
            const struct cb_body_link *l = &body.links[body.joint_link[j]];
            if (lo[j] < l->min_angle - 0.35 || hi[j] > l->max_angle + 0.35 || last_lo[j] < l->min_angle - 0.1 ||
                last_hi[j] > l->max_angle + 0.1) {
                print_error("%s left [%g, %g]: seen %g .. %g, at rest %g .. %g\n", cb_joint_name(j), l->min_angle,
                            l->max_angle, lo[j], hi[j], last_lo[j], last_hi[j]);
                fail();
            }
        }
        /* The pushed joints reached their stop. */
        for (size_t k = 0; k < sizeof joints / sizeof joints[0]; k++) {
            const struct cb_body_link *l = &body.links[body.joint_link[joints[k]]];
            if (dir > 0)
                assert_near(hi[joints[k]], l->max_angle, 0.35);
            else
                assert_near(lo[joints[k]], l->min_angle, 0.35);
        }
        sim_world_destroy(&world);
    }
}

/* Standing still, the FSRs carry the robot's weight (within 3 %). */
static void test_fsr_sum_is_the_weight(void **state)
{
    (void)state;
    make_world(1, 7);
    sim_robot_place(&world, 0, 0.5, 0.0, 0.0, config.motion.stand_pose, 0.0);
    run_cycles(200);
    double sum = 0, feet[2] = {0};
    for (int c = 0; c < 50; c++) {
        sim_world_cycle(&world);
        for (int f = 0; f < 2; f++)
            for (int k = 0; k < CB_FSR_PER_FOOT; k++) {
                float v = world.robots[0].sensors.fsr[f][k];
                assert_true(v >= 0.0f && v <= body.fsr_max);
                sum += v / 50;
                feet[f] += v / 50;
            }
    }
    double weight = cb_body_total_mass(&body) * 9.81;
    assert_near(sum, weight, 0.03 * weight);
    /* A symmetric stance loads both feet about equally. */
    assert_near(feet[0], feet[1], 0.2 * weight / 2);
    sim_world_destroy(&world);
}

/* The armature adds inertia about the joint axis only: mass unchanged, the
 * neck's (HeadYaw, z axis) Izz grows by the cap, its Ixx does not; the robot
 * still holds the stand pose. */
static void test_armature(void **state)
{
    (void)state;
    dMass plain, arm;
    int neck;
    make_world(1, 1);
    neck = body.joint_link[CB_HEAD_YAW];
    dBodyGetMass(world.robots[0].body[neck], &plain);
    sim_world_destroy(&world);
    make_world_armature(1, 1, 0.001);
    dBodyGetMass(world.robots[0].body[neck], &arm);
    assert_near(sim_robot_mass(&world, 0), cb_body_total_mass(&body), 1e-6);
    assert_near(arm.I[10], plain.I[10] + 0.001, 1e-9); /* zz */
    assert_near(arm.I[0], plain.I[0], 1e-12);          /* xx */
    sim_robot_place(&world, 0, 0.5, 0.0, 0.0, config.motion.stand_pose, 0.0);
    run_cycles(100);
    assert_true(sim_robot_tilt(&world, 0) < 0.1);
    sim_world_destroy(&world);
}

/* A parked robot hangs where it was put, its soles reading nothing; let go,
 * it drops onto the carpet. */
static void test_parked_robot_hangs_still_until_let_go(void **state)
{
    (void)state;
    make_world(1, 3);
    sim_robot_place(&world, 0, 0.5, 0.0, 0.0, config.motion.stand_pose, 0.2);
    sim_robot_park(&world, 0, 1);
    double z0 = dBodyGetPosition(world.robots[0].body[0])[2];
    run_cycles(100);
    assert_true(dBodyGetPosition(world.robots[0].body[0])[2] == z0);
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < CB_FSR_PER_FOOT; k++)
            assert_true(world.robots[0].sensors.fsr[f][k] == 0.0f);
    sim_robot_park(&world, 0, 0);
    run_cycles(50);
    assert_true(dBodyGetPosition(world.robots[0].body[0])[2] < z0 - 0.15);
    sim_world_destroy(&world);
}

static void test_ball_rolls_and_stops(void **state)
{
    (void)state;
    make_world(0, 1);
    dBodySetLinearVel(world.ball, 1.0, 0.0, 0.0);
    dBodySetAngularVel(world.ball, 0.0, 1.0 / cb_field_2008.ball_radius, 0.0);
    run_cycles(1000);
    const dReal *p = dBodyGetPosition(world.ball), *v = dBodyGetLinearVel(world.ball);
    assert_true(fabs(v[0]) < 0.01);
    /* Stops on the carpet after a few metres, not at the border. */
    assert_true(p[0] > 0.5 && p[0] < 3.0);
    assert_near(p[2], cb_field_2008.ball_radius, 0.002);
    sim_world_destroy(&world);
}

static void run(int scenario, int robots, double duration, const char *log, uint64_t seed,
                struct sim_run_result *r)
{
    struct sim_run_args a;
    char err[400];
    sim_run_default_args(&a);
    a.scenario = scenario;
    a.robots = robots;
    a.duration = duration;
    a.log = log;
    a.seed = seed;
    if (sim_run(&a, r, NULL, err, sizeof err) != 0) {
        print_error("%s\n", err);
        fail();
    }
}

static void test_stand_six_robots(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_STAND, 6, 4.0, NULL, 1, &r);
    assert_int_equal(r.robots, 6);
    assert_int_equal(r.falls, 0);
    assert_near(r.fsr_ratio_min, 1.0, 0.03);
    assert_near(r.fsr_ratio_max, 1.0, 0.03);
    assert_int_equal(r.contacts_dropped, 0);
}

static void test_drop_falls(void **state)
{
    (void)state;
    struct sim_run_result r;
    run(SIM_SCENARIO_DROP, 0, 3.0, NULL, 1, &r);
    assert_int_equal(r.falls, 1);
    assert_true(r.max_tilt[0] > 1.2);
}

static void test_push_small_stands_large_falls(void **state)
{
    (void)state;
    struct sim_run_args a;
    struct sim_run_result r;
    char err[400];
    sim_run_default_args(&a);
    a.scenario = SIM_SCENARIO_PUSH;
    a.duration = 4.0;
    a.impulses[0] = 0.5;
    a.impulses[1] = 4.0;
    a.n_impulses = 2;
    assert_int_equal(sim_run(&a, &r, NULL, err, sizeof err), 0);
    assert_int_equal(r.fallen[0], 0);
    assert_int_equal(r.fallen[1], 1);
    assert_int_equal(r.falls, 1);
}

static long read_file(const char *path, unsigned char **out)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    *out = malloc((size_t)n + 1);
    assert_non_null(*out);
    assert_int_equal(fread(*out, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return n;
}

/* Same seed and arguments: byte-identical logs; another seed: another log. */
static void test_log_is_deterministic(void **state)
{
    (void)state;
    const char *tmp = getenv("CB_TEST_TMP") ? getenv("CB_TEST_TMP") : "/tmp";
    char p1[300], p2[300], p3[300];
    struct sim_run_result r;
    unsigned char *a, *b, *c;
    snprintf(p1, sizeof p1, "%s/sim_det_1.lcm", tmp);
    snprintf(p2, sizeof p2, "%s/sim_det_2.lcm", tmp);
    snprintf(p3, sizeof p3, "%s/sim_det_3.lcm", tmp);
    run(SIM_SCENARIO_STAND, 2, 1.0, p1, 5, &r);
    assert_true(r.log_events > 100);
    run(SIM_SCENARIO_STAND, 2, 1.0, p2, 5, &r);
    run(SIM_SCENARIO_STAND, 2, 1.0, p3, 6, &r);
    long na = read_file(p1, &a), nb = read_file(p2, &b), nc = read_file(p3, &c);
    assert_true(na > 10000);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, (size_t)na);
    assert_true(na != nc || memcmp(a, c, (size_t)na) != 0);
    free(a);
    free(b);
    free(c);
    remove(p1);
    remove(p2);
    remove(p3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model_matches_body),
        cmocka_unit_test(test_joint_limits_enforced),
        cmocka_unit_test(test_fsr_sum_is_the_weight),
        cmocka_unit_test(test_armature),
        cmocka_unit_test(test_parked_robot_hangs_still_until_let_go),
        cmocka_unit_test(test_ball_rolls_and_stops),
        cmocka_unit_test(test_stand_six_robots),
        cmocka_unit_test(test_drop_falls),
        cmocka_unit_test(test_push_small_stands_large_falls),
        cmocka_unit_test(test_log_is_deterministic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
