/* Test helper: a tiny ray caster for landmark tests. A scene (robot frame,
 * ground z = 0) of field lines and a circle painted on green carpet, goal
 * posts (vertical rods) and crossbars (horizontal rods), seen by a
 * synth_scene_camera; every pixel gets one class colour, and synth_scene_table
 * classifies those colours back. Static functions only. */
#ifndef CB_TEST_SYNTH_SCENE_H
#define CB_TEST_SYNTH_SCENE_H

#include <math.h>
#include <string.h>

#include "cb/camera_matrix.h"
#include "cb/color.h"
#include "cb/colortable.h"
#include "cb/vision.h"

#define SYNTH_MAX_SEGS 16
#define SYNTH_MAX_RODS 8

struct synth_rod {
    struct cb_vec3 a, b; /* m, axis ends */
    float r;             /* m */
    int cls;             /* enum cb_color */
};

struct synth_scene {
    struct cb_vec2 seg_a[SYNTH_MAX_SEGS], seg_b[SYNTH_MAX_SEGS]; /* line centres, m */
    int n_segs;
    struct cb_vec2 circle_c;                                     /* m */
    float circle_r;                                              /* m; 0: no circle */
    float line_half;                                             /* m, half the line width */
    struct synth_rod rods[SYNTH_MAX_RODS];
    int n_rods;
};

/* A camera 0.45 m above the ground 5 cm ahead of the robot origin, pitched
 * down by pitch (rad), yawed by yaw, rolled by roll. */
static inline void synth_scene_camera(float pitch, float yaw, float roll, int w, int h, struct cb_camera *cam)
{
    struct cb_camera_params cp;
    struct cb_mat3 rz = cb_mat3_rot_z(yaw), ry = cb_mat3_rot_y(pitch), rx = cb_mat3_rot_x(roll), rzy;
    cb_camera_default_params(&cp);
    rzy = cb_mat3_mul(&rz, &ry);
    struct cb_transform3 t = cb_transform3_make(cb_mat3_mul(&rzy, &rx), cb_vec3_make(0.05f, 0.0f, 0.45f));
    cb_camera_from_pose(&cp, &t, w, h, 0, cam);
}

static inline void synth_scene_init(struct synth_scene *s)
{
    memset(s, 0, sizeof *s);
    s->line_half = 0.025f;
}

static inline void synth_scene_line(struct synth_scene *s, float ax, float ay, float bx, float by)
{
    s->seg_a[s->n_segs] = cb_vec2_make(ax, ay);
    s->seg_b[s->n_segs] = cb_vec2_make(bx, by);
    s->n_segs++;
}

static inline void synth_scene_rod(struct synth_scene *s, struct cb_vec3 a, struct cb_vec3 b, float r, int cls)
{
    s->rods[s->n_rods].a = a;
    s->rods[s->n_rods].b = b;
    s->rods[s->n_rods].r = r;
    s->rods[s->n_rods].cls = cls;
    s->n_rods++;
}

/* A 2008 goal (posts 1.4 m apart, 0.8 m high, 10 cm thick, 5 cm crossbar)
 * whose goal line crosses the robot's x axis at x, facing the robot. */
static inline void synth_scene_goal(struct synth_scene *s, float x, float y, int cls, int with_crossbar)
{
    synth_scene_rod(s, cb_vec3_make(x, y + 0.7f, 0.0f), cb_vec3_make(x, y + 0.7f, 0.8f), 0.05f, cls);
    synth_scene_rod(s, cb_vec3_make(x, y - 0.7f, 0.0f), cb_vec3_make(x, y - 0.7f, 0.8f), 0.05f, cls);
    if (with_crossbar)
        synth_scene_rod(s, cb_vec3_make(x, y + 0.7f, 0.775f), cb_vec3_make(x, y - 0.7f, 0.775f), 0.025f, cls);
}

/* Ray parameter where the ray o + t d enters a vertical rod (a true
 * cylinder, flat ends), or -1. */
static inline float synth_vertical_hit(const struct synth_rod *r, struct cb_vec3 o, struct cb_vec3 d)
{
    float px = o.x - r->a.x, py = o.y - r->a.y, A = d.x * d.x + d.y * d.y;
    float B = 2.0f * (px * d.x + py * d.y), C = px * px + py * py - r->r * r->r, D = B * B - 4.0f * A * C;
    float z0 = fminf(r->a.z, r->b.z), z1 = fmaxf(r->a.z, r->b.z);
    if (A < 1e-12f || D < 0.0f)
        return -1.0f;
    float t = (-B - sqrtf(D)) / (2.0f * A), z = o.z + t * d.z;
    return t > 0.0f && z >= z0 && z <= z1 ? t : -1.0f;
}

/* Ray parameter where the ray o + t d first comes within the rod's radius of
 * its axis segment (closest approach; good enough for the thin crossbar;
 * vertical rods are true cylinders), or -1. */
static inline float synth_rod_hit(const struct synth_rod *r, struct cb_vec3 o, struct cb_vec3 d)
{
    if (fabsf(r->a.x - r->b.x) < 1e-6f && fabsf(r->a.y - r->b.y) < 1e-6f)
        return synth_vertical_hit(r, o, d);
    struct cb_vec3 u = cb_vec3_sub(r->b, r->a), w0 = cb_vec3_sub(o, r->a);
    float a = cb_vec3_dot(d, d), b = cb_vec3_dot(d, u), c = cb_vec3_dot(u, u);
    float dd = cb_vec3_dot(d, w0), e = cb_vec3_dot(u, w0), den = a * c - b * b;
    float t, s;
    if (den < 1e-9f)
        return -1.0f;
    t = (b * e - c * dd) / den;
    s = (a * e - b * dd) / den;
    if (s < 0.0f || s > 1.0f || t <= 0.0f)
        return -1.0f;
    struct cb_vec3 p = cb_vec3_add(o, cb_vec3_scale(d, t)), q = cb_vec3_add(r->a, cb_vec3_scale(u, s));
    return cb_vec3_norm(cb_vec3_sub(p, q)) <= r->r ? t : -1.0f;
}

static inline int synth_ground_class(const struct synth_scene *s, struct cb_vec2 g)
{
    for (int k = 0; k < s->n_segs; k++) {
        struct cb_vec2 ab = cb_vec2_sub(s->seg_b[k], s->seg_a[k]), ag = cb_vec2_sub(g, s->seg_a[k]);
        float l2 = cb_vec2_dot(ab, ab), t = l2 > 0.0f ? cb_vec2_dot(ag, ab) / l2 : 0.0f;
        t = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
        if (cb_vec2_dist(g, cb_vec2_add(s->seg_a[k], cb_vec2_scale(ab, t))) <= s->line_half)
            return CB_COLOR_WHITE;
    }
    if (s->circle_r > 0.0f && fabsf(cb_vec2_dist(g, s->circle_c) - s->circle_r) <= s->line_half)
        return CB_COLOR_WHITE;
    return CB_COLOR_GREEN;
}

static inline void synth_class_yuv(int cls, uint8_t yuv[3])
{
    switch (cls) {
    case CB_COLOR_GREEN: yuv[0] = 80, yuv[1] = 110, yuv[2] = 110; break;
    case CB_COLOR_WHITE: yuv[0] = 200, yuv[1] = 130, yuv[2] = 130; break;
    case CB_COLOR_BLUE: yuv[0] = 90, yuv[1] = 150, yuv[2] = 100; break;
    case CB_COLOR_YELLOW: yuv[0] = 150, yuv[1] = 80, yuv[2] = 150; break;
    case CB_COLOR_ROBOT_BLUE: yuv[0] = 60, yuv[1] = 170, yuv[2] = 110; break;
    case CB_COLOR_RED: yuv[0] = 80, yuv[1] = 110, yuv[2] = 190; break;
    default: yuv[0] = 40, yuv[1] = 130, yuv[2] = 130; break;
    }
}

/* The table classifying synth_class_yuv's colours (every Y for the
 * coloured classes; white only when bright, so dark grey is none). */
static inline void synth_scene_table(struct cb_colortable *t)
{
    uint8_t c[3];
    cb_colortable_clear(t);
    for (int y = 0; y < 256; y += 4) {
        synth_class_yuv(CB_COLOR_GREEN, c);
        t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_GREEN;
        synth_class_yuv(CB_COLOR_BLUE, c);
        t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_BLUE;
        synth_class_yuv(CB_COLOR_YELLOW, c);
        t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_YELLOW;
        synth_class_yuv(CB_COLOR_ROBOT_BLUE, c);
        t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_ROBOT_BLUE;
        synth_class_yuv(CB_COLOR_RED, c);
        t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_RED;
        synth_class_yuv(CB_COLOR_WHITE, c);
        if (y >= 160)
            t->cls[cb_colortable_index(y, c[1], c[2])] = CB_COLOR_WHITE;
    }
}

/* Ray-casts s through cam into yuyv (w x h): one class per macropixel
 * (its left pixel's), so chroma never mixes two classes. */
static inline void synth_scene_render(const struct synth_scene *s, const struct cb_camera *cam, uint8_t *yuyv, int w, int h)
{
    const struct cb_vec3 o = cam->camera_to_robot.trans;
    for (int v = 0; v < h; v++)
        for (int u = 0; u < w; u += 2) {
            struct cb_vec3 d = cb_camera_ray(cam, (float)u, (float)v);
            int cls = CB_COLOR_NONE;
            float best = 1e9f;
            for (int k = 0; k < s->n_rods; k++) {
                float t = synth_rod_hit(&s->rods[k], o, d);
                if (t > 0.0f && t < best)
                    best = t, cls = s->rods[k].cls;
            }
            if (d.z < 0.0f) {
                float t = -o.z / d.z;
                if (t < best && t < 30.0f)
                    cls = synth_ground_class(s, cb_vec2_make(o.x + t * d.x, o.y + t * d.y));
            }
            uint8_t c[3], *p = yuyv + ((long)v * w + u) * 2;
            synth_class_yuv(cls, c);
            p[0] = c[0], p[1] = c[1], p[2] = c[0], p[3] = c[2];
        }
}

/* Renders s at 320x240 into pixels (320 * 240 * 2 bytes) from a camera
 * pitched down by pitch (rad) and runs the whole vision step on it with the
 * synthetic table and default params (attacking the yellow goal). */
static inline void synth_scene_vision(const struct synth_scene *s, float pitch, uint8_t *pixels, struct cb_vision *vision,
                                      struct cb_colortable *table, struct cb_percepts *out)
{
    struct cb_vision_params vp;
    struct cb_camera cam;
    struct cb_image img = {pixels, 320, 240, 0, 0};
    cb_vision_default_params(&vp);
    synth_scene_table(table);
    synth_scene_camera(pitch, 0.0f, 0.0f, 320, 240, &cam);
    synth_scene_render(s, &cam, pixels, 320, 240);
    cb_vision_init(vision, &vp);
    cb_vision_set_colortable(vision, table);
    cb_vision_step(vision, &vp, &img, &cam, out);
}

#endif
