/* The robot perceptor: other robots from their team markers. An SPL robot
 * wears its team's colour (2008: sky blue or pink-red) round the waist; the
 * band's lower edge stands marker_height above the carpet. On each scanline
 * the lowest run of a marker class is taken for that edge and projected
 * onto the plane z = marker_height; points beyond max_dist are dropped.
 * Nearest first, a point joins the robot whose direction it shares (within
 * cluster_dist across at that robot's distance); only the points within
 * cluster_dist behind its nearest place the robot, at their mean moved
 * marker_radius on along the ray (the edge seen is the band's front). A
 * line that saw only a shoulder marker, or a band cut by something in
 * front, lands farther in the same direction and only counts as a line.
 * A robot needs min_lines scanlines. Runs on a ball percept are the ball's
 * (its shaded rim can take the red marker's class).
 *
 * Requires: cb_scan (the frame's runs), cb_camera, the frame's cb_ball_percept. Provides: cb_robot_percept
 * in cb_percepts (robots, n_robots). Used as obstacles by the planner's
 * walk (src/plan): every robot falls when two walk into each other. */
#ifndef CB_ROBOT_PERCEPT_H
#define CB_ROBOT_PERCEPT_H

#include "cb/image.h"
#include "cb/percepts.h"
#include "cb/scanlines.h"

struct cb_robot_params {
    float marker_height; /* m, lower edge of the waist marker above the carpet */
    float marker_radius; /* m, the band's radius round the robot's axis */
    float cluster_dist;  /* m: points of one class this close are one robot */
    float max_dist;      /* m: points farther than this are dropped */
    int min_lines;       /* scanlines a robot needs */
};

/* Writes the defaults (marker edge 0.308 m, radius 0.075 m, 0.3 m clusters,
 * 3 m, 3 lines). */
void cb_robot_default_params(struct cb_robot_params *p);

/* Finds the robots of frame scan seen through cam, leaving out runs on the
 * frame's n_balls ball percepts (a ball's shaded rim can look red); writes
 * at most max into out (robot frame, nearest first) and returns how many.
 * Returns 0 when the camera is not valid or max <= 0. */
int cb_robot_detect(const struct cb_robot_params *p, const struct cb_scan *scan, const struct cb_camera *cam,
                    const struct cb_ball_percept *balls, int n_balls, struct cb_robot_percept *out, int max);

#endif
