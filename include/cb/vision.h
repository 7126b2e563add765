/* Vision: camera frame -> percepts (the report's Chapter 3).
 * Step reads: cb_image, cb_camera (camera matrix and horizon at capture time,
 * see camera_matrix.h). Step writes: cb_percepts.
 * Per frame: scanlines perpendicular to the horizon (scanlines.h), only their
 * pixels classified through the colour table (colortable.h), runs of one
 * class as the important points, then the perceptors: the ball
 * (ball_percept.h), the goal bars (goal_percept.h), the lines, centre
 * circle and corners (line_percept.h), the goal target on the opponent goal
 * (goal_target.h) and the goalkeeper's on-goal-line signal (goal_line.h).
 * Until a colour table is set every pixel is "none" and nothing is seen; a
 * frame without pixels or without a valid camera matrix yields empty
 * percepts stamped with the image's time. */
#ifndef CB_VISION_H
#define CB_VISION_H

#include <stdint.h>

#include "cb/ball_percept.h"
#include "cb/colortable.h"
#include "cb/config.h"
#include "cb/distance_model.h"
#include "cb/goal_line.h"
#include "cb/goal_percept.h"
#include "cb/goal_target.h"
#include "cb/line_percept.h"
#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/robot_percept.h"
#include "cb/scanlines.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cb_vision_params {
    struct cb_scan_params scan;
    struct cb_ball_params ball;
    struct cb_goal_params goal;
    struct cb_line_params line;
    struct cb_goal_target_params target;
    struct cb_goal_line_params goal_line;
    struct cb_robot_params robot;
    struct cb_distance_params distance; /* config/distance.ini (cb_distance_param_table) */
};

struct cb_vision {
    uint32_t frames;                /* frames processed */
    uint32_t frames_without_image;
    uint32_t frames_without_camera; /* frames skipped for want of a valid camera matrix */
    int table_set;                  /* 1 once a colour table was given */
    struct cb_colortable table;
    struct cb_scan scan;            /* the last frame's scanlines and runs */
    struct cb_goal_result goals;    /* the last frame's goal-bar candidates */
    int opponent_goal_yellow;       /* 1: the goal target is sought on the yellow goal (the default) */
    struct cb_goal_line goal_line;  /* the on-goal-line sightings (own goal: the other colour) */
};

/* Writes the default vision parameters into p. */
void cb_vision_default_params(struct cb_vision_params *p);
/* The parameter table for config/vision.ini. */
extern const struct cb_param_table cb_vision_param_table;

/* Resets v (colour table all "none"). */
void cb_vision_init(struct cb_vision *v, const struct cb_vision_params *p);
/* Copies the colour table t into v. */
void cb_vision_set_colortable(struct cb_vision *v, const struct cb_colortable *t);
/* Loads the colour table file at path into v (cb_colortable_load_file).
 * Returns 0, or -1 with err filled and v's table as it was. */
int cb_vision_load_colortable(struct cb_vision *v, const char *path, struct cb_config_error *err);
/* Sets the colour of the goal the goal target is sought on (1 yellow, 0 blue). */
void cb_vision_set_opponent_goal(struct cb_vision *v, int opponent_goal_yellow);
/* Processes one frame into out. A missing frame (image->yuyv NULL) yields empty
 * percepts stamped with the image's time. */
void cb_vision_step(struct cb_vision *v, const struct cb_vision_params *p,
                    const struct cb_image *image, const struct cb_camera *camera,
                    struct cb_percepts *out);

#ifdef __cplusplus
}
#endif

#endif
