/* The ODE co-simulation of the Nao on the 2008 SPL field (issue 3).
 *
 * World frame: origin at the field centre, x towards the yellow goal, y left,
 * z up; the carpet top is z = 0. Every robot is built from the body config
 * (include/cb/body.h): one ODE body per link (fixed links merge into their
 * parent), hinge joints driven as position servos, one ODE space per robot.
 * The simulator talks to each robot's core only through cb_player: sensors in,
 * cb_player_motion at 100 Hz, actuator commands out.
 *
 * Timing: the physics step is fixed (sim_params.step, at most 5 ms) and the
 * actuator cycle is 10 ms; sim_world_cycle advances one actuator cycle. */
#ifndef CB_SIM_H
#define CB_SIM_H

#include <ode/ode.h>

#include "cb/body.h"
#include "cb/field.h"
#include "cb/player.h"
#include "cb/rng.h"
#include "cb/telemetry.h"

#define SIM_CYCLE_US 10000        /* actuator cycle */
#define SIM_MAX_CONTACTS 1024     /* contact joints per physics step */
#define SIM_MAX_STATIC_GEOMS 32   /* goals and border */

/* Physics and contact parameters (defaults: sim_default_params). */
struct sim_params {
    double step;           /* s, physics step; divides cycle; at most 5 ms */
    double cycle;          /* s, the actuator cycle the steps must divide: 0.010 for sim_world_cycle
                              (the default); sim_lola.c's outside driver uses LoLA's 0.012 */
    int iterations;        /* dWorldQuickStep iterations */
    double quickstep_w;    /* SOR over-relaxation */
    double gravity;        /* m/s^2 */
    /* Sole / carpet and robot / robot contacts: a spring-damper per contact
     * point mapped to ODE's ERP/CFM, Coulomb friction mu (friction pyramid). */
    double contact_kp;     /* N/m per contact point */
    double contact_kd;     /* N s/m per contact point */
    double carpet_mu;
    double robot_mu;       /* robot against robot or goal */
    /* Ball. */
    double ball_mu;
    double ball_rolling;   /* m, rolling-resistance arm (torque limit = rolling * normal force) */
    double ball_bounce;
    /* Servos: velocity command kp * (target - angle) + target rate, clamped to
     * the joint's no-load speed; torque limit stiffness * stall torque. */
    double servo_kp;       /* 1/s */
    double limp_friction;  /* fraction of the stall torque resisting motion when limp */
    double fall_angle;     /* rad, torso tilt from vertical that counts as a fall (ground truth) */
    /* Armature: each joint's gearmotor reflected rotor inertia, capped here
     * (kg m^2; 0, the default: none), added to the joint's child body about
     * the axis (mass and CoM unchanged). See sim_world.c for the numbers. */
    double armature_cap;
};

/* What a geom is, for the collision callback. */
enum sim_geom_kind { SIM_GEOM_GROUND, SIM_GEOM_STATIC, SIM_GEOM_BALL, SIM_GEOM_ROBOT };

struct sim_geom_tag {
    int kind;              /* enum sim_geom_kind */
    int robot;             /* SIM_GEOM_ROBOT: index */
    int link;              /* SIM_GEOM_ROBOT: link index */
    int foot;              /* -1, or the cb_foot this sole belongs to */
    int leg;               /* -1, 0 left leg, 1 right leg (self-collision between legs only) */
};

struct sim_contact {
    dJointFeedback fb;
    int robot, foot;       /* foot >= 0: a sole contact to measure */
    int foot_is_body1;
    dVector3 pos;          /* world */
};

struct sim_robot {
    int index;
    dSpaceID space;
    dBodyID body[CB_MAX_LINKS];       /* per link; fixed links share their parent's */
    int owner[CB_MAX_LINKS];          /* link -> link that owns its ODE body (fixed links: the parent's; shapeless links between two joints: the child's) */
    dVector3 com[CB_MAX_LINKS];       /* owner link's body origin in its link frame (the body's CoM) */
    /* Per joint: its ODE joint, a hinge, or a universal joint when the link
     * between two intersecting perpendicular axes has no shape (neck,
     * shoulders, elbows, pelvis, ankles; its mass goes to the child body):
     * joint_axis 0 hinge, 1 or 2 the universal's axis. */
    dJointID joint[CB_JOINT_COUNT];
    int joint_axis[CB_JOINT_COUNT];
    int joint_partner[CB_JOINT_COUNT]; /* axis-1 joint -> the joint on the same universal's axis 2 */
    /* Joint angles (rad) read for the sensors, reused by the first physics
     * step's servos (nothing moves in between); stale after any step. */
    double angle[CB_JOINT_COUNT];
    int angle_fresh;
    dGeomID geom[CB_MAX_LINKS];
    struct sim_geom_tag tag[CB_MAX_LINKS];
    struct cb_player player;
    struct cb_sensors sensors;
    struct cb_actuators act;
    float target[CB_JOINT_COUNT];     /* rad, servo targets in use */
    float target_rate[CB_JOINT_COUNT];
    float stiffness[CB_JOINT_COUNT];
    int have_targets;
    struct cb_rng rng;
    double fsr_acc[2][CB_FSR_PER_FOOT];
    double foot_force[2];             /* N, sole normal force, mean over the last cycle */
    int steps_acc;
    double gyro_acc[3];               /* rad/s, the torso's angular velocity (torso frame) summed over those steps */
    dVector3 accel_vel;               /* velocity of the accelerometer point at the last cycle */
    int fallen;                       /* ground truth: torso tilt beyond fall_angle */
    int falls;                        /* transitions into fallen */
    int parked;                       /* bodies frozen, touching nothing: held off the field (sim_robot_park) */
    /* A scenario's joint table that replaces the core's commands (until the
     * motion issue lands); used when override_on. */
    double push[3];                   /* N s, applied over the next physics step */
    int push_pending;
    int override_on;
    float override_pos[CB_JOINT_COUNT];
    float override_stiffness;
    /* Scenario hook: when request_on, request replaces what the planner left
     * in player.exchange.request just before each cb_player_motion (the way
     * cognition would write it); the core's outputs are used unchanged. */
    int request_on;
    struct cb_motion_request request;
};

struct sim_world;

/* A camera for the robots: fills img with robot r's frame at the world's
 * current time (the pixels stay valid until the next call). Returns 0, or -1
 * for no frame (cognition then runs on "no frame"). See sim_camera.h. */
typedef int (*sim_camera_fn)(void *ctx, const struct sim_world *w, int r, struct cb_image *img);

struct sim_world {
    struct sim_params params;
    sim_camera_fn camera;             /* NULL: no camera (physics and motion scenarios) */
    void *camera_ctx;
    struct cb_body body;
    dWorldID world;
    dSpaceID space;                   /* top level: robot spaces, ball, goals, border */
    dGeomID ground;
    dJointGroupID contacts;
    dBodyID ball;
    dGeomID ball_geom;
    dGeomID statics[SIM_MAX_STATIC_GEOMS];
    int n_statics;
    struct sim_geom_tag ground_tag, static_tag, ball_tag;
    int n_robots;
    struct sim_robot *robots;         /* n_robots, heap (cb_player is large) */
    struct sim_contact contact[SIM_MAX_CONTACTS];
    int n_contacts;
    int contacts_dropped;
    cb_time_us now;
    uint64_t cycles;
    int substeps;
    /* Profiling (set profile = 1): CPU seconds spent in each part, read at
     * each part's end only (the thread CPU clock is a system call): physics
     * (the ODE steps), camera (the camera hook's rendering), cognition
     * (cb_player_cognition after the frame), motion (cb_player_motion with
     * the simulated robot's sensors and servos). */
    int profile;
    double cpu_physics_s, cpu_camera_s, cpu_cognition_s, cpu_motion_s;
};

/* The field itself is the core's cb_field_2008 (include/cb/field.h), which
 * localization and the planner read too. The border is the simulator's own:
 * low, it only keeps the ball in the world. */
#define SIM_BORDER_HEIGHT 0.1  /* m */
#define SIM_BORDER_THICKNESS 0.05 /* m */

void sim_default_params(struct sim_params *p);

/* Creates the world with the field, the ball at the centre and n robots
 * (robots[i] built from body, its cb_player from config with number
 * i % CB_MAX_TEAM + 1, team i / CB_MAX_TEAM ... see sim_world.c), every random
 * stream from seed. Returns 0, or -1 with a message in err. */
int sim_world_create(struct sim_world *w, const struct sim_params *p, const struct cb_body *body,
                     const struct cb_player_config *config, int n_robots, uint64_t seed, char *err, size_t err_size);
void sim_world_destroy(struct sim_world *w);

/* Places robot r with its torso at (x, y, heading yaw), joint angles q and the
 * soles height above the carpet (0: standing on it), at rest. */
void sim_robot_place(struct sim_world *w, int r, double x, double y, double yaw, const float q[CB_JOINT_COUNT],
                     double height);

/* Parks robot r (on = 1) or lets it go (on = 0). A parked robot's bodies are
 * disabled and collide with nothing, as if a handler held it off the field:
 * a penalised robot costs no physics. Its software still runs (sensors read
 * the frozen pose, no sole contact). Placing it again (sim_robot_place) before
 * letting it go puts it down at rest. */
void sim_robot_park(struct sim_world *w, int r, int on);

/* One 10 ms actuator cycle: every robot's sensors -> cb_player_motion (and
 * cb_player_cognition on camera-frame cycles) -> servos; then the physics steps. */
void sim_world_cycle(struct sim_world *w);

/* 1 when actuator cycle number `cycle` (counted from 0) is one on which a
 * camera frame arrives and cognition runs: the Nao's camera gives 15 frames
 * per second (report Fig. 2.4), i.e. 3 of every 20 cycles of 10 ms, spaced
 * 7, 7, 6 cycles apart. */
int sim_world_frame_cycle(long cycle);

/* A robot driven from outside instead (cerberus-sim --lola, sim_lola.c),
 * with a cycle of dt_us, a whole number of physics steps: per cycle
 * sim_robot_sense, then the commands into robots[r].act, sim_robot_command,
 * and sim_world_advance. No cb_player runs. */
/* Reads robot r's sensors (over the dt_us since the last read) into robots[r].sensors. */
void sim_robot_sense(struct sim_world *w, int r, cb_time_us dt_us);
/* Makes robots[r].act robot r's servo targets and stiffness, reached over dt_us. */
void sim_robot_command(struct sim_world *w, int r, cb_time_us dt_us);
/* Runs the physics for dt_us and the fall bookkeeping. Returns 0, or -1 (nothing
 * done) when dt_us is not a whole number of physics steps. */
int sim_world_advance(struct sim_world *w, cb_time_us dt_us);

/* Adds an impulse (N s, world frame) at the torso's centre of mass of robot r
 * over the next physics step. */
void sim_robot_push(struct sim_world *w, int r, const double impulse[3]);

/* Ground truth. */
double sim_robot_tilt(const struct sim_world *w, int r);   /* rad, torso z from vertical */
double sim_robot_mass(const struct sim_world *w, int r);   /* kg, sum of the ODE bodies */
void sim_robot_torso_pose(const struct sim_world *w, int r, double out[3]); /* x, y, yaw */
/* Joint angle (rad) of robot r, without noise. */
double sim_robot_joint(const struct sim_world *w, int r, int joint);
/* Adds a torque (N m) about joint's axis between its two bodies for the next
 * physics step (tests: external loads). */
void sim_robot_add_joint_torque(struct sim_world *w, int r, int joint, double torque);

/* Disables the goals and the border (walk scenarios: the carpet plane goes on for ever). */
void sim_world_open_field(struct sim_world *w);
/* Puts the ball at rest on the carpet at (x, y). */
void sim_ball_place(struct sim_world *w, double x, double y);
void sim_ball_pos(const struct sim_world *w, double out[2]);
/* World position of robot r's foot link frame (the ankle), foot enum cb_foot. */
void sim_robot_foot_pos(const struct sim_world *w, int r, int foot, double out[3]);

/* Publishes CB_TRUTH for every robot and the ball. */
int sim_world_publish_truth(const struct sim_world *w, struct cb_telemetry_out *out);

#endif
