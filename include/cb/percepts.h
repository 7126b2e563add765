/* Representation: cb_percepts, what vision found in one frame. Bearings and
 * distances are in the robot frame on the ground (x forward, y left); image
 * coordinates are pixels of that frame. */
#ifndef CB_PERCEPTS_H
#define CB_PERCEPTS_H

#include <stdint.h>

#include "cb/geometry.h"
#include "cb/limits.h"
#include "cb/time.h"

struct cb_ball_percept {
    float bearing;    /* rad */
    float dist;       /* m */
    float confidence; /* 0..1 */
    int16_t u, v;     /* px, centre in the image */
    int16_t radius;   /* px */
};

enum cb_post_id {
    CB_POST_BLUE_LEFT,
    CB_POST_BLUE_RIGHT,
    CB_POST_YELLOW_LEFT,
    CB_POST_YELLOW_RIGHT,
    CB_POST_ID_NUM
};

struct cb_post_percept {
    int id;           /* enum cb_post_id; left/right as seen facing that goal from the field */
    float bearing;    /* rad */
    float dist;       /* m */
    float confidence; /* 0..1 */
    uint8_t foot_visible;         /* 1 when the post's bottom is in the image */
    int16_t u0, v0, u1, v1;       /* px, bounding box */
};

struct cb_line_percept {
    struct cb_vec2 p0, p1; /* m, segment end points on the ground, robot frame */
};

enum cb_corner_type { CB_CORNER_L, CB_CORNER_T };

struct cb_corner_percept {
    int type;              /* enum cb_corner_type */
    struct cb_vec2 pos;    /* m, robot frame */
    float orientation;     /* rad, direction of the corner's bisector (L) or stem (T) */
    float confidence;      /* 0..1 */
};

struct cb_circle_percept {
    struct cb_vec2 centre; /* m, robot frame */
    float confidence;      /* 0..1 */
};

struct cb_goal_target_percept {
    float bearing_left, bearing_right; /* rad, edges of the largest free gap */
    float confidence;                  /* 0..1 */
};

/* Another robot, from its team marker (src/vision/robot_percept.c). */
struct cb_robot_percept {
    struct cb_vec2 pos; /* m, robot frame on the ground */
    float dist;         /* m */
    float bearing;      /* rad */
    int team;           /* enum cb_team_color of its marker */
    int16_t lines;      /* scanlines that saw it */
};

struct cb_percepts {
    cb_time_us stamp;
    uint32_t frame;
    struct cb_ball_percept balls[CB_MAX_BALLS];
    int n_balls;
    struct cb_post_percept posts[CB_MAX_POSTS];
    int n_posts;
    struct cb_line_percept lines[CB_MAX_LINES];
    int n_lines;
    struct cb_corner_percept corners[CB_MAX_CORNERS];
    int n_corners;
    struct cb_circle_percept circle;
    int circle_seen;
    struct cb_goal_target_percept goal_target;
    int goal_target_known;
    int on_goal_line; /* goalkeeper: own post -> corner -> corner -> own post seen in one scan */
    struct cb_robot_percept robots[CB_MAX_ROBOT_PERCEPTS];
    int n_robots;
};

#endif
