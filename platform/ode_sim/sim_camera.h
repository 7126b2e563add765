/* The robots' cameras in the simulator: each robot's frame rendered
 * (render.h, render_sim.h) from its head's ODE pose when sim_world_cycle asks
 * for it (15 frames per second), so cognition runs on pixels as on the Nao.
 * One hook for every scenario: the standing and walking scenarios and the
 * localization evaluation draw every ODE link of every robot; the match
 * draws the other robots as the renderer's simple robots, gives each robot
 * its own noise stream, switches a removed robot's camera off and skips the
 * ground truth (classes, object list) nobody reads there. */
#ifndef CB_SIM_CAMERA_H
#define CB_SIM_CAMERA_H

#include "render.h"
#include "sim.h"

/* One frame buffer shared by every robot: sim_world_cycle renders a robot's
 * frame right before its cognition step, and the core does not keep the
 * pixels past that call. Large (the frame's working buffers and a noise
 * table per stream): allocate it, do not put it on the stack. */
struct sim_camera {
    struct renderer renderer[CB_MAX_ROBOTS]; /* noise streams: [0] for all, or [r] for robot r (per_robot) */
    int per_robot;                    /* 1: robot r draws from renderer[r], 0: all from renderer[0] */
    struct render_scene scene;
    struct render_frame frame;        /* the last frame rendered */
    int last_robot;                   /* whose frame that is, -1 none yet */
    int width;                        /* px: 320 or 640 */
    int bodies;                       /* 1: every robot from its ODE links (the viewer's but its head);
                                       * 0: the others as simple robots at their torso poses, the viewer unseen */
    int (*off)(const void *ctx, int r); /* 1 when robot r's camera is off (it gets no frame); NULL: never */
    const void *off_ctx;
    uint32_t frames[CB_MAX_ROBOTS];   /* frames rendered per robot */
    uint64_t rendered;                /* frames rendered in all */
};

/* Prepares c for frames of width px (320 or 640) with realism (NULL: the
 * renderer's defaults), every random draw from seed: one noise stream, every
 * ODE link drawn, the ground truth filled, no camera off. Returns 0, or -1
 * for a bad width. */
int sim_camera_init(struct sim_camera *c, int width, const struct render_realism *realism, uint64_t seed);

/* The match's camera: as sim_camera_init, then robot r's noise from its own
 * stream (seed * 7919 + r), the other robots drawn as simple robots unless
 * bodies, no ground truth, and robot r's camera off while off(ctx, r).
 * Returns 0, or -1 for a bad width. */
int sim_camera_init_match(struct sim_camera *c, int width, const struct render_realism *realism, uint64_t seed,
                          int bodies, int (*off)(const void *ctx, int r), const void *off_ctx);

/* The sim_camera_fn: renders robot r's view with the camera mount of its own
 * player configuration. ctx is a struct sim_camera. Returns 0, or -1 when the
 * robot's camera is off, it has no head link or the scene is full. */
int sim_camera_frame(void *ctx, const struct sim_world *w, int r, struct cb_image *img);

/* Gives w's robots the camera c (NULL: none). */
void sim_world_set_camera(struct sim_world *w, struct sim_camera *c);

#endif
