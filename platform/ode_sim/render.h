/* The simulator's camera renderer (issue 4): a pinhole model of the Nao
 * camera (include/cb/camera_model.h) drawing the 2008 SPL field
 * (cb_field_2008), both goals, the ball and the robots into a YUV422 frame in
 * the Nao's YUYV byte order, with a ground-truth colour class per pixel
 * (enum cb_color) and the list of the objects in view.
 *
 * The core of the renderer (render.c) does not depend on ODE: a render_scene
 * (field texture, goals, ball, robots as primitives) and a render_camera (the
 * camera's pose in the world frame) give a render_frame. render_sim.c poses
 * the camera from a sim_world robot's head link and fills the scene from the
 * world.
 *
 * Frames. World: origin at the field centre, x towards the yellow goal, y
 * left, z up, carpet top at z = 0. Camera: x along the optical axis, y left,
 * z up. Image: u right (columns), v down (rows); pixel (i, j) covers
 * [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5); the principal
 * point is (width/2, height/2). A camera-frame point (x, y, z) with x > 0
 * lands at u = cx - f y / x, v = cy - f z / x (f = cb_camera_focal_px).
 *
 * How it draws. The carpet and its lines are a top-down texture (1 cm texels,
 * one byte: white bit + carpet shading) sampled through the ground plane row
 * by row: along a row the ray direction is linear in u, so the ground point
 * costs one division per pixel. Rays that miss the carpet go to the room: a
 * floor and walls around the field (class none). Goals, ball and robots are
 * primitives (sphere, cylinder, box) ray-cast only inside each row's span of
 * their box's projection (clipped to the camera's front), with a per-pixel
 * depth among them (the camera is above the carpet, so the carpet never
 * hides them). A final pass turns materials into YUV with
 * the realism knobs (render_realism) and packs YUYV.
 *
 * Colours (YUV, full range) measured on the B-Human 2009 Nao frames in
 * shared/data/real-frames/bhuman2009 through their Default colour table
 * (median of the pixels of each class over the 26 frames): carpet green
 * (76, 118, 118), white lines (168, 120, 129), goal sky-blue (87, 147, 109),
 * ball orange (118, 93, 175). Those frames have no yellow goal, no robot
 * markers and no grey robot: yellow (150, 80, 145), robot grey
 * (120, 126, 129), team red (80, 110, 180) and robot blue (60, 160, 112) are
 * chosen with the same camera's chroma gain (a saturated RAL colour lands
 * about 20-50 levels from 128). The room (class none) is beige walls
 * (146, 125, 131; the real walls are as bright as the lines, these are kept
 * 20 levels darker), a dark curtain (34, 129, 127), a grey-brown floor
 * (88, 124, 134; the real frames' none pixels: 70, 125, 132). Default
 * realism: Y noise sd 3 and chroma sd 1.5 (the real white's U/V spread is
 * 2-3), gain sd 4 %, offset sd 2, colour temperature sd 1.5, vignetting 30 %
 * in the corners, 15 ms exposure. render.c's material table holds them.
 *
 * Speed: `cerberus-render --bench N` (bench/render.sh). The per-span ground
 * setup, the carpet texel lookups, the exact per-pixel ground and wall
 * paths, plain wall spans, shading (with the per-frame luma table) and the
 * visible-pixel counts have SSE2 paths doing the same IEEE float and integer
 * operations as the C fallback (build with -DRENDER_NO_SIMD), so both give
 * byte-identical frames. */
#ifndef CB_RENDER_H
#define CB_RENDER_H

#include <stdint.h>

#include "cb/body.h"
#include "cb/camera_model.h"
#include "cb/color.h"
#include "cb/field.h"
#include "cb/geometry.h"
#include "cb/limits.h"
#include "cb/rng.h"

#define RENDER_MAX_WIDTH CB_MAX_IMAGE_WIDTH
#define RENDER_MAX_HEIGHT CB_MAX_IMAGE_HEIGHT
#define RENDER_MAX_PIXELS (RENDER_MAX_WIDTH * RENDER_MAX_HEIGHT)
#define RENDER_MAX_PRIMS 256
#define RENDER_MAX_ROBOTS 12
#define RENDER_MAX_OBJECTS 64
#define RENDER_TEXEL 0.01f          /* m, carpet texture resolution */
#define RENDER_TEX_MAX_W 720        /* texels along x (carpet length + margin) */
#define RENDER_TEX_MAX_H 480        /* texels along y */
#define RENDER_NOISE_TABLE 65536    /* pre-drawn unit Gaussian samples (x 16, int8) */

/* What a surface is made of: its base colour and its ground-truth class. */
enum render_material {
    RENDER_MAT_FLOOR,      /* floor beyond the carpet: none */
    RENDER_MAT_WALL,       /* room walls: none */
    RENDER_MAT_CURTAIN,    /* dark wall panels: none */
    RENDER_MAT_CEILING,    /* above the walls: none */
    RENDER_MAT_GREEN,      /* carpet */
    RENDER_MAT_WHITE,      /* lines */
    RENDER_MAT_YELLOW,     /* yellow goal */
    RENDER_MAT_SKYBLUE,    /* sky-blue goal */
    RENDER_MAT_ORANGE,     /* ball */
    RENDER_MAT_GREY,       /* robot bodies: none */
    RENDER_MAT_RED,        /* red team marker */
    RENDER_MAT_ROBOT_BLUE, /* blue team marker */
    RENDER_MAT_DARK,       /* robot joints, shadows under robots: none */
    RENDER_MAT_NUM
};

/* A pixel's surface: material (high byte) and signed luma shading (low byte). */
#define RENDER_CODE(material, shade) ((uint16_t)(((unsigned)(material) << 8) | ((unsigned)(shade) & 0xffu)))
#define RENDER_CODE_MATERIAL(code) ((int)((code) >> 8))
#define RENDER_CODE_SHADE(code) ((int)((code) & 0xffu) - (((code) & 0x80u) ? 256 : 0))

/* Returns the ground-truth class (enum cb_color) of material m. */
int render_material_class(int m);
/* Writes the base YUV of material m (no realism) into yuv[3]. */
void render_material_yuv(int m, uint8_t yuv[3]);

enum render_prim_kind { RENDER_PRIM_SPHERE, RENDER_PRIM_CYLINDER, RENDER_PRIM_BOX };

/* A solid: a sphere (size[0] radius), a cylinder along its local z (size[0]
 * radius, size[1] half length) or a box (size[0..2] half extents), placed by
 * pose (local -> world). */
struct render_prim {
    int kind;                  /* enum render_prim_kind */
    int material;              /* enum render_material */
    int object;                /* index into render_scene.objects */
    struct cb_transform3 pose; /* local -> world */
    float size[3];             /* m */
    float shade;               /* luma levels of shading between lit top and unlit bottom */
};

/* What a ground-truth object is. */
enum render_object_type {
    RENDER_OBJ_POST,       /* kind: enum cb_object_kind post */
    RENDER_OBJ_CROSSBAR,   /* kind: 0 blue, 1 yellow */
    RENDER_OBJ_BALL,
    RENDER_OBJ_ROBOT,      /* kind: enum cb_team_color */
    RENDER_OBJ_LINE,       /* kind: index into cb_field.lines */
    RENDER_OBJ_CIRCLE,
    RENDER_OBJ_CORNER_L,
    RENDER_OBJ_CORNER_T,
    RENDER_OBJ_TYPE_NUM
};

/* Returns "post", "ball", "line", ... for an enum render_object_type. */
const char *render_object_type_name(int type);

/* One object of the scene and, after a render, what the camera saw of it. */
struct render_object {
    int type;                  /* enum render_object_type */
    int kind;                  /* see enum render_object_type */
    struct cb_vec3 pos;        /* m, world: post foot, ball centre, robot torso
                                * ground point, corner, circle centre, line's first end */
    struct cb_vec3 pos2;       /* m, world: a line's second end */
    /* Filled by render_frame_render: */
    int visible;               /* 1: at least one pixel of it in the image, not occluded */
    int pixels;                /* visible pixels (solids); visible samples (lines, circle: one per 5 cm) */
    float dist;                /* m, on the ground from the camera's ground point to pos's ground point */
    float bearing;             /* rad, from the camera's heading (its optical axis on the ground), counter-clockwise */
    float u, v;                /* px, image position of pos (post: its foot; may be outside the image) */
    int in_front;              /* pos is in front of the camera (u, v meaningful) */
    float radius_px;           /* ball: apparent radius */
    /* Lines and the circle: the visible part, first and last visible sample. */
    struct cb_vec3 vis_a, vis_b; /* m, world */
    float ua, va, ub, vb;      /* px */
};

/* A robot of the scene (for telemetry and the match: its team and where). */
struct render_robot {
    int object;                /* index into objects */
    int team_color;            /* enum cb_team_color */
};

/* Everything the camera can see. render_scene_init builds the carpet
 * texture and the goals; the ball and robots change per frame. */
struct render_scene {
    struct cb_field field;
    /* Carpet texture, texel (tx, ty) centred at world
     * (tex_x0 + (tx + 0.5) RENDER_TEXEL, tex_y0 + (ty + 0.5) RENDER_TEXEL);
     * byte: bit 0 white (line), bits 1..7 signed luma shading (levels). */
    uint8_t tex[RENDER_TEX_MAX_H * RENDER_TEX_MAX_W]; /* row-major, RENDER_TEX_MAX_W per row */
    int tex_w, tex_h;
    uint16_t tex_code[256];    /* texel byte -> RENDER_CODE */
    float tex_x0, tex_y0;      /* m, carpet corner (-x, -y) */
    float room_x, room_y;      /* m, walls at x = +-room_x, y = +-room_y */
    float wall_height;         /* m */
    struct render_prim prims[RENDER_MAX_PRIMS];
    int n_prims, n_static_prims; /* goals first: the static prims */
    struct render_object objects[RENDER_MAX_OBJECTS];
    int n_objects, n_static_objects;
    int ball_object;           /* -1 while no ball */
    struct render_robot robots[RENDER_MAX_ROBOTS];
    int n_robots;
};

/* Builds scene s for field f: the carpet texture (shading drawn from seed),
 * the goals (yellow at +x, sky-blue at -x: posts, crossbar, white supports),
 * the lines, corners and circle as objects; no ball, no robots. */
void render_scene_init(struct render_scene *s, const struct cb_field *f, uint64_t seed);
/* Removes the ball and every robot. */
void render_scene_clear_dynamic(struct render_scene *s);
/* Puts the ball with its centre at pos (world). Returns 0, -1 when full. */
int render_scene_set_ball(struct render_scene *s, struct cb_vec3 pos);
/* Adds a robot object of team team_color (enum cb_team_color) standing at
 * ground point (x, y); returns its object index, or -1 when full. Its solids
 * follow through render_scene_add_prim. */
int render_scene_add_robot(struct render_scene *s, float x, float y, int team_color);
/* Adds solid p (p->object names its object). Returns 0, -1 when full. */
int render_scene_add_prim(struct render_scene *s, const struct render_prim *p);
/* Adds a standing Nao-sized robot of boxes and cylinders at pose (ground,
 * world frame) with its team marker (waist band and shoulders). Returns its
 * object index, or -1 when full. */
int render_scene_add_simple_robot(struct render_scene *s, struct cb_pose2d pose, int team_color);

/* The camera of one frame. */
struct render_camera {
    struct cb_transform3 pose; /* camera -> world (x optical axis, y left, z up) */
    float focal_px;            /* px, cb_camera_focal_px at this width */
    int width, height;         /* px; width even, at most RENDER_MAX_* */
    struct cb_vec3 omega;      /* rad/s, camera angular velocity in the camera frame (motion blur) */
};

/* Sets c for camera params p at image width width (height from the aspect of
 * p) from the head link's pose (head frame -> world): mount position, then
 * mount pitch (positive looks down). omega is zeroed. */
void render_camera_from_head(struct render_camera *c, const struct cb_camera_params *p, int width,
                             const struct cb_transform3 *head_to_world);

/* Realism knobs. A *_sd is the standard deviation of a per-frame draw around
 * the fixed value. render_realism_default gives the defaults, _off none. */
struct render_realism {
    float noise_y;         /* levels, sensor noise sd on Y, per pixel */
    float noise_uv;        /* levels, sd on U and V, per macropixel */
    float gain, gain_sd;   /* illumination gain on luma and chroma (1: none) */
    float offset, offset_sd; /* levels added to Y */
    float temp, temp_sd;   /* colour temperature: levels added to V and taken from U (warm > 0) */
    float vignetting;      /* fraction of luma lost in the image corners (quadratic in radius) */
    float exposure;        /* s, exposure time: blur = camera rotation during it (omega) */
};

void render_realism_default(struct render_realism *r);
void render_realism_off(struct render_realism *r);

/* One rendered frame (about 4 MB: allocate it once, reuse it). */
struct render_frame {
    int width, height;
    uint8_t yuyv[RENDER_MAX_PIXELS * 2];  /* Y0 U Y1 V, row-major */
    uint8_t classes[RENDER_MAX_PIXELS];   /* enum cb_color per pixel, ground truth */
    /* Per-frame draws actually used. */
    float gain, offset, temp;
    float blur_px;                        /* length of the motion-blur streak */
    /* The camera's ground point and heading (world), for dist and bearing. */
    struct cb_pose2d ground;
    float height_m;                       /* camera height above the carpet */
    struct render_object objects[RENDER_MAX_OBJECTS];
    int n_objects;
    /* Working buffers. */
    uint16_t code[RENDER_MAX_PIXELS];     /* RENDER_CODE(material, luma shading) per pixel */
    uint8_t oid[RENDER_MAX_PIXELS];       /* object + 1 per pixel, 0: carpet or room */
    float depth[RENDER_MAX_PIXELS];       /* distance along the ray where oid != 0 */
    int16_t solid_lo[RENDER_MAX_HEIGHT];  /* px: row j's solid pixels lie in [solid_lo, solid_hi) */
    int16_t solid_hi[RENDER_MAX_HEIGHT];
    uint8_t plane[3][RENDER_MAX_PIXELS];  /* Y, U, V before noise */
};

/* Image rectangles each object drew in (working state). */
struct render_boxes {
    int i0[RENDER_MAX_OBJECTS], i1[RENDER_MAX_OBJECTS], j0[RENDER_MAX_OBJECTS], j1[RENDER_MAX_OBJECTS];
};

/* The renderer's state: realism and its random stream. The realism knobs may
 * change between frames. */
struct renderer {
    struct render_realism realism;
    int exhaustive;                       /* 1: ray-test every pixel against every solid in front (the
                                           * reference the per-row spans are tested against; slow), 0 */
    int truth;                            /* 1 (renderer_init): fill the frame's classes and objects; 0: only
                                           * the YUYV image (classes left stale, no objects; the same pixels) */
    struct cb_rng rng;
    int8_t noise[RENDER_NOISE_TABLE];     /* unit Gaussian x 16 */
    /* Working state. */
    int16_t noise_y[RENDER_NOISE_TABLE], noise_uv[RENDER_NOISE_TABLE]; /* at the knobs' sd */
    float noise_scaled_y, noise_scaled_uv;
    struct render_boxes boxes;
    struct render_shade {
        int16_t ly[RENDER_MAT_NUM * 256]; /* Q5 luma * gain, indexed by RENDER_CODE */
        int16_t cu[16][16], cv[16][16]; /* Q5 pair chroma - 128 by the pair's materials (16 >= RENDER_MAT_NUM) */
        uint32_t cuv[256];               /* cu | cv << 16 by pair index m0 * 16 + m1 */
        uint16_t cls2[256];              /* cls[m0] | cls[m1] << 8 by pair index */
        uint8_t cls[RENDER_MAT_NUM];
        int16_t yoff, coff;              /* Q4: offset + 0.5, 128.5 */
        int16_t ucol[RENDER_MAX_WIDTH];  /* Q15 vignetting loss per column */
        int16_t vrow;                    /* Q15 vignetting gain of the row being shaded, before ucol */
    } luts;
};

/* Seeds r (the noise table and every per-frame draw come from seed). */
void renderer_init(struct renderer *r, const struct render_realism *realism, uint64_t seed);

/* Renders scene s seen by camera c into out (frame; classes and objects
 * when r->truth). Returns 0, or -1 when c's size is out of range. */
int render_frame_render(struct renderer *r, const struct render_scene *s, const struct render_camera *c,
                        struct render_frame *out);

/* Writes the head link's frame (head -> world) of a robot standing at pose
 * (world, on the ground) in joint angles q (the stand pose) with HeadYaw and
 * HeadPitch set to yaw and pitch: cb_body_forward, torso upright at the height
 * that puts the soles (sole_z below the foot frames) on the carpet. Returns
 * that torso height (m), or -1 when body has no "Head" link. */
float render_standing_head(const struct cb_body *body, const float q[CB_JOINT_COUNT], struct cb_pose2d pose,
                           float yaw, float pitch, struct cb_transform3 *head_to_world);

/* Projects world point p with camera c. Returns 1 and writes (u, v) when p is
 * in front of the camera, else 0. */
int render_project(const struct render_camera *c, struct cb_vec3 p, float *u, float *v);

/* Converts frame f's YUYV into RGB (3 bytes per pixel, BT.601 full range). */
void render_yuyv_to_rgb(const uint8_t *yuyv, int width, int height, uint8_t *rgb);
/* Writes the classes of f as a colour-coded RGB image (3 bytes per pixel). */
void render_classes_to_rgb(const uint8_t *classes, int width, int height, uint8_t *rgb);
/* Writes an 8-bit RGB PNG (stored deflate, no compression) to path.
 * Returns 0, or -1 (errno set). */
int render_write_png(const char *path, const uint8_t *rgb, int width, int height);

#endif
