/* Line perception on ray-cast synthetic fields: the total-least-squares
 * fit, a line across the view, L and T corners at known points, the centre
 * circle (and no corners once it is found), and the corner sanity checks. */
#include "cb_test.h"

#include <string.h>

#include "synth_scene.h"
#include "cb/line_percept.h"
#include "cb/vision.h"

static uint8_t pixels[320 * 240 * 2];
static struct cb_vision vision;
static struct synth_scene scene;

static void run(float pitch, struct cb_percepts *out)
{
    static struct cb_colortable table;
    synth_scene_vision(&scene, pitch, pixels, &vision, &table, out);
}

static void test_tls_fit_is_exact_on_collinear_points(void **state)
{
    struct cb_vec2 pts[10];
    struct cb_line_fit f;
    (void)state;
    for (int i = 0; i < 10; i++)
        pts[i] = cb_vec2_make(1.0f + 0.3f * (float)i, -2.0f + 0.4f * (float)i); /* direction (3, 4) / 5 */
    assert_int_equal(cb_line_fit_points(pts, 10, &f), 0);
    assert_near(fabsf(f.dir.x), 0.6, 1e-5);
    assert_near(fabsf(f.dir.y), 0.8, 1e-5);
    assert_near(f.dir.x * f.dir.y, 0.48, 1e-5);
    assert_near(f.centre.x, 1.0 + 0.3 * 4.5, 1e-5);
    assert_near(f.centre.y, -2.0 + 0.4 * 4.5, 1e-5);
    assert_near(f.s1 - f.s0, 0.5 * 9.0, 1e-4);
    assert_near(f.rms, 0.0, 1e-5);
    assert_int_equal(cb_line_fit_points(pts, 1, &f), -1);
    pts[1] = pts[0];
    assert_int_equal(cb_line_fit_points(pts, 2, &f), -1);
}

static void test_line_across_the_view_is_one_line_where_it_lies(void **state)
{
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_line(&scene, 1.2f, -3.0f, 1.2f, 3.0f);
    run(0.4f, &out);
    assert_int_equal(out.n_lines, 1);
    assert_near(out.lines[0].p0.x, 1.2, 0.03);
    assert_near(out.lines[0].p1.x, 1.2, 0.03);
    float ang = atan2f(out.lines[0].p1.y - out.lines[0].p0.y, out.lines[0].p1.x - out.lines[0].p0.x);
    assert_near(fabsf(sinf(ang)), 1.0, 1e-3); /* along y, within 2.6 deg */
    assert_int_equal(out.n_corners, 0);
    assert_int_equal(out.circle_seen, 0);
}

/* A line running straight away from the camera is upright in the image
 * and can lie between the scanlines: with no scanline at all the image
 * rows alone find it, every point on it (y = 0.1 m, x from 0.8 to 3 m),
 * one per row from the bottom to where the ground is max_dist away. */
static void test_rows_find_a_line_running_away_without_scanlines(void **state)
{
    static struct cb_scan scan;
    static struct cb_colortable table;
    static struct cb_line_point pts[CB_LINE_MAX_POINTS];
    struct cb_line_params p;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    (void)state;
    synth_scene_init(&scene);
    synth_scene_line(&scene, 0.3f, 0.1f, 3.0f, 0.1f);
    synth_scene_table(&table);
    synth_scene_camera(0.4f, 0.0f, 0.0f, 320, 240, &cam);
    synth_scene_render(&scene, &cam, pixels, 320, 240);
    cb_line_default_params(&p);
    memset(&scan, 0, sizeof scan);
    int n = cb_line_points(&p, &scan, &cam, &img, &table, pts, CB_LINE_MAX_POINTS), rows = 0;
    for (int v = 239 - p.row_spacing / 2; v >= 0; v -= p.row_spacing) {
        struct cb_vec3 g;
        if (cb_camera_project_to_plane(&cam, 160.0f, (float)v, 0.0f, &g) != 0 ||
            sqrtf(g.x * g.x + g.y * g.y) > p.max_dist_m)
            break;
        rows++;
    }
    assert_true(rows >= 8);
    /* The farthest row's point may lie just past max_dist (it is 0.1 m aside). */
    assert_true(n == rows || n == rows - 1);
    for (int i = 0; i < n; i++) {
        assert_near(pts[i].g.y, 0.1, 0.02);
        assert_true(pts[i].line >= CB_LINE_ROW_BASE);
    }
    p.row_spacing = 0; /* rows off: nothing */
    assert_int_equal(cb_line_points(&p, &scan, &cam, &img, &table, pts, CB_LINE_MAX_POINTS), 0);
}

static void test_l_corner_where_two_lines_end(void **state)
{
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_line(&scene, 1.2f, 0.2f, 1.2f, -3.0f);
    synth_scene_line(&scene, 1.2f, 0.2f, 4.0f, 0.2f);
    run(0.4f, &out);
    assert_int_equal(out.n_corners, 1);
    assert_int_equal(out.corners[0].type, CB_CORNER_L);
    assert_near(out.corners[0].pos.x, 1.2, 0.05);
    assert_near(out.corners[0].pos.y, 0.2, 0.05);
    /* Bisector between +x and -y: -45 deg. */
    assert_near(out.corners[0].orientation, CB_DEG2RAD(-45.0), CB_DEG2RAD(5.0));
}

static void test_t_corner_where_a_stem_meets_a_line(void **state)
{
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_line(&scene, 1.2f, -3.0f, 1.2f, 3.0f);
    synth_scene_line(&scene, 1.2f, 0.0f, 4.0f, 0.0f);
    run(0.4f, &out);
    assert_int_equal(out.n_corners, 1);
    assert_int_equal(out.corners[0].type, CB_CORNER_T);
    assert_near(out.corners[0].pos.x, 1.2, 0.05);
    assert_near(out.corners[0].pos.y, 0.0, 0.05);
    assert_near(out.corners[0].orientation, 0.0, CB_DEG2RAD(5.0)); /* the stem points away along +x */
}

static void test_centre_circle_is_found_and_stops_the_corner_search(void **state)
{
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    scene.circle_c = cb_vec2_make(1.4f, 0.0f);
    scene.circle_r = 0.65f;
    synth_scene_line(&scene, 1.4f, -3.0f, 1.4f, 3.0f); /* the halfway line through its centre */
    run(0.45f, &out);
    assert_int_equal(out.circle_seen, 1);
    assert_near(out.circle.centre.x, 1.4, 0.05);
    assert_near(out.circle.centre.y, 0.0, 0.05);
    assert_int_equal(out.n_corners, 0);
}

static void test_corner_checks_refuse_crossings_and_shallow_angles(void **state)
{
    struct cb_line_params p;
    struct cb_line_fit a, b;
    struct cb_corner_percept c;
    (void)state;
    cb_line_default_params(&p);
    memset(&a, 0, sizeof a);
    b = a;
    a.centre = cb_vec2_make(1.0f, 0.0f), a.dir = cb_vec2_make(0.0f, 1.0f), a.s0 = -1.0f, a.s1 = 1.0f, a.n = 10;
    b.centre = cb_vec2_make(1.0f, 0.0f), b.dir = cb_vec2_make(1.0f, 0.0f), b.s0 = -1.0f, b.s1 = 1.0f, b.n = 10;
    assert_int_equal(cb_line_corner(&p, &a, &b, &c), 0); /* a crossing (X), not a field corner */
    b.s0 = 0.0f; /* b starts at the intersection: a T */
    assert_int_equal(cb_line_corner(&p, &a, &b, &c), 1);
    assert_int_equal(c.type, CB_CORNER_T);
    b.dir = cb_vec2_make(cosf(CB_DEG2RAD(45.0f)), sinf(CB_DEG2RAD(45.0f))); /* 45 deg apart */
    assert_int_equal(cb_line_corner(&p, &a, &b, &c), 0);
    b.dir = cb_vec2_make(1.0f, 0.0f);
    b.s0 = 0.6f; /* seen only from 0.6 m beyond the intersection */
    assert_int_equal(cb_line_corner(&p, &a, &b, &c), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tls_fit_is_exact_on_collinear_points),
        cmocka_unit_test(test_line_across_the_view_is_one_line_where_it_lies),
        cmocka_unit_test(test_rows_find_a_line_running_away_without_scanlines),
        cmocka_unit_test(test_l_corner_where_two_lines_end),
        cmocka_unit_test(test_t_corner_where_a_stem_meets_a_line),
        cmocka_unit_test(test_centre_circle_is_found_and_stops_the_corner_search),
        cmocka_unit_test(test_corner_checks_refuse_crossings_and_shallow_angles),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
