/* Goal perception (the report's §3.2.2): the goal bars one by one, so that
 * one goal can give two landmarks.
 *
 * Four goal-bar perceptors (blue left, blue right, yellow left, yellow
 * right), each looking at three bar-perceptor candidates of its colour. A
 * bar perceptor runs four stages:
 *   1. vertical base: the important points of the goal colour (its runs on
 *      the scanlines) joined along each scanline where the gaps between
 *      them are at most max_gap px; the longest such segment not inside an
 *      earlier candidate is the base;
 *   2. ranger lines: `rangers` lines perpendicular to the projected world
 *      vertical (a post leans in the image when the camera is pitched),
 *      from points spread along the base outwards to where the colour ends
 *      (ranger_gap px of other classes tolerated), and as many along the
 *      vertical from the base's ends up and down inside the bar;
 *   3. bounds: each of the four sets of ranger-line ends goes through a
 *      histogram (1 px bins, the count within +-1 px) and its fullest bin is
 *      the edge;
 *   4. bounding box: the four corners of those bounds, in the frame of the
 *      projected vertical (q across, t along), kept as the bar's plane.
 * The candidates are the three longest bases on distinct bars.
 *
 * Confidence squares (the goal-bar perceptors): squares of the bar's width
 * drawn where the colours are expected, sampled for the ratio of the
 * expected colour: inside the bar (goal colour: `fill`), beside it at two
 * thirds of its height on both sides (no goal colour: `clear`), and, when
 * the bar's top is in the image, beside its top on both sides (crossbar
 * height: the goal colour on the crossbar's side only).
 *
 * Left or right. Facing a goal from the field, the crossbar leaves the left
 * post's top to the right. Two cues decide:
 *   crossbar: with the top visible, xr = goal-colour ratio of the square
 *             right of the top, xl the left one; evidence for "left"
 *             xr (1 - xl), for "right" xl (1 - xr);
 *   other post: another candidate of the same colour of similar size
 *             (widths within a factor of 3, heights of 2 when both are whole,
 *             a whole other bar at least 0.3 of this one's height; itself
 *             with fill above 0.7 and clear above 0.5) lying
 *             2..25 bar widths to the side (a gap of 3 px between their
 *             boxes and at least one width: seen along the goal line the
 *             posts stand close), and, when both are located on the ground,
 *             0.7..2.5 m from it (the goal is 1.4 m wide: a robot's leg
 *             taken for the goal colour is not): to the right gives
 *             evidence 1 for "left", to the left for "right".
 * A side's score is the larger of its two cues; the side's confidence is
 * score (1 - other side's score), so contradicting cues cancel. A bar with
 * neither cue (a lone post whose top is out of the image) gets no side
 * here; after line perception cb_goal_detect_line_sides asks the field
 * lines (cb_goal_side_from_lines: the penalty area beside the post) and
 * reports it when they answer and its fill * clear is above
 * min_confidence_lines (0.5: the lines' geometry is a much stronger check
 * than a colour square, and a post near the image's edge often fills its
 * squares at 0.5-0.7). Otherwise it is not reported: its identity would be
 * a guess.
 * Confidence = fill * clear * side confidence; percepts above
 * min_confidence are reported: 0.7, not the report's 0.5, since at 0.5
 * about 4 % of the sky-blue posts reported were robots' grey bodies that
 * the colour table takes for sky-blue (cerberus-eval vision, seed 3000). Each
 * goal-bar perceptor takes its best candidate; one candidate is never both.
 *
 * Distance (§3.2.6). Three estimates, combined by inverse variance:
 *   ground projection of the foot (when the bar's bottom ends on green or
 *   white, not on the image border or an occluder), plus the post radius;
 *   its error per px of the foot row is (d^2 + h^2) / (h f) and with the
 *   camera matrix's angle error sigma_angle (d^2 + h^2) / h * sigma_angle;
 *   the height model (top and foot visible): relative error sigma_px / height;
 *   the width model (always): relative error sigma_px / width.
 * Near the robot and with an exact camera matrix the projection wins; with
 * both ends visible the height model wins from about 1 m (its 80 cm are
 * many pixels, and it needs no camera angles); a post whose foot is hidden
 * or out of the image has only the width. Bearing: the direction from the
 * robot origin to the post's axis at that distance along the ray through
 * the bar's centre.
 *
 * Image coordinates: pixel i is centred at i (camera_matrix.h). All bounds
 * are within the image; every walk stops at the border. */
#ifndef CB_GOAL_PERCEPT_H
#define CB_GOAL_PERCEPT_H

#include <stdint.h>

#include "cb/colortable.h"
#include "cb/distance_model.h"
#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/scanlines.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CB_GOAL_CANDIDATES 3      /* bar-perceptor candidates per colour */
#define CB_GOAL_MAX_RANGERS 16
#define CB_GOAL_MAX_SEGMENTS 96   /* vertical-base segments kept per colour */

struct cb_goal_params {
    int max_gap;          /* px at 320 px width: gap between two runs of the goal colour on one scanline bridged */
    int min_base;         /* px at 320 px width, shortest vertical base */
    int rangers;          /* ranger lines per bound, 3..CB_GOAL_MAX_RANGERS */
    int ranger_gap;       /* px of other classes a ranger line steps over */
    float min_aspect;     /* height / width below which a bar not cut by the image is dropped */
    int min_width;        /* px at 320 px width, narrower bars are dropped (a post 7 m away is 5 px) */
    float min_confidence; /* percepts above it are reported */
    float min_confidence_lines; /* fill * clear above which a bar whose side the lines tell is reported */
    float post_radius;    /* m */
    float sigma_px;       /* px, error of a measured size or edge */
    float sigma_angle;    /* rad, error of the camera matrix's angles */
};

/* One bar-perceptor candidate: the box in the frame of the projected
 * vertical through (ou, ov): an image point is (ou, ov) + q across + t down
 * with down = (down_u, down_v) and across = (down_v, -down_u) (to the right
 * for an upright camera). */
struct cb_goal_bar {
    int cls;                  /* enum cb_color: blue or yellow */
    float ou, ov;             /* px, frame origin (base middle) */
    float down_u, down_v;     /* unit image direction of the world's downward vertical there */
    float q0, q1;             /* px, left and right bounds across (q0 <= q1) */
    float t0, t1;             /* px, top and bottom bounds along down */
    int top_visible;          /* the top ends inside the image on another colour */
    int foot_visible;         /* the bottom ends on green or white inside the image */
    float corners[4][2];      /* px, (u, v) of the box: top-left, top-right, bottom-right, bottom-left */
    float fill, clear;        /* confidence-square ratios */
    float xbar_left, xbar_right; /* goal-colour ratio beside the top (crossbar squares); -1 unknown */
    int located;              /* 1: pos holds the bar's ground position (cb_goal_detect) */
    struct cb_vec2 pos;       /* m, robot frame, the post's axis on the ground */
};

/* The goal perceptor's result per colour (0 blue, 1 yellow). */
struct cb_goal_result {
    struct cb_goal_bar bars[2][CB_GOAL_CANDIDATES];
    int n_bars[2];
    int reported[2][CB_GOAL_CANDIDATES]; /* 1: the candidate became a post percept */
    int side_reported[2][2];             /* [colour][left]: that post was reported */
};

/* Writes the default goal parameters into p. */
void cb_goal_default_params(struct cb_goal_params *p);

/* Runs the bar perceptor for goal colour cls (CB_COLOR_BLUE or
 * CB_COLOR_YELLOW) on scan (made on image with table t and camera cam):
 * up to CB_GOAL_CANDIDATES candidates into bars, best (longest base)
 * first. Returns how many. */
int cb_goal_bar_candidates(const struct cb_goal_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                           const struct cb_image *image, const struct cb_colortable *t, int cls,
                           struct cb_goal_bar *bars);

/* Confidence of candidate k of bars[0..n) being the post on side `left`
 * (1: left, 0: right) as seen facing its goal from the field, 0..1. */
float cb_goal_side_confidence(const struct cb_goal_bar *bars, int n, int k, int left);

/* The four goal-bar perceptors: the candidates of both colours into res
 * (when res is not NULL) and up to max post percepts into out (bearing,
 * distance, confidence, identity). Returns how many. */
int cb_goal_detect(const struct cb_goal_params *p, const struct cb_distance_params *dm, const struct cb_scan *scan,
                   const struct cb_camera *cam, const struct cb_image *image, const struct cb_colortable *t,
                   struct cb_goal_result *res, struct cb_post_percept *out, int max);

/* Side of a post from the field lines when the image has no crossbar or
 * other post to tell it: the penalty area's side line meets the goal line
 * 0.3 m outside each post, so a T corner percept, or a line segment that
 * starts 0.15..0.5 m beside the post's foot `foot` (robot frame, m) and runs
 * from there into the field (square to a seen goal line through the foot),
 * lies on the post's outer side: left of it (facing the goal) for the left
 * post. Returns 1 left, 0 right, -1 when the percepts pc hold no such cue or
 * the cues disagree. */
int cb_goal_side_from_lines(struct cb_vec2 foot, const struct cb_percepts *pc);

/* After line perception: the candidates in res that look like posts
 * (fill * clear above min_confidence) with the foot in the image but no
 * side from the goal-bar perceptors get it from cb_goal_side_from_lines
 * and are appended to pc->posts (one per identity). Returns how many. */
int cb_goal_detect_line_sides(const struct cb_goal_params *p, const struct cb_distance_params *dm,
                              const struct cb_camera *cam, struct cb_goal_result *res, struct cb_percepts *pc);

/* Ground positions (robot frame, m) of the candidates in res that look like
 * goal bars (fill * clear at least 0.5), side known or not, into feet (at
 * most max). Returns how many. */
int cb_goal_bar_feet(const struct cb_goal_params *p, const struct cb_distance_params *dm, const struct cb_camera *cam,
                     const struct cb_goal_result *res, struct cb_vec2 *feet, int max);

/* Distance (m, from the camera's ground point to the post's axis) and
 * robot-frame ground position of the post of bar b, combining the ground
 * projection, height and width models as above. Returns 0, or -1 when no
 * estimate exists. */
int cb_goal_bar_locate(const struct cb_goal_params *p, const struct cb_distance_params *dm,
                       const struct cb_camera *cam, const struct cb_goal_bar *b, float *dist_cam,
                       struct cb_vec2 *pos);

#ifdef __cplusplus
}
#endif

#endif
