/* `cerberus-eval vision`'s landmark figures (issue 5): goal posts, lines,
 * centre circle, corners and goal target percepts matched to the
 * renderer's ground truth, frame by frame, then printed as
 * `vision: object=NAME ...` lines. */
#ifndef CB_EVAL_LANDMARKS_H
#define CB_EVAL_LANDMARKS_H

#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/goal_percept.h"
#include "cb/colortable.h"
#include "render.h"

#define EVAL_LM_MAX_ERR 100000

/* Counts of one object kind. */
struct eval_lm_count {
    int percepts, tp;           /* reported, matched to a true object of the same identity */
    int in_view, found;         /* true ones in range and in view, of them matched */
    int decidable, decidable_found; /* posts: in view with the crossbar or the goal's other post in view too */
    int n_err;
    float dist_err[EVAL_LM_MAX_ERR / 8];  /* relative */
    float bear_err[EVAL_LM_MAX_ERR / 8];  /* deg */
};

struct eval_landmarks {
    struct eval_lm_count post[CB_POST_ID_NUM];
    int post_matched, post_wrong_side;       /* percepts on a true post of their colour; of them the other side */
    int post_behind;                         /* percepts of a goal the viewer stands behind (not counted) */
    struct eval_lm_count circle, corner[2];  /* corner[enum cb_corner_type] */
    struct eval_lm_count line;               /* percepts: lines; tp: on a true line */
    int line_angle_n;
    float line_angle_err[EVAL_LM_MAX_ERR / 8];
    struct eval_lm_count target;             /* goal target: tp = centre inside a true free gap */
    int target_facing, target_facing_known;
    /* Debugging (EVAL_DEBUG): the frame's goal result, image and table, for
     * tracing which stage lost a missed post; NULL when not set. */
    const struct cb_goal_result *dbg_goals;
    const struct cb_image *dbg_image;
    const struct cb_colortable *dbg_table;
};

/* Zeroes a. */
void eval_landmarks_reset(struct eval_landmarks *a);
/* Matches the percepts pc of frame fr (viewer at pose, world frame; player's
 * camera cam) against the truth and adds to a. */
void eval_landmarks_frame(struct eval_landmarks *a, const struct render_frame *fr, struct cb_pose2d pose,
                          const struct cb_camera *cam, const struct cb_percepts *pc);
/* Prints a's `vision: object=...` lines to stdout. */
void eval_landmarks_print(struct eval_landmarks *a);

#define EVAL_MAX_PAIRS 20000

/* (pixel size at 320 px width, true distance from the camera's ground
 * point) pairs per distance feature (enum cb_distance_feature). */
struct eval_distance_pairs {
    float x[CB_DIST_FEATURE_NUM][EVAL_MAX_PAIRS], y[CB_DIST_FEATURE_NUM][EVAL_MAX_PAIRS];
    int n[CB_DIST_FEATURE_NUM];
};

/* Adds to out the pairs of frame fr: every goal-bar candidate of g lying on
 * exactly one true post (width when the bar is not cut by the image's
 * sides; height when top and foot are visible) and every ball percept on
 * the true ball (its fitted radius). Returns how many were added. */
int eval_landmarks_distance_pairs(const struct render_frame *fr, struct cb_pose2d pose, const struct cb_camera *cam,
                                  const struct cb_goal_result *g, const struct cb_percepts *pc,
                                  struct eval_distance_pairs *out);

/* Debugging: writes frame fr's truth classes (or, when img and t are not
 * NULL, img's pixels classified through t) with the goal-bar candidates of
 * g drawn in to the PNG at path, and the candidates and post percepts to stderr. */
void eval_landmarks_debug(const struct render_frame *fr, const struct cb_camera *cam, const struct cb_goal_result *g,
                          const struct cb_percepts *pc, const struct cb_image *img, const struct cb_colortable *t,
                          const char *path);

#endif
