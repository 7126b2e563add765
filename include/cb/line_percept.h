/* Line perception (the report's §3.2.3): field lines, the centre circle and
 * the line corners, all on the ground plane in the robot frame.
 *
 * Important points: on one scanline (and on image rows every row_spacing
 * px from the bottom up to max_dist_m: lines running away from the robot
 * look upright and fall between the scanlines) a green run, then a white
 * run, then a green run; the white run's middle is the point (a green->white and the
 * next white->green transition), kept when its ground projection is at most
 * max_run_m long (a line crossed at a slant; longer white is a robot or a
 * goal support) and within max_dist_m. A longer white run between green is
 * usually a line seen along the scanline (a line running away from the
 * robot): rows across it every width/80 px find green, white, green
 * sideways, and the white's middle on each row is a point (these link
 * down the one scanline).
 *
 * Chains: a point links to the point on one of the next two scanlines
 * that reach its row (near the feet only the top level's lines run) nearest
 * to it on the ground, within link_m; each chain is split where it
 * bends (Douglas-Peucker, tolerance split_m + 1.5 sigma, sigma the ground
 * error of half a sampling step there: far away one row is many cm), and
 * every piece with min_points points or more gets a least-squares line
 * (total least squares: the principal axis of the points, the fit
 * cv::fitLine's DIST_L2 makes). Pieces on one field line (directions within
 * merge_deg, each centre within that tolerance of the other's line) are
 * merged and refitted.
 *
 * Centre circle, first (the report runs it on the fitted lines): the
 * points not on a line longer than the circle's diameter (its arc breaks
 * into short chords; field lines are longer) are searched for circles of
 * the field's radius (+- circle_tol) through the first, middle and last
 * point of every chain of 5 or more (an arc's chain bends with it) and
 * through spread triples of them; the one with the most points within
 * 2 split_m is refitted on those (Kasa's algebraic fit, then the geometric
 * refinement of ball_percept.h) and accepted with at least 12 points, rms
 * under circle_rms_m and an arc of at least circle_min_arc rad, and then
 * only when the image shows it painted: white within 1 px at 60 % of the
 * 32 points around it that are in the image, not white 0.15 m inside and
 * outside at 70 % (fits through a goal's white supports or bits of
 * straight lines fail that). When it is found its chords are not reported
 * as lines and the corners are not searched (the chords' many
 * intersections make false corners).
 *
 * Corners (otherwise): two lines whose directions differ by
 * 90 +- corner_tol_deg, each at least corner_gap_m / 2 long (an arm seen
 * for 12 cm still has a direction; requiring the whole gap lost a third of
 * the L corners, cerberus-eval vision --seed 3000), meet at X. Both must be
 * seen near X: each segment's nearest point to X within corner_gap_m. A
 * segment shorter than 2 corner_gap_m counts as ending at X (the image
 * check below decides what goes on beyond it). X near an end of both is an L,
 * near an end of one and inside the other (farther than corner_gap_m from
 * its ends) a T; inside both (a crossing) is none of the field's corners
 * and is dropped. Last, the image is asked: X must be painted (white within
 * 2 px of its image: two extrapolated lines often meet on the carpet), and
 * beyond X along each arm's extension (0.1..0.2 m) an L needs green past
 * both arms; white past one makes it a T with the other as stem (a T whose
 * bar's far side is out of the image or out of range looks like an L);
 * anything else (out of the image, an occluder) drops it. A T whose stem
 * goes on past the bar is a crossing and is dropped. */
#ifndef CB_LINE_PERCEPT_H
#define CB_LINE_PERCEPT_H

#include "cb/geometry.h"
#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/scanlines.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CB_LINE_MAX_POINTS 384
#define CB_LINE_ROW_BASE 10000 /* cb_line_point.line of the first image row's points */
#define CB_LINE_MAX_PIECES 32

struct cb_line_params {
    float max_run_m;      /* m, longest white run (on the ground) taken as a line crossing */
    float max_dist_m;     /* m, farther points are ignored */
    float link_m;         /* m, longest link between points of one chain */
    float split_m;        /* m, Douglas-Peucker tolerance and merge offset */
    int min_points;       /* points of a fitted line */
    int row_spacing;      /* px at 320 px width between the image rows also crossed (0: none) */
    float merge_deg;      /* deg, direction difference of pieces merged into one line */
    float circle_radius;  /* m, the centre circle (to the line's middle) */
    float circle_tol;     /* fraction of the radius */
    float circle_rms_m;   /* m, fit residual limit */
    float circle_min_arc; /* rad, least arc the points must cover */
    float corner_tol_deg; /* deg, from 90 */
    float corner_gap_m;   /* m, how near X each segment must come, and what counts as its end */
};

/* One point: the white run's middle in the image and on the ground. */
struct cb_line_point {
    float u, v;             /* px */
    struct cb_vec2 g;       /* m, robot frame */
    int line;               /* scanline index, or CB_LINE_ROW_BASE + (row from the bottom) * reach / 2 */
    float sigma;            /* m, ground error of half a sampling step down the scanline there */
    int across;             /* 1: found by a row across a line seen along its scanline */
};

/* A total-least-squares line: points p = centre + s dir, s in [s0, s1]. */
struct cb_line_fit {
    struct cb_vec2 centre;  /* m */
    struct cb_vec2 dir;     /* unit */
    float s0, s1;           /* m, extent of the points along dir */
    float rms;              /* m, perpendicular residual */
    int n;                  /* points */
};

/* Writes the default line parameters into p. */
void cb_line_default_params(struct cb_line_params *p);

/* Fits a line to n >= 2 points by total least squares (the principal axis).
 * Returns 0, or -1 when fewer than 2 points or all coincide. */
int cb_line_fit_points(const struct cb_vec2 *pts, int n, struct cb_line_fit *out);

/* The important points of scan (made on img with table t and camera cam)
 * into pts (at most max); returns how many. img and t may be NULL (no rows
 * across lines seen along a scanline). */
int cb_line_points(const struct cb_line_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                   const struct cb_image *img, const struct cb_colortable *t, struct cb_line_point *pts, int max);

/* Lines, circle and corners from the scan (made on img with table t) into
 * out (n_lines, lines, circle_seen, circle, n_corners, corners).
 * goal_feet[0..n_goal_feet) (robot frame, m; may be NULL when 0) are the
 * ground positions of goal-colour bars seen in this frame: no centre circle
 * is accepted within 2 m of one (the real one is 3.08 m from every post). */
void cb_line_detect(const struct cb_line_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                    const struct cb_image *img, const struct cb_colortable *t, const struct cb_vec2 *goal_feet,
                    int n_goal_feet, struct cb_percepts *out);

/* The corner (L or T) formed by fits a and b, if any: returns 1 and writes
 * c, or 0 (angle or sanity checks failed). */
int cb_line_corner(const struct cb_line_params *p, const struct cb_line_fit *a, const struct cb_line_fit *b,
                   struct cb_corner_percept *c);

#ifdef __cplusplus
}
#endif

#endif
