/* struct cb_robot: the robot's whole state vector at one time (the report's
 * Robot/BOUNCore class). It holds one of each representation and nothing
 * else; modules read and write their parts of it through cb_player. */
#ifndef CB_ROBOT_H
#define CB_ROBOT_H

#include "cb/game.h"
#include "cb/image.h"
#include "cb/motion_request.h"
#include "cb/percepts.h"
#include "cb/sensors.h"
#include "cb/team.h"
#include "cb/time.h"
#include "cb/world.h"

struct cb_robot {
    int team_number;
    int player_number;               /* 1..CB_MAX_TEAM */
    cb_time_us now;                  /* time of the last cycle */
    struct cb_image image;           /* last frame (pixels owned by the platform) */
    struct cb_camera camera;
    struct cb_sensors sensors;
    struct cb_percepts percepts;
    struct cb_world world;
    struct cb_pose_estimate pose;
    struct cb_particles particles;
    struct cb_team team;
    struct cb_game game;
    struct cb_gc_return gc_return;
    struct cb_motion_request motion_request;
    struct cb_odometry odometry;
    struct cb_motion_status motion_status;
    struct cb_actuators actuators;
};

#endif
