/* Sensor resetting (src/loc/sensor_reset.c): poses drawn from what is seen,
 * checked against the geometry of hand-placed percepts of a known true pose. */
#include "cb_test.h"

#include <math.h>
#include <string.h>

#include "cb/sensor_reset.h"

static struct cb_landmark_map map;
static struct cb_sensor_reset_params rp;
static const float box[4] = {-3.3f, 3.3f, -2.3f, 2.3f};

static int setup(void **state)
{
    (void)state;
    cb_field_landmarks(&cb_field_2008, 1, &map); /* yellow attacked: its left post at (3, 0.7) */
    rp.max_age = 2;
    rp.max_sd_dist = 0.3f;
    rp.pair_gate = 0.3f;
    rp.sd_xy = 0.0f;
    rp.sd_theta = 0.0f;
    return 0;
}

static struct cb_vec2 landmark(int kind)
{
    for (int k = 0; k < map.n_landmarks; k++)
        if (map.landmarks[k].kind == kind)
            return map.landmarks[k].pos;
    fail();
    return cb_vec2_make(0, 0);
}

/* Appends the exact percept of landmark kind from pose, with the given sigmas. */
static void see(struct cb_loc_obs_set *s, int kind, struct cb_pose2d pose, float sd_d, float sd_b)
{
    struct cb_vec2 r = cb_pose2d_inverse_transform(pose, landmark(kind));
    struct cb_loc_obs *o = &s->obs[s->n++];
    memset(o, 0, sizeof *o);
    o->kind = kind;
    o->dist = cb_vec2_norm(r);
    o->bearing = cb_vec2_angle(r);
    o->var_d = sd_d * sd_d;
    o->var_b = sd_b * sd_b;
    s->n_posts += kind <= CB_OBJ_POST_YELLOW_RIGHT;
}

static const struct cb_pose2d truth = {1.0f, 0.5f, 0.3f};

static void test_one_post_puts_every_sample_on_its_circle_facing_it(void **state)
{
    (void)state;
    struct cb_loc_obs_set obs = {0};
    struct cb_sensor_reset r;
    struct cb_rng rng;
    cb_rng_seed(&rng, 1, 1);
    see(&obs, CB_OBJ_POST_YELLOW_LEFT, truth, 1e-4f, 1e-5f);
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 1);
    assert_int_equal(r.triangulated, 0);
    struct cb_vec2 post = landmark(CB_OBJ_POST_YELLOW_LEFT);
    float nearest = 1e9f;
    for (int i = 0; i < 200; i++) {
        struct cb_pose2d q;
        assert_int_equal(cb_sensor_reset_sample(&r, &rp, box, &rng, &q), 0);
        /* the post at the seen distance and bearing from the sample */
        struct cb_vec2 rel = cb_pose2d_inverse_transform(q, post);
        assert_near(cb_vec2_norm(rel), obs.obs[0].dist, 1e-3);
        assert_near(cb_angle_diff(cb_vec2_angle(rel), obs.obs[0].bearing), 0.0, 1e-3);
        nearest = fminf(nearest, hypotf(q.x - truth.x, q.y - truth.y));
    }
    /* the circle is 2 pi 2.04 m = 12.8 m long: 200 samples pass the truth */
    assert_true(nearest < 0.3f);
}

static void test_two_posts_triangulate_the_true_pose(void **state)
{
    (void)state;
    struct cb_loc_obs_set obs = {0};
    struct cb_sensor_reset r;
    struct cb_rng rng;
    cb_rng_seed(&rng, 2, 1);
    see(&obs, CB_OBJ_POST_YELLOW_LEFT, truth, 0.1f, 0.03f);
    see(&obs, CB_OBJ_POST_YELLOW_RIGHT, truth, 0.1f, 0.03f);
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 2);
    assert_int_equal(r.triangulated, 1);
    assert_near(r.tri.x, truth.x, 1e-3);
    assert_near(r.tri.y, truth.y, 1e-3);
    assert_near(r.tri.theta, truth.theta, 1e-3);
    rp.sd_xy = 0.1f;
    rp.sd_theta = 0.05f;
    double sx = 0, sy = 0;
    for (int i = 0; i < 400; i++) {
        struct cb_pose2d q;
        assert_int_equal(cb_sensor_reset_sample(&r, &rp, box, &rng, &q), 0);
        sx += q.x;
        sy += q.y;
    }
    /* mean of 400 draws of sigma 0.1 m: within 4 standard errors (0.02 m) */
    assert_near(sx / 400, truth.x, 0.02);
    assert_near(sy / 400, truth.y, 0.02);
}

static void test_posts_whose_spacing_disagrees_are_not_triangulated(void **state)
{
    (void)state;
    struct cb_loc_obs_set obs = {0};
    struct cb_sensor_reset r;
    see(&obs, CB_OBJ_POST_YELLOW_LEFT, truth, 0.1f, 0.03f);
    see(&obs, CB_OBJ_POST_YELLOW_RIGHT, truth, 0.1f, 0.03f);
    obs.obs[1].dist += 0.6f; /* a distance 0.6 m off: the seen posts are > 1.4 + 0.3 m apart */
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 2);
    assert_int_equal(r.triangulated, 0);
}

static void test_far_stale_or_lone_circle_percepts_allow_no_reset(void **state)
{
    (void)state;
    struct cb_loc_obs_set obs = {0};
    struct cb_sensor_reset r;
    struct cb_rng rng;
    struct cb_pose2d q = truth;
    cb_rng_seed(&rng, 3, 1);
    see(&obs, CB_OBJ_POST_YELLOW_LEFT, truth, 0.5f, 0.03f); /* distance sigma above 0.3 m */
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 0);
    assert_int_equal(cb_sensor_reset_sample(&r, &rp, box, &rng, &q), -1);
    assert_true(q.x == truth.x && q.y == truth.y); /* untouched */
    memset(&obs, 0, sizeof obs);
    see(&obs, CB_OBJ_POST_YELLOW_LEFT, truth, 0.1f, 0.03f);
    obs.obs[0].age = 3; /* older than max_age */
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 0);
    memset(&obs, 0, sizeof obs);
    see(&obs, CB_OBJ_CIRCLE, truth, 0.1f, 0.03f); /* symmetric: no anchor alone */
    assert_int_equal(cb_sensor_reset_prepare(&map, &obs, &rp, &r), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_one_post_puts_every_sample_on_its_circle_facing_it, setup),
        cmocka_unit_test_setup(test_two_posts_triangulate_the_true_pose, setup),
        cmocka_unit_test_setup(test_posts_whose_spacing_disagrees_are_not_triangulated, setup),
        cmocka_unit_test_setup(test_far_stale_or_lone_circle_percepts_allow_no_reset, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
