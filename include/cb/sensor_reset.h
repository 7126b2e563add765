/* Sensor resetting (Lenser & Veloso 2000) for MCL: fresh particles drawn not
 * uniformly but from the poses consistent with what is seen now.
 *
 * The anchors are the unique landmarks the world model saw within the last
 * max_age frames: goal posts (which also break the field's symmetry) and the
 * centre circle. With two or more anchors the pose is triangulated (the rigid
 * alignment of cb_sloc_align) and samples are drawn around it; with one goal
 * post the robot lies on the circle of the post's distance around it, facing
 * the post at the seen bearing, so samples are drawn along that circle (inside
 * the field), with the percept's distance and bearing noise. The circle alone
 * is not an anchor: it leaves the field's half-turn symmetry open. */
#ifndef CB_SENSOR_RESET_H
#define CB_SENSOR_RESET_H

#include "cb/field.h"
#include "cb/geometry.h"
#include "cb/loc_obs.h"
#include "cb/rng.h"

#define CB_SENSOR_RESET_MAX_ANCHORS 5

/* One unique landmark seen recently. */
struct cb_sensor_reset_anchor {
    struct cb_vec2 map;   /* m, field frame: where the landmark is */
    float dist;           /* m, seen distance */
    float bearing;        /* rad, seen bearing (robot frame) */
    float sd_dist;        /* m */
    float sd_bearing;     /* rad */
    int is_post;          /* 1: goal post, 0: centre circle */
};

/* The pose hypotheses of one step's percepts. */
struct cb_sensor_reset {
    struct cb_sensor_reset_anchor anchors[CB_SENSOR_RESET_MAX_ANCHORS];
    int n_anchors;
    int n_posts;                  /* posts among the anchors; 0: no reset possible */
    int triangulated;             /* 1: tri holds the aligned pose of all anchors */
    struct cb_pose2d tri;         /* field frame */
    float tri_residual;           /* m, rms residual of that alignment */
};

struct cb_sensor_reset_params {
    int max_age;          /* frames: landmarks seen at most this long ago are anchors */
    float max_sd_dist;    /* m, landmarks whose distance sigma is larger are not anchors */
    float pair_gate;      /* m, anchors are triangulated only when every two are as far apart as
                           * their landmarks within this (else the surest post's circle is used) */
    float sd_xy;          /* m, spread added around a triangulated pose */
    float sd_theta;       /* rad, spread added to every sample's heading */
};

/* Collects the anchors of obs (see the header and p) and triangulates them
 * when there are two or more that agree. Returns the number of posts among
 * them (0: the step allows no sensor reset). */
int cb_sensor_reset_prepare(const struct cb_landmark_map *map, const struct cb_loc_obs_set *obs,
                            const struct cb_sensor_reset_params *p, struct cb_sensor_reset *r);

/* Draws a pose consistent with the prepared percepts into *out: around the
 * triangulated pose (p->sd_xy, p->sd_theta, with the alignment's residual),
 * or along the surest post's circle inside bounds (x0, x1, y0, y1 in m).
 * Returns 0, or -1 (out untouched) when r has no post. */
int cb_sensor_reset_sample(const struct cb_sensor_reset *r, const struct cb_sensor_reset_params *p,
                           const float bounds[4], struct cb_rng *rng, struct cb_pose2d *out);

#endif
