/* The ball perceptor: circle fits on exact points, distance from the radius
 * with the focal length, and whole synthetic frames. */
#include "cb_test.h"

#include <string.h>

#include "synth_frame.h"
#include "cb/ball_percept.h"
#include "cb/vision.h"

static uint8_t pixels[640 * 480 * 2];
static struct cb_vision vision;

static void test_kasa_and_refine_are_exact_on_exact_points(void **state)
{
    struct cb_point2 pts[24];
    struct cb_circle c;
    (void)state;
    for (int i = 0; i < 24; i++) {
        float a = 0.3f + (float)i * 0.26f;
        pts[i].x = 120.5f + 17.25f * cosf(a);
        pts[i].y = 80.0f - 17.25f * sinf(a);
    }
    assert_int_equal(cb_circle_fit_kasa(pts, 24, &c), 0);
    assert_near(c.cx, 120.5, 1e-3);
    assert_near(c.cy, 80.0, 1e-3);
    assert_near(c.r, 17.25, 1e-3);
    assert_near(c.rms, 0.0, 1e-3);
    /* A short arc (60 degrees) with the refinement started off the answer. */
    for (int i = 0; i < 8; i++) {
        float a = (float)i * 0.15f;
        pts[i].x = 10.0f + 30.0f * cosf(a);
        pts[i].y = 20.0f + 30.0f * sinf(a);
    }
    c.cx = 12.0f;
    c.cy = 18.0f;
    c.r = 25.0f;
    assert_int_equal(cb_circle_fit_refine(pts, 8, 20, &c), 0);
    assert_near(c.cx, 10.0, 1e-2);
    assert_near(c.cy, 20.0, 1e-2);
    assert_near(c.r, 30.0, 1e-2);
    /* Collinear or too few points are refused. */
    for (int i = 0; i < 5; i++) {
        pts[i].x = (float)i;
        pts[i].y = 2.0f * (float)i;
    }
    assert_int_equal(cb_circle_fit_kasa(pts, 5, &c), -1);
    assert_int_equal(cb_circle_fit_kasa(pts, 2, &c), -1);
}

static void test_distance_from_radius_uses_the_focal_length(void **state)
{
    struct cb_camera_params cp;
    float f;
    (void)state;
    cb_camera_default_params(&cp);
    f = cb_camera_focal_px(&cp, 320);
    assert_near(f, 361.0, 0.5);
    /* A 43 mm ball 2 m away subtends asin(R / D); its image radius is f tan of that. */
    for (float D = 0.3f; D < 8.0f; D *= 1.7f) {
        float r = f * tanf(asinf(0.043f / D));
        assert_near(cb_ball_distance_from_radius(0.043f, r, f), D, 1e-4 * D);
    }
    /* Small-angle form: r ~ f R / D. */
    assert_near(cb_ball_distance_from_radius(0.043f, 7.76f, f), f * 0.043f / 7.76f, 2e-3);
}

static void run_frame(int w, int h, float pitch, float yaw, struct cb_vec3 ball, struct cb_percepts *out,
                      float *ru, float *rv, float *rr)
{
    struct cb_vision_params vp;
    struct cb_colortable table;
    struct cb_camera cam;
    struct cb_image img = {pixels, w, h, 0, 0};
    struct cb_vec3 d;
    float u, v, r;
    cb_vision_default_params(&vp);
    synth_table(&table);
    synth_camera(pitch, yaw, 0.0f, w, h, &cam);
    synth_fill(pixels, w, h);
    assert_int_equal(cb_camera_project_point(&cam, ball, &u, &v), 0);
    d = cb_vec3_sub(ball, cam.camera_to_robot.trans);
    r = cam.focal_px * tanf(asinf(0.043f / cb_vec3_norm(d)));
    synth_disc(pixels, w, h, u, v, r);
    cb_vision_init(&vision, &vp);
    cb_vision_set_colortable(&vision, &table);
    cb_vision_step(&vision, &vp, &img, &cam, out);
    *ru = u;
    *rv = v;
    *rr = r;
}

static void test_finds_synthetic_balls_near_and_far(void **state)
{
    const float spots[][3] = {{0.5f, 0.05f, 0.6f}, {1.2f, -0.3f, 0.4f}, {2.5f, 0.4f, 0.25f}, {4.0f, -0.3f, 0.15f}};
    (void)state;
    for (int res = 320; res <= 640; res += 320)
        for (size_t i = 0; i < sizeof spots / sizeof spots[0]; i++) {
            struct cb_percepts out;
            struct cb_vec3 ball = cb_vec3_make(spots[i][0], spots[i][1], 0.043f);
            float u, v, r, dist = sqrtf(ball.x * ball.x + ball.y * ball.y);
            run_frame(res, res * 3 / 4, spots[i][2], 0.0f, ball, &out, &u, &v, &r);
            print_message("ball: res=%d true u=%.1f v=%.1f r=%.2f dist=%.2f | found %d u=%d v=%d r=%d dist=%.3f "
                          "bearing=%.2f deg conf=%.2f\n",
                          res, u, v, r, dist, out.n_balls, out.balls[0].u, out.balls[0].v, out.balls[0].radius,
                          out.balls[0].dist, CB_RAD2DEG(out.balls[0].bearing), out.balls[0].confidence);
            assert_int_equal(out.n_balls, 1);
            assert_near(out.balls[0].u, u, 1.0);
            assert_near(out.balls[0].v, v, 1.0);
            assert_near(out.balls[0].radius, r, 0.15 * r + 0.6);
            assert_near(out.balls[0].dist, dist, 0.05 * dist);
            assert_near(out.balls[0].bearing, atan2f(ball.y, ball.x), CB_DEG2RAD(1.5));
            assert_true(out.balls[0].confidence > 0.5f);
        }
}

/* A ball 0.6 m ahead with a distance model that says 0.7 m whatever the
 * radius (a = 0, c = 0.7): cut by the image's bottom edge (its foot out of
 * the image) the model alone gives the distance, 0.7 m from the camera's
 * ground point (0.05 m ahead of the robot's origin); seen whole, the
 * projection (exact here) comes in. */
static float ball_dist_with_constant_model(float pitch, int *n)
{
    struct cb_vision_params vp;
    struct cb_colortable table;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    struct cb_percepts out;
    struct cb_vec3 ball = cb_vec3_make(0.6f, 0.0f, 0.043f);
    float u, v;
    cb_vision_default_params(&vp);
    vp.distance.model[CB_DIST_BALL_RADIUS].a = 0.0f;
    vp.distance.model[CB_DIST_BALL_RADIUS].c = 0.7f;
    synth_table(&table);
    synth_camera(pitch, 0.0f, 0.0f, 320, 240, &cam);
    synth_fill(pixels, 320, 240);
    assert_int_equal(cb_camera_project_point(&cam, ball, &u, &v), 0);
    float r = cam.focal_px * tanf(asinf(0.043f / cb_vec3_norm(cb_vec3_sub(ball, cam.camera_to_robot.trans))));
    synth_disc(pixels, 320, 240, u, v, r);
    cb_vision_init(&vision, &vp);
    cb_vision_set_colortable(&vision, &table);
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    *n = out.n_balls;
    return out.n_balls ? out.balls[0].dist : -1.0f;
}

static void test_ball_cut_at_the_bottom_takes_the_model_distance(void **state)
{
    struct cb_camera cam;
    float cut = -1.0f, whole = -1.0f;
    int n;
    (void)state;
    /* The pitch that puts the ball's centre 0.3 radii above the bottom edge. */
    for (float pitch = 0.0f; pitch < 0.8f && cut < 0.0f; pitch += 0.005f) {
        float u, v;
        synth_camera(pitch, 0.0f, 0.0f, 320, 240, &cam);
        if (cb_camera_project_point(&cam, cb_vec3_make(0.6f, 0.0f, 0.043f), &u, &v) == 0 && v < 239.0f - 3.0f &&
            v > 239.0f - 8.0f)
            cut = pitch;
    }
    assert_true(cut > 0.0f);
    assert_near(ball_dist_with_constant_model(cut, &n), 0.05 + 0.7, 0.01);
    assert_int_equal(n, 1);
    whole = ball_dist_with_constant_model(0.6f, &n); /* the ball near the image's middle */
    assert_int_equal(n, 1);
    /* Seen whole, the projection (exact: 0.6) and the model (0.75) are
     * averaged by inverse variance; at 0.6 m their sigmas are about equal
     * (1.4 and 1.3 cm with the defaults), so the result lies between. */
    assert_true(whole > 0.62f && whole < 0.72f);
}

static void test_no_ball_on_an_empty_carpet_or_without_a_table(void **state)
{
    struct cb_vision_params vp;
    struct cb_colortable table;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    struct cb_percepts out;
    float u, v, r;
    (void)state;
    cb_vision_default_params(&vp);
    synth_table(&table);
    synth_camera(0.3f, 0.0f, 0.0f, 320, 240, &cam);
    synth_fill(pixels, 320, 240);
    cb_vision_init(&vision, &vp);
    cb_vision_set_colortable(&vision, &table);
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(out.n_balls, 0);
    /* A ball, but vision never got a table: nothing is orange. */
    run_frame(320, 240, 0.4f, 0.0f, cb_vec3_make(1.0f, 0.0f, 0.043f), &out, &u, &v, &r);
    assert_int_equal(out.n_balls, 1);
    cb_vision_init(&vision, &vp);
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(out.n_balls, 0);
    /* No camera matrix: empty percepts, counted. */
    cam.valid = 0;
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(vision.frames_without_camera, 1);
}

/* Orange just above the horizon (the scanlines start above_horizon px
 * over it, for the posts) is no ball on the carpet, whatever its radius says. */
/* Vision with the defaults and the synthetic table, a 320 x 240 camera
 * pitched down by pitch and a frame of plain carpet. */
static void start_vision(float pitch, struct cb_vision_params *vp, struct cb_camera *cam)
{
    static struct cb_colortable table;
    cb_vision_default_params(vp);
    synth_table(&table);
    synth_camera(pitch, 0.0f, 0.0f, 320, 240, cam);
    synth_fill(pixels, 320, 240);
    cb_vision_init(&vision, vp);
    cb_vision_set_colortable(&vision, &table);
}

static void test_orange_above_the_horizon_is_not_a_ball(void **state)
{
    struct cb_vision_params vp;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    struct cb_percepts out;
    (void)state;
    start_vision(0.0f, &vp, &cam);
    float horizon_v = -(cam.horizon_a * 160.0f + cam.horizon_c) / cam.horizon_b;
    assert_true(horizon_v > 20.0f && horizon_v < 220.0f);
    /* A ball 5 m ahead is found; the same disc 4 px above the horizon is not. */
    struct cb_vec3 ball = cb_vec3_make(5.0f, 0.0f, 0.043f);
    float u, v, r;
    assert_int_equal(cb_camera_project_point(&cam, ball, &u, &v), 0);
    r = cam.focal_px * tanf(asinf(0.043f / cb_vec3_norm(cb_vec3_sub(ball, cam.camera_to_robot.trans))));
    synth_disc(pixels, 320, 240, u, v, r);
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(out.n_balls, 1);
    synth_fill(pixels, 320, 240);
    synth_disc(pixels, 320, 240, u, horizon_v - 4.0f, r);
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(out.n_balls, 0);
}

static void test_thin_orange_stripe_is_not_a_ball(void **state)
{
    struct cb_vision_params vp;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    struct cb_percepts out;
    (void)state;
    start_vision(0.3f, &vp, &cam);
    /* A ring (the red hoop that classifies orange): fill ratio far below a ball's. */
    synth_disc(pixels, 320, 240, 160.0f, 170.0f, 40.0f);
    {
        uint8_t *keep = pixels;
        for (int vv = 0; vv < 240; vv++)
            for (int uu = 0; uu < 320; uu++) {
                float du = (float)uu - 160.0f, dv = (float)vv - 170.0f;
                if (du * du + dv * dv < 34.0f * 34.0f) {
                    uint8_t *p = keep + ((long)vv * 320 + (uu & ~1)) * 2;
                    p[(uu & 1) * 2] = SYNTH_GREEN_Y;
                    p[1] = SYNTH_GREEN_U;
                    p[3] = SYNTH_GREEN_V;
                }
            }
    }
    cb_vision_step(&vision, &vp, &img, &cam, &out);
    assert_int_equal(out.n_balls, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_kasa_and_refine_are_exact_on_exact_points),
        cmocka_unit_test(test_distance_from_radius_uses_the_focal_length),
        cmocka_unit_test(test_finds_synthetic_balls_near_and_far),
        cmocka_unit_test(test_ball_cut_at_the_bottom_takes_the_model_distance),
        cmocka_unit_test(test_no_ball_on_an_empty_carpet_or_without_a_table),
        cmocka_unit_test(test_orange_above_the_horizon_is_not_a_ball),
        cmocka_unit_test(test_thin_orange_stripe_is_not_a_ball),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
