/* The ball perceptor (the report's §3.2, for the orange ball): orange runs of
 * the scanlines -> candidates (runs on neighbouring lines that overlap) ->
 * edge points (rays from the candidate's centre out to where orange ends) ->
 * circle fit (algebraic least squares after Kasa, outliers inside the circle
 * dropped, then a geometric Gauss-Newton refinement) -> centre and radius ->
 * distance and bearing.
 *
 * Distance. Two estimates along the viewing ray through the ball's centre:
 *   from the radius:     the distance model y = a x^b + c fitted on the
 *                        renderer's truth (config/distance.ini, ball_radius:
 *                        ground distance for the radius x at 320 px), turned
 *                        along the ray; where it gives under 0.1 m (a ball
 *                        at the feet) or none is given, D_r = R / sin(atan(r / f))
 *                        (no camera pose needed either way);
 *   from the projection: the ray meets the plane z = R at D_p (needs the pose),
 *                        used only while the ball's lowest point (its foot)
 *                        is in the image: a ball cut by the bottom edge has
 *                        the model alone.
 * Their errors grow differently: D_r's relative error is sigma_radius / r
 * (half a pixel on a 3 px ball is 17 %), D_p's is D_p cos(e) / (h sin(e)) *
 * sigma_angle for a ray e below the horizontal from a camera h above the
 * ball's centre (a 1 degree pose error is 1.7 % at 0.5 m and 12 % at 3.5 m).
 * They are combined by inverse variance: the projection wins near the robot,
 * the radius far away (beyond about 2.5 m with the defaults), and the radius
 * alone is used when the ray does not meet the ground or the foot is out of
 * the image. The model beats R / sin(atan(r / f)) since it absorbs any
 * systematic bias of the fitted radius against the true one:
 * cerberus-eval vision --seed 2000 --frames 1000, median distance error
 * 3.2 % -> 2.1 %, 90th percentile 7.0 % -> 5.1 %. Bearing: the
 * direction, in the robot frame, of the ball's centre so found.
 *
 * Confidence: the orange fraction inside the fitted circle, times a fit term
 * exp(-(rms / (0.1 r + 0.5))^2), times (1 + a) / 2 for the agreement
 * a = min(D_r, D_p) / max(D_r, D_p). A candidate whose size does not fit
 * where it stands (a < min_agreement: a small orange blob at the robot's
 * feet, a big one at the horizon) is dropped, as is one below
 * min_confidence. */
#ifndef CB_BALL_PERCEPT_H
#define CB_BALL_PERCEPT_H

#include "cb/colortable.h"
#include "cb/distance_model.h"
#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/scanlines.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CB_BALL_MAX_EDGE_POINTS 64
#define CB_BALL_MAX_RUNS 256

struct cb_ball_params {
    float radius;         /* m, the ball */
    int min_radius;       /* px, smaller fitted circles are ignored */
    float min_fill;       /* orange fraction inside the fitted circle */
    float max_rms;        /* px per px of radius: fit residual limit, rms / r */
    float sigma_radius;   /* px, error of the fitted radius */
    float sigma_angle;    /* rad, error of the camera matrix's angles */
    int rays;             /* edge rays cast from each candidate's centre, 8..32 */
    float min_agreement;  /* min(D_r, D_p) / max(D_r, D_p) below which a candidate is dropped */
    float min_confidence; /* candidates below this confidence are not reported */
};

/* A circle in the image (px). */
struct cb_circle {
    float cx, cy, r;
    float rms;            /* px, rms of the points' distance from the circle */
};

struct cb_point2 {
    float x, y;           /* px */
};

/* Fits a circle to n >= 3 points by Kasa's algebraic least squares (centred
 * for stability). Returns 0, or -1 when the points are collinear or too few. */
int cb_circle_fit_kasa(const struct cb_point2 *pts, int n, struct cb_circle *out);
/* Refines c by up to iterations Gauss-Newton steps on the geometric distance
 * sum (|p - centre| - r)^2. Returns 0, or -1 (c untouched) when singular. */
int cb_circle_fit_refine(const struct cb_point2 *pts, int n, int iterations, struct cb_circle *c);

/* Finds balls among the orange runs of scan (made on image with table t and
 * camera cam), distances from radius_model (config/distance.ini's
 * ball_radius; NULL: R / sin(atan(r / f))) and the projection as above.
 * Writes up to max percepts to out, best first, and returns how many. */
int cb_ball_detect(const struct cb_ball_params *p, const struct cb_distance_model *radius_model,
                   const struct cb_scan *scan, const struct cb_camera *cam,
                   const struct cb_image *image, const struct cb_colortable *t, struct cb_ball_percept *out,
                   int max);

/* Distance (m) along the viewing ray to the centre of a ball of radius R (m)
 * whose image has radius r px, with focal length f px. */
float cb_ball_distance_from_radius(float R, float r, float f);

#ifdef __cplusplus
}
#endif

#endif
