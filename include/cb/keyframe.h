/* The motion player (report section 5.1): key-frame motions read from pose
 * definition files and played by interpolation (kicks, standing up).
 *
 * Pose file format (text, one statement a line; '#' or ';' starts a comment):
 *   cerberus-pose 1             first statement: the format and its version
 *   name NAME                   optional, at most 31 characters
 *   stiffness S                 stiffness 0..1 of every joint for the frames that
 *   stiffness S0 ... S21        follow (default 1), or one value per joint
 *   frame T A0 ... A21          a key frame: reached T seconds (0.001 <= T <= 10) after
 *                               the previous one, with the 22 joint angles in
 *                               degrees in enum cb_joint order (HeadYaw first,
 *                               RElbowRoll last), each inside its joint's range
 * At least one and at most CB_KEYFRAME_MAX_FRAMES frames. RHipYawPitch must
 * equal LHipYawPitch (one motor). The parser rejects anything else with a
 * cb_config_error naming the file and line.
 *
 * Playing: from the joint targets at the start, each frame is approached with
 * a smooth (3t^2 - 2t^3) blend over its time; the stiffness is the frame's.
 * A player with mirror set plays every frame left for right
 * (cb_keyframe_mirror): the same motion, to the other side.
 * As an engine (cb_keyframe_engine): state struct cb_keyframe_player, params
 * struct cb_keyframe_motion; it can stop only once finished. */
#ifndef CB_KEYFRAME_H
#define CB_KEYFRAME_H

#include "cb/config.h"
#include "cb/joints.h"
#include "cb/motion_engine.h"

#define CB_KEYFRAME_MAX_FRAMES 12
#define CB_KEYFRAME_MAX_TEXT 8192 /* bytes of a pose file */

struct cb_keyframe {
    float duration;                  /* s from the previous frame */
    float angle[CB_JOINT_COUNT];     /* rad */
    float stiffness[CB_JOINT_COUNT]; /* 0..1 */
};

struct cb_keyframe_motion {
    char name[32];
    int n_frames;
    struct cb_keyframe frames[CB_KEYFRAME_MAX_FRAMES];
};

struct cb_keyframe_player {
    float from[CB_JOINT_COUNT]; /* rad, the pose the current frame starts from */
    int frame;                  /* index of the frame being approached */
    float t;                    /* s into it */
    int done;
    int mirror;                 /* 1: the frames played mirrored left for right; init clears it, set it after */
};

/* Parses NUL-terminated pose text; name stands for the file in errors.
 * Returns 0, or -1 with err filled (err may be NULL) and m untouched. */
int cb_keyframe_parse_string(const char *text, const char *name, struct cb_keyframe_motion *m,
                             struct cb_config_error *err);
/* As cb_keyframe_parse_string from the file at path. */
int cb_keyframe_load_file(const char *path, struct cb_keyframe_motion *m, struct cb_config_error *err);
/* The range (rad) of joint j (V3.3, shared/reference/nao-model.md). */
void cb_motion_joint_range(int j, float *lo, float *hi);
/* out = in mirrored left for right: each left joint takes its right
 * partner's angle and back, the rolls and yaws (head, shoulder and hip
 * roll, elbow yaw and roll, ankle roll) with their sign turned; HipYawPitch,
 * one motor, keeps its angle. in and out may be the same array. */
void cb_keyframe_mirror(const float in[CB_JOINT_COUNT], float out[CB_JOINT_COUNT]);
/* Total duration (s). */
float cb_keyframe_duration(const struct cb_keyframe_motion *m);

extern const struct cb_motion_engine cb_keyframe_engine;

#endif
