/* The camera renderer (platform/ode_sim/render.h): hand-computed projections,
 * horizon, ball size, class truth on the carpet and beyond it, occlusion,
 * YUYV byte order, determinism, exact colours with the realism off, the
 * realism knobs, the object list, and the view of a simulated robot. */
#include "cb_test.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cb/game.h"
#include "render.h"
#include "render_sim.h"
#include "sim_test_world.h"

static struct render_scene scene;
static struct render_frame frame, frame2;
static struct renderer rd, rd2;
static struct cb_camera_params cam_params;

/* A camera at (x, y, z) looking along heading yaw, pitched down by pitch. */
static struct render_camera make_camera(float x, float y, float z, float yaw, float pitch, int width)
{
    struct render_camera c;
    memset(&c, 0, sizeof c);
    struct cb_mat3 rz = cb_mat3_rot_z(yaw), ry = cb_mat3_rot_y(pitch);
    c.pose = cb_transform3_make(cb_mat3_mul(&rz, &ry), cb_vec3_make(x, y, z));
    c.width = width;
    c.height = width * 3 / 4;
    c.focal_px = cb_camera_focal_px(&cam_params, width);
    return c;
}

static int setup(void **state)
{
    (void)state;
    cb_camera_default_params(&cam_params);
    render_scene_init(&scene, &cb_field_2008, 5);
    struct render_realism off;
    render_realism_off(&off);
    renderer_init(&rd, &off, 1);
    return 0;
}

static int pix(const struct render_frame *f, int i, int j)
{
    return f->classes[j * f->width + i];
}

static void test_projection_by_hand(void **state)
{
    (void)state;
    struct render_camera c = make_camera(0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 320);
    float f = 160.0f / tanf(0.5f * 0.834267f);
    assert_near(c.focal_px, f, 1e-3);
    float u, v;
    /* (2, 0.3, 0.1) is 2 m ahead, 0.3 m left, 0.4 m below the camera. */
    assert_int_equal(render_project(&c, cb_vec3_make(2.0f, 0.3f, 0.1f), &u, &v), 1);
    assert_near(u, 160.0 - f * 0.3 / 2.0, 1e-3);
    assert_near(v, 120.0 + f * 0.4 / 2.0, 1e-3);
    assert_int_equal(render_project(&c, cb_vec3_make(-1.0f, 0.0f, 0.5f), &u, &v), 0); /* behind */
    /* Turned left by 90 deg: the point 2 m to the world's +y is straight ahead. */
    c = make_camera(0.0f, 0.0f, 0.5f, CB_PI / 2, 0.0f, 320);
    assert_int_equal(render_project(&c, cb_vec3_make(0.0f, 2.0f, 0.5f), &u, &v), 1);
    assert_near(u, 160.0, 1e-3);
    assert_near(v, 120.0, 1e-3);
    /* A rendered ball lands where projected: the pixel under its centre is orange. */
    render_scene_clear_dynamic(&scene);
    render_scene_set_ball(&scene, cb_vec3_make(1.5f, -0.2f, 0.043f));
    c = make_camera(0.0f, 0.0f, 0.5f, 0.0f, 0.3f, 320);
    assert_int_equal(render_project(&c, cb_vec3_make(1.5f, -0.2f, 0.043f), &u, &v), 1);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    assert_int_equal(pix(&frame, (int)u, (int)v), CB_COLOR_ORANGE);
    assert_near(frame.objects[scene.ball_object].u, u, 1e-4);
    /* Camera mount: the head frame at the origin puts the camera at the mount. */
    struct cb_transform3 id = cb_transform3_identity();
    render_camera_from_head(&c, &cam_params, 640, &id);
    assert_near(c.pose.trans.x, 0.0539, 1e-6);
    assert_near(c.pose.trans.z, 0.0679, 1e-6);
    assert_int_equal(c.height, 480);
    assert_near(c.focal_px, 2.0 * f, 1e-2);
}

static void test_horizon_row(void **state)
{
    (void)state;
    struct render_scene *s = malloc(sizeof *s);
    assert_non_null(s);
    render_scene_init(s, &cb_field_2008, 5);
    s->room_x = s->room_y = 1e6f; /* walls out of the way: the floor meets the ceiling at the horizon */
    for (int k = 0; k < 2; k++) {
        float pitch = k ? CB_DEG2RAD(10.0f) : 0.0f;
        struct render_camera c = make_camera(0.0f, 0.0f, 0.5f, 1.6f, pitch, 320);
        assert_int_equal(render_frame_render(&rd, s, &c, &frame), 0);
        /* Level: rows above the principal point look up. Pitched down by a:
         * the horizon row is cy - f tan(a). */
        float vh = 120.0f - c.focal_px * tanf(pitch);
        int row = (int)floorf(vh + 0.5f); /* first row whose centre looks down */
        for (int i = 0; i < 320; i += 7) {
            assert_int_equal(RENDER_CODE_MATERIAL(frame.code[(row - 1) * 320 + i]), RENDER_MAT_CEILING);
            assert_int_not_equal(RENDER_CODE_MATERIAL(frame.code[row * 320 + i]), RENDER_MAT_CEILING);
        }
    }
    free(s);
}

static void test_ball_radius(void **state)
{
    (void)state;
    float r = cb_field_2008.ball_radius;
    for (int res = 320; res <= 640; res += 320) {
        float d = 1.2f;
        render_scene_clear_dynamic(&scene);
        render_scene_set_ball(&scene, cb_vec3_make(-1.0f + d, 0.5f, r));
        struct render_camera c = make_camera(-1.0f, 0.5f, r, 0.0f, 0.0f, res);
        assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
        float expect = c.focal_px * r / sqrtf(d * d - r * r);
        const struct render_object *b = &frame.objects[scene.ball_object];
        assert_near(b->radius_px, expect, 1e-3);
        assert_near(b->dist, d, 1e-4);
        assert_near(b->bearing, 0.0, 1e-4);
        /* The orange run through the centre row spans the diameter. */
        int row = c.height / 2, n = 0;
        for (int i = 0; i < c.width; i++)
            n += pix(&frame, i, row) == CB_COLOR_ORANGE;
        assert_near(n, 2.0 * expect, 2.0);
        assert_near(b->pixels, CB_PI * expect * expect, 0.05 * CB_PI * expect * expect);
    }
}

/* Ground point of pixel (i, j), or 0 when it looks up. */
static int ground_point(const struct render_camera *c, int i, int j, float *gx, float *gy)
{
    struct cb_vec3 dc = cb_vec3_make(c->focal_px, 0.5f * (float)c->width - ((float)i + 0.5f),
                                     0.5f * (float)c->height - ((float)j + 0.5f));
    struct cb_vec3 d = cb_mat3_apply(&c->pose.rot, dc);
    if (d.z >= 0.0f)
        return 0;
    float t = -c->pose.trans.z / d.z;
    *gx = c->pose.trans.x + t * d.x;
    *gy = c->pose.trans.y + t * d.y;
    return 1;
}

static float line_distance(float x, float y)
{
    const struct cb_field *f = &cb_field_2008;
    float best = fabsf(sqrtf(x * x + y * y) - f->circle_radius);
    for (int k = 0; k < f->n_lines; k++) {
        const struct cb_field_line *l = &f->lines[k];
        float dx = l->b.x - l->a.x, dy = l->b.y - l->a.y;
        float t = ((x - l->a.x) * dx + (y - l->a.y) * dy) / (dx * dx + dy * dy);
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        float ex = l->a.x + t * dx - x, ey = l->a.y + t * dy - y;
        float e = sqrtf(ex * ex + ey * ey);
        best = e < best ? e : best;
    }
    return best;
}

static void test_carpet_is_green_except_lines(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    /* Looking down at the centre circle and the halfway line. */
    struct render_camera c = make_camera(-0.9f, 0.3f, 0.5f, 0.2f, 0.6f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    int white = 0, checked = 0;
    for (int j = 0; j < c.height; j++)
        for (int i = 0; i < c.width; i++) {
            float gx, gy;
            assert_true(ground_point(&c, i, j, &gx, &gy));
            float e = line_distance(gx, gy) - 0.5f * cb_field_2008.line_width;
            if (fabsf(e) < 0.012f)
                continue; /* within a texel of a line edge */
            int expect = e < 0.0f ? CB_COLOR_WHITE : CB_COLOR_GREEN;
            assert_int_equal(pix(&frame, i, j), expect);
            white += expect == CB_COLOR_WHITE;
            checked++;
        }
    if (white <= 500 || checked <= 60000)
        print_error("white %d checked %d\n", white, checked);
    assert_true(white > 500);
    assert_true(checked > 60000);
}

static void test_beyond_carpet_is_none(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    /* On the left side line, looking out of the field. */
    struct render_camera c = make_camera(1.0f, 1.5f, 0.5f, CB_PI / 2, 0.6f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    int none = 0;
    for (int j = 0; j < c.height; j++)
        for (int i = 0; i < c.width; i++) {
            float gx, gy;
            int ground = ground_point(&c, i, j, &gx, &gy);
            if (!ground || gy > 0.5f * cb_field_2008.carpet_width + 0.011f) {
                assert_int_equal(pix(&frame, i, j), CB_COLOR_NONE);
                none++;
            } else if (ground && gy < 0.5f * cb_field_2008.carpet_width - 0.011f) {
                assert_int_not_equal(pix(&frame, i, j), CB_COLOR_NONE);
            }
        }
    assert_true(none > 10000);
    assert_true(none < 76800 - 5000);
}

static void test_robot_hides_post(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    struct render_camera c = make_camera(1.2f, 0.7f, 0.48f, 0.0f, 0.15f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    int post = -1;
    for (int k = 0; k < frame.n_objects; k++)
        if (frame.objects[k].type == RENDER_OBJ_POST && frame.objects[k].kind == CB_OBJ_POST_YELLOW_LEFT)
            post = k;
    assert_true(post >= 0);
    int seen = frame.objects[post].pixels;
    assert_true(frame.objects[post].visible);
    assert_true(seen > 300);
    float u, v;
    assert_true(render_project(&c, cb_vec3_make(3.0f, 0.7f, 0.3f), &u, &v));
    assert_int_equal(pix(&frame, (int)u, (int)v), CB_COLOR_YELLOW);
    /* A robot between the camera and the post. */
    int o = render_scene_add_simple_robot(&scene, cb_pose2d_make(2.2f, 0.7f, CB_PI), CB_TEAM_RED);
    assert_true(o >= 0);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    assert_true(frame.objects[post].pixels < seen / 2);
    assert_true(frame.objects[o].visible);
    assert_int_not_equal(pix(&frame, (int)u, (int)v), CB_COLOR_YELLOW);
    assert_int_equal(frame.oid[(int)v * 320 + (int)u], o + 1);
    /* The team marker is red in the truth. */
    int red = 0;
    for (int p = 0; p < 320 * 240; p++)
        red += frame.classes[p] == CB_COLOR_RED;
    assert_true(red > 50);
}

static void test_yuyv_byte_order(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    render_scene_set_ball(&scene, cb_vec3_make(0.6f, 0.0f, 0.043f));
    struct render_camera c = make_camera(0.0f, 0.0f, 0.3f, 0.0f, 0.45f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    float u, v;
    assert_true(render_project(&c, cb_vec3_make(0.6f, 0.0f, 0.043f), &u, &v));
    int i = ((int)u) & ~1, j = (int)v;
    assert_int_equal(RENDER_CODE_MATERIAL(frame.code[j * 320 + i]), RENDER_MAT_ORANGE);
    assert_int_equal(RENDER_CODE_MATERIAL(frame.code[j * 320 + i + 1]), RENDER_MAT_ORANGE);
    const uint8_t *q = frame.yuyv + (j * 320 + i) * 2;
    uint8_t yuv[3];
    render_material_yuv(RENDER_MAT_ORANGE, yuv);
    assert_int_equal(q[1], yuv[1]); /* U */
    assert_int_equal(q[3], yuv[2]); /* V */
    assert_int_equal(q[0], yuv[0] + RENDER_CODE_SHADE(frame.code[j * 320 + i]));     /* Y0 */
    assert_int_equal(q[2], yuv[0] + RENDER_CODE_SHADE(frame.code[j * 320 + i + 1])); /* Y1 */
}

static void test_realism_off_exact_colours(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    render_scene_set_ball(&scene, cb_vec3_make(2.0f, 0.3f, 0.043f));
    render_scene_add_simple_robot(&scene, cb_pose2d_make(2.2f, -0.4f, 2.0f), CB_TEAM_BLUE);
    struct render_camera c = make_camera(0.5f, 0.0f, 0.48f, 0.0f, 0.1f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    int pairs = 0;
    for (int p = 0; p < 320 * 240; p += 2) {
        int m = RENDER_CODE_MATERIAL(frame.code[p]);
        uint8_t yuv[3];
        render_material_yuv(m, yuv);
        int y0 = yuv[0] + RENDER_CODE_SHADE(frame.code[p]);
        y0 = y0 < 0 ? 0 : y0 > 255 ? 255 : y0;
        assert_int_equal(frame.yuyv[2 * p], y0);
        assert_int_equal(frame.classes[p], render_material_class(m));
        if (RENDER_CODE_MATERIAL(frame.code[p + 1]) == m) {
            assert_int_equal(frame.yuyv[2 * p + 1], yuv[1]);
            assert_int_equal(frame.yuyv[2 * p + 3], yuv[2]);
            pairs++;
        }
    }
    assert_true(pairs > 30000);
    assert_near(frame.gain, 1.0, 0.0);
    assert_near(frame.blur_px, 0.0, 0.0);
}

static double mean_y(const struct render_frame *f, int i0, int i1, int j0, int j1, double *sd)
{
    double s = 0, s2 = 0;
    int n = 0;
    for (int j = j0; j < j1; j++)
        for (int i = i0; i < i1; i++) {
            double y = f->yuyv[2 * (j * f->width + i)];
            s += y, s2 += y * y, n++;
        }
    double m = s / n;
    if (sd)
        *sd = sqrt(s2 / n - m * m);
    return m;
}

static void test_determinism_and_knobs(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    render_scene_set_ball(&scene, cb_vec3_make(1.0f, 0.0f, 0.043f));
    struct render_camera c = make_camera(-0.5f, 0.1f, 0.48f, 0.0f, 0.3f, 320);
    struct render_realism def;
    render_realism_default(&def);
    /* Same seed: the same frames; another seed: other noise. */
    renderer_init(&rd2, &def, 11);
    assert_int_equal(render_frame_render(&rd2, &scene, &c, &frame), 0);
    renderer_init(&rd2, &def, 11);
    assert_int_equal(render_frame_render(&rd2, &scene, &c, &frame2), 0);
    assert_memory_equal(frame.yuyv, frame2.yuyv, 320 * 240 * 2);
    assert_memory_equal(frame.classes, frame2.classes, 320 * 240);
    renderer_init(&rd2, &def, 12);
    assert_int_equal(render_frame_render(&rd2, &scene, &c, &frame2), 0);
    assert_true(memcmp(frame.yuyv, frame2.yuyv, 320 * 240 * 2) != 0);
    assert_memory_equal(frame.classes, frame2.classes, 320 * 240); /* the truth does not depend on realism */

    /* Gain: +20 % on the carpet's luma. */
    struct render_realism k;
    render_realism_off(&k);
    renderer_init(&rd2, &k, 1);
    render_frame_render(&rd2, &scene, &c, &frame);
    double base = mean_y(&frame, 100, 220, 200, 240, NULL);
    k.gain = 1.2f;
    renderer_init(&rd2, &k, 1);
    render_frame_render(&rd2, &scene, &c, &frame2);
    assert_near(mean_y(&frame2, 100, 220, 200, 240, NULL) / base, 1.2, 0.02);
    /* Noise: its standard deviation on a flat patch (texture removed). */
    render_realism_off(&k);
    k.noise_y = 4.0f;
    renderer_init(&rd2, &k, 3);
    render_frame_render(&rd2, &scene, &c, &frame2);
    double diff = 0, diff2 = 0;
    int n = 0;
    for (int p = 0; p < 320 * 240; p++) {
        double d = (double)frame2.yuyv[2 * p] - (double)frame.yuyv[2 * p];
        diff += d, diff2 += d * d, n++;
    }
    assert_near(sqrt(diff2 / n - (diff / n) * (diff / n)), 4.0, 0.4);
    /* Vignetting: corners darker than the centre on the same material. */
    render_realism_off(&k);
    k.vignetting = 0.3f;
    renderer_init(&rd2, &k, 3);
    render_frame_render(&rd2, &scene, &c, &frame2);
    for (int p = 0; p < 320 * 240; p++)
        assert_true(frame2.yuyv[2 * p] <= frame.yuyv[2 * p]);
    assert_true(frame2.yuyv[2 * (239 * 320 + 0)] < 0.8 * frame.yuyv[2 * (239 * 320 + 0)] + 1);
    /* Colour temperature: warm moves V up and U down. */
    render_realism_off(&k);
    k.temp = 6.0f;
    renderer_init(&rd2, &k, 3);
    render_frame_render(&rd2, &scene, &c, &frame2);
    assert_int_equal(frame2.yuyv[200 * 640 + 1], frame.yuyv[200 * 640 + 1] - 6);
    assert_int_equal(frame2.yuyv[200 * 640 + 3], frame.yuyv[200 * 640 + 3] + 6);
    /* Blur: a turning head smears the ball sideways. */
    render_realism_off(&k);
    k.exposure = 0.02f;
    renderer_init(&rd2, &k, 3);
    c.omega = cb_vec3_make(0.0f, 0.0f, 3.0f);
    render_frame_render(&rd2, &scene, &c, &frame2);
    assert_near(frame2.blur_px, c.focal_px * 3.0 * 0.02, 1e-3);
    assert_true(memcmp(frame.yuyv, frame2.yuyv, 320 * 240 * 2) != 0);
    assert_memory_equal(frame.classes, frame2.classes, 320 * 240);
}

static void test_objects_of_a_goal(void **state)
{
    (void)state;
    render_scene_clear_dynamic(&scene);
    /* From 1 m behind the centre spot towards the yellow goal. */
    struct render_camera c = make_camera(-1.0f, 0.0f, 0.48f, 0.0f, 0.05f, 320);
    assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
    const struct render_object *left = NULL, *right = NULL, *blue = NULL, *circle = NULL;
    int tcorners = 0;
    for (int k = 0; k < frame.n_objects; k++) {
        const struct render_object *o = &frame.objects[k];
        if (o->type == RENDER_OBJ_POST && o->kind == CB_OBJ_POST_YELLOW_LEFT)
            left = o;
        if (o->type == RENDER_OBJ_POST && o->kind == CB_OBJ_POST_YELLOW_RIGHT)
            right = o;
        if (o->type == RENDER_OBJ_POST && o->kind == CB_OBJ_POST_BLUE_LEFT)
            blue = o;
        if (o->type == RENDER_OBJ_CIRCLE)
            circle = o;
        if (o->type == RENDER_OBJ_CORNER_T && o->visible)
            tcorners++;
    }
    assert_non_null(left);
    assert_non_null(right);
    assert_non_null(blue);
    assert_non_null(circle);
    assert_true(left->visible && right->visible);
    assert_false(blue->visible); /* behind */
    assert_true(left->u < right->u);
    assert_near(left->dist, sqrtf(16.0f + 0.49f), 1e-3);
    assert_near(left->bearing, atan2f(0.7f, 4.0f), 1e-4);
    assert_near(right->bearing, -atan2f(0.7f, 4.0f), 1e-4);
    assert_true(circle->visible);
    assert_true(tcorners >= 2); /* penalty-area T corners on the goal line */
    /* The yellow goal's pixels are yellow in the truth, at the posts' feet. */
    assert_int_equal(pix(&frame, (int)left->u, (int)left->v - 2), CB_COLOR_YELLOW);
}

static void test_standing_camera_height(void **state)
{
    (void)state;
    static struct cb_body body;
    static struct cb_player_config config;
    struct cb_config_error e;
    assert_int_equal(cb_body_load_file("config/nao_body.ini", &body, &e), 0);
    cb_player_default_config(&config);
    assert_int_equal(cb_player_load_config("config", &config, &e), 0);
    struct cb_transform3 head;
    float h = render_standing_head(&body, config.motion.stand_pose, cb_pose2d_make(1.0f, 2.0f, 0.5f), 0.0f, 0.0f,
                                   &head);
    assert_true(h > 0.25f && h < 0.40f); /* torso origin in a knees-bent stand */
    struct render_camera c;
    render_camera_from_head(&c, &config.camera, 320, &head);
    assert_true(c.pose.trans.z > 0.40f && c.pose.trans.z < 0.55f);
    /* Heading theta, level: the optical axis is (cos, sin, 0). */
    assert_near(c.pose.rot.m[0][0], cosf(0.5f), 1e-4);
    assert_near(c.pose.rot.m[1][0], sinf(0.5f), 1e-4);
    assert_near(c.pose.rot.m[2][0], 0.0, 1e-4);
    /* Head pitch down 0.3 rad tilts the optical axis down by 0.3. */
    render_standing_head(&body, config.motion.stand_pose, cb_pose2d_make(1.0f, 2.0f, 0.5f), 0.0f, 0.3f, &head);
    render_camera_from_head(&c, &config.camera, 320, &head);
    assert_near(c.pose.rot.m[2][0], -sinf(0.3f), 1e-4);
}

static void test_sim_robot_view(void **state)
{
    (void)state;
    static struct sim_world world;
    static struct cb_body body;
    static struct cb_player_config config;
    sim_test_world_create(&world, &body, &config, NULL, 2, 1);
    float q[CB_JOINT_COUNT];
    memcpy(q, config.motion.stand_pose, sizeof q);
    q[CB_HEAD_PITCH] = 0.2f;
    sim_robot_place(&world, 0, -1.0, 0.0, 0.0, q, 0.0);
    sim_robot_place(&world, 1, 0.2, 0.0, M_PI, config.motion.stand_pose, 0.0);
    /* The camera of robot 0 agrees with the kinematic stand (placed, before any step). */
    struct render_camera c, ck;
    assert_int_equal(render_sim_camera(&c, &world, 0, &config.camera, 320), 0);
    struct cb_transform3 head;
    render_standing_head(&body, q, cb_pose2d_make(-1.0f, 0.0f, 0.0f), 0.0f, 0.2f, &head);
    render_camera_from_head(&ck, &config.camera, 320, &head);
    assert_near(c.pose.trans.x, ck.pose.trans.x, 0.01);
    assert_near(c.pose.trans.y, ck.pose.trans.y, 0.01);
    assert_near(c.pose.trans.z, ck.pose.trans.z, 0.03);
    assert_near(c.pose.rot.m[2][0], ck.pose.rot.m[2][0], 0.01);
    /* Robot 1 stands in view, with its team marker; the ball at the centre too. */
    assert_int_equal(render_sim_view(&rd, &scene, &world, 0, &config.camera, 320, &frame), 0);
    int robot1 = scene.robots[1].object;
    assert_true(frame.objects[robot1].visible);
    assert_true(frame.objects[robot1].pixels > 1000);
    assert_true(frame.objects[scene.robots[0].object].pixels < frame.objects[robot1].pixels);
    int team = 0;
    for (int k = 0; k < 320 * 240; k++)
        team += frame.classes[k] == CB_COLOR_RED || frame.classes[k] == CB_COLOR_ROBOT_BLUE;
    assert_true(team > 50);
    sim_world_destroy(&world);
    render_scene_clear_dynamic(&scene);
}

static void test_png_writer(void **state)
{
    (void)state;
    const char *dir = getenv("CB_TEST_TMP");
    char path[512];
    snprintf(path, sizeof path, "%s/test_render.png", dir ? dir : "/tmp");
    uint8_t rgb[3 * 5 * 3];
    for (int k = 0; k < (int)sizeof rgb; k++)
        rgb[k] = (uint8_t)(k * 7);
    assert_int_equal(render_write_png(path, rgb, 5, 3), 0);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    uint8_t b[256];
    size_t n = fread(b, 1, sizeof b, f);
    fclose(f);
    /* signature, IHDR, IDAT (2 + 3 * 16 + 5 + 4 bytes of zlib), IEND */
    assert_int_equal(n, 8 + 25 + 12 + 2 + 48 + 5 + 4 + 12);
    assert_memory_equal(b, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(b + 12, "IHDR", 4);
    /* CRC of IHDR for a 5x3 8-bit RGB image (zlib crc32 of "IHDR" + the 13 bytes). */
    assert_int_equal(b[29], 0xd4);
    assert_int_equal(b[30], 0x54);
    assert_int_equal(b[31], 0x52);
    assert_int_equal(b[32], 0xaf);
    assert_int_equal(render_write_png("/nonexistent-dir/x.png", rgb, 5, 3), -1);
}

/* The per-row spans each solid is ray-tested over give the image of testing
 * every pixel: robots around the camera (one 0.15 m away, others beside and
 * behind it, so their boxes straddle the camera plane), the goal's rods
 * seen along and across, the ball at the image's edge. */
static void test_row_spans_equal_exhaustive(void **state)
{
    (void)state;
    static const float cams[][5] = {
        /* x, y, z, yaw, pitch */
        {2.6f, 0.3f, 0.45f, 0.0f, 0.1f},    /* before the yellow goal, its bar across the image */
        {2.9f, 0.75f, 0.45f, -1.4f, 0.2f},  /* beside the yellow goal's left post, looking along the goal line */
        {3.2f, -0.2f, 0.40f, 3.0f, -0.2f},  /* in the goal, looking out and up */
        {0.0f, 0.0f, 0.50f, 0.8f, 0.4f},    /* midfield, among the robots */
        {-2.8f, 0.0f, 0.45f, 3.14f, 0.0f},  /* the blue goal's keeper, its goal behind */
    };
    struct render_realism def;
    render_realism_default(&def);
    def.exposure = 0.0f;
    for (size_t k = 0; k < sizeof cams / sizeof cams[0]; k++) {
        const float *q = cams[k];
        render_scene_clear_dynamic(&scene);
        render_scene_set_ball(&scene, cb_vec3_make(q[0] + 0.5f * cosf(q[3] + 0.5f), q[1] + 0.5f * sinf(q[3] + 0.5f), 0.043f));
        for (int r = 0; r < 6; r++) {
            float a = q[3] + 0.6f + 1.05f * (float)r, d = 0.25f + 0.3f * (float)r;
            render_scene_add_simple_robot(&scene, cb_pose2d_make(q[0] + d * cosf(a), q[1] + d * sinf(a), a + 0.3f),
                                          r & 1 ? CB_TEAM_RED : CB_TEAM_BLUE);
        }
        struct render_camera c = make_camera(q[0], q[1], q[2], q[3], q[4], k % 2 ? 640 : 320);
        renderer_init(&rd, &def, 3 + k);
        renderer_init(&rd2, &def, 3 + k);
        rd2.exhaustive = 1;
        assert_int_equal(render_frame_render(&rd, &scene, &c, &frame), 0);
        assert_int_equal(render_frame_render(&rd2, &scene, &c, &frame2), 0);
        size_t n = (size_t)c.width * (size_t)c.height;
        assert_memory_equal(frame.yuyv, frame2.yuyv, 2 * n);
        assert_memory_equal(frame.classes, frame2.classes, n);
        int solid_pixels = 0;
        for (int o = 0; o < frame.n_objects; o++) {
            assert_int_equal(frame.objects[o].pixels, frame2.objects[o].pixels);
            if (frame.objects[o].type == RENDER_OBJ_ROBOT || frame.objects[o].type == RENDER_OBJ_POST)
                solid_pixels += frame.objects[o].pixels;
        }
        assert_true(solid_pixels > 0); /* the scene shows solids */
    }
    struct render_realism off;
    render_realism_off(&off);
    renderer_init(&rd, &off, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_projection_by_hand),
        cmocka_unit_test(test_horizon_row),
        cmocka_unit_test(test_ball_radius),
        cmocka_unit_test(test_carpet_is_green_except_lines),
        cmocka_unit_test(test_beyond_carpet_is_none),
        cmocka_unit_test(test_robot_hides_post),
        cmocka_unit_test(test_yuyv_byte_order),
        cmocka_unit_test(test_realism_off_exact_colours),
        cmocka_unit_test(test_determinism_and_knobs),
        cmocka_unit_test(test_objects_of_a_goal),
        cmocka_unit_test(test_standing_camera_height),
        cmocka_unit_test(test_sim_robot_view),
        cmocka_unit_test(test_png_writer),
        cmocka_unit_test(test_row_spans_equal_exhaustive),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
