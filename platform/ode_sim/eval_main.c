/* cerberus-eval: vision figures measured on the simulator's camera renderer
 * (render.h) against its ground truth (issue 4).
 *
 *   cerberus-eval train-table --seed N --frames K --out FILE
 *       renders K frames from random standing poses at default lighting,
 *       samples the renderer's truth classes as labels (every class
 *       represented), trains the GRNN with held-out kernel-width selection
 *       and writes the colour table (make colortable: config/colortable.bin).
 *   cerberus-eval colour --seed N --frames K [--gain G]
 *       pixel accuracy of the shipped table against the truth.
 *   cerberus-eval vision --seed N --frames K [--res 320|640] [--dump FILE]
 *       the player's pipeline (camera matrix from the joint angles, then
 *       cb_vision_step with the shipped table) on random scenes; ball
 *       percepts matched to the truth.
 *
 * Frame k of a run is drawn from the stream (seed, k) only, so a run is
 * reproducible and K frames of seed N are the first K of any longer run.
 * The training seeds (make colortable: seed 1) must differ from the seeds
 * the figures are measured on. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cb/camera_matrix.h"
#include "cb/colortable.h"
#include "cb/game.h"
#include "cb/grnn.h"
#include "cb/motion.h"
#include "cb/player.h"
#include "cb/rng.h"
#include "cb/samples.h"
#include "eval_landmarks.h"
#include "eval_loc.h"
#include "eval_vision.h"
#include "render.h"

static const char usage[] =
    "usage: cerberus-eval colour --seed N --frames K [--gain G] [--config DIR]\n"
    "       cerberus-eval vision --seed N --frames K [--res 320|640] [--config DIR] [--dump FILE]\n"
    "       cerberus-eval train-table --seed N --frames K --out FILE [--config DIR]\n"
    "       cerberus-eval fit-distance --seed N --frames K [--out FILE] [--config DIR]\n"
    "       cerberus-eval loc [--engine NAME] [--seed N] [--duration S] ...   (see cerberus-eval loc --help)\n"
    "Renders K frames from random standing robot poses and head angles on the 2008 field (other robots\n"
    "and the ball at random) with the simulator's camera renderer and measures against its truth:\n"
    "  colour       pixel accuracy of DIR/colortable.bin over the field pixels (the carpet and everything\n"
    "               on it: all but the room's floor, walls and ceiling, whose accuracy is room_accuracy),\n"
    "               per class `colour: class=NAME pixels=... accuracy=...`, then\n"
    "               `colour: frames=K gain=G accuracy=...`. --gain fixes the illumination gain (default 1).\n"
    "  vision       the player's camera matrix and cb_vision_step; ball percepts matched to the truth:\n"
    "               `vision: object=ball precision=... recall_3m=... recall_far=... dist_rel_med=...\n"
    "               dist_rel_p90=... bearing_deg_med=... bearing_deg_p90=...`, then `vision: frames=K ...`.\n"
    "               A truth ball counts for recall when at least half its disc is visible. --dump writes\n"
    "               the frames and camera matrices for bench/vision.sh.\n"
    "  fit-distance (pixel size, true distance) pairs of goal-bar candidates and ball percepts matched to\n"
    "               the truth; y = a x^b + c per model by Levenberg-Marquardt, written to FILE (default\n"
    "               config/distance.ini), `fit: model=NAME pairs=... a=... b=... c=... rel_err_med=...`.\n"
    "  train-table  GRNN colour table from the truth of K frames at default lighting (held-out kernel\n"
    "               width), written to FILE.\n"
    "Progress goes to stderr. Exit status: 0 done, 1 a file failed, 2 bad arguments.\n";

static int bad(const char *what, const char *arg)
{
    fprintf(stderr, "cerberus-eval: %s: '%s' (see --help)\n", what, arg ? arg : "");
    return 2;
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = s ? strtol(s, &end, 10) : 0;
    if (!s || end == s || *end || errno || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_float(const char *s, float lo, float hi, float *out)
{
    char *end;
    errno = 0;
    double v = s ? strtod(s, &end) : 0;
    if (!s || end == s || *end || errno || !(v >= lo && v <= hi))
        return -1;
    *out = (float)v;
    return 0;
}

/* ---------------------------------------------------------------- scenes */

struct eval_ctx {
    struct cb_player_config config; /* the ini files (and, except for train-table, the table) */
    struct render_scene scene;
    struct renderer rd;
    struct render_frame frame;
    struct cb_player player;
    struct eval_landmarks landmarks;
};

/* Draws frame k's scene and camera from the stream (seed, k): the viewer
 * standing anywhere on the carpet, head yaw and pitch in their usual range,
 * 0..4 other robots, the ball (in 3 of 4 frames inside the viewing cone,
 * 0.25..5 m away, else anywhere on the field). Writes the joint angles and
 * the viewer's pose. */
static void draw_scene(struct eval_ctx *e, uint64_t seed, int k, int width, float q[CB_JOINT_COUNT],
                       struct cb_pose2d *pose)
{
    struct cb_rng rng;
    const struct cb_field *f = &cb_field_2008;
    cb_rng_seed(&rng, seed, 0x5eedu + (uint64_t)k);
    float hx = 0.5f * f->carpet_length - 0.2f, hy = 0.5f * f->carpet_width - 0.2f;
    *pose = cb_pose2d_make(cb_rng_range(&rng, -hx, hx), cb_rng_range(&rng, -hy, hy),
                           cb_rng_range(&rng, -CB_PI, CB_PI));
    float yaw = cb_rng_range(&rng, -1.0f, 1.0f), pitch = cb_rng_range(&rng, -0.2f, 0.5f);
    memcpy(q, e->config.motion.stand_pose, sizeof(float) * CB_JOINT_COUNT);
    q[CB_HEAD_YAW] = yaw;
    q[CB_HEAD_PITCH] = pitch;
    struct cb_transform3 head;
    render_standing_head(&e->config.body, q, *pose, yaw, pitch, &head);
    struct render_camera cam;
    render_camera_from_head(&cam, &e->config.camera, width, &head);

    render_scene_clear_dynamic(&e->scene);
    struct cb_vec3 ball;
    if (cb_rng_uniform(&rng) < 0.75f) {
        float a = pose->theta + yaw + cb_rng_range(&rng, -0.4f, 0.4f), d = cb_rng_range(&rng, 0.25f, 5.0f);
        ball = cb_vec3_make(pose->x + d * cosf(a), pose->y + d * sinf(a), f->ball_radius);
    } else {
        ball = cb_vec3_make(cb_rng_range(&rng, -0.5f * f->length, 0.5f * f->length),
                            cb_rng_range(&rng, -0.5f * f->width, 0.5f * f->width), f->ball_radius);
    }
    ball.x = fminf(fmaxf(ball.x, -hx), hx);
    ball.y = fminf(fmaxf(ball.y, -hy), hy);
    render_scene_set_ball(&e->scene, ball);
    int n_robots = (int)cb_rng_bounded(&rng, 5);
    for (int i = 0; i < n_robots; i++) {
        float x = cb_rng_range(&rng, -0.5f * f->length, 0.5f * f->length);
        float y = cb_rng_range(&rng, -0.5f * f->width, 0.5f * f->width);
        float dx = x - pose->x, dy = y - pose->y, dbx = x - ball.x, dby = y - ball.y;
        if (dx * dx + dy * dy < 0.3f * 0.3f || dbx * dbx + dby * dby < 0.2f * 0.2f)
            continue; /* not inside the viewer nor on the ball */
        render_scene_add_simple_robot(&e->scene, cb_pose2d_make(x, y, cb_rng_range(&rng, -CB_PI, CB_PI)),
                                      (int)cb_rng_bounded(&rng, 2));
    }
    render_frame_render(&e->rd, &e->scene, &cam, &e->frame);
}

static int load_config(struct eval_ctx *e, const char *dir, int with_table)
{
    struct cb_config_error err;
    char path[1024], msg[512];
    cb_player_default_config(&e->config);
    if (with_table) {
        if (cb_player_load_config(dir, &e->config, &err) == 0)
            return 0;
        fprintf(stderr, "cerberus-eval: %s\n", cb_config_error_format(&err, msg, sizeof msg));
        return -1;
    }
    /* Training makes the table: read the camera, the stand pose and the body alone. */
    snprintf(path, sizeof path, "%s/camera.ini", dir);
    if (cb_config_load_file(path, &cb_camera_param_table, &e->config.camera, &err) == 0) {
        snprintf(path, sizeof path, "%s/motion.ini", dir);
        if (cb_config_load_file(path, &cb_motion_param_table, &e->config.motion, &err) == 0) {
            snprintf(path, sizeof path, "%s/nao_body.ini", dir);
            if (cb_body_load_file(path, &e->config.body, &err) == 0)
                return 0;
        }
    }
    fprintf(stderr, "cerberus-eval: %s\n", cb_config_error_format(&err, msg, sizeof msg));
    return -1;
}

/* ---------------------------------------------------------------- train-table */

#define TRAIN_PER_CLASS_FRAME 600  /* samples drawn per class and frame at most */
#define TRAIN_MAX_SAMPLES 400000
#define TRAIN_ROBOT_BLUE_PRIOR 0.3f /* robot-blue's weight after balancing (see cmd_train) */

static int cmd_train(struct eval_ctx *e, uint64_t seed, int frames, const char *out)
{
    static struct cb_sample samples[TRAIN_MAX_SAMPLES];
    static struct cb_grnn_work work;
    static struct cb_colortable table;
    static int idx[CB_COLOR_NUM][RENDER_MAX_PIXELS / 4];
    int n = 0, per_class[CB_COLOR_NUM] = {0};
    struct cb_rng rng;
    struct render_realism real;
    render_realism_default(&real);
    renderer_init(&e->rd, &real, seed);
    cb_rng_seed(&rng, seed, 77);
    for (int k = 0; k < frames; k++) {
        float q[CB_JOINT_COUNT];
        struct cb_pose2d pose;
        draw_scene(e, seed, k, 320, q, &pose);
        const struct render_frame *fr = &e->frame;
        int cnt[CB_COLOR_NUM] = {0};
        /* Every class: a random subset of its pixels (a reservoir per class,
         * taken from every 4th pixel). */
        for (int p = 0; p < fr->width * fr->height; p += 4) {
            int c = fr->classes[p];
            if (cnt[c] < RENDER_MAX_PIXELS / 4)
                idx[c][cnt[c]++] = p;
        }
        for (int c = 0; c < CB_COLOR_NUM; c++) {
            int take = cnt[c] < TRAIN_PER_CLASS_FRAME ? cnt[c] : TRAIN_PER_CLASS_FRAME;
            for (int i = 0; i < take && n < TRAIN_MAX_SAMPLES; i++) {
                int j = i + (int)cb_rng_bounded(&rng, (uint32_t)(cnt[c] - i));
                int p = idx[c][j];
                idx[c][j] = idx[c][i];
                int u = p % fr->width, v = p / fr->width;
                const uint8_t *m = fr->yuyv + ((size_t)v * (size_t)fr->width + (size_t)(u & ~1)) * 2;
                samples[n].y = m[(u & 1) * 2];
                samples[n].u = m[1];
                samples[n].v = m[3];
                samples[n].cls = (uint8_t)c;
                n++;
                per_class[c]++;
            }
        }
        if ((k + 1) % 20 == 0 || k + 1 == frames)
            fprintf(stderr, "train-table: frame %d/%d, %d samples\n", k + 1, frames, n);
    }
    for (int c = 0; c < CB_COLOR_NUM; c++)
        if (per_class[c] == 0) {
            fprintf(stderr, "cerberus-eval: train-table: no %s pixels in %d frames; render more\n",
                    cb_color_name(c), frames);
            return 1;
        }
    static const float sigmas[] = {3.0f, 4.0f, 6.0f, 8.0f, 11.0f, 15.0f};
    float acc[sizeof sigmas / sizeof sigmas[0]];
    struct cb_grnn_params gp;
    cb_grnn_default_params(&gp);
    /* Robot-blue's U 160 and V 112 sit on the table's 16-level chroma cell
     * edges, so a quarter of its pixels share sky-blue's cell (U 144..159,
     * V 96..111), where vignetting and shading darken the goal's sky-blue
     * to robot-blue's luma. Balanced priors give robot-blue (17x fewer
     * pixels) those cells and the blue posts lose their image-edge pixels;
     * no perceptor reads robot-blue, so its weight is lowered. */
    gp.prior[CB_COLOR_ROBOT_BLUE] = TRAIN_ROBOT_BLUE_PRIOR;
    int best = cb_grnn_select_sigma(&gp, sigmas, (int)(sizeof sigmas / sizeof sigmas[0]), samples, n, 5,
                                    (uint32_t)seed, &work, &table, acc);
    if (best < 0) {
        fprintf(stderr, "cerberus-eval: train-table: no samples\n");
        return 1;
    }
    for (int j = 0; j < (int)(sizeof sigmas / sizeof sigmas[0]); j++)
        printf("train: sigma=%.1f heldout_balanced_accuracy=%.4f\n", sigmas[j], acc[j]);
    struct cb_config_error err;
    char msg[512];
    if (cb_colortable_save_file(out, &table, &err) != 0) {
        fprintf(stderr, "cerberus-eval: %s\n", cb_config_error_format(&err, msg, sizeof msg));
        return 1;
    }
    int cells = 0;
    for (int i = 0; i < CB_COLORTABLE_SIZE; i++)
        cells += table.cls[i] != CB_COLOR_NONE;
    printf("train: frames=%d seed=%llu samples=%d sigma=%.1f y_scale=%.1f heldout_balanced_accuracy=%.4f "
           "cells=%d out=%s\n",
           frames, (unsigned long long)seed, n, gp.sigma, gp.y_scale, acc[best], cells, out);
    return 0;
}

/* ---------------------------------------------------------------- colour */

static int cmd_colour(struct eval_ctx *e, uint64_t seed, int frames, float gain, int have_gain)
{
    struct render_realism real;
    long n[CB_COLOR_NUM] = {0}, ok[CB_COLOR_NUM] = {0};
    long room_n = 0, room_ok = 0;
    render_realism_default(&real);
    if (have_gain)
        real.gain = gain;
    renderer_init(&e->rd, &real, seed);
    for (int k = 0; k < frames; k++) {
        float q[CB_JOINT_COUNT];
        struct cb_pose2d pose;
        draw_scene(e, seed, k, 320, q, &pose);
        const struct render_frame *fr = &e->frame;
        for (int v = 0; v < fr->height; v++)
            for (int u = 0; u < fr->width; u++) {
                const uint8_t *m = fr->yuyv + ((size_t)v * (size_t)fr->width + (size_t)(u & ~1)) * 2;
                int t = fr->classes[v * fr->width + u];
                int c = cb_colortable_classify(&e->config.colortable, m[(u & 1) * 2], m[1], m[3]);
                int mat = RENDER_CODE_MATERIAL(fr->code[v * fr->width + u]);
                if (mat <= RENDER_MAT_CEILING) { /* the room beyond the carpet: not a field pixel */
                    room_n++;
                    room_ok += c == t;
                    continue;
                }
                n[t]++;
                ok[t] += c == t;
            }
        if ((k + 1) % 50 == 0)
            fprintf(stderr, "colour: frame %d/%d\n", k + 1, frames);
    }
    long fn = 0, fok = 0;
    for (int c = 0; c < CB_COLOR_NUM; c++) {
        printf("colour: class=%s pixels=%ld accuracy=%.4f\n", cb_color_name(c), n[c],
               n[c] ? (double)ok[c] / (double)n[c] : 0.0);
    }
    for (int c = 0; c < CB_COLOR_NUM; c++)
        fn += n[c], fok += ok[c];
    printf("colour: frames=%d seed=%llu gain=%.2f pixels=%ld room_pixels=%ld room_accuracy=%.4f accuracy=%.4f\n",
           frames, (unsigned long long)seed, have_gain ? gain : real.gain, fn, room_n,
           room_n ? (double)room_ok / (double)room_n : 0.0, fn ? (double)fok / (double)fn : 0.0);
    return 0;
}

/* ---------------------------------------------------------------- vision */

static int cmp_float(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static float quantile(float *v, int n, float q)
{
    if (n == 0)
        return 0.0f;
    qsort(v, (size_t)n, sizeof *v, cmp_float);
    int i = (int)ceilf(q * (float)n) - 1;
    return v[i < 0 ? 0 : (i >= n ? n - 1 : i)];
}

static float wrap(float a)
{
    while (a > CB_PI)
        a -= 2.0f * CB_PI;
    while (a < -CB_PI)
        a += 2.0f * CB_PI;
    return a;
}

#define EVAL_MAX_FRAMES 100000

static int cmd_vision(struct eval_ctx *e, uint64_t seed, int frames, int res, const char *dump)
{
    static float dist_err[EVAL_MAX_FRAMES], bear_err[EVAL_MAX_FRAMES];
    int n_err = 0, percepts = 0, tp = 0, near_n = 0, near_hit = 0, far_n = 0, far_hit = 0, cam_ok = 0;
    struct render_realism real;
    FILE *df = NULL;
    render_realism_default(&real);
    renderer_init(&e->rd, &real, seed);
    cb_player_init(&e->player, &e->config, seed);
    eval_landmarks_reset(&e->landmarks);
    if (dump) {
        df = fopen(dump, "wb");
        struct eval_dump_header h = {EVAL_DUMP_MAGIC, res, res * 3 / 4, frames, (int)sizeof(struct cb_camera)};
        if (!df || fwrite(&h, sizeof h, 1, df) != 1) {
            fprintf(stderr, "cerberus-eval: cannot write %s: %s\n", dump, strerror(errno));
            return 1;
        }
    }
    for (int k = 0; k < frames; k++) {
        float q[CB_JOINT_COUNT];
        struct cb_pose2d pose;
        draw_scene(e, seed, k, res, q, &pose);
        const struct render_frame *fr = &e->frame;
        struct cb_sensors s;
        memset(&s, 0, sizeof s);
        memcpy(s.joint_angle, q, sizeof s.joint_angle);
        struct cb_image img = {fr->yuyv, fr->width, fr->height, (cb_time_us)k * 33333, (uint32_t)k};
        s.stamp = img.stamp;
        cb_player_cognition(&e->player, &img, &s, img.stamp);
        const struct cb_percepts *pc = &e->player.robot.percepts;
        cam_ok += e->player.robot.camera.valid;
        e->landmarks.dbg_goals = &e->player.vision.goals;
        e->landmarks.dbg_image = &img;
        e->landmarks.dbg_table = &e->player.vision.table;
        eval_landmarks_frame(&e->landmarks, fr, pose, &e->player.robot.camera, pc);
        if (getenv("EVAL_DEBUG_FRAME") && atoi(getenv("EVAL_DEBUG_FRAME")) == k)
            eval_landmarks_debug(fr, &e->player.robot.camera, &e->player.vision.goals, pc,
                                 getenv("EVAL_DEBUG_CLASSIFIED") ? &img : NULL, &e->player.vision.table,
                                 "/tmp/lm/debug.png");
        if (df && (fwrite(&e->player.robot.camera, sizeof(struct cb_camera), 1, df) != 1 ||
                   fwrite(fr->yuyv, (size_t)fr->width * (size_t)fr->height * 2, 1, df) != 1)) {
            fprintf(stderr, "cerberus-eval: cannot write %s: %s\n", dump, strerror(errno));
            fclose(df);
            return 1;
        }
        /* Truth in the robot frame (ground under the torso, x its heading). */
        const struct render_object *b = &fr->objects[e->scene.ball_object];
        float c = cosf(pose.theta), sn = sinf(pose.theta), dx = b->pos.x - pose.x, dy = b->pos.y - pose.y;
        float bx = c * dx + sn * dy, by = -sn * dx + c * dy;
        float tdist = sqrtf(bx * bx + by * by), tbear = atan2f(by, bx);
        float disc = CB_PI * b->radius_px * b->radius_px;
        int in_view = b->visible && b->in_front && (float)b->pixels >= 0.5f * disc;
        int hit = 0;
        for (int i = 0; i < pc->n_balls; i++) {
            const struct cb_ball_percept *bp = &pc->balls[i];
            float du = (float)bp->u - (b->u - 0.5f), dv = (float)bp->v - (b->v - 0.5f);
            float tol = fmaxf(1.5f * b->radius_px, 4.0f);
            int match = b->visible && b->in_front && du * du + dv * dv <= tol * tol;
            percepts++;
            tp += match;
            if (match && !hit && in_view && n_err < EVAL_MAX_FRAMES) {
                dist_err[n_err] = fabsf(bp->dist - tdist) / tdist;
                bear_err[n_err] = fabsf(wrap(bp->bearing - tbear)) * (float)(180.0f / CB_PI);
                n_err++;
            }
            hit |= match;
        }
        if (in_view) {
            if (tdist <= 3.0f)
                near_n++, near_hit += hit;
            else
                far_n++, far_hit += hit;
        }
        if ((k + 1) % 100 == 0)
            fprintf(stderr, "vision: frame %d/%d\n", k + 1, frames);
    }
    if (df && fclose(df) != 0) {
        fprintf(stderr, "cerberus-eval: cannot write %s: %s\n", dump, strerror(errno));
        return 1;
    }
    float dmed = quantile(dist_err, n_err, 0.5f), d90 = quantile(dist_err, n_err, 0.9f);
    float bmed = quantile(bear_err, n_err, 0.5f), b90 = quantile(bear_err, n_err, 0.9f);
    printf("vision: object=ball percepts=%d true=%d in_view_3m=%d in_view_far=%d precision=%.4f recall_3m=%.4f "
           "recall_far=%.4f dist_rel_med=%.4f dist_rel_p90=%.4f bearing_deg_med=%.3f bearing_deg_p90=%.3f\n",
           percepts, tp, near_n, far_n, percepts ? (double)tp / percepts : 1.0,
           near_n ? (double)near_hit / near_n : 0.0, far_n ? (double)far_hit / far_n : 0.0, dmed, d90, bmed, b90);
    eval_landmarks_print(&e->landmarks);
    printf("vision: frames=%d seed=%llu res=%dx%d camera_valid=%d scanned_px_last=%d\n", frames,
           (unsigned long long)seed, res, res * 3 / 4, cam_ok, e->player.vision.scan.pixels);
    return 0;
}

/* ---------------------------------------------------------------- fit-distance */

static int cmd_fit_distance(struct eval_ctx *e, uint64_t seed, int frames, const char *out)
{
    static struct eval_distance_pairs pairs;
    struct render_realism real;
    render_realism_default(&real);
    renderer_init(&e->rd, &real, seed);
    cb_player_init(&e->player, &e->config, seed);
    memset(pairs.n, 0, sizeof pairs.n);
    for (int k = 0; k < frames; k++) {
        float q[CB_JOINT_COUNT];
        struct cb_pose2d pose;
        struct cb_sensors s;
        draw_scene(e, seed, k, 320, q, &pose);
        const struct render_frame *fr = &e->frame;
        memset(&s, 0, sizeof s);
        memcpy(s.joint_angle, q, sizeof s.joint_angle);
        struct cb_image img = {fr->yuyv, fr->width, fr->height, (cb_time_us)k * 33333, (uint32_t)k};
        s.stamp = img.stamp;
        cb_player_cognition(&e->player, &img, &s, img.stamp);
        if (e->player.robot.camera.valid)
            eval_landmarks_distance_pairs(fr, pose, &e->player.robot.camera, &e->player.vision.goals,
                                          &e->player.robot.percepts, &pairs);
        if ((k + 1) % 200 == 0)
            fprintf(stderr, "fit-distance: frame %d/%d\n", k + 1, frames);
    }
    struct cb_distance_params dp;
    cb_distance_default_params(&dp);
    FILE *f = fopen(out, "w");
    if (!f) {
        fprintf(stderr, "cerberus-eval: cannot write %s: %s\n", out, strerror(errno));
        return 1;
    }
    fprintf(f, "; Distance models y = a * x^b + c (src/vision/distance_model.c): y the distance (m) from the\n"
               "; camera's ground point, x the size in px at 320 px width. Written by\n"
               "; `cerberus-eval fit-distance --seed %llu --frames %d` (Levenberg-Marquardt on the renderer's truth).\n",
            (unsigned long long)seed, frames);
    for (int m = 0; m < CB_DIST_FEATURE_NUM; m++) {
        struct cb_distance_model dm = dp.model[m];
        float rms = 0.0f;
        static float wt[EVAL_MAX_PAIRS];
        for (int i = 0; i < pairs.n[m]; i++)
            wt[i] = 1.0f / (pairs.y[m][i] * pairs.y[m][i]); /* relative errors: a far post is no noisier in % */
        int ok = pairs.n[m] >= 3;
        /* Trimmed least squares: the pairs include bars cut by occluders or
         * merged with a neighbour; three times, drop those whose relative
         * residual from the current model (first the pinhole default) is
         * over 3 sigma (1.4826 MAD) and refit on the rest. */
        static float tx[EVAL_MAX_PAIRS], ty[EVAL_MAX_PAIRS], rr[EVAL_MAX_PAIRS];
        int nt = pairs.n[m];
        for (int round = 0; round < 3 && ok; round++) {
            int n = 0;
            static float tw[EVAL_MAX_PAIRS];
            for (int i = 0; i < pairs.n[m]; i++)
                rr[i] = fabsf(cb_distance_model_eval(&dm, pairs.x[m][i]) - pairs.y[m][i]) / pairs.y[m][i];
            memcpy(tx, rr, sizeof(float) * (size_t)pairs.n[m]);
            float lim = 3.0f * 1.4826f * quantile(tx, pairs.n[m], 0.5f);
            for (int i = 0; i < pairs.n[m]; i++)
                if (rr[i] <= lim) {
                    tx[n] = pairs.x[m][i];
                    tw[n] = wt[i];
                    ty[n++] = pairs.y[m][i];
                }
            nt = n;
            ok = cb_distance_model_fit(tx, ty, tw, n, 100, &dm, &rms) == 0;
        }
        if (!ok)
            dm = dp.model[m];
        if (getenv("EVAL_DEBUG"))
            for (int i = 0; i < pairs.n[m]; i++)
                fprintf(stderr, "pair %d %.2f %.3f\n", m, (double)pairs.x[m][i], (double)pairs.y[m][i]);
        /* Median relative error of the fitted model on its own pairs. */
        static float rel[EVAL_MAX_PAIRS];
        for (int i = 0; i < pairs.n[m]; i++)
            rel[i] = fabsf(cb_distance_model_eval(&dm, pairs.x[m][i]) - pairs.y[m][i]) / pairs.y[m][i];
        printf("fit: model=%s pairs=%d inliers=%d fitted=%d a=%.4g b=%.4g c=%.4g rms_rel=%.4f rel_err_med=%.4f\n",
               cb_distance_feature_name(m), pairs.n[m], nt, ok, (double)dm.a, (double)dm.b, (double)dm.c, (double)rms,
               (double)quantile(rel, pairs.n[m], 0.5f));
        fprintf(f, "\n[%s]\na = %.4g\nb = %.4g\nc = %.4g\n", cb_distance_feature_name(m), (double)dm.a,
                (double)dm.b, (double)dm.c);
    }
    if (fclose(f) != 0) {
        fprintf(stderr, "cerberus-eval: cannot write %s: %s\n", out, strerror(errno));
        return 1;
    }
    printf("fit: frames=%d seed=%llu out=%s\n", frames, (unsigned long long)seed, out);
    return 0;
}

int main(int argc, char **argv)
{
    long seed = -1, frames = -1, res = 320;
    float gain = 1.0f;
    int have_gain = 0;
    const char *out = NULL, *dump = NULL, *config_dir = "config";
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        fputs(usage, stdout);
        return 0;
    }
    if (argc < 2)
        return bad("a command is required (colour, vision, train-table, fit-distance, loc)", "");
    const char *cmd = argv[1];
    if (!strcmp(cmd, "loc"))
        return eval_loc_main(argc - 1, argv + 1);
    if (strcmp(cmd, "colour") && strcmp(cmd, "vision") && strcmp(cmd, "train-table") && strcmp(cmd, "fit-distance"))
        return bad("unknown command", cmd);
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--seed")) {
            if (parse_long(v, 0, 1000000000L, &seed))
                return bad("--seed wants an integer 0..1e9", v);
            i++;
        } else if (!strcmp(a, "--frames")) {
            if (parse_long(v, 1, EVAL_MAX_FRAMES, &frames))
                return bad("--frames wants an integer 1..100000", v);
            i++;
        } else if (!strcmp(a, "--res") && !strcmp(cmd, "vision")) {
            if (parse_long(v, 320, 640, &res) || (res != 320 && res != 640))
                return bad("--res wants 320 or 640", v);
            i++;
        } else if (!strcmp(a, "--gain") && !strcmp(cmd, "colour")) {
            if (parse_float(v, 0.2f, 5.0f, &gain))
                return bad("--gain wants a number 0.2..5", v);
            have_gain = 1;
            i++;
        } else if (!strcmp(a, "--out") && (!strcmp(cmd, "train-table") || !strcmp(cmd, "fit-distance"))) {
            if (!v)
                return bad("--out wants a file", v);
            out = v;
            i++;
        } else if (!strcmp(a, "--dump") && !strcmp(cmd, "vision")) {
            if (!v)
                return bad("--dump wants a file", v);
            dump = v;
            i++;
        } else if (!strcmp(a, "--config")) {
            if (!v)
                return bad("--config wants a directory", v);
            config_dir = v;
            i++;
        } else {
            return bad("unknown argument", a);
        }
    }
    if (seed < 0)
        return bad("--seed is required", "");
    if (frames < 0)
        return bad("--frames is required", "");
    if (!strcmp(cmd, "train-table") && !out)
        return bad("--out is required", "");
    struct eval_ctx *e = malloc(sizeof *e);
    if (!e) {
        fprintf(stderr, "cerberus-eval: out of memory\n");
        return 1;
    }
    memset(e, 0, sizeof *e);
    if (load_config(e, config_dir, strcmp(cmd, "train-table") != 0) != 0)
        return 1;
    render_scene_init(&e->scene, &cb_field_2008, (uint64_t)seed);
    int rc;
    if (!strcmp(cmd, "train-table"))
        rc = cmd_train(e, (uint64_t)seed, (int)frames, out);
    else if (!strcmp(cmd, "fit-distance"))
        rc = cmd_fit_distance(e, (uint64_t)seed, (int)frames, out ? out : "config/distance.ini");
    else if (!strcmp(cmd, "colour"))
        rc = cmd_colour(e, (uint64_t)seed, (int)frames, gain, have_gain);
    else
        rc = cmd_vision(e, (uint64_t)seed, (int)frames, (int)res, dump);
    free(e);
    return rc;
}
