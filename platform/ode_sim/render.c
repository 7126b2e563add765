/* The camera renderer's core (render.h): scene, projection, rasterisation,
 * realism and ground truth. No ODE here. */
#include "render.h"

#include <float.h>
#include <math.h>
#include <string.h>
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
#include <emmintrin.h>
#endif

#include "cb/game.h"
#include "cb/world.h"

/* ------------------------------------------------------------ materials */

struct material {
    uint8_t y, u, v;
    uint8_t cls;
};

/* See render.h for where the numbers come from. */
static const struct material materials[RENDER_MAT_NUM] = {
    [RENDER_MAT_FLOOR] = {88, 124, 134, CB_COLOR_NONE},
    [RENDER_MAT_WALL] = {146, 125, 131, CB_COLOR_NONE},
    [RENDER_MAT_CURTAIN] = {34, 129, 127, CB_COLOR_NONE},
    [RENDER_MAT_CEILING] = {112, 127, 126, CB_COLOR_NONE},
    [RENDER_MAT_GREEN] = {76, 118, 118, CB_COLOR_GREEN},
    [RENDER_MAT_WHITE] = {168, 120, 129, CB_COLOR_WHITE},
    [RENDER_MAT_YELLOW] = {150, 80, 145, CB_COLOR_YELLOW},
    [RENDER_MAT_SKYBLUE] = {87, 147, 109, CB_COLOR_BLUE},
    [RENDER_MAT_ORANGE] = {118, 93, 175, CB_COLOR_ORANGE},
    [RENDER_MAT_GREY] = {120, 126, 129, CB_COLOR_NONE},
    [RENDER_MAT_RED] = {80, 110, 180, CB_COLOR_RED},
    [RENDER_MAT_ROBOT_BLUE] = {60, 160, 112, CB_COLOR_ROBOT_BLUE},
    [RENDER_MAT_DARK] = {42, 128, 128, CB_COLOR_NONE},
};

int render_material_class(int m)
{
    return (m >= 0 && m < RENDER_MAT_NUM) ? materials[m].cls : CB_COLOR_NONE;
}

void render_material_yuv(int m, uint8_t yuv[3])
{
    if (m < 0 || m >= RENDER_MAT_NUM)
        m = RENDER_MAT_FLOOR;
    yuv[0] = materials[m].y;
    yuv[1] = materials[m].u;
    yuv[2] = materials[m].v;
}

const char *render_object_type_name(int type)
{
    static const char *const names[RENDER_OBJ_TYPE_NUM] = {"post", "crossbar", "ball", "robot", "line",
                                                           "circle", "corner_l", "corner_t"};
    return (type >= 0 && type < RENDER_OBJ_TYPE_NUM) ? names[type] : "?";
}

/* ------------------------------------------------------------ small maths */

static struct cb_vec3 v3(float x, float y, float z)
{
    struct cb_vec3 r = {x, y, z};
    return r;
}

static struct cb_vec3 col(const struct cb_mat3 *m, int c)
{
    return v3(m->m[0][c], m->m[1][c], m->m[2][c]);
}

/* m^T v */
static struct cb_vec3 mul_t(const struct cb_mat3 *m, struct cb_vec3 v)
{
    return v3(m->m[0][0] * v.x + m->m[1][0] * v.y + m->m[2][0] * v.z,
              m->m[0][1] * v.x + m->m[1][1] * v.y + m->m[2][1] * v.z,
              m->m[0][2] * v.x + m->m[1][2] * v.y + m->m[2][2] * v.z);
}

static float clampf(float x, float lo, float hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

/* fminf and fmaxf for operands that are not NaN (no libm call) */
static float min2f(float a, float b)
{
    return b < a ? b : a;
}

static float max2f(float a, float b)
{
    return b > a ? b : a;
}

/* ------------------------------------------------------------ scene */

static int add_object(struct render_scene *s, int type, int kind, struct cb_vec3 pos, struct cb_vec3 pos2)
{
    if (s->n_objects >= RENDER_MAX_OBJECTS || s->n_objects >= 255)
        return -1;
    struct render_object *o = &s->objects[s->n_objects];
    memset(o, 0, sizeof *o);
    o->type = type;
    o->kind = kind;
    o->pos = pos;
    o->pos2 = pos2;
    return s->n_objects++;
}

int render_scene_add_prim(struct render_scene *s, const struct render_prim *p)
{
    if (s->n_prims >= RENDER_MAX_PRIMS || p->object < 0 || p->object >= s->n_objects)
        return -1;
    s->prims[s->n_prims++] = *p;
    return 0;
}

/* A cylinder from a to b (world), radius r. */
static void add_rod(struct render_scene *s, struct cb_vec3 a, struct cb_vec3 b, float r, int mat, int object,
                    float shade)
{
    struct cb_vec3 axis = cb_vec3_sub(b, a);
    float len = cb_vec3_norm(axis);
    struct cb_vec3 z = cb_vec3_scale(axis, 1.0f / len);
    struct cb_vec3 helper = fabsf(z.z) < 0.9f ? v3(0, 0, 1) : v3(1, 0, 0);
    struct cb_vec3 x = cb_vec3_normalize(cb_vec3_cross(helper, z));
    struct cb_vec3 y = cb_vec3_cross(z, x);
    struct render_prim p;
    memset(&p, 0, sizeof p);
    p.kind = RENDER_PRIM_CYLINDER;
    p.material = mat;
    p.object = object;
    p.pose.rot.m[0][0] = x.x, p.pose.rot.m[1][0] = x.y, p.pose.rot.m[2][0] = x.z;
    p.pose.rot.m[0][1] = y.x, p.pose.rot.m[1][1] = y.y, p.pose.rot.m[2][1] = y.z;
    p.pose.rot.m[0][2] = z.x, p.pose.rot.m[1][2] = z.y, p.pose.rot.m[2][2] = z.z;
    p.pose.trans = cb_vec3_scale(cb_vec3_add(a, b), 0.5f);
    p.size[0] = r;
    p.size[1] = 0.5f * len;
    p.shade = shade;
    render_scene_add_prim(s, &p);
}

static float dist_to_segment(float px, float py, const struct cb_field_line *l)
{
    float dx = l->b.x - l->a.x, dy = l->b.y - l->a.y;
    float len2 = dx * dx + dy * dy;
    float t = len2 > 0.0f ? ((px - l->a.x) * dx + (py - l->a.y) * dy) / len2 : 0.0f;
    t = clampf(t, 0.0f, 1.0f);
    float ex = l->a.x + t * dx - px, ey = l->a.y + t * dy - py;
    return sqrtf(ex * ex + ey * ey);
}

/* Smooth value noise for the carpet: a coarse random grid, bilinear. */
#define CARPET_GRID 48
static void build_texture(struct render_scene *s, uint64_t seed)
{
    const struct cb_field *f = &s->field;
    struct cb_rng rng;
    cb_rng_seed(&rng, seed, 77);
    float coarse[CARPET_GRID][CARPET_GRID];
    for (int a = 0; a < CARPET_GRID; a++)
        for (int b = 0; b < CARPET_GRID; b++)
            coarse[a][b] = cb_rng_gaussian(&rng, 0.0f, 4.0f);
    s->tex_w = (int)ceilf(f->carpet_length / RENDER_TEXEL - 1e-3f);
    s->tex_h = (int)ceilf(f->carpet_width / RENDER_TEXEL - 1e-3f);
    if (s->tex_w > RENDER_TEX_MAX_W)
        s->tex_w = RENDER_TEX_MAX_W;
    if (s->tex_h > RENDER_TEX_MAX_H)
        s->tex_h = RENDER_TEX_MAX_H;
    s->tex_x0 = -0.5f * (float)s->tex_w * RENDER_TEXEL;
    s->tex_y0 = -0.5f * (float)s->tex_h * RENDER_TEXEL;
    float half = 0.5f * f->line_width;
    float cell = 0.25f; /* m per coarse cell */
    for (int ty = 0; ty < s->tex_h; ty++) {
        float y = s->tex_y0 + ((float)ty + 0.5f) * RENDER_TEXEL;
        for (int tx = 0; tx < s->tex_w; tx++) {
            float x = s->tex_x0 + ((float)tx + 0.5f) * RENDER_TEXEL;
            int white = fabsf(sqrtf(x * x + y * y) - f->circle_radius) <= half;
            for (int k = 0; k < f->n_lines && !white; k++)
                white = dist_to_segment(x, y, &f->lines[k]) <= half;
            float gx = (x - s->tex_x0) / cell, gy = (y - s->tex_y0) / cell;
            int ix = (int)gx, iy = (int)gy;
            float fx = gx - (float)ix, fy = gy - (float)iy;
            int ix1 = (ix + 1) % CARPET_GRID, iy1 = (iy + 1) % CARPET_GRID;
            ix %= CARPET_GRID, iy %= CARPET_GRID;
            float sm = (1 - fx) * (1 - fy) * coarse[iy][ix] + fx * (1 - fy) * coarse[iy][ix1] +
                       (1 - fx) * fy * coarse[iy1][ix] + fx * fy * coarse[iy1][ix1];
            /* fibres: fine grain, stronger on the carpet than on the paint */
            float fine = cb_rng_range(&rng, -1.0f, 1.0f) * (white ? 2.0f : 4.0f);
            int sh = (int)lrintf(clampf((white ? 0.5f : 1.0f) * sm + fine, -63.0f, 63.0f));
            s->tex[ty * RENDER_TEX_MAX_W + tx] = (uint8_t)((((unsigned)sh & 0x7fu) << 1) | (unsigned)white);
        }
    }
}

static void build_goal(struct render_scene *s, int yellow)
{
    const struct cb_field *f = &s->field;
    float sx = yellow ? 1.0f : -1.0f;
    float gx = sx * 0.5f * f->length, gy = 0.5f * f->goal_width;
    float h = f->goal_height, back = sx * f->goal_depth;
    int mat = yellow ? RENDER_MAT_YELLOW : RENDER_MAT_SKYBLUE;
    /* Facing the goal from the field, the yellow goal's left post is at +y,
     * the blue goal's at -y (cb_field_landmarks). */
    int left = yellow ? CB_OBJ_POST_YELLOW_LEFT : CB_OBJ_POST_BLUE_LEFT;
    float left_y = yellow ? gy : -gy;
    int pl = add_object(s, RENDER_OBJ_POST, left, v3(gx, left_y, 0), v3(gx, left_y, h));
    int pr = add_object(s, RENDER_OBJ_POST, left + 1, v3(gx, -left_y, 0), v3(gx, -left_y, h));
    int bar = add_object(s, RENDER_OBJ_CROSSBAR, yellow, v3(gx, 0, h), v3(gx, 0, h));
    add_rod(s, v3(gx, left_y, 0), v3(gx, left_y, h), f->post_radius, mat, pl, 10.0f);
    add_rod(s, v3(gx, -left_y, 0), v3(gx, -left_y, h), f->post_radius, mat, pr, 10.0f);
    float zb = h - f->crossbar_radius;
    add_rod(s, v3(gx, -gy, zb), v3(gx, gy, zb), f->crossbar_radius, mat, bar, 10.0f);
    /* White support triangles behind the posts and the bar joining them. */
    float rs = 0.015f;
    for (int side = -1; side <= 1; side += 2) {
        float y = (float)side * gy;
        add_rod(s, v3(gx + sx * f->post_radius, y, zb), v3(gx + back, y, rs), rs, RENDER_MAT_WHITE, bar, 6.0f);
        add_rod(s, v3(gx + sx * f->post_radius, y, rs), v3(gx + back, y, rs), rs, RENDER_MAT_WHITE, bar, 6.0f);
    }
    add_rod(s, v3(gx + back, -gy, rs), v3(gx + back, gy, rs), rs, RENDER_MAT_WHITE, bar, 6.0f);
}

void render_scene_init(struct render_scene *s, const struct cb_field *f, uint64_t seed)
{
    memset(s, 0, sizeof *s);
    s->field = *f;
    s->ball_object = -1;
    s->room_x = 0.5f * f->carpet_length + 0.6f;
    s->room_y = 0.5f * f->carpet_width + 0.6f;
    s->wall_height = 1.8f;
    build_texture(s, seed);
    build_goal(s, 1);
    build_goal(s, 0);
    for (int k = 0; k < f->n_lines; k++)
        add_object(s, RENDER_OBJ_LINE, k, v3(f->lines[k].a.x, f->lines[k].a.y, 0),
                   v3(f->lines[k].b.x, f->lines[k].b.y, 0));
    add_object(s, RENDER_OBJ_CIRCLE, 0, v3(0, 0, 0), v3(0, 0, 0));
    struct cb_landmark_map map;
    cb_field_landmarks(f, 1, &map); /* the world frame is the field frame of a team attacking yellow */
    for (int k = 0; k < map.n_landmarks; k++) {
        int kind = map.landmarks[k].kind;
        if (kind == CB_OBJ_CORNER_L || kind == CB_OBJ_CORNER_T)
            add_object(s, kind == CB_OBJ_CORNER_L ? RENDER_OBJ_CORNER_L : RENDER_OBJ_CORNER_T, 0,
                       v3(map.landmarks[k].pos.x, map.landmarks[k].pos.y, 0),
                       v3(map.landmarks[k].pos.x, map.landmarks[k].pos.y, 0));
    }
    for (int t = 0; t < 256; t++) {
        int s7 = t >> 1; /* 7-bit two's complement */
        s->tex_code[t] = RENDER_CODE(RENDER_MAT_GREEN + (t & 1), s7 - ((s7 & 64) << 1));
    }
    s->n_static_prims = s->n_prims;
    s->n_static_objects = s->n_objects;
}

void render_scene_clear_dynamic(struct render_scene *s)
{
    s->n_prims = s->n_static_prims;
    s->n_objects = s->n_static_objects;
    s->n_robots = 0;
    s->ball_object = -1;
}

int render_scene_set_ball(struct render_scene *s, struct cb_vec3 pos)
{
    if (s->ball_object >= 0) {
        s->objects[s->ball_object].pos = pos;
        s->objects[s->ball_object].pos2 = pos;
        for (int i = s->n_static_prims; i < s->n_prims; i++)
            if (s->prims[i].object == s->ball_object)
                s->prims[i].pose.trans = pos;
        return 0;
    }
    int o = add_object(s, RENDER_OBJ_BALL, 0, pos, pos);
    if (o < 0)
        return -1;
    struct render_prim p;
    memset(&p, 0, sizeof p);
    p.kind = RENDER_PRIM_SPHERE;
    p.material = RENDER_MAT_ORANGE;
    p.object = o;
    p.pose = cb_transform3_identity();
    p.pose.trans = pos;
    p.size[0] = s->field.ball_radius;
    p.shade = 60.0f;
    if (render_scene_add_prim(s, &p) < 0) {
        s->n_objects--;
        return -1;
    }
    s->ball_object = o;
    return 0;
}

int render_scene_add_robot(struct render_scene *s, float x, float y, int team_color)
{
    if (s->n_robots >= RENDER_MAX_ROBOTS)
        return -1;
    int o = add_object(s, RENDER_OBJ_ROBOT, team_color, v3(x, y, 0), v3(x, y, 0));
    if (o < 0)
        return -1;
    s->robots[s->n_robots].object = o;
    s->robots[s->n_robots].team_color = team_color;
    s->n_robots++;
    return o;
}

static void add_local_box(struct render_scene *s, const struct cb_transform3 *base, struct cb_vec3 c, float hx,
                          float hy, float hz, int mat, int object)
{
    struct render_prim p;
    memset(&p, 0, sizeof p);
    p.kind = RENDER_PRIM_BOX;
    p.material = mat;
    p.object = object;
    p.pose.rot = base->rot;
    p.pose.trans = cb_transform3_apply(base, c);
    p.size[0] = hx, p.size[1] = hy, p.size[2] = hz;
    p.shade = 16.0f;
    render_scene_add_prim(s, &p);
}

static void add_local_cyl(struct render_scene *s, const struct cb_transform3 *base, struct cb_vec3 c, float r,
                          float hl, int mat, int object)
{
    struct render_prim p;
    memset(&p, 0, sizeof p);
    p.kind = RENDER_PRIM_CYLINDER;
    p.material = mat;
    p.object = object;
    p.pose.rot = base->rot;
    p.pose.trans = cb_transform3_apply(base, c);
    p.size[0] = r, p.size[1] = hl;
    p.shade = 16.0f;
    render_scene_add_prim(s, &p);
}

int render_scene_add_simple_robot(struct render_scene *s, struct cb_pose2d pose, int team_color)
{
    if (s->n_prims + 12 > RENDER_MAX_PRIMS)
        return -1;
    int o = render_scene_add_robot(s, pose.x, pose.y, team_color);
    if (o < 0)
        return -1;
    struct cb_transform3 base = cb_transform3_make(cb_mat3_rot_z(pose.theta), v3(pose.x, pose.y, 0));
    int team = team_color == CB_TEAM_RED ? RENDER_MAT_RED : RENDER_MAT_ROBOT_BLUE;
    for (int side = -1; side <= 1; side += 2) {
        float y = 0.05f * (float)side;
        add_local_box(s, &base, v3(0.02f, y, 0.015f), 0.08f, 0.04f, 0.015f, RENDER_MAT_GREY, o); /* foot */
        add_local_box(s, &base, v3(0, y, 0.17f), 0.035f, 0.035f, 0.14f, RENDER_MAT_GREY, o);     /* leg */
        add_local_cyl(s, &base, v3(0, 0.10f * (float)side, 0.37f), 0.03f, 0.10f, RENDER_MAT_GREY, o); /* arm */
        add_local_cyl(s, &base, v3(0, 0.10f * (float)side, 0.47f), 0.032f, 0.012f, team, o); /* shoulder marker */
    }
    add_local_box(s, &base, v3(0, 0, 0.40f), 0.05f, 0.07f, 0.09f, RENDER_MAT_GREY, o);   /* torso */
    add_local_cyl(s, &base, v3(0, 0, 0.33f), 0.075f, 0.022f, team, o);                 /* waist band */
    add_local_cyl(s, &base, v3(0, 0, 0.54f), 0.06f, 0.05f, RENDER_MAT_GREY, o);        /* head */
    add_local_box(s, &base, v3(0.055f, 0, 0.55f), 0.008f, 0.04f, 0.015f, RENDER_MAT_DARK, o); /* eyes */
    return o;
}

/* ------------------------------------------------------------ camera */

void render_camera_from_head(struct render_camera *c, const struct cb_camera_params *p, int width,
                             const struct cb_transform3 *head_to_world)
{
    struct cb_transform3 mount = cb_transform3_make(cb_mat3_rot_y(p->mount_pitch),
                                                    v3(p->mount[0], p->mount[1], p->mount[2]));
    memset(c, 0, sizeof *c);
    c->pose = cb_transform3_compose(head_to_world, &mount);
    c->width = width;
    c->height = p->width > 0 ? (int)lrintf((float)width * (float)p->height / (float)p->width) : width * 3 / 4;
    c->focal_px = cb_camera_focal_px(p, width);
}

float render_standing_head(const struct cb_body *body, const float q[CB_JOINT_COUNT], struct cb_pose2d pose,
                           float yaw, float pitch, struct cb_transform3 *head_to_world)
{
    int head = cb_body_find_link(body, "Head");
    if (head < 0)
        return -1.0f;
    float qq[CB_JOINT_COUNT];
    memcpy(qq, q, sizeof qq);
    qq[CB_HEAD_YAW] = yaw;
    qq[CB_HEAD_PITCH] = pitch;
    struct cb_transform3 fr[CB_MAX_LINKS];
    cb_body_forward(body, qq, fr);
    float zl = fr[body->foot_link[CB_FOOT_LEFT]].trans.z, zr = fr[body->foot_link[CB_FOOT_RIGHT]].trans.z;
    float height = -(0.5f * (zl + zr) + body->sole_z);
    struct cb_transform3 torso = cb_transform3_make(cb_mat3_rot_z(pose.theta), v3(pose.x, pose.y, height));
    *head_to_world = cb_transform3_compose(&torso, &fr[head]);
    return height;
}

int render_project(const struct render_camera *c, struct cb_vec3 p, float *u, float *v)
{
    struct cb_vec3 q = mul_t(&c->pose.rot, cb_vec3_sub(p, c->pose.trans));
    if (q.x <= 1e-6f)
        return 0;
    *u = 0.5f * (float)c->width - c->focal_px * q.y / q.x;
    *v = 0.5f * (float)c->height - c->focal_px * q.z / q.x;
    return 1;
}

/* ------------------------------------------------------------ realism */

void render_realism_off(struct render_realism *r)
{
    memset(r, 0, sizeof *r);
    r->gain = 1.0f;
}

void render_realism_default(struct render_realism *r)
{
    render_realism_off(r);
    r->noise_y = 3.0f;     /* the real frames' Y noise on flat white: ~3 levels */
    r->noise_uv = 1.5f;
    r->gain_sd = 0.04f;
    r->offset_sd = 2.0f;
    r->temp_sd = 1.5f;
    r->vignetting = 0.30f; /* the Nao V3 camera loses about a third of its luma in the corners */
    r->exposure = 0.015f;  /* s: indoor light at 30 fps */
}

void renderer_init(struct renderer *r, const struct render_realism *realism, uint64_t seed)
{
    r->realism = *realism;
    r->exhaustive = 0;
    r->truth = 1;
    r->noise_scaled_y = r->noise_scaled_uv = -1.0f;
    cb_rng_seed(&r->rng, seed, 4);
    for (int i = 0; i < RENDER_NOISE_TABLE; i++)
        r->noise[i] = (int8_t)lrintf(clampf(cb_rng_gaussian(&r->rng, 0.0f, 16.0f), -127.0f, 127.0f));
}

/* ------------------------------------------------------------ raster */

struct ray_rows {
    struct cb_vec3 a0, dj, b; /* d(i, j) = a0 + j dj + i b, world (not unit) */
};

static void make_rays(const struct render_camera *c, struct ray_rows *rr)
{
    const struct cb_mat3 *R = &c->pose.rot;
    float f = c->focal_px, cx = 0.5f * (float)c->width, cy = 0.5f * (float)c->height;
    struct cb_vec3 X = col(R, 0), Y = col(R, 1), Z = col(R, 2);
    /* camera-frame direction of pixel (i, j): (f, cx - i - 0.5, cy - j - 0.5) */
    rr->a0 = cb_vec3_add(cb_vec3_add(cb_vec3_scale(X, f), cb_vec3_scale(Y, cx - 0.5f)), cb_vec3_scale(Z, cy - 0.5f));
    rr->dj = cb_vec3_scale(Z, -1.0f);
    rr->b = cb_vec3_scale(Y, -1.0f);
}

/* The walls of the room: which wall a ray meets (0: x = +room_x, 1: x =
 * -room_x, 2: y = +room_y, 3: y = -room_y), how far along it (m, its y or x)
 * and how high (m), and the distance t in units of d. */
struct wall_hit {
    int wall;
    float along, z, t;
};

static inline struct wall_hit wall_at(const struct render_scene *s, struct cb_vec3 c, float dx, float dy, float dz)
{
    float adx = fabsf(dx) > 1e-9f ? dx : 1e-9f, ady = fabsf(dy) > 1e-9f ? dy : 1e-9f;
    float inv = 1.0f / (adx * ady); /* one division for both walls */
    float tx = ((adx > 0.0f ? s->room_x : -s->room_x) - c.x) * ady * inv;
    float ty = ((ady > 0.0f ? s->room_y : -s->room_y) - c.y) * adx * inv;
    struct wall_hit h;
    if (tx < ty) {
        h.wall = adx > 0.0f ? 0 : 1;
        h.t = tx;
        h.along = c.y + tx * dy;
    } else {
        h.wall = ady > 0.0f ? 2 : 3;
        h.t = ty;
        h.along = c.x + ty * dx;
    }
    h.z = c.z + h.t * dz;
    return h;
}

/* What the wall looks like at (along, z): panels 1.2 m wide with dark
 * joints, a curtain behind the sky-blue goal's left side, a skirting board,
 * the ceiling above. */
static uint16_t wall_material(const struct render_scene *s, int wall, float along, float z)
{
    if (z > s->wall_height) {
        return RENDER_CODE(RENDER_MAT_CEILING, 0);
    } else if (wall == 1 && along > 0.9f && along < 2.8f) {
        float fold = along * 12.0f + 64.0f;
        return RENDER_CODE(RENDER_MAT_CURTAIN, (int)(12.0f * (fold - (float)(int)fold) - 6.0f));
    } else if (z < 0.08f) {
        return RENDER_CODE(RENDER_MAT_FLOOR, -20);
    } else {
        float pan = along * (1.0f / 1.2f) + 64.0f;
        return RENDER_CODE(RENDER_MAT_WALL, (pan - (float)(int)pan < 0.02f ? -35 : -5) + (int)(z * 6.0f));
    }
}

/* A plain wall's panel joints: Q16 panel widths. */
#define WALL_JOINT ((int32_t)(0.02f * 65536.0f))

/* Plain wall pixels [i0, i1): panel position pq (Q16 panel widths) and
 * shading zq (Q16 levels) at i0, their steps dpq and dzq. */
static void wall_fill(uint16_t *crow, int i0, int i1, int32_t pq, int32_t dpq, int32_t zq, int32_t dzq)
{
    int i = i0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    /* the same integers, 8 pixels at a time */
    const __m128i lo16 = _mm_set1_epi32(0xffff), jv = _mm_set1_epi32(WALL_JOINT);
    const __m128i dj = _mm_set1_epi32(-30), mlo = _mm_set1_epi16(0xff);
    const __m128i mat = _mm_set1_epi16((int16_t)(RENDER_MAT_WALL << 8));
    const __m128i dp8 = _mm_set1_epi32(8 * dpq), dz8 = _mm_set1_epi32(8 * dzq);
    __m128i pa = _mm_set_epi32(pq + 3 * dpq, pq + 2 * dpq, pq + dpq, pq);
    __m128i pb = _mm_add_epi32(pa, _mm_set1_epi32(4 * dpq));
    __m128i za = _mm_set_epi32(zq + 3 * dzq, zq + 2 * dzq, zq + dzq, zq);
    __m128i zb = _mm_add_epi32(za, _mm_set1_epi32(4 * dzq));
    const __m128i m5 = _mm_set1_epi32(-5);
    for (; i + 8 <= i1; i += 8, pq += 8 * dpq, zq += 8 * dzq) {
        __m128i sa = _mm_add_epi32(_mm_add_epi32(_mm_srai_epi32(za, 16), m5),
                                   _mm_and_si128(_mm_cmplt_epi32(_mm_and_si128(pa, lo16), jv), dj));
        __m128i sb = _mm_add_epi32(_mm_add_epi32(_mm_srai_epi32(zb, 16), m5),
                                   _mm_and_si128(_mm_cmplt_epi32(_mm_and_si128(pb, lo16), jv), dj));
        __m128i code = _mm_or_si128(_mm_and_si128(_mm_packs_epi32(sa, sb), mlo), mat);
        _mm_storeu_si128((__m128i *)(crow + i), code);
        pa = _mm_add_epi32(pa, dp8), pb = _mm_add_epi32(pb, dp8);
        za = _mm_add_epi32(za, dz8), zb = _mm_add_epi32(zb, dz8);
    }
#endif
    for (; i < i1; i++, pq += dpq, zq += dzq)
        crow[i] = RENDER_CODE(RENDER_MAT_WALL, ((pq & 0xffff) < WALL_JOINT ? -35 : -5) + (zq >> 16));
}

#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
/* wall_at and wall_material for the rays a + k b of pixels k in [i, i1),
 * four at a time (i1 - i a multiple of 4): the same IEEE float operations in
 * the same order and the same truncations (cvttps2dq is C's (int) for these
 * in-range values), so the same codes. Room pixels only, or all when all. */
static void walls_exact(const struct render_scene *s, struct cb_vec3 c, struct cb_vec3 a, struct cb_vec3 b, int i,
                        int i1, const uint8_t *room, int all, uint16_t *crow)
{
    const __m128 sign = _mm_set1_ps(-0.0f), tiny = _mm_set1_ps(1e-9f), zero = _mm_setzero_ps();
    const __m128 ax = _mm_set1_ps(a.x), ay = _mm_set1_ps(a.y), az = _mm_set1_ps(a.z);
    const __m128 bx = _mm_set1_ps(b.x), by = _mm_set1_ps(b.y), bz = _mm_set1_ps(b.z);
    const __m128 cx = _mm_set1_ps(c.x), cy = _mm_set1_ps(c.y), cz = _mm_set1_ps(c.z), one = _mm_set1_ps(1.0f);
    const __m128 rxp = _mm_set1_ps(s->room_x), rxn = _mm_set1_ps(-s->room_x);
    const __m128 ryp = _mm_set1_ps(s->room_y), ryn = _mm_set1_ps(-s->room_y);
    const __m128 wh = _mm_set1_ps(s->wall_height), c09 = _mm_set1_ps(0.9f), c28 = _mm_set1_ps(2.8f);
    const __m128 c008 = _mm_set1_ps(0.08f), c12 = _mm_set1_ps(12.0f), c64 = _mm_set1_ps(64.0f);
    const __m128 c6 = _mm_set1_ps(6.0f), cpan = _mm_set1_ps(1.0f / 1.2f), c002 = _mm_set1_ps(0.02f);
    const __m128i lo = _mm_set1_epi32(0xff), m35 = _mm_set1_epi32(-35), m5 = _mm_set1_epi32(-5);
    const __m128i mw = _mm_set1_epi32(RENDER_MAT_WALL << 8), mc = _mm_set1_epi32(RENDER_MAT_CURTAIN << 8);
    const __m128i cf = _mm_set1_epi32((int)RENDER_CODE(RENDER_MAT_FLOOR, -20));
    const __m128i ce = _mm_set1_epi32((int)RENDER_CODE(RENDER_MAT_CEILING, 0));
    const __m128 four = _mm_set1_ps(4.0f);
    __m128 fi = _mm_add_ps(_mm_set1_ps((float)i), _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f)); /* exact: small integers */
    int i0 = i;
    for (; i < i1; i += 4, fi = _mm_add_ps(fi, four)) {
        __m128 dx = _mm_add_ps(ax, _mm_mul_ps(fi, bx));
        __m128 dy = _mm_add_ps(ay, _mm_mul_ps(fi, by));
        __m128 dz = _mm_add_ps(az, _mm_mul_ps(fi, bz));
        __m128 bigx = _mm_cmpgt_ps(_mm_andnot_ps(sign, dx), tiny), bigy = _mm_cmpgt_ps(_mm_andnot_ps(sign, dy), tiny);
        __m128 adx = _mm_or_ps(_mm_and_ps(bigx, dx), _mm_andnot_ps(bigx, tiny));
        __m128 ady = _mm_or_ps(_mm_and_ps(bigy, dy), _mm_andnot_ps(bigy, tiny));
        __m128 inv = _mm_div_ps(one, _mm_mul_ps(adx, ady));
        __m128 px = _mm_cmpgt_ps(adx, zero), py = _mm_cmpgt_ps(ady, zero);
        __m128 rx = _mm_or_ps(_mm_and_ps(px, rxp), _mm_andnot_ps(px, rxn));
        __m128 ry = _mm_or_ps(_mm_and_ps(py, ryp), _mm_andnot_ps(py, ryn));
        __m128 tx = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(rx, cx), ady), inv);
        __m128 ty = _mm_mul_ps(_mm_mul_ps(_mm_sub_ps(ry, cy), adx), inv);
        __m128 onx = _mm_cmplt_ps(tx, ty); /* an x wall (0 or 1) */
        __m128 t = _mm_or_ps(_mm_and_ps(onx, tx), _mm_andnot_ps(onx, ty));
        __m128 alx = _mm_add_ps(cy, _mm_mul_ps(tx, dy)), aly = _mm_add_ps(cx, _mm_mul_ps(ty, dx));
        __m128 along = _mm_or_ps(_mm_and_ps(onx, alx), _mm_andnot_ps(onx, aly));
        __m128 z = _mm_add_ps(cz, _mm_mul_ps(t, dz));
        __m128 wall1 = _mm_andnot_ps(px, onx); /* wall 1: an x wall with dx not > 0 */
        __m128 ceiling = _mm_cmpgt_ps(z, wh);
        __m128 curtain = _mm_and_ps(wall1, _mm_and_ps(_mm_cmpgt_ps(along, c09), _mm_cmplt_ps(along, c28)));
        /* wall_material's precedence: ceiling, curtain, floor, wall (the
         * curtain's and the panels' codes only where some lane needs them) */
        __m128i r = ce;
        if (_mm_movemask_ps(ceiling) != 0xf) {
            __m128 floor_ = _mm_cmplt_ps(z, c008);
            __m128 pan = _mm_add_ps(_mm_mul_ps(along, cpan), c64);
            __m128i joint = _mm_castps_si128(_mm_cmplt_ps(_mm_sub_ps(pan, _mm_cvtepi32_ps(_mm_cvttps_epi32(pan))), c002));
            __m128i jsh = _mm_or_si128(_mm_and_si128(joint, m35), _mm_andnot_si128(joint, m5));
            __m128i sw = _mm_add_epi32(jsh, _mm_cvttps_epi32(_mm_mul_ps(z, c6)));
            __m128i cw = _mm_or_si128(mw, _mm_and_si128(sw, lo));
            __m128i m = _mm_castps_si128(floor_);
            r = _mm_or_si128(_mm_and_si128(m, cf), _mm_andnot_si128(m, cw));
            if (_mm_movemask_ps(curtain)) {
                __m128 fold = _mm_add_ps(_mm_mul_ps(along, c12), c64);
                __m128 ffr = _mm_sub_ps(_mm_mul_ps(c12, _mm_sub_ps(fold, _mm_cvtepi32_ps(_mm_cvttps_epi32(fold)))), c6);
                __m128i cc = _mm_or_si128(mc, _mm_and_si128(_mm_cvttps_epi32(ffr), lo));
                m = _mm_castps_si128(curtain);
                r = _mm_or_si128(_mm_and_si128(m, cc), _mm_andnot_si128(m, r));
            }
            m = _mm_castps_si128(ceiling);
            r = _mm_or_si128(_mm_and_si128(m, ce), _mm_andnot_si128(m, r));
        }
        __m128i codes = _mm_packs_epi32(r, r); /* codes < 0x8000 */
        if (all) {
            _mm_storel_epi64((__m128i *)(crow + i), codes);
        } else {
            uint16_t q[8];
            _mm_storeu_si128((__m128i *)q, codes);
            for (int k = 0; k < 4; k++)
                if (room[i + k - i0])
                    crow[i + k] = q[k];
        }
    }
}
#endif

/* Along a span of L pixels whose ends see one wall at distances t0, t1 (in
 * units of the ray), the hit's position on the wall is a ratio of linear
 * functions of the pixel; the straight line between the exact ends is off
 * by about L e / 4 px at the middle, e = |t1 - t0| / t. At e < 1/16 a
 * 16-pixel span is off by under a quarter pixel (panel joints and shading
 * steps move by that); it was 0.01, which sent every wall seen more than
 * ~10 deg off square to the exact path (half the room's cost in a match). */
#define WALL_LERP 0.0625f
#define SPAN_LERP 0.0625f /* the same bound for the ground: dz's relative change along a span */

/* Room pixels [i0, i1) of a row whose rays are a + i b and do not land on
 * the carpet or the floor (room[] flags them): the wall hit interpolated
 * between exact ends when both ends see the same wall from about the same
 * distance (WALL_LERP), else exact per pixel. */
/* The wall hits at pixels i0 and i1 - 1 of a row whose rays are a + i b.
 * Returns 1 when they see one wall from distances close enough (WALL_LERP,
 * scaled to the span's length) for the span to be interpolated. */
static int wall_ends(const struct render_scene *s, struct cb_vec3 c, struct cb_vec3 a, struct cb_vec3 b, int i0, int i1,
                     struct wall_hit *h0, struct wall_hit *h1)
{
    *h0 = wall_at(s, c, a.x + (float)i0 * b.x, a.y + (float)i0 * b.y, a.z + (float)i0 * b.z);
    *h1 = wall_at(s, c, a.x + (float)(i1 - 1) * b.x, a.y + (float)(i1 - 1) * b.y, a.z + (float)(i1 - 1) * b.z);
    /* e L / 4 px off: L e < 16 WALL_LERP (x 16 is exact in float: a 16-pixel span as before) */
    return i1 - i0 > 1 && h0->wall == h1->wall &&
           fabsf(h1->t - h0->t) * (float)(i1 - i0) < WALL_LERP * 16.0f * min2f(h0->t, h1->t);
}

/* An interpolated span between hits h0 and h1 when it is all ceiling or
 * plain wall all along (room pixels only, or all when all). Returns 0,
 * drawing nothing, otherwise. */
static int wall_lerp_plain(const struct render_scene *s, struct wall_hit h0, struct wall_hit h1, int i0, int i1,
                           const uint8_t *room, int all, uint16_t *crow)
{
    float k = 1.0f / (float)(i1 - 1 - i0);
    float da = (h1.along - h0.along) * k, dz = (h1.z - h0.z) * k;
    float lo = min2f(h0.along, h1.along), hi = max2f(h0.along, h1.along);
    float zlo = min2f(h0.z, h1.z), zhi = max2f(h0.z, h1.z);
    if (zlo > s->wall_height) { /* all ceiling */
        for (int i = i0; i < i1; i++)
            if (all || room[i - i0])
                crow[i] = RENDER_CODE(RENDER_MAT_CEILING, 0);
        return 1;
    }
    if (!(zlo >= 0.08f && zhi <= s->wall_height && (h0.wall != 1 || hi < 0.9f || lo > 2.8f)))
        return 0;
    /* plain wall all along: panels in Q16 panel widths, shading in Q16 levels */
    int32_t pq = (int32_t)((h0.along * (1.0f / 1.2f) + 64.0f) * 65536.0f);
    int32_t dpq = (int32_t)(da * (1.0f / 1.2f) * 65536.0f);
    int32_t zq = (int32_t)(h0.z * 6.0f * 65536.0f), dzq = (int32_t)(dz * 6.0f * 65536.0f);
    if (all) {
        wall_fill(crow, i0, i1, pq, dpq, zq, dzq);
        return 1;
    }
    for (int i = i0; i < i1; i++, pq += dpq, zq += dzq)
        if (room[i - i0])
            crow[i] = RENDER_CODE(RENDER_MAT_WALL, ((pq & 0xffff) < WALL_JOINT ? -35 : -5) + (zq >> 16));
    return 1;
}

static void room_span(const struct render_scene *s, struct cb_vec3 c, struct cb_vec3 a, struct cb_vec3 b, int i0,
                      int i1, const uint8_t *room, int all, uint16_t *crow)
{
    struct wall_hit h0, h1;
    if (wall_ends(s, c, a, b, i0, i1, &h0, &h1)) {
        if (wall_lerp_plain(s, h0, h1, i0, i1, room, all, crow))
            return;
        float k = 1.0f / (float)(i1 - 1 - i0);
        float da = (h1.along - h0.along) * k, dz = (h1.z - h0.z) * k;
        float al = h0.along, z = h0.z;
        for (int i = i0; i < i1; i++, al += da, z += dz)
            if (room[i - i0])
                crow[i] = wall_material(s, h0.wall, al, z);
        return;
    }
    int i = i0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    i = i0 + ((i1 - i0) & ~3);
    walls_exact(s, c, a, b, i0, i, room, all, crow);
#else
    (void)all;
#endif
    for (; i < i1; i++)
        if (room[i - i0]) {
            struct wall_hit h = wall_at(s, c, a.x + (float)i * b.x, a.y + (float)i * b.y, a.z + (float)i * b.z);
            crow[i] = wall_material(s, h.wall, h.along, h.z);
        }
}

/* Texels of n (<= 16) ground points fx + k sx, fy + k sy (texel units):
 * idx = row * RENDER_TEX_MAX_W + column, ok where on the carpet. Returns 1
 * when all n are on the carpet. */
static int ground_texels(float fx, float fy, float sx, float sy, int n, int tw, int th, int32_t *idx, int32_t *ok)
{
    int k = 0, all = 1;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    /* 8 at a time: c = (int)(g + 1) = floor(g) + 1 for g > -1 (below that
     * the point is off the carpet anyway), on the carpet where 1 <= c <= tw
     * (saturated to 16 bits, which keeps every c outside that range
     * outside), idx = (cx - 1) + RENDER_TEX_MAX_W (cy - 1) by pmaddwd. */
    const __m128 one = _mm_set1_ps(1.0f), eight = _mm_set1_ps(8.0f);
    const __m128i zero = _mm_setzero_si128(), tw1 = _mm_set1_epi16((int16_t)(tw + 1)), th1 = _mm_set1_epi16((int16_t)(th + 1));
    const __m128i mw = _mm_set1_epi32((RENDER_TEX_MAX_W << 16) | 1), base = _mm_set1_epi32(RENDER_TEX_MAX_W + 1);
    const __m128 vfx = _mm_set1_ps(fx), vfy = _mm_set1_ps(fy), vsx = _mm_set1_ps(sx), vsy = _mm_set1_ps(sy);
    __m128 k0 = _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f), k1 = _mm_set_ps(7.0f, 6.0f, 5.0f, 4.0f); /* exact in float */
    for (; k + 8 <= n; k += 8, k0 = _mm_add_ps(k0, eight), k1 = _mm_add_ps(k1, eight)) {
        __m128i cx0 = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfx, _mm_mul_ps(k0, vsx)), one));
        __m128i cx1 = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfx, _mm_mul_ps(k1, vsx)), one));
        __m128i cy0 = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfy, _mm_mul_ps(k0, vsy)), one));
        __m128i cy1 = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfy, _mm_mul_ps(k1, vsy)), one));
        __m128i cx = _mm_packs_epi32(cx0, cx1), cy = _mm_packs_epi32(cy0, cy1);
        __m128i in = _mm_and_si128(_mm_and_si128(_mm_cmpgt_epi16(cx, zero), _mm_cmplt_epi16(cx, tw1)),
                                   _mm_and_si128(_mm_cmpgt_epi16(cy, zero), _mm_cmplt_epi16(cy, th1)));
        __m128i id0 = _mm_sub_epi32(_mm_madd_epi16(_mm_unpacklo_epi16(cx, cy), mw), base);
        __m128i id1 = _mm_sub_epi32(_mm_madd_epi16(_mm_unpackhi_epi16(cx, cy), mw), base);
        __m128i in0 = _mm_unpacklo_epi16(in, in), in1 = _mm_unpackhi_epi16(in, in);
        _mm_storeu_si128((__m128i *)(idx + k), _mm_and_si128(id0, in0));
        _mm_storeu_si128((__m128i *)(idx + k + 4), _mm_and_si128(id1, in1));
        _mm_storeu_si128((__m128i *)(ok + k), in0);
        _mm_storeu_si128((__m128i *)(ok + k + 4), in1);
        all &= _mm_movemask_epi8(in) == 0xffff;
    }
#endif
    for (; k < n; k++) {
        float gx = fx + (float)k * sx, gy = fy + (float)k * sy;
        /* the same arithmetic as above; out-of-range conversions are kept off */
        int in = gx > -1.0f && gy > -1.0f && gx < (float)tw && gy < (float)th;
        int32_t ix = in ? (int32_t)(gx + 1.0f) - 1 : -1, iy = in ? (int32_t)(gy + 1.0f) - 1 : -1;
        in = in && ix >= 0 && ix < tw && iy >= 0 && iy < th;
        ok[k] = in ? -1 : 0;
        idx[k] = in ? (int32_t)((float)iy * (float)RENDER_TEX_MAX_W + (float)ix) : 0;
        all &= in;
    }
    return all;
}

/* The codes of n (<= 16) ground points fx + k sx, fy + k sy (texels) when
 * both ends, so all n, are on the texture: ground_texels' texels (the same
 * float operations; its column (int)(g + 1) is monotonic in k, so the ends
 * bound every point) without its per-point tests, one lookup per pixel.
 * Returns 0, drawing nothing, when an end is off the texture. */
static int ground_inside(const struct render_scene *s, float fx, float fy, float sx, float sy, int n, uint16_t *crow)
{
    float kn = (float)(n - 1);
    float ex = fx + kn * sx, ey = fy + kn * sy;
    /* off when an end's g is at or below -1 (ground_texels' guard), else by its column */
    if (!(fx > -1.0f && fy > -1.0f && ex > -1.0f && ey > -1.0f && fx < (float)s->tex_w && ex < (float)s->tex_w &&
          fy < (float)s->tex_h && ey < (float)s->tex_h))
        return 0;
    int32_t c0 = (int32_t)(fx + 1.0f), c1 = (int32_t)(ex + 1.0f), r0 = (int32_t)(fy + 1.0f), r1 = (int32_t)(ey + 1.0f);
    if (c0 < 1 || c1 < 1 || r0 < 1 || r1 < 1 || c0 > s->tex_w || c1 > s->tex_w || r0 > s->tex_h || r1 > s->tex_h)
        return 0;
    const uint8_t *tex = s->tex;
    const uint16_t *code = s->tex_code;
    int k = 0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    const __m128 one = _mm_set1_ps(1.0f), four = _mm_set1_ps(4.0f);
    const __m128 vfx = _mm_set1_ps(fx), vfy = _mm_set1_ps(fy), vsx = _mm_set1_ps(sx), vsy = _mm_set1_ps(sy);
    const __m128i mw = _mm_set1_epi32((RENDER_TEX_MAX_W << 16) | 1), base = _mm_set1_epi32(RENDER_TEX_MAX_W + 1);
    __m128 k0 = _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f);
    for (; k + 4 <= n; k += 4, k0 = _mm_add_ps(k0, four)) {
        __m128i cx = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfx, _mm_mul_ps(k0, vsx)), one));
        __m128i cy = _mm_cvttps_epi32(_mm_add_ps(_mm_add_ps(vfy, _mm_mul_ps(k0, vsy)), one));
        /* columns and rows fit 16 bits: (cx, cy) pairs times (1, RENDER_TEX_MAX_W) */
        __m128i xy = _mm_or_si128(cx, _mm_slli_epi32(cy, 16));
        int32_t idx[4];
        _mm_storeu_si128((__m128i *)idx, _mm_sub_epi32(_mm_madd_epi16(xy, mw), base));
        crow[k] = code[tex[idx[0]]];
        crow[k + 1] = code[tex[idx[1]]];
        crow[k + 2] = code[tex[idx[2]]];
        crow[k + 3] = code[tex[idx[3]]];
    }
#endif
    for (; k < n; k++) {
        int32_t ix = (int32_t)(fx + (float)k * sx + 1.0f) - 1, iy = (int32_t)(fy + (float)k * sy + 1.0f) - 1;
        crow[k] = code[tex[iy * RENDER_TEX_MAX_W + ix]];
    }
    return 1;
}

/* The 16-pixel spans of a row: [16 k, min(16 k + 16, w)). */
#define GROUND_MAX_SPANS ((RENDER_MAX_WIDTH + 15) / 16 + 3)
struct ground_spans {
    int n;
    float f0[GROUND_MAX_SPANS], f1[GROUND_MAX_SPANS], fn[GROUND_MAX_SPANS]; /* i0, i1 - 1, i1 - 1 - i0 */
    int32_t wide[GROUND_MAX_SPANS];                                          /* -1 where i1 - i0 > 1 */
    /* per row: */
    int32_t mode[GROUND_MAX_SPANS]; /* 1: interpolated on the ground, 2: every ray goes up, 0: per pixel */
    float fx[GROUND_MAX_SPANS], fy[GROUND_MAX_SPANS], sx[GROUND_MAX_SPANS], sy[GROUND_MAX_SPANS];
};


/* One span of a row whose rays are a + i b: the mode and, when interpolated,
 * the ground point (texels) at i0 and its step. dz is monotonic along the
 * row (a.z + i bz, rounded), so both ends up means every ray goes up. */
static void span_setup(struct ground_spans *g, int k, struct cb_vec3 a, struct cb_vec3 b, float kz, float ox, float oy)
{
    float f0 = g->f0[k], f1 = g->f1[k];
    float dz0 = a.z + f0 * b.z, dz1 = a.z + f1 * b.z;
    g->mode[k] = 0;
    if (dz0 >= 0.0f && dz1 >= 0.0f) {
        g->mode[k] = 2;
    } else if (dz0 < 0.0f && dz1 < 0.0f && fabsf(dz1 - dz0) < SPAN_LERP * min2f(-dz0, -dz1) && g->wide[k]) {
        float t0 = kz / dz0, t1 = kz / dz1;
        float fx = ox + t0 * (a.x + f0 * b.x), fy = oy + t0 * (a.y + f0 * b.y);
        float fx1 = ox + t1 * (a.x + f1 * b.x), fy1 = oy + t1 * (a.y + f1 * b.y);
        g->mode[k] = 1;
        g->fx[k] = fx, g->fy[k] = fy;
        g->sx[k] = (fx1 - fx) / g->fn[k], g->sy[k] = (fy1 - fy) / g->fn[k];
    }
}

/* span_setup for every span of a row (SSE2: four at a time, the same arithmetic). */
static void spans_setup(struct ground_spans *g, struct cb_vec3 a, struct cb_vec3 b, float kz, float ox, float oy)
{
    int k = 0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    const __m128 ax = _mm_set1_ps(a.x), ay = _mm_set1_ps(a.y), az = _mm_set1_ps(a.z);
    const __m128 bx = _mm_set1_ps(b.x), by = _mm_set1_ps(b.y), bz = _mm_set1_ps(b.z);
    const __m128 vkz = _mm_set1_ps(kz), vox = _mm_set1_ps(ox), voy = _mm_set1_ps(oy), zero = _mm_setzero_ps();
    const __m128 pct = _mm_set1_ps(SPAN_LERP), sign = _mm_set1_ps(-0.0f);
    const __m128i one = _mm_set1_epi32(1), two = _mm_set1_epi32(2);
    for (; k + 4 <= g->n; k += 4) {
        __m128 f0 = _mm_loadu_ps(g->f0 + k), f1 = _mm_loadu_ps(g->f1 + k);
        __m128 dz0 = _mm_add_ps(az, _mm_mul_ps(f0, bz)), dz1 = _mm_add_ps(az, _mm_mul_ps(f1, bz));
        __m128 up = _mm_and_ps(_mm_cmpge_ps(dz0, zero), _mm_cmpge_ps(dz1, zero));
        __m128 n0 = _mm_xor_ps(dz0, sign), n1 = _mm_xor_ps(dz1, sign);
        __m128 lin = _mm_and_ps(_mm_and_ps(_mm_cmplt_ps(dz0, zero), _mm_cmplt_ps(dz1, zero)),
                                _mm_cmplt_ps(_mm_andnot_ps(sign, _mm_sub_ps(dz1, dz0)),
                                             _mm_mul_ps(pct, _mm_min_ps(n1, n0)))); /* min2f(n0, n1) */
        lin = _mm_and_ps(lin, _mm_castsi128_ps(_mm_loadu_si128((const __m128i *)(g->wide + k))));
        __m128 t0 = _mm_div_ps(vkz, dz0), t1 = _mm_div_ps(vkz, dz1);
        __m128 fx = _mm_add_ps(vox, _mm_mul_ps(t0, _mm_add_ps(ax, _mm_mul_ps(f0, bx))));
        __m128 fy = _mm_add_ps(voy, _mm_mul_ps(t0, _mm_add_ps(ay, _mm_mul_ps(f0, by))));
        __m128 fx1 = _mm_add_ps(vox, _mm_mul_ps(t1, _mm_add_ps(ax, _mm_mul_ps(f1, bx))));
        __m128 fy1 = _mm_add_ps(voy, _mm_mul_ps(t1, _mm_add_ps(ay, _mm_mul_ps(f1, by))));
        __m128 fn = _mm_loadu_ps(g->fn + k);
        _mm_storeu_ps(g->fx + k, fx);
        _mm_storeu_ps(g->fy + k, fy);
        _mm_storeu_ps(g->sx + k, _mm_div_ps(_mm_sub_ps(fx1, fx), fn));
        _mm_storeu_ps(g->sy + k, _mm_div_ps(_mm_sub_ps(fy1, fy), fn));
        __m128i mode = _mm_or_si128(_mm_and_si128(_mm_castps_si128(lin), one), _mm_and_si128(_mm_castps_si128(up), two));
        _mm_storeu_si128((__m128i *)(g->mode + k), mode);
    }
#endif
    for (; k < g->n; k++)
        span_setup(g, k, a, b, kz, ox, oy);
}

/* The ground's constants in texels (draw_ground). */
struct ground_consts {
    float ox, oy, kz;     /* camera position; -height */
    float twf, thf;       /* texture size */
    float rx0, rx1, ry0, ry1; /* the floor between the carpet and the walls */
};

#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
/* draw_ground's exact per-pixel path for the rays a + k b of pixels
 * k = i .. i + 3: the same IEEE float operations and truncations, carpet and
 * floor codes into crow, room[k - i] set where the ray goes to the walls.
 * Returns how many do. */
static int ground_exact4(const struct render_scene *s, const struct ground_consts *g, struct cb_vec3 a,
                         struct cb_vec3 b, int i, uint16_t *crow, uint8_t *room)
{
    __m128 fi = _mm_add_ps(_mm_set1_ps((float)i), _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f));
    __m128 dx = _mm_add_ps(_mm_set1_ps(a.x), _mm_mul_ps(fi, _mm_set1_ps(b.x)));
    __m128 dy = _mm_add_ps(_mm_set1_ps(a.y), _mm_mul_ps(fi, _mm_set1_ps(b.y)));
    __m128 dz = _mm_add_ps(_mm_set1_ps(a.z), _mm_mul_ps(fi, _mm_set1_ps(b.z)));
    __m128 down = _mm_cmplt_ps(dz, _mm_setzero_ps());
    __m128 t = _mm_div_ps(_mm_set1_ps(g->kz), _mm_or_ps(_mm_and_ps(down, dz), _mm_andnot_ps(down, _mm_set1_ps(-1.0f))));
    __m128 fx = _mm_add_ps(_mm_set1_ps(g->ox), _mm_mul_ps(t, dx));
    __m128 fy = _mm_add_ps(_mm_set1_ps(g->oy), _mm_mul_ps(t, dy));
    const __m128 m1 = _mm_set1_ps(-1.0f), one = _mm_set1_ps(1.0f);
    __m128 near = _mm_and_ps(_mm_and_ps(_mm_cmpgt_ps(fx, m1), _mm_cmplt_ps(fx, _mm_set1_ps(g->twf))),
                             _mm_and_ps(_mm_cmpgt_ps(fy, m1), _mm_cmplt_ps(fy, _mm_set1_ps(g->thf))));
    near = _mm_and_ps(near, down);
    /* near: fx + 1 in (0, tw + 1), so the conversion is in range; elsewhere 0 */
    __m128i ix = _mm_sub_epi32(_mm_cvttps_epi32(_mm_and_ps(near, _mm_add_ps(fx, one))), _mm_set1_epi32(1));
    __m128i iy = _mm_sub_epi32(_mm_cvttps_epi32(_mm_and_ps(near, _mm_add_ps(fy, one))), _mm_set1_epi32(1));
    __m128 floor_ = _mm_and_ps(_mm_and_ps(_mm_cmpgt_ps(fx, _mm_set1_ps(g->rx0)), _mm_cmplt_ps(fx, _mm_set1_ps(g->rx1))),
                               _mm_and_ps(_mm_cmpgt_ps(fy, _mm_set1_ps(g->ry0)), _mm_cmplt_ps(fy, _mm_set1_ps(g->ry1))));
    floor_ = _mm_and_ps(floor_, down);
    /* on the texture: near and 0 <= ix < tw, 0 <= iy < th (ix, iy >= -1 there) */
    __m128i tex = _mm_and_si128(_mm_castps_si128(near),
                                _mm_and_si128(_mm_and_si128(_mm_cmpgt_epi32(ix, _mm_set1_epi32(-1)),
                                                            _mm_cmplt_epi32(ix, _mm_set1_epi32(s->tex_w))),
                                              _mm_and_si128(_mm_cmpgt_epi32(iy, _mm_set1_epi32(-1)),
                                                            _mm_cmplt_epi32(iy, _mm_set1_epi32(s->tex_h)))));
    int tm = _mm_movemask_ps(_mm_castsi128_ps(tex));
    int32_t vx[4], vy[4];
    _mm_storeu_si128((__m128i *)vx, ix);
    _mm_storeu_si128((__m128i *)vy, iy);
    if (tm == 0xf) { /* all four on the carpet */
        for (int k = 0; k < 4; k++) {
            room[k] = 0;
            crow[i + k] = s->tex_code[s->tex[vy[k] * RENDER_TEX_MAX_W + vx[k]]];
        }
        return 0;
    }
    int fm = _mm_movemask_ps(floor_), n_room = 0;
    for (int k = 0; k < 4; k++) {
        room[k] = 0;
        if (tm >> k & 1) {
            crow[i + k] = s->tex_code[s->tex[vy[k] * RENDER_TEX_MAX_W + vx[k]]];
        } else if (fm >> k & 1) {
            crow[i + k] = RENDER_CODE(RENDER_MAT_FLOOR, 0);
        } else {
            room[k] = 1;
            n_room++;
        }
    }
    return n_room;
}
#endif

/* How many of pixels [i0, i1) of a row solids cover (oid != 0). */
static int span_solids(const uint8_t *oid, int i0, int i1)
{
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    if (i1 - i0 == 16) {
        __m128i z = _mm_cmpeq_epi8(_mm_loadu_si128((const __m128i *)(oid + i0)), _mm_setzero_si128());
        unsigned m = (unsigned)_mm_movemask_epi8(z); /* the free pixels; popcount without POPCNT: */
        m = m - ((m >> 1) & 0x5555u);
        m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
        m = (m + (m >> 4)) & 0x0f0fu;
        return 16 - (int)((m + (m >> 8)) & 0x1fu);
    }
#endif
    int n = 0;
    for (int i = i0; i < i1; i++)
        n += oid[i] != 0;
    return n;
}

static void draw_ground(const struct render_scene *s, const struct render_camera *c, const struct ray_rows *rr,
                        struct render_frame *out)
{
    int w = c->width, h = c->height;
    struct cb_vec3 cam = c->pose.trans;
    if (cam.z < 1e-3f)
        cam.z = 1e-3f;
    float inv = 1.0f / RENDER_TEXEL;
    float ox = (cam.x - s->tex_x0) * inv, oy = (cam.y - s->tex_y0) * inv; /* camera in texels */
    unsigned tw = (unsigned)s->tex_w, th = (unsigned)s->tex_h;
    float twf = (float)s->tex_w, thf = (float)s->tex_h;
    float kz = -cam.z * inv;
    /* The floor between the carpet and the walls, in texels. */
    float rx0 = (-s->room_x - s->tex_x0) * inv, rx1 = (s->room_x - s->tex_x0) * inv;
    float ry0 = (-s->room_y - s->tex_y0) * inv, ry1 = (s->room_y - s->tex_y0) * inv;
    const struct ground_consts gx = {ox, oy, kz, twf, thf, rx0, rx1, ry0, ry1};
#if !defined(__SSE2__) || defined(RENDER_NO_SIMD)
    (void)gx;
#endif
    struct ground_spans g;
    g.n = (w + 15) / 16;
    for (int k = 0; k < g.n; k++) {
        int i0 = 16 * k, i1 = i0 + 16 < w ? i0 + 16 : w;
        g.f0[k] = (float)i0, g.f1[k] = (float)(i1 - 1), g.fn[k] = (float)(i1 - 1 - i0);
        g.wide[k] = i1 - i0 > 1 ? -1 : 0;
    }
    uint16_t under[RENDER_MAX_WIDTH]; /* a span's ground where solids cover part of it */
    for (int j = 0; j < h; j++) {
        struct cb_vec3 a = cb_vec3_add(rr->a0, cb_vec3_scale(rr->dj, (float)j));
        uint16_t *const row_code = out->code + (size_t)j * (size_t)w;
        const uint8_t *oid = out->oid + (size_t)j * (size_t)w;
        int s_lo = out->solid_lo[j], s_hi = out->solid_hi[j];
        float bx = rr->b.x, by = rr->b.y, bz = rr->b.z;
        /* Spans of 16 pixels: where the ray's dz changes by under 1/16 along
         * a span (SPAN_LERP), the ground point is interpolated linearly
         * between its exact ends (off by under 1/4 px, as the walls, see
         * WALL_LERP; it was 1/100); elsewhere (near a tilted horizon) every
         * pixel is exact. */
        spans_setup(&g, a, rr->b, kz, ox, oy);
        for (int i0 = 0, sp = 0; i0 < w; i0 += 16, sp++) {
            int i1 = i0 + 16 < w ? i0 + 16 : w;
            /* Solids were drawn first: a span they cover is skipped, one they
             * cover in part is drawn aside and merged where they are not. */
            uint16_t *crow = row_code;
            int part = 0;
            if (i1 > s_lo && i0 < s_hi) {
                int n_solid = span_solids(oid, i0, i1);
                if (n_solid == i1 - i0)
                    continue;
                if (n_solid) {
                    crow = under;
                    part = 1;
                }
            }
            do { /* one span; a continue here ends it */
                uint8_t room[16];
                int n_room = 0;
                if (g.mode[sp] == 2) {
                    memset(room, 1, sizeof room);
                    room_span(s, cam, a, rr->b, i0, i1, room, 1, crow);
                    continue;
                }
                if (g.mode[sp] == 1) {
                    float fx = g.fx[sp], fy = g.fy[sp], sx = g.sx[sp], sy = g.sy[sp];
                    if (ground_inside(s, fx, fy, sx, sy, i1 - i0, crow + i0))
                        continue; /* all on the carpet */
                    int32_t idx[16], ok[16];
                    if (ground_texels(fx, fy, sx, sy, i1 - i0, s->tex_w, s->tex_h, idx, ok)) {
                        /* all on the carpet: no room pixels */
                        int k = 0, n = i1 - i0;
                        for (; k + 4 <= n; k += 4) {
                            crow[i0 + k] = s->tex_code[s->tex[idx[k]]];
                            crow[i0 + k + 1] = s->tex_code[s->tex[idx[k + 1]]];
                            crow[i0 + k + 2] = s->tex_code[s->tex[idx[k + 2]]];
                            crow[i0 + k + 3] = s->tex_code[s->tex[idx[k + 3]]];
                        }
                        for (; k < n; k++)
                            crow[i0 + k] = s->tex_code[s->tex[idx[k]]];
                        continue;
                    }
                    {
                        /* both ends over the floor, so all (the points are monotonic along the
                         * span, as in ground_inside): what is off the carpet is floor */
                        float kn = (float)(i1 - 1 - i0), ex = fx + kn * sx, ey = fy + kn * sy;
                        if (fx > rx0 && fx < rx1 && fy > ry0 && fy < ry1 && ex > rx0 && ex < rx1 && ey > ry0 &&
                            ey < ry1) {
                            for (int i = i0; i < i1; i++)
                                crow[i] = ok[i - i0] ? s->tex_code[s->tex[idx[i - i0]]]
                                                     : RENDER_CODE(RENDER_MAT_FLOOR, 0);
                            continue;
                        }
                    }
                    for (int i = i0; i < i1; i++) {
                        room[i - i0] = 0;
                        if (ok[i - i0]) {
                            unsigned tex = s->tex[idx[i - i0]];
                            crow[i] = s->tex_code[tex];
                            continue;
                        }
                        float gx = fx + (float)(i - i0) * sx, gy = fy + (float)(i - i0) * sy;
                        if (gx > rx0 && gx < rx1 && gy > ry0 && gy < ry1) {
                            crow[i] = RENDER_CODE(RENDER_MAT_FLOOR, 0);
                        } else {
                            room[i - i0] = 1;
                            n_room++;
                        }
                    }
                } else {
                    int i = i0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
                    for (; i + 4 <= i1; i += 4)
                        n_room += ground_exact4(s, &gx, a, rr->b, i, crow, room + (i - i0));
#endif
                    for (; i < i1; i++) {
                        float dx = a.x + (float)i * bx, dy = a.y + (float)i * by, dz = a.z + (float)i * bz;
                        room[i - i0] = 0;
                        if (dz < 0.0f) {
                            float t = kz / dz; /* texels per unit of d */
                            float fx = ox + t * dx, fy = oy + t * dy;
                            /* Compared as floats first: near the horizon t is huge
                             * and fx, fy need not fit an int. */
                            int near = fx > -1.0f && fx < twf && fy > -1.0f && fy < thf;
                            unsigned ix = near ? (unsigned)((int)(fx + 1.0f) - 1) : tw;
                            unsigned iy = near ? (unsigned)((int)(fy + 1.0f) - 1) : th;
                            if (ix < tw && iy < th) {
                                unsigned tex = s->tex[iy * RENDER_TEX_MAX_W + ix];
                                crow[i] = s->tex_code[tex];
                                continue;
                            }
                            if (fx > rx0 && fx < rx1 && fy > ry0 && fy < ry1) {
                                crow[i] = RENDER_CODE(RENDER_MAT_FLOOR, 0);
                                continue;
                            }
                        }
                        room[i - i0] = 1;
                        n_room++;
                    }
                }
                if (n_room)
                    room_span(s, cam, a, rr->b, i0, i1, room, n_room == i1 - i0, crow);
            } while (0);
            if (part)
                for (int i = i0; i < i1; i++)
                    if (!oid[i])
                        row_code[i] = under[i];
        }
    }
}

/* Which pixels of each row a solid may cover: its box (the solid's local
 * extents) clipped to the camera's front, projected; the projection of a
 * convex polytope is the convex hull of its projected edges, so a row's
 * pixels lie between the leftmost and rightmost crossing of those edges
 * with the row's centre line. Every pixel whose ray meets the solid has its
 * centre inside, up to float rounding, which the 1 px margin on every side
 * covers: the per-pixel ray tests inside decide, so the image is that of
 * testing the whole bounding rectangle, without the rows' empty parts. */
struct prim_rows {
    int j0, j1;                   /* rows [j0, j1) */
    int i0, i1;                   /* columns: the union of the rows' spans */
    int lo[RENDER_MAX_HEIGHT];    /* row j: pixels [lo[j], hi[j]) */
    int hi[RENDER_MAX_HEIGHT];
    float fl[RENDER_MAX_HEIGHT];  /* px: row j's leftmost and rightmost edge crossing */
    float fh[RENDER_MAX_HEIGHT];
};

#define PRIM_NEAR 0.01f /* m: box corners closer to the camera plane count as behind it */

/* The image point of camera-frame point q (q.x > 0). */
static void project_cam(const struct render_camera *c, struct cb_vec3 q, float *u, float *v)
{
    *u = 0.5f * (float)c->width - c->focal_px * q.y / q.x;
    *v = 0.5f * (float)c->height - c->focal_px * q.z / q.x;
}

/* Widens the rows' spans of pr by segment (ua, va)-(ub, vb) (px): each row
 * whose centre line is within 1 px of it takes the segment's point nearest
 * that line. fl, fh: the h rows' extents (px). */
static void rows_add_segment(float *fl, float *fh, int h, float ua, float va, float ub, float vb)
{
    if (va > vb) {
        float t = ua;
        ua = ub, ub = t;
        t = va;
        va = vb, vb = t;
    }
    float j0f = clampf(ceilf(va - 1.5f), 0.0f, (float)h), j1f = clampf(floorf(vb + 0.5f) + 1.0f, 0.0f, (float)h);
    float dv = vb - va, k = dv > 1e-6f ? (ub - ua) / dv : 0.0f;
    for (int j = (int)j0f; j < (int)j1f; j++) {
        float y = clampf((float)j + 0.5f, va, vb);
        float x = dv > 1e-6f ? ua + (y - va) * k : ua;
        float x2 = dv > 1e-6f ? x : ub;
        fl[j] = min2f(fl[j], min2f(x, x2));
        fh[j] = max2f(fh[j], max2f(x, x2));
    }
}

static void rows_whole(const struct render_camera *c, struct prim_rows *pr);

/* The rows of solid p: 0 when it cannot be seen, else pr filled. A solid
 * with no box corner in front of the camera is not drawn; one reaching
 * within PRIM_NEAR of the camera's centre is tested over the whole image
 * (its pixels need not be inside the clipped box's projection). */
static int prim_rows(const struct render_prim *p, const struct render_camera *c, struct prim_rows *pr)
{
    float e[3];
    if (p->kind == RENDER_PRIM_SPHERE)
        e[0] = e[1] = e[2] = p->size[0];
    else if (p->kind == RENDER_PRIM_CYLINDER)
        e[0] = e[1] = p->size[0], e[2] = p->size[1];
    else
        e[0] = p->size[0], e[1] = p->size[1], e[2] = p->size[2];
    struct cb_vec3 q[8];
    int front = 0;
    for (int k = 0; k < 8; k++) {
        struct cb_vec3 l = v3((k & 1) ? e[0] : -e[0], (k & 2) ? e[1] : -e[1], (k & 4) ? e[2] : -e[2]);
        q[k] = mul_t(&c->pose.rot, cb_vec3_sub(cb_transform3_apply(&p->pose, l), c->pose.trans));
        front += q[k].x > PRIM_NEAR;
    }
    if (!front)
        return 0;
    int w = c->width, h = c->height;
    if (front < 8) {
        /* The camera's distance to the box (in the solid's frame) against the
         * frustum's tip within PRIM_NEAR of the camera plane. */
        struct cb_vec3 o = mul_t(&p->pose.rot, cb_vec3_sub(c->pose.trans, p->pose.trans));
        float dx = fmaxf(fabsf(o.x) - e[0], 0.0f), dy = fmaxf(fabsf(o.y) - e[1], 0.0f), dz = fmaxf(fabsf(o.z) - e[2], 0.0f);
        float tu = 0.5f * (float)w / c->focal_px, tv = 0.5f * (float)h / c->focal_px;
        float tip2 = PRIM_NEAR * PRIM_NEAR * (1.0f + tu * tu + tv * tv) * 1.05f;
        if (dx * dx + dy * dy + dz * dz <= tip2) {
            rows_whole(c, pr);
            return 1;
        }
    }
    /* The 12 edges (corners differing in one bit), clipped to x >= PRIM_NEAR;
     * where one crosses that plane, the crossing joins the near face. */
    float cu[8], cv[8], su[24], sv[24], nu[12], nv[12];
    int n_seg = 0, n_near = 0;
    float umin = FLT_MAX, umax = -FLT_MAX, vmin = FLT_MAX, vmax = -FLT_MAX;
    for (int k = 0; k < 8; k++)
        if (q[k].x > PRIM_NEAR) {
            project_cam(c, q[k], &cu[k], &cv[k]);
            umin = min2f(umin, cu[k]), umax = max2f(umax, cu[k]);
            vmin = min2f(vmin, cv[k]), vmax = max2f(vmax, cv[k]);
        }
    for (int a = 0; a < 8; a++)
        for (int bit = 1; bit < 8; bit <<= 1) {
            int b = a | bit;
            if (b == a)
                continue;
            int fa = q[a].x > PRIM_NEAR, fb = q[b].x > PRIM_NEAR;
            if (fa && fb) {
                su[2 * n_seg] = cu[a], sv[2 * n_seg] = cv[a];
                su[2 * n_seg + 1] = cu[b], sv[2 * n_seg + 1] = cv[b];
                n_seg++;
            } else if (fa || fb) {
                int in = fa ? a : b, out = fa ? b : a;
                float t = (q[in].x - PRIM_NEAR) / (q[in].x - q[out].x);
                struct cb_vec3 x = cb_vec3_add(q[in], cb_vec3_scale(cb_vec3_sub(q[out], q[in]), t));
                x.x = PRIM_NEAR;
                project_cam(c, x, &nu[n_near], &nv[n_near]);
                umin = min2f(umin, nu[n_near]), umax = max2f(umax, nu[n_near]);
                vmin = min2f(vmin, nv[n_near]), vmax = max2f(vmax, nv[n_near]);
                su[2 * n_seg] = cu[in], sv[2 * n_seg] = cv[in];
                su[2 * n_seg + 1] = nu[n_near], sv[2 * n_seg + 1] = nv[n_near];
                n_seg++, n_near++;
            }
        }
    /* wholly beside, above or below the image (the margins as in the rows) */
    if (umax < -2.0f || umin > (float)w + 2.0f || vmax < -2.0f || vmin > (float)h + 2.0f)
        return 0;
    /* rows_add_segment's rows for the whole extent: no segment reaches beyond them */
    int jr0 = (int)clampf(ceilf(vmin - 1.5f), 0.0f, (float)h), jr1 = (int)clampf(floorf(vmax + 0.5f) + 1.0f, 0.0f, (float)h);
    float *fl = pr->fl, *fh = pr->fh;
    for (int j = jr0; j < jr1; j++)
        fl[j] = FLT_MAX, fh[j] = -FLT_MAX;
    for (int k = 0; k < n_seg; k++)
        rows_add_segment(fl, fh, h, su[2 * k], sv[2 * k], su[2 * k + 1], sv[2 * k + 1]);
    for (int a = 0; a < n_near; a++)
        for (int b = a + 1; b < n_near; b++)
            rows_add_segment(fl, fh, h, nu[a], nv[a], nu[b], nv[b]);
    pr->j0 = h, pr->j1 = 0, pr->i0 = w, pr->i1 = 0; /* draw_prims reads rows [j0, j1) only */
    for (int j = jr0; j < jr1; j++) {
        int lo = 0, hi = 0;
        if (fl[j] <= fh[j]) {
            /* pixel i's centre is i + 0.5: i in [lo - 0.5, hi - 0.5], 1 px more each side */
            lo = (int)clampf(floorf(fl[j] - 0.5f) - 1.0f, 0.0f, (float)w);
            hi = (int)clampf(ceilf(fh[j] - 0.5f) + 2.0f, 0.0f, (float)w);
        }
        pr->lo[j] = lo, pr->hi[j] = hi;
        if (lo < hi) {
            pr->j0 = j < pr->j0 ? j : pr->j0;
            pr->j1 = j + 1;
            pr->i0 = lo < pr->i0 ? lo : pr->i0;
            pr->i1 = hi > pr->i1 ? hi : pr->i1;
        }
    }
    return pr->j0 < pr->j1;
}

/* Every row whole, for the reference image (renderer.exhaustive). */
static void rows_whole(const struct render_camera *c, struct prim_rows *pr)
{
    pr->j0 = 0, pr->j1 = c->height, pr->i0 = 0, pr->i1 = c->width;
    for (int j = 0; j < c->height; j++)
        pr->lo[j] = 0, pr->hi[j] = c->width;
}

#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
/* A solid's per-frame constants in its own frame (draw_prims). */
struct prim_consts {
    int kind, faces, fax[3], fb1[3], fb2[3];
    float fpl[3], fnum[3], fo1[3], fo2[3], fs1[3], fs2[3];
    uint16_t fcode[3];
    struct cb_vec3 o, lw;
    float r, cc, oo, hl, zc, ncap, half_shade;
    int cap, mat;
};

static inline __m128 sel_ps(__m128 m, __m128 a, __m128 b)
{
    return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b));
}

/* draw_prims' per-pixel ray test for the four rays d = al + (i + k) bl, k =
 * 0..3: the same IEEE float operations in the same order as the C code
 * there, so the same hits, distances and codes. Returns the hit lanes' bits. */
static int prim_hit4(const struct prim_consts *p, struct cb_vec3 al, struct cb_vec3 bl, int i, float t4[4],
                     uint16_t code4[4])
{
    const __m128 fi = _mm_add_ps(_mm_set1_ps((float)i), _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f)); /* exact */
    const __m128 dx = _mm_add_ps(_mm_set1_ps(al.x), _mm_mul_ps(fi, _mm_set1_ps(bl.x)));
    const __m128 dy = _mm_add_ps(_mm_set1_ps(al.y), _mm_mul_ps(fi, _mm_set1_ps(bl.y)));
    const __m128 dz = _mm_add_ps(_mm_set1_ps(al.z), _mm_mul_ps(fi, _mm_set1_ps(bl.z)));
    const __m128 zero = _mm_setzero_ps(), sign = _mm_set1_ps(-0.0f);
    const __m128 ox = _mm_set1_ps(p->o.x), oy = _mm_set1_ps(p->o.y), oz = _mm_set1_ps(p->o.z);
    __m128 t = _mm_set1_ps(-1.0f);
    int hit;
    if (p->kind == RENDER_PRIM_BOX) {
        const __m128 dc[3] = {dx, dy, dz};
        __m128 found = zero;
        __m128i code = _mm_setzero_si128();
        for (int f = 0; f < p->faces; f++) {
            __m128 da = dc[p->fax[f]];
            __m128 away = _mm_cmpge_ps(_mm_mul_ps(da, _mm_set1_ps(p->fpl[f])), zero);
            __m128 tf = _mm_div_ps(_mm_set1_ps(p->fnum[f]), da);
            __m128 e1 = _mm_andnot_ps(sign, _mm_add_ps(_mm_set1_ps(p->fo1[f]), _mm_mul_ps(tf, dc[p->fb1[f]])));
            __m128 e2 = _mm_andnot_ps(sign, _mm_add_ps(_mm_set1_ps(p->fo2[f]), _mm_mul_ps(tf, dc[p->fb2[f]])));
            __m128 in = _mm_and_ps(_mm_cmple_ps(e1, _mm_set1_ps(p->fs1[f])), _mm_cmple_ps(e2, _mm_set1_ps(p->fs2[f])));
            __m128 take = _mm_andnot_ps(found, _mm_andnot_ps(away, in)); /* the first face met */
            t = sel_ps(take, tf, t);
            code = _mm_or_si128(_mm_andnot_si128(_mm_castps_si128(take), code),
                                _mm_and_si128(_mm_castps_si128(take), _mm_set1_epi32(p->fcode[f])));
            found = _mm_or_ps(found, take);
        }
        hit = _mm_movemask_ps(_mm_cmpgt_ps(t, zero));
        if (!hit)
            return 0;
        int32_t cv[4];
        _mm_storeu_si128((__m128i *)cv, code);
        for (int k = 0; k < 4; k++)
            code4[k] = (uint16_t)cv[k];
        _mm_storeu_ps(t4, t);
        return hit;
    }
    __m128 nx = zero, ny = zero, nz = zero;
    if (p->kind == RENDER_PRIM_CYLINDER) {
        const __m128 r = _mm_set1_ps(p->r), hl = _mm_set1_ps(p->hl), tiny = _mm_set1_ps(1e-12f);
        __m128 A = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
        __m128 B = _mm_add_ps(_mm_mul_ps(ox, dx), _mm_mul_ps(oy, dy));
        __m128 disc = _mm_sub_ps(_mm_mul_ps(B, B), _mm_mul_ps(A, _mm_set1_ps(p->cc)));
        __m128 gone = _mm_cmplt_ps(disc, zero); /* misses the infinite cylinder */
        if (_mm_movemask_ps(gone) == 0xf)
            return 0;
        __m128 ts = _mm_div_ps(_mm_sub_ps(_mm_xor_ps(B, sign), _mm_sqrt_ps(disc)), A);
        __m128 z = _mm_add_ps(oz, _mm_mul_ps(ts, dz));
        __m128 side = _mm_and_ps(_mm_cmpgt_ps(A, tiny),
                                 _mm_and_ps(_mm_cmpgt_ps(ts, zero), _mm_cmple_ps(_mm_andnot_ps(sign, z), hl)));
        t = sel_ps(side, ts, t);
        nx = _mm_and_ps(side, _mm_div_ps(_mm_add_ps(ox, _mm_mul_ps(ts, dx)), r));
        ny = _mm_and_ps(side, _mm_div_ps(_mm_add_ps(oy, _mm_mul_ps(ts, dy)), r));
        if (p->cap) {
            __m128 tc = _mm_div_ps(_mm_sub_ps(_mm_set1_ps(p->zc), oz), dz);
            __m128 x = _mm_add_ps(ox, _mm_mul_ps(tc, dx)), y = _mm_add_ps(oy, _mm_mul_ps(tc, dy));
            __m128 on = _mm_and_ps(_mm_cmpgt_ps(_mm_andnot_ps(sign, dz), tiny), _mm_cmpgt_ps(tc, zero));
            on = _mm_and_ps(on, _mm_cmple_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(r, r)));
            on = _mm_and_ps(on, _mm_or_ps(_mm_cmplt_ps(t, zero), _mm_cmplt_ps(tc, t)));
            t = sel_ps(on, tc, t);
            nx = _mm_andnot_ps(on, nx), ny = _mm_andnot_ps(on, ny);
            nz = _mm_and_ps(on, _mm_set1_ps(p->ncap));
        }
        hit = _mm_movemask_ps(_mm_andnot_ps(gone, _mm_cmpgt_ps(t, zero)));
    } else {
        __m128 A = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
        __m128 B = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ox, dx), _mm_mul_ps(oy, dy)), _mm_mul_ps(oz, dz));
        __m128 disc = _mm_sub_ps(_mm_mul_ps(B, B), _mm_mul_ps(A, _mm_set1_ps(p->oo)));
        if (p->oo <= 0.0f)
            return 0;
        hit = _mm_movemask_ps(_mm_andnot_ps(_mm_or_ps(_mm_cmplt_ps(disc, zero), _mm_cmpge_ps(B, zero)),
                                            _mm_castsi128_ps(_mm_set1_epi32(-1))));
        if (!hit)
            return 0;
        t = _mm_div_ps(_mm_sub_ps(_mm_xor_ps(B, sign), _mm_sqrt_ps(disc)), A);
        __m128 ir = _mm_set1_ps(1.0f / p->r);
        nx = _mm_mul_ps(_mm_add_ps(ox, _mm_mul_ps(t, dx)), ir);
        ny = _mm_mul_ps(_mm_add_ps(oy, _mm_mul_ps(t, dy)), ir);
        nz = _mm_mul_ps(_mm_add_ps(oz, _mm_mul_ps(t, dz)), ir);
    }
    if (!hit)
        return 0;
    __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, _mm_set1_ps(p->lw.x)), _mm_mul_ps(ny, _mm_set1_ps(p->lw.y))),
                            _mm_mul_ps(nz, _mm_set1_ps(p->lw.z)));
    int32_t sh[4];
    _mm_storeu_si128((__m128i *)sh, _mm_cvttps_epi32(_mm_mul_ps(_mm_set1_ps(p->half_shade), dot)));
    for (int k = 0; k < 4; k++)
        code4[k] = RENDER_CODE(p->mat, sh[k]);
    _mm_storeu_ps(t4, t);
    return hit;
}
#endif

static void draw_prims(const struct render_scene *s, const struct render_camera *c, const struct ray_rows *rr,
                       struct render_frame *out, struct render_boxes *ob, int exhaustive)
{
    const struct cb_vec3 light = {0.35f, 0.25f, 0.90f};
    int w = c->width;
    for (int k = 0; k < s->n_objects; k++) {
        ob->i0[k] = ob->j0[k] = INT32_MAX;
        ob->i1[k] = ob->j1[k] = 0;
    }
    struct prim_rows pr;
    for (int k = 0; k < s->n_prims; k++) {
        const struct render_prim *p = &s->prims[k];
        if (!prim_rows(p, c, &pr))
            continue;
        if (exhaustive)
            rows_whole(c, &pr);
        int j0 = pr.j0, j1 = pr.j1;
        const struct cb_mat3 *R = &p->pose.rot;
        struct cb_vec3 o = mul_t(R, cb_vec3_sub(c->pose.trans, p->pose.trans));
        struct cb_vec3 bl = mul_t(R, rr->b);
        struct cb_vec3 lw = mul_t(R, light); /* the light in the solid's frame */
        float half_shade = clampf(0.5f * p->shade, -127.0f, 127.0f); /* |n . light| <= 1 */
        uint8_t id = (uint8_t)(p->object + 1);
        uint8_t mat = (uint8_t)p->material;
        int oi = p->object;
        int hit_i0 = INT32_MAX, hit_i1 = 0, hit_j0 = INT32_MAX, hit_j1 = 0;
        float r = p->size[0], r2 = r * r;
        float oo = cb_vec3_dot(o, o) - r2;                 /* sphere: |o|^2 - r^2 */
        float cc = o.x * o.x + o.y * o.y - r2;              /* cylinder: side */
        /* Box: the faces turned to the camera (at most three; a ray through
         * the box enters by exactly one of them), each with its flat shade. */
        int faces = 0, fax[3] = {0, 0, 0};
        float fpl[3] = {0, 0, 0}, fsh[3] = {0, 0, 0};
        if (p->kind == RENDER_PRIM_BOX) {
            const float oc[3] = {o.x, o.y, o.z}, lc[3] = {lw.x, lw.y, lw.z};
            for (int a = 0; a < 3; a++)
                if (fabsf(oc[a]) > p->size[a]) {
                    float sg = oc[a] > 0.0f ? 1.0f : -1.0f;
                    fax[faces] = a;
                    fpl[faces] = sg * p->size[a];
                    fsh[faces] = clampf(half_shade * sg * lc[a], -127.0f, 127.0f);
                    faces++;
                }
            if (!faces)
                continue; /* the camera is inside */
        }
        /* Box faces: the axes and constants of each, and its pixel code. */
        int fb1[3] = {0, 0, 0}, fb2[3] = {0, 0, 0};
        float fnum[3] = {0, 0, 0}, fo1[3] = {0, 0, 0}, fo2[3] = {0, 0, 0}, fs1[3] = {0, 0, 0}, fs2[3] = {0, 0, 0};
        uint16_t fcode[3] = {0, 0, 0};
        {
            const float oc[3] = {o.x, o.y, o.z};
            for (int f = 0; f < faces; f++) {
                int a = fax[f];
                fb1[f] = a == 0 ? 1 : 0, fb2[f] = a == 2 ? 1 : 2;
                fnum[f] = fpl[f] - oc[a];
                fo1[f] = oc[fb1[f]], fo2[f] = oc[fb2[f]];
                fs1[f] = p->size[fb1[f]], fs2[f] = p->size[fb2[f]];
                fcode[f] = RENDER_CODE(mat, (int)fsh[f]);
            }
        }
        /* Cylinder caps: only the one on the camera's side can be seen. */
        float hl = p->size[1];
        int cap = fabsf(o.z) > hl;
        float zc = o.z > 0.0f ? hl : -hl, ncap = o.z > 0.0f ? 1.0f : -1.0f;
        const int kind = p->kind;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
        struct prim_consts pc;
        pc.kind = kind, pc.faces = faces, pc.o = o, pc.lw = lw, pc.r = r, pc.cc = cc, pc.oo = oo, pc.hl = hl;
        pc.zc = zc, pc.ncap = ncap, pc.half_shade = half_shade, pc.cap = cap, pc.mat = mat;
        for (int f = 0; f < 3; f++) {
            pc.fax[f] = fax[f], pc.fb1[f] = fb1[f], pc.fb2[f] = fb2[f], pc.fpl[f] = fpl[f], pc.fnum[f] = fnum[f];
            pc.fo1[f] = fo1[f], pc.fo2[f] = fo2[f], pc.fs1[f] = fs1[f], pc.fs2[f] = fs2[f], pc.fcode[f] = fcode[f];
        }
#endif
        for (int j = j0; j < j1; j++) {
            int i0 = pr.lo[j], i1 = pr.hi[j];
            if (i0 >= i1)
                continue;
            struct cb_vec3 al = mul_t(R, cb_vec3_add(rr->a0, cb_vec3_scale(rr->dj, (float)j)));
            size_t row = (size_t)j * (size_t)w;
            int in = 0; /* solids are convex: their pixels in a row are one run */
            int run0 = i1, run1 = i0; /* the run's pixels drawn */
            int i = i0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
            /* four rays at a time, then taken in order as the loop below does */
            for (; i + 4 <= i1; i += 4) {
                float t4[4];
                uint16_t c4[4];
                int m = prim_hit4(&pc, al, bl, i, t4, c4);
                if (!m) {
                    if (in)
                        goto row_done; /* past the run */
                    continue;
                }
                /* the run's lanes: from the first hit (or lane 0 inside the run) to the next miss */
                int k0 = in ? 0 : __builtin_ctz((unsigned)m);
                int n = __builtin_ctz(~((unsigned)m >> k0));
                if (n == 0)
                    goto row_done;
                in = 1;
                size_t px = row + (size_t)i;
                for (int k = k0; k < k0 + n; k++) {
                    if (out->oid[px + (size_t)k] && out->depth[px + (size_t)k] <= t4[k])
                        continue;
                    out->oid[px + (size_t)k] = id;
                    out->depth[px + (size_t)k] = t4[k];
                    out->code[px + (size_t)k] = c4[k];
                    run0 = i + k < run0 ? i + k : run0;
                    run1 = i + k + 1;
                }
                if (k0 + n < 4)
                    goto row_done; /* a miss after the run */
            }
#endif
            for (; i < i1; i++) {
                /* the ray of pixel i, whatever span it is tested in */
                struct cb_vec3 d = {al.x + (float)i * bl.x, al.y + (float)i * bl.y, al.z + (float)i * bl.z};
                float t;
                uint16_t code;
                if (kind == RENDER_PRIM_BOX) {
                    const float dc[3] = {d.x, d.y, d.z};
                    int f = 0;
                    t = -1.0f;
                    for (; f < faces; f++) {
                        float da = dc[fax[f]];
                        if (da * fpl[f] >= 0.0f)
                            continue; /* moving away from that face */
                        float tf = fnum[f] / da;
                        if (fabsf(fo1[f] + tf * dc[fb1[f]]) <= fs1[f] && fabsf(fo2[f] + tf * dc[fb2[f]]) <= fs2[f]) {
                            t = tf;
                            break;
                        }
                    }
                    if (t <= 0.0f)
                        goto miss;
                    code = fcode[f];
                } else {
                    struct cb_vec3 n;
                    if (kind == RENDER_PRIM_CYLINDER) {
                        float A = d.x * d.x + d.y * d.y, B = o.x * d.x + o.y * d.y;
                        float disc = B * B - A * cc;
                        if (disc < 0.0f) /* misses the infinite cylinder, so the caps too */
                            goto miss;
                        t = -1.0f;
                        if (A > 1e-12f) { /* the side */
                            float ts = (-B - sqrtf(disc)) / A;
                            float z = o.z + ts * d.z;
                            if (ts > 0.0f && fabsf(z) <= hl) {
                                t = ts;
                                n = v3((o.x + ts * d.x) / r, (o.y + ts * d.y) / r, 0.0f);
                            }
                        }
                        if (cap && fabsf(d.z) > 1e-12f) {
                            float tc = (zc - o.z) / d.z;
                            float x = o.x + tc * d.x, y = o.y + tc * d.y;
                            if (tc > 0.0f && x * x + y * y <= r * r && (t < 0.0f || tc < t)) {
                                t = tc;
                                n = v3(0, 0, ncap);
                            }
                        }
                        if (t <= 0.0f)
                            goto miss;
                    } else {
                        float A = d.x * d.x + d.y * d.y + d.z * d.z, B = o.x * d.x + o.y * d.y + o.z * d.z;
                        float disc = B * B - A * oo;
                        if (disc < 0.0f || oo <= 0.0f || B >= 0.0f)
                            goto miss;
                        t = (-B - sqrtf(disc)) / A;
                        float ir = 1.0f / r;
                        n = v3((o.x + t * d.x) * ir, (o.y + t * d.y) * ir, (o.z + t * d.z) * ir);
                    }
                    code = RENDER_CODE(mat, (int)(half_shade * (n.x * lw.x + n.y * lw.y + n.z * lw.z)));
                }
                in = 1;
                size_t px = row + (size_t)i;
                if (out->oid[px] && out->depth[px] <= t)
                    continue;
                out->oid[px] = id;
                out->depth[px] = t;
                out->code[px] = code;
                run0 = i < run0 ? i : run0;
                run1 = i + 1;
                continue;
            miss:
                if (in)
                    break; /* past the run */
            }
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
        row_done:
#endif
            if (run0 < run1) {
                hit_i0 = run0 < hit_i0 ? run0 : hit_i0;
                hit_i1 = run1 > hit_i1 ? run1 : hit_i1;
                hit_j0 = j < hit_j0 ? j : hit_j0;
                hit_j1 = j + 1;
                out->solid_lo[j] = (int16_t)(run0 < out->solid_lo[j] ? run0 : out->solid_lo[j]);
                out->solid_hi[j] = (int16_t)(run1 > out->solid_hi[j] ? run1 : out->solid_hi[j]);
            }
        }
        if (hit_i1 > 0) {
            ob->i0[oi] = hit_i0 < ob->i0[oi] ? hit_i0 : ob->i0[oi];
            ob->i1[oi] = hit_i1 > ob->i1[oi] ? hit_i1 : ob->i1[oi];
            ob->j0[oi] = hit_j0 < ob->j0[oi] ? hit_j0 : ob->j0[oi];
            ob->j1[oi] = hit_j1 > ob->j1[oi] ? hit_j1 : ob->j1[oi];
        }
    }
}

/* Visible pixels of each object: its id left in the rectangle it drew in. */
static void count_objects(const struct render_scene *s, const struct render_frame *f, const struct render_boxes *ob,
                          uint32_t *count)
{
    for (int k = 0; k < s->n_objects; k++) {
        count[k] = 0;
        uint8_t id = (uint8_t)(k + 1);
        for (int j = ob->j0[k]; j < ob->j1[k]; j++) {
            const uint8_t *row = f->oid + (size_t)j * (size_t)f->width;
            uint32_t n = 0;
            int i = ob->i0[k];
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
            if (ob->i1[k] - i >= 16) {
                const __m128i idv = _mm_set1_epi8((char)id);
                __m128i acc = _mm_setzero_si128(); /* -count per byte lane: RENDER_MAX_WIDTH / 16 <= 255 rounds */
                for (; i + 16 <= ob->i1[k]; i += 16)
                    acc = _mm_add_epi8(acc, _mm_cmpeq_epi8(_mm_loadu_si128((const __m128i *)(row + i)), idv));
                __m128i sum = _mm_sad_epu8(_mm_sub_epi8(_mm_setzero_si128(), acc), _mm_setzero_si128());
                n = (uint32_t)_mm_cvtsi128_si32(sum) + (uint32_t)_mm_cvtsi128_si32(_mm_srli_si128(sum, 8));
            }
#endif
            for (; i < ob->i1[k]; i++)
                n += row[i] == id;
            count[k] += n;
        }
    }
}

/* Ground truth of one object: dist, bearing, image position. */
static void object_pose(struct render_object *o, const struct render_camera *c, const struct render_frame *f,
                        struct cb_vec3 p)
{
    float dx = p.x - f->ground.x, dy = p.y - f->ground.y;
    o->dist = sqrtf(dx * dx + dy * dy);
    o->bearing = cb_angle_normalize(atan2f(dy, dx) - f->ground.theta);
    o->in_front = render_project(c, p, &o->u, &o->v);
}

/* Visible when the pixel at p is in the image and no solid covers it. */
static int sample_visible(const struct render_camera *c, const struct render_frame *f, struct cb_vec3 p, float *u,
                          float *v)
{
    if (!render_project(c, p, u, v))
        return 0;
    if (!(*u >= 0.0f && *u < (float)c->width && *v >= 0.0f && *v < (float)c->height))
        return 0;
    return f->oid[(size_t)(int)*v * (size_t)c->width + (size_t)(int)*u] == 0;
}

static void ground_samples(struct render_object *o, const struct render_camera *c, const struct render_frame *f,
                           const struct cb_field *field)
{
    int n;
    if (o->type == RENDER_OBJ_CIRCLE)
        n = (int)ceilf(2.0f * CB_PI * field->circle_radius / 0.05f);
    else
        n = (int)ceilf(cb_vec3_norm(cb_vec3_sub(o->pos2, o->pos)) / 0.05f) + 1;
    for (int k = 0; k < n; k++) {
        struct cb_vec3 p;
        if (o->type == RENDER_OBJ_CIRCLE) {
            float a = 2.0f * CB_PI * (float)k / (float)n;
            p = v3(o->pos.x + field->circle_radius * cosf(a), o->pos.y + field->circle_radius * sinf(a), 0);
        } else {
            p = cb_vec3_add(o->pos, cb_vec3_scale(cb_vec3_sub(o->pos2, o->pos), (float)k / (float)(n - 1)));
        }
        float u, v;
        if (!sample_visible(c, f, p, &u, &v))
            continue;
        if (!o->pixels) {
            o->vis_a = p;
            o->ua = u, o->va = v;
        }
        o->vis_b = p;
        o->ub = u, o->vb = v;
        o->pixels++;
    }
    o->visible = o->pixels > 0;
}

static void fill_truth(const struct render_scene *s, const struct render_camera *c, struct render_frame *f,
                       const uint32_t *count)
{
    f->n_objects = s->n_objects;
    for (int k = 0; k < s->n_objects; k++) {
        struct render_object *o = &f->objects[k];
        *o = s->objects[k];
        struct cb_vec3 ref = o->pos;
        if (o->type == RENDER_OBJ_LINE || o->type == RENDER_OBJ_CIRCLE) {
            ground_samples(o, c, f, &s->field);
            if (o->type == RENDER_OBJ_LINE && o->visible)
                ref = cb_vec3_scale(cb_vec3_add(o->vis_a, o->vis_b), 0.5f); /* dist/bearing of the visible part's middle */
        } else if (o->type == RENDER_OBJ_CORNER_L || o->type == RENDER_OBJ_CORNER_T) {
            float u, v;
            o->visible = sample_visible(c, f, o->pos, &u, &v);
            o->pixels = o->visible;
        } else {
            o->pixels = (int)count[k];
            o->visible = o->pixels > 0;
        }
        object_pose(o, c, f, ref);
        if (o->type == RENDER_OBJ_BALL) {
            float d = cb_vec3_norm(cb_vec3_sub(o->pos, c->pose.trans));
            float r = s->field.ball_radius;
            o->radius_px = d > r ? c->focal_px * r / sqrtf(d * d - r * r) : 0.0f;
        }
    }
}

/* Motion blur: average along the streak (dx, dy) px, n taps. */
static void blur_planes(struct render_frame *f, int w, int h, float bx, float by)
{
    uint8_t *tmp = (uint8_t *)f->depth; /* scratch: the depths are spent once the planes exist */
    float len = sqrtf(bx * bx + by * by);
    int n = (int)ceilf(len) + 1;
    if (n > 24)
        n = 24;
    int offx[24], offy[24];
    for (int k = 0; k < n; k++) {
        float a = (float)k / (float)(n - 1) - 0.5f;
        offx[k] = (int)lrintf(a * bx);
        offy[k] = (int)lrintf(a * by);
    }
    for (int pl = 0; pl < 3; pl++) {
        uint8_t *src = f->plane[pl];
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                int sum = 0;
                for (int k = 0; k < n; k++) {
                    int x = i + offx[k], y = j + offy[k];
                    x = x < 0 ? 0 : x >= w ? w - 1 : x;
                    y = y < 0 ? 0 : y >= h ? h - 1 : y;
                    sum += src[y * w + x];
                }
                tmp[j * w + i] = (uint8_t)((sum + n / 2) / n);
            }
        memcpy(src, tmp, (size_t)w * (size_t)h);
    }
}

/* Shading in 16-bit integers, the same arithmetic in SSE2 and in C: luma
 * and chroma Q5 from per-frame tables, times the vignetting gain Q15 (high
 * half of the product: Q4), plus the offset with its rounding half, shifted
 * down (floor), plus the noise, saturated into 0..255. */

/* floor(a * b / 65536) for 16-bit a and b (pmulhw). */
static inline int32_t mulhi16(int32_t a, int32_t b)
{
    return (int32_t)(((int64_t)a * b + ((int64_t)1 << 40)) >> 16) - ((int32_t)1 << 24);
}

/* floor(x / 16) (psraw 4). */
static inline int32_t shr4(int32_t x)
{
    return ((x + (1 << 20)) >> 4) - (1 << 16);
}

static inline uint8_t sat_u8(int32_t x)
{
    return (uint8_t)(x < 0 ? 0 : x > 255 ? 255 : x);
}

static inline int32_t sat_s16(int32_t x)
{
    return x < -32768 ? -32768 : x > 32767 ? 32767 : x;
}

/* Pixels [i0, w) of a row in C. */
static void shade_row_c(const struct render_shade *L, const uint16_t *code, uint8_t *cls,
                        uint8_t *dst, int i0, int w, const int16_t *ny, const int16_t *nuv)
{
    for (int i = i0; i < w; i += 2) {
        unsigned c0 = code[i], c1 = code[i + 1], m0 = c0 >> 8, m1 = c1 >> 8;
        if (cls) {
            cls[i] = L->cls[m0];
            cls[i + 1] = L->cls[m1];
        }
        int32_t v0 = L->vrow - L->ucol[i], v1 = L->vrow - L->ucol[i + 1];
        int32_t y0 = shr4(sat_s16(mulhi16(L->ly[c0], v0) + L->yoff));
        int32_t y1 = shr4(sat_s16(mulhi16(L->ly[c1], v1) + L->yoff));
        int32_t u = shr4(sat_s16(mulhi16(L->cu[m0][m1], v0) + L->coff));
        int32_t v = shr4(sat_s16(mulhi16(L->cv[m0][m1], v0) + L->coff));
        dst[2 * i] = sat_u8(sat_s16(y0 + ny[i]));
        dst[2 * i + 1] = sat_u8(sat_s16(u + nuv[i]));
        dst[2 * i + 2] = sat_u8(sat_s16(y1 + ny[i + 1]));
        dst[2 * i + 3] = sat_u8(sat_s16(v + nuv[i + 1]));
    }
}

/* One row: materials -> classes (when truth) and YUYV with noise (no blur).
 * ny and nuv point at this row's noise (w samples each; chroma: U at even, V
 * at odd). */
static void shade_row(const struct render_shade *L, struct render_frame *f, size_t row, int w, const int16_t *ny,
                      const int16_t *nuv, int truth)
{
    const uint16_t *code = f->code + row;
    uint8_t *cls = truth ? f->classes + row : NULL, *dst = f->yuyv + 2 * row;
    int i = 0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
    const __m128i yoff = _mm_set1_epi16(L->yoff), coff = _mm_set1_epi16(L->coff), vr = _mm_set1_epi16(L->vrow);
    const __m128i pair_hi = _mm_set1_epi32(0xf0);
    for (; i + 8 <= w; i += 8) {
        /* pair index m0 * 16 + m1 of each pair (a 32-bit lane: first code in the low half) */
        __m128i cv = _mm_loadu_si128((const __m128i *)(code + i));
        __m128i qv = _mm_or_si128(_mm_and_si128(_mm_srli_epi32(cv, 4), pair_hi), _mm_srli_epi32(cv, 24));
        unsigned q0 = (unsigned)_mm_cvtsi128_si32(qv), q1 = (unsigned)_mm_extract_epi16(qv, 2);
        unsigned q2 = (unsigned)_mm_extract_epi16(qv, 4), q3 = (unsigned)_mm_extract_epi16(qv, 6);
        if (cls) {
            memcpy(cls + i, &L->cls2[q0], 2), memcpy(cls + i + 2, &L->cls2[q1], 2);
            memcpy(cls + i + 4, &L->cls2[q2], 2), memcpy(cls + i + 6, &L->cls2[q3], 2);
        }
        __m128i yl = _mm_cvtsi32_si128(L->ly[code[i]]);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 1]], 1);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 2]], 2);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 3]], 3);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 4]], 4);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 5]], 5);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 6]], 6);
        yl = _mm_insert_epi16(yl, L->ly[code[i + 7]], 7);
        __m128i cl = _mm_set_epi32((int)L->cuv[q3], (int)L->cuv[q2], (int)L->cuv[q1], (int)L->cuv[q0]);
        __m128i vg = _mm_sub_epi16(vr, _mm_loadu_si128((const __m128i *)(L->ucol + i)));
        __m128i vc = _mm_shufflehi_epi16(_mm_shufflelo_epi16(vg, _MM_SHUFFLE(2, 2, 0, 0)), _MM_SHUFFLE(2, 2, 0, 0));
        __m128i y = _mm_mulhi_epi16(yl, vg);
        __m128i c = _mm_mulhi_epi16(cl, vc);
        y = _mm_adds_epi16(_mm_srai_epi16(_mm_adds_epi16(y, yoff), 4), _mm_loadu_si128((const __m128i *)(ny + i)));
        c = _mm_adds_epi16(_mm_srai_epi16(_mm_adds_epi16(c, coff), 4), _mm_loadu_si128((const __m128i *)(nuv + i)));
        __m128i yb = _mm_packus_epi16(y, y), cb = _mm_packus_epi16(c, c);
        _mm_storeu_si128((__m128i *)(dst + 2 * i), _mm_unpacklo_epi8(yb, cb)); /* Y0 U Y1 V ... */
    }
#endif
    shade_row_c(L, code, cls, dst, i, w, ny, nuv);
}

/* One row into the Y, U, V planes (before blur and noise). */
static void shade_row_planes(const struct render_shade *L, struct render_frame *f, size_t row, int w)
{
    for (int i = 0; i < w; i++) {
        size_t p = row + (size_t)i;
        unsigned c = f->code[p], m = c >> 8;
        int32_t vig = L->vrow - L->ucol[i];
        f->classes[p] = L->cls[m];
        f->plane[0][p] = sat_u8(shr4(sat_s16(mulhi16(L->ly[c], vig) + L->yoff)));
        f->plane[1][p] = sat_u8(shr4(sat_s16(mulhi16(L->cu[m][m], vig) + L->coff)));
        f->plane[2][p] = sat_u8(shr4(sat_s16(mulhi16(L->cv[m][m], vig) + L->coff)));
    }
}

/* One row of the planes -> YUYV with noise (as shade_row). */
static void pack_row(struct render_frame *f, size_t row, int w, const int16_t *ny, const int16_t *nuv)
{
    const uint8_t *Y = f->plane[0] + row, *U = f->plane[1] + row, *V = f->plane[2] + row;
    uint8_t *dst = f->yuyv + 2 * row;
    for (int i = 0; i < w; i += 2) {
        dst[2 * i] = sat_u8(Y[i] + ny[i]);
        dst[2 * i + 1] = sat_u8(((U[i] + U[i + 1] + 1) >> 1) + nuv[i]);
        dst[2 * i + 2] = sat_u8(Y[i + 1] + ny[i + 1]);
        dst[2 * i + 3] = sat_u8(((V[i] + V[i + 1] + 1) >> 1) + nuv[i + 1]);
    }
}

/* A random window of the noise tables for one row (the zero row without noise). */
static void noise_row(struct renderer *r, int noisy, int w, const int16_t **ny, const int16_t **nuv)
{
    static const int16_t zero[RENDER_MAX_WIDTH] = {0};
    if (!noisy) {
        *ny = *nuv = zero;
        return;
    }
    uint32_t span = (uint32_t)(RENDER_NOISE_TABLE - w);
    *ny = r->noise_y + cb_rng_bounded(&r->rng, span);
    *nuv = r->noise_uv + cb_rng_bounded(&r->rng, span);
}

/* The noise tables at the knobs' standard deviations (rebuilt when they change). */
static void scale_noise(struct renderer *r)
{
    if (r->noise_scaled_y == r->realism.noise_y && r->noise_scaled_uv == r->realism.noise_uv)
        return;
    /* the table holds int8 values: scale each of the 256 once */
    int16_t ly[256], luv[256];
    for (int v = -128; v < 128; v++) {
        ly[v & 0xff] = (int16_t)lrintf(clampf((float)v * r->realism.noise_y / 16.0f, -255.0f, 255.0f));
        luv[v & 0xff] = (int16_t)lrintf(clampf((float)v * r->realism.noise_uv / 16.0f, -255.0f, 255.0f));
    }
    for (int k = 0; k < RENDER_NOISE_TABLE; k++) {
        r->noise_y[k] = ly[(uint8_t)r->noise[k]];
        r->noise_uv[k] = luv[(uint8_t)r->noise[(k * 7 + 13) & (RENDER_NOISE_TABLE - 1)]];
    }
    r->noise_scaled_y = r->realism.noise_y;
    r->noise_scaled_uv = r->realism.noise_uv;
}

int render_frame_render(struct renderer *r, const struct render_scene *s, const struct render_camera *c,
                        struct render_frame *out)
{
    int w = c->width, h = c->height;
    if (w < 2 || h < 1 || w > RENDER_MAX_WIDTH || h > RENDER_MAX_HEIGHT || (w & 1) || !(c->focal_px > 0.0f))
        return -1;
    const struct render_realism *q = &r->realism;
    out->width = w, out->height = h;
    out->gain = q->gain + (q->gain_sd > 0.0f ? cb_rng_gaussian(&r->rng, 0.0f, q->gain_sd) : 0.0f);
    out->offset = q->offset + (q->offset_sd > 0.0f ? cb_rng_gaussian(&r->rng, 0.0f, q->offset_sd) : 0.0f);
    out->temp = q->temp + (q->temp_sd > 0.0f ? cb_rng_gaussian(&r->rng, 0.0f, q->temp_sd) : 0.0f);
    struct cb_vec3 X = col(&c->pose.rot, 0);
    out->ground = cb_pose2d_make(c->pose.trans.x, c->pose.trans.y, atan2f(X.y, X.x));
    out->height_m = c->pose.trans.z;

    struct ray_rows rr;
    make_rays(c, &rr);
    /* Solids first, then the ground and the room only where no solid is. */
    for (int j = 0; j < h; j++) {
        memset(out->oid + (size_t)j * (size_t)w, 0, (size_t)w); /* by rows: vector stores, not rep stosb */
        out->solid_lo[j] = (int16_t)w, out->solid_hi[j] = 0;
    }
    draw_prims(s, c, &rr, out, &r->boxes, r->exhaustive);
    draw_ground(s, c, &rr, out);

    /* Materials -> Y, U, V with illumination, colour temperature and vignetting. */
    struct render_shade *L = &r->luts;
    float g = clampf(out->gain, 0.0f, 4.0f);
    for (int m = 0; m < RENDER_MAT_NUM; m++) {
        int t = 0;
#if defined(__SSE2__) && !defined(RENDER_NO_SIMD)
        {
            /* the same arithmetic 8 at a time (cvtps2dq rounds to nearest even as lrintf does) */
            const __m128 vy = _mm_set1_ps((float)materials[m].y), vg = _mm_set1_ps(g), z = _mm_setzero_ps();
            const __m128 hi = _mm_set1_ps(1023.0f), q5 = _mm_set1_ps(32.0f), eight = _mm_set1_ps(8.0f);
            __m128 s0 = _mm_set_ps(3.0f, 2.0f, 1.0f, 0.0f), s1 = _mm_set_ps(7.0f, 6.0f, 5.0f, 4.0f);
            for (; t < 256; t += 8, s0 = _mm_add_ps(s0, eight), s1 = _mm_add_ps(s1, eight)) {
                if (t == 128) { /* the (uint8) index of an int8 shading: 128.. are -128.. */
                    s0 = _mm_set_ps(-125.0f, -126.0f, -127.0f, -128.0f);
                    s1 = _mm_set_ps(-121.0f, -122.0f, -123.0f, -124.0f);
                }
                __m128 a0 = _mm_mul_ps(_mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_add_ps(vy, s0), vg), z), hi), q5);
                __m128 a1 = _mm_mul_ps(_mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_add_ps(vy, s1), vg), z), hi), q5);
                _mm_storeu_si128((__m128i *)(L->ly + m * 256 + t),
                                 _mm_packs_epi32(_mm_cvtps_epi32(a0), _mm_cvtps_epi32(a1)));
            }
        }
#endif
        for (; t < 256; t++) {
            int sh = t < 128 ? t : t - 256; /* the (uint8) index of an int8 shading */
            L->ly[m * 256 + t] = (int16_t)lrintf(clampf(((float)materials[m].y + (float)sh) * g, 0.0f, 1023.0f) * 32.0f);
        }
        for (int n = 0; n < RENDER_MAT_NUM; n++) {
            float u = 0.5f * ((float)materials[m].u + (float)materials[n].u) - 128.0f;
            float v = 0.5f * ((float)materials[m].v + (float)materials[n].v) - 128.0f;
            L->cu[m][n] = (int16_t)lrintf(clampf(u * g - out->temp, -1000.0f, 1000.0f) * 32.0f);
            L->cv[m][n] = (int16_t)lrintf(clampf(v * g + out->temp, -1000.0f, 1000.0f) * 32.0f);
        }
        L->cls[m] = materials[m].cls;
    }
    for (int m = 0; m < 16; m++)
        for (int n = 0; n < 16; n++) {
            int ok = m < RENDER_MAT_NUM && n < RENDER_MAT_NUM;
            L->cuv[m * 16 + n] = ok ? (uint32_t)(uint16_t)L->cu[m][n] | (uint32_t)(uint16_t)L->cv[m][n] << 16 : 0;
            L->cls2[m * 16 + n] = ok ? (uint16_t)(L->cls[m] | L->cls[n] << 8) : 0;
        }
    L->yoff = (int16_t)lrintf((clampf(out->offset, -200.0f, 200.0f) + 0.5f) * 16.0f);
    L->coff = (int16_t)lrintf(128.5f * 16.0f);
    float cx = 0.5f * (float)w, cy = 0.5f * (float)h;
    float k = clampf(q->vignetting, 0.0f, 0.9f) / (cx * cx + cy * cy);
    for (int i = 0; i < w; i++)
        L->ucol[i] = (int16_t)lrintf(32767.0f * k * ((float)i + 0.5f - cx) * ((float)i + 0.5f - cx));
    scale_noise(r);

    uint32_t count[RENDER_MAX_OBJECTS];
    if (r->truth) {
        count_objects(s, out, &r->boxes, count);
        fill_truth(s, c, out, count);
    } else {
        out->n_objects = 0;
    }

    /* Motion blur: the image moves by f * (omega_z, -omega_y) * exposure. */
    float bx = c->focal_px * c->omega.z * q->exposure, by = -c->focal_px * c->omega.y * q->exposure;
    out->blur_px = sqrtf(bx * bx + by * by);
    int blur = out->blur_px >= 1.0f;
    int noisy = q->noise_y > 0.0f || q->noise_uv > 0.0f;
    for (int j = 0; j < h; j++) {
        int32_t vr = (int32_t)lrintf(32767.0f * (1.0f - k * ((float)j + 0.5f - cy) * ((float)j + 0.5f - cy)));
        L->vrow = (int16_t)vr;
        size_t row = (size_t)j * (size_t)w;
        const int16_t *ny, *nuv;
        if (blur) {
            shade_row_planes(L, out, row, w);
        } else {
            noise_row(r, noisy, w, &ny, &nuv);
            shade_row(L, out, row, w, ny, nuv, r->truth);
        }
    }
    if (blur) {
        blur_planes(out, w, h, bx, by);
        for (int j = 0; j < h; j++) {
            const int16_t *ny, *nuv;
            noise_row(r, noisy, w, &ny, &nuv);
            pack_row(out, (size_t)j * (size_t)w, w, ny, nuv);
        }
    }
    return 0;
}
