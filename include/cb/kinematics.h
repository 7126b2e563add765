/* Leg kinematics of the Nao (report section 5.1): foot poses from joint
 * angles and the legs' inverse kinematics, including the coupled HipYawPitch.
 *
 * Frames: the torso frame of cb_body (x forward, y left, z up, origin at the
 * Aldebaran "Torso" point). A leg's hip frame has the torso's orientation and
 * its origin at the hip joint point (where the HipYawPitch, HipRoll and
 * HipPitch axes meet, 50 mm to the side of and 85 mm below the torso origin).
 * The foot pose is the sole frame: the AnkleRoll link frame moved down by the
 * foot height along its own z, so the sole frame lies on the ground plane
 * under the ankle when the foot is flat.
 *
 * A leg's 6 joint angles (rad) are in chain order: HipYawPitch, HipRoll,
 * HipPitch, KneePitch, AnklePitch, AnkleRoll (CB_LEG_*), the same order as the
 * leg's entries of enum cb_joint. */
#ifndef CB_KINEMATICS_H
#define CB_KINEMATICS_H

#include "cb/body.h"
#include "cb/geometry.h"
#include "cb/joints.h"

enum cb_leg_joint { CB_LEG_HYP, CB_LEG_HIP_ROLL, CB_LEG_HIP_PITCH, CB_LEG_KNEE, CB_LEG_ANKLE_PITCH, CB_LEG_ANKLE_ROLL, CB_LEG_JOINTS };

/* The leg dimensions the analytic kinematics use. */
struct cb_leg_geometry {
    float hip_y;       /* m, |y| of each hip joint point from the torso origin */
    float hip_z;       /* m, depth of the hip joint points below the torso origin */
    float thigh;       /* m, hip to knee */
    float tibia;       /* m, knee to ankle */
    float foot_height; /* m, ankle axes to sole */
    float fsr[2][2 * CB_FSR_PER_FOOT]; /* m, [cb_foot]: x y of each enum cb_fsr in the sole frame */
};

/* Returns the first enum cb_joint of a leg's 6 joints (CB_L_HIP_YAW_PITCH or
 * CB_R_HIP_YAW_PITCH). */
int cb_kin_leg_base(int foot);
/* The Nao V3.3 dimensions and FSR positions (shared/reference/nao-model.md). */
void cb_leg_geometry_default(struct cb_leg_geometry *g);
/* Reads the leg dimensions (left leg) and both feet's FSR positions out of a loaded body. Returns 0, or -1
 * when the body has no leg joints. */
int cb_leg_geometry_from_body(const struct cb_body *b, struct cb_leg_geometry *g);

/* The sole frame of foot (enum cb_foot) in the torso frame for joint angles q
 * (rad, enum cb_joint order), through cb_body_forward. */
struct cb_transform3 cb_kin_foot_pose_body(const struct cb_body *b, const float q[CB_JOINT_COUNT], int foot);
/* The hip joint point of foot in the torso frame. */
struct cb_vec3 cb_kin_hip_point(const struct cb_leg_geometry *g, int foot);
/* The sole frame of foot in its hip frame for the leg's 6 angles (analytic;
 * equals cb_kin_foot_pose_body for the same dimensions). */
struct cb_transform3 cb_kin_leg_forward(const struct cb_leg_geometry *g, int foot, const float leg[CB_LEG_JOINTS]);
/* The sole frame of foot in the torso frame for joint angles q. */
struct cb_transform3 cb_kin_foot_pose(const struct cb_leg_geometry *g, const float q[CB_JOINT_COUNT], int foot);

/* Inverse kinematics of one leg: the 6 angles that put the sole frame at
 * sole_in_hip (the foot pose in the hip frame). All 6 degrees of freedom are
 * met when the pose is reachable. Returns 0, or -1 when the ankle is out of
 * reach (then the leg is stretched towards it and the angles are the closest
 * the leg gets). Angles are not clamped to the joint ranges. */
int cb_kin_leg_inverse(const struct cb_leg_geometry *g, int foot, const struct cb_transform3 *sole_in_hip,
                       float leg[CB_LEG_JOINTS]);
/* As cb_kin_leg_inverse with HipYawPitch fixed at hyp (rad): the ankle
 * position is met exactly, the foot's roll and pitch as well as the remaining
 * freedom allows (its yaw follows from hyp). Returns 0 or -1 (out of reach). */
int cb_kin_leg_inverse_fixed_hyp(const struct cb_leg_geometry *g, int foot, const struct cb_transform3 *sole_in_hip,
                                 float hyp, float leg[CB_LEG_JOINTS]);
/* Both legs at once with the one HipYawPitch motor: each leg's own solution
 * gives a HipYawPitch; the shared value is their mean, and each leg is then
 * solved with it fixed. Feet poses are in the torso frame. Writes the 12 leg
 * entries of q (both HipYawPitch entries equal) and leaves the others alone.
 * Returns 0, or -1 when a foot was out of reach. */
int cb_kin_legs_inverse(const struct cb_leg_geometry *g, const struct cb_transform3 *left_sole,
                        const struct cb_transform3 *right_sole, float q[CB_JOINT_COUNT]);

#endif
