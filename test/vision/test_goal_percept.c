/* The goal perceptor on ray-cast synthetic goals: identities from the
 * crossbar and the other post, the four-stage box against the projected
 * post, distances and bearings against the scene's geometry, and the
 * lone post whose side cannot be told. */
#include "cb_test.h"

#include <string.h>

#include "synth_scene.h"
#include "cb/goal_percept.h"
#include "cb/vision.h"

static uint8_t pixels[320 * 240 * 2];
static struct cb_vision vision;
static struct synth_scene scene;

static void run(float pitch, struct cb_camera *cam, struct cb_percepts *out)
{
    struct cb_vision_params vp;
    static struct cb_colortable table;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    cb_vision_default_params(&vp);
    synth_scene_table(&table);
    synth_scene_camera(pitch, 0.0f, 0.0f, 320, 240, cam);
    synth_scene_render(&scene, cam, pixels, 320, 240);
    cb_vision_init(&vision, &vp);
    cb_vision_set_colortable(&vision, &table);
    cb_vision_step(&vision, &vp, &img, cam, out);
}

static const struct cb_post_percept *find(const struct cb_percepts *out, int id)
{
    for (int i = 0; i < out->n_posts; i++)
        if (out->posts[i].id == id)
            return &out->posts[i];
    return NULL;
}

static void expect_post(const struct cb_post_percept *p, float x, float y)
{
    float d = sqrtf(x * x + y * y);
    assert_non_null(p);
    assert_near(p->dist, d, 0.05 * d);
    assert_near(p->bearing, atan2f(y, x), CB_DEG2RAD(1.0));
    assert_true(p->confidence > 0.5f);
}

static void test_whole_goal_gives_left_and_right_posts(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 2.5f, 0.0f, CB_COLOR_BLUE, 1);
    run(0.0f, &cam, &out);
    assert_int_equal(out.n_posts, 2);
    /* Facing the goal, its left post is on the robot's left (+y). */
    expect_post(find(&out, CB_POST_BLUE_LEFT), 2.5f, 0.7f);
    expect_post(find(&out, CB_POST_BLUE_RIGHT), 2.5f, -0.7f);
    assert_int_equal(find(&out, CB_POST_BLUE_LEFT)->foot_visible, 1);
}

static void test_yellow_goal_without_crossbar_decides_by_the_other_post(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 3.0f, 0.2f, CB_COLOR_YELLOW, 0);
    run(0.25f, &cam, &out); /* looking down: the tops are out of the image */
    assert_int_equal(vision.goals.n_bars[1], 2);
    assert_int_equal(vision.goals.bars[1][0].top_visible, 0);
    expect_post(find(&out, CB_POST_YELLOW_LEFT), 3.0f, 0.9f);
    expect_post(find(&out, CB_POST_YELLOW_RIGHT), 3.0f, -0.5f);
}

static void test_lone_post_with_crossbar_to_its_right_is_a_left_post(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 2.0f, -0.6f, CB_COLOR_BLUE, 1); /* left post at y = 0.1, right one out of view */
    run(0.0f, &cam, &out);
    assert_int_equal(out.n_posts, 1);
    assert_int_equal(out.posts[0].id, CB_POST_BLUE_LEFT);
    expect_post(&out.posts[0], 2.0f, 0.1f);
}

static void test_lone_post_without_its_top_gets_no_identity(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 2.0f, -0.6f, CB_COLOR_BLUE, 1);
    run(0.35f, &cam, &out); /* the top (10 deg up) is above the image (its top edge 1.6 deg down) */
    assert_true(vision.goals.n_bars[0] >= 1);
    assert_int_equal(out.n_posts, 0);
}

/* A lone post, its top out of the image, with the goal line and the
 * penalty area's side line (0.3 m outside the post, 0.6 m into the field)
 * painted: the line tells the side. */
static void lone_post_with_penalty_line(float goal_y, float pen_y, struct cb_percepts *out)
{
    struct cb_camera cam;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 2.0f, goal_y, CB_COLOR_BLUE, 1);
    synth_scene_line(&scene, 2.0f, -3.0f, 2.0f, 3.0f);
    synth_scene_line(&scene, 2.0f, pen_y, 1.4f, pen_y);
    run(0.35f, &cam, out);
}

static void test_lone_post_without_its_top_takes_its_side_from_the_penalty_line(void **state)
{
    struct cb_percepts out;
    (void)state;
    lone_post_with_penalty_line(-0.6f, 0.4f, &out); /* left post at y = 0.1, its T at y = 0.4 */
    assert_int_equal(out.n_posts, 1);
    assert_int_equal(out.posts[0].id, CB_POST_BLUE_LEFT);
    /* Distance within the 8 %: with the top cut off the width model
     * (fitted on the renderer, whose edges are softer than these) weighs most. */
    assert_near(out.posts[0].dist, sqrtf(2.0f * 2.0f + 0.1f * 0.1f), 0.08 * 2.0);
    assert_near(out.posts[0].bearing, atan2f(0.1f, 2.0f), CB_DEG2RAD(1.0));
    lone_post_with_penalty_line(0.6f, -0.4f, &out); /* right post at y = -0.1, its T at y = -0.4 */
    assert_int_equal(out.n_posts, 1);
    assert_int_equal(out.posts[0].id, CB_POST_BLUE_RIGHT);
    assert_near(out.posts[0].bearing, atan2f(-0.1f, 2.0f), CB_DEG2RAD(1.0));
}

/* cb_goal_side_from_lines on hand-made percepts: the yellow goal's left
 * post (3, 0.7) seen from the origin (world = robot frame), its penalty T
 * at (3, 1); then the whole scene turned by 60 deg about the robot. */
static void test_side_from_lines_geometry(void **state)
{
    struct cb_percepts pc;
    (void)state;
    for (int turn = 0; turn < 2; turn++) {
        float a = turn ? CB_DEG2RAD(60.0f) : 0.0f, c = cosf(a), s = sinf(a);
#define ROT(x, y) cb_vec2_make(c * (x) - s * (y), s * (x) + c * (y))
        memset(&pc, 0, sizeof pc);
        pc.n_lines = 1;
        pc.lines[0].p0 = ROT(3.0f, 1.0f), pc.lines[0].p1 = ROT(2.4f, 1.0f);
        assert_int_equal(cb_goal_side_from_lines(ROT(3.0f, 0.7f), &pc), 1);
        /* The right post (3, -0.7) and its T at (3, -1). */
        pc.lines[0].p0 = ROT(3.0f, -1.0f), pc.lines[0].p1 = ROT(2.4f, -1.0f);
        assert_int_equal(cb_goal_side_from_lines(ROT(3.0f, -0.7f), &pc), 0);
        /* A T corner percept alone: at (3, 1), stem pointing -x into the field. */
        pc.n_lines = 0;
        pc.n_corners = 1;
        pc.corners[0].type = CB_CORNER_T;
        pc.corners[0].pos = ROT(3.0f, 1.0f);
        pc.corners[0].orientation = CB_PI + a;
        assert_int_equal(cb_goal_side_from_lines(ROT(3.0f, 0.7f), &pc), 1);
        /* A line crossing the goal line beside the post (not ending there),
         * or the goal line itself, tells nothing. */
        pc.n_corners = 0;
        pc.n_lines = 1;
        pc.lines[0].p0 = ROT(3.5f, 1.0f), pc.lines[0].p1 = ROT(2.4f, 1.0f);
        assert_int_equal(cb_goal_side_from_lines(ROT(3.0f, 0.7f), &pc), -1);
        pc.lines[0].p0 = ROT(3.0f, -2.0f), pc.lines[0].p1 = ROT(3.0f, 2.0f);
        assert_int_equal(cb_goal_side_from_lines(ROT(3.0f, 0.7f), &pc), -1);
#undef ROT
    }
}

static void test_bar_box_matches_the_projected_post(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    synth_scene_goal(&scene, 2.0f, -0.6f, CB_COLOR_BLUE, 1);
    run(0.0f, &cam, &out);
    const struct cb_goal_bar *b = &vision.goals.bars[0][0];
    /* Camera 1.95 m in front of the post axis at y = 0.1: centre column
     * cx - f 0.1 / 1.95, width 2 f 0.05 / 1.95 (the silhouette's tangents
     * are a hair nearer), top row cy - f 0.35 / 1.95, foot row at the
     * front surface cy + f 0.45 / 1.90. */
    float f = cam.focal_px, uc = cam.cx - f * 0.1f / 1.95f;
    float u0 = fminf(b->corners[0][0], b->corners[3][0]), u1 = fmaxf(b->corners[1][0], b->corners[2][0]);
    assert_near(0.5f * (u0 + u1), uc, 1.0);
    assert_near(u1 - u0 + 1.0f, 2.0f * f * 0.05f / 1.95f, 1.5);
    assert_near(b->corners[0][1], cam.cy - f * 0.35f / 1.95f, 2.0);
    assert_near(b->corners[3][1], cam.cy + f * 0.45f / 1.90f, 2.0);
    assert_int_equal(b->top_visible, 1);
    assert_int_equal(b->foot_visible, 1);
    assert_true(b->fill > 0.95f);
    assert_true(b->clear > 0.95f);
    assert_true(b->xbar_right > 0.7f);
    assert_true(b->xbar_left < 0.3f);
}

static void test_side_confidence_from_the_other_post_and_contradictions(void **state)
{
    struct cb_goal_bar bars[2];
    (void)state;
    memset(bars, 0, sizeof bars);
    for (int k = 0; k < 2; k++) {
        bars[k].down_u = 0.0f, bars[k].down_v = 1.0f;
        bars[k].ou = k ? 250.0f : 50.0f, bars[k].ov = 120.0f;
        bars[k].q0 = -5.0f, bars[k].q1 = 5.0f, bars[k].t0 = -60.0f, bars[k].t1 = 60.0f;
        bars[k].fill = bars[k].clear = 1.0f;
        bars[k].xbar_left = bars[k].xbar_right = -1.0f;
    }
    /* The other post 200 px (18 widths) to the right: bar 0 is the left post. */
    assert_near(cb_goal_side_confidence(bars, 2, 0, 1), 1.0, 1e-6);
    assert_near(cb_goal_side_confidence(bars, 2, 0, 0), 0.0, 1e-6);
    assert_near(cb_goal_side_confidence(bars, 2, 1, 0), 1.0, 1e-6);
    /* Alone, nothing tells. */
    assert_near(cb_goal_side_confidence(bars, 1, 0, 1), 0.0, 1e-6);
    /* A crossbar on the left contradicts the other post on the right. */
    bars[0].top_visible = 1;
    bars[0].xbar_left = 1.0f, bars[0].xbar_right = 0.0f;
    assert_near(cb_goal_side_confidence(bars, 2, 0, 1), 0.0, 1e-6);
    /* Too far apart for one goal (40 widths): no vouching. */
    bars[0].xbar_left = bars[0].xbar_right = -1.0f;
    bars[1].ou = 50.0f + 440.0f;
    assert_near(cb_goal_side_confidence(bars, 2, 0, 1), 0.0, 1e-6);
}

static void test_empty_carpet_gives_no_posts(void **state)
{
    struct cb_camera cam;
    struct cb_percepts out;
    (void)state;
    synth_scene_init(&scene);
    run(0.2f, &cam, &out);
    assert_int_equal(out.n_posts, 0);
    assert_int_equal(vision.goals.n_bars[0] + vision.goals.n_bars[1], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_whole_goal_gives_left_and_right_posts),
        cmocka_unit_test(test_yellow_goal_without_crossbar_decides_by_the_other_post),
        cmocka_unit_test(test_lone_post_with_crossbar_to_its_right_is_a_left_post),
        cmocka_unit_test(test_lone_post_without_its_top_gets_no_identity),
        cmocka_unit_test(test_lone_post_without_its_top_takes_its_side_from_the_penalty_line),
        cmocka_unit_test(test_side_from_lines_geometry),
        cmocka_unit_test(test_bar_box_matches_the_projected_post),
        cmocka_unit_test(test_side_confidence_from_the_other_post_and_contradictions),
        cmocka_unit_test(test_empty_carpet_gives_no_posts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
