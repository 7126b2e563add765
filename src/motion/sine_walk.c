/* The report's custom sinusoidal CPG walk (section 5.2.2, second part):
 *   hip roll   =  A_hip_roll sin(period)          (the body sways foot to foot)
 *   ankle roll = -A_ankle_roll sin(period)        (keeps the feet parallel to the ground)
 *   hip pitch  =  A_pitch sin(period) + rest_hip
 *   knee       = -2 A_pitch sin(period) + rest_knee
 *   ankle pitch=  A_pitch sin(period) + rest_ankle
 * The pitch chain's amplitude is A_pitch * forward; the right leg runs half a
 * period behind the left. Lateral motion sets the roll chain (A_roll * left)
 * and turning the HipYawPitch (A_yaw * turn); the components are summed.
 * Additions the report leaves implicit: a knee shortening a_lift of the
 * swinging leg (the half period where its pitch signal is negative, i.e. the
 * leg moves forward) so the foot clears the ground whatever the direction,
 * and an amplitude ramp (level) for a smooth start and stop; backwards is a
 * negative forward command (the report's reversed period). The report's
 * pitch chain (hip, knee, ankle as A, -2A, A) lengthens and shortens the leg
 * and does not step, so a swing is added: the hip pitches the foot forward by
 * a_swing cos(period) (times forward) while lifted and back while standing,
 * the ankle keeping the sole level. A_hip_roll is negative in Aldebaran's
 * roll sign (the sway has to put the torso over the standing leg). */
#include "cb/walk.h"

#include <math.h>
#include <string.h>

#define TWO_PI (2.0f * CB_PI)

static void sine_init(void *state, const void *params, const float current[CB_JOINT_COUNT])
{
    struct cb_sine_walk *w = state;
    (void)params;
    memset(w, 0, sizeof *w);
    memcpy(w->stand, current, sizeof w->stand);
}

static void sine_step(void *state, const void *params, const struct cb_engine_input *in, struct cb_engine_output *out)
{
    struct cb_sine_walk *w = state;
    const struct cb_sine_params *p = params;
    float cmd[3] = {in->walk->vx, in->walk->vy, in->walk->vturn};
    int at_rest = 1;
    for (int i = 0; i < 3; i++) {
        float t = in->stop ? 0.0f : cmd[i] < -1.0f ? -1.0f : cmd[i] > 1.0f ? 1.0f : cmd[i];
        w->v[i] = cb_motion_approach(w->v[i], t, p->accel * in->dt);
        if (w->v[i] != 0.0f)
            at_rest = 0;
    }
    float step = p->frequency * TWO_PI * in->dt;
    float before = w->period;
    w->period = fmodf(w->period + step, TWO_PI);
    /* Stop only at a period boundary (both feet down, sway centred). */
    int wrapped = w->period < before;
    if (in->stop && at_rest && (wrapped || w->level < 1.0f))
        w->stopping = 1;
    if (!in->stop)
        w->stopping = 0;
    w->level = cb_motion_approach(w->level, w->stopping ? 0.0f : 1.0f, 2.0f * p->frequency * in->dt);

    memcpy(out->position, w->stand, sizeof out->position);
    float sway = sinf(w->period) * w->level;
    float load[2] = {0.0f, 0.0f};
    for (int f = 0; f < 2; f++)
        for (int i = 0; i < CB_FSR_PER_FOOT; i++)
            load[f] += in->sensors->fsr[f][i];
    float total = load[0] + load[1];
    for (int f = 0; f < 2; f++) {
        int base = cb_kin_leg_base(f);
        float s = sinf(w->period + (f == CB_FOOT_RIGHT ? CB_PI : 0.0f)) * w->level;
        float pitch0 = p->a_pitch * w->v[0] * s;
        /* FSR feedback: the swing leg lifts only as far as the other foot
         * has taken the weight (its share from 1/2 to 9/10), so a sway that
         * lags its command does not leave the body on a lifted leg. Without
         * FSR readings the lift is the open-loop one. */
        float share = total < 1.0f ? 1.0f : load[1 - f] / total;
        float gate = total < 1.0f ? 1.0f : (share - 0.5f) / 0.4f;
        gate = gate < 0.0f ? 0.0f : gate > 1.0f ? 1.0f : gate;
        float lift = p->a_lift * (s < 0.0f ? -s : 0.0f) * gate;
        float pitch = s < 0.0f ? pitch0 * gate : pitch0;
        float roll = p->a_roll * w->v[1] * s;
        /* The step: the foot swings forward while lifted (s < 0) and back
         * under the body while it stands, the sole kept level. */
        float swing = p->a_swing * w->v[0] * cosf(w->period + (f == CB_FOOT_RIGHT ? CB_PI : 0.0f)) * w->level;
        out->position[base + CB_LEG_HIP_ROLL] = p->a_hip_roll * sway + roll;
        out->position[base + CB_LEG_ANKLE_ROLL] = -p->a_ankle_roll * sway - roll;
        out->position[base + CB_LEG_HIP_PITCH] = p->rest_hip + pitch - lift - swing;
        out->position[base + CB_LEG_KNEE] = p->rest_knee - 2.0f * pitch + 2.0f * lift;
        out->position[base + CB_LEG_ANKLE_PITCH] = p->rest_ankle + pitch - lift + swing;
    }
    float hyp = p->a_yaw * w->v[2] * sinf(w->period) * w->level;
    out->position[CB_L_HIP_YAW_PITCH] = hyp;
    out->position[CB_R_HIP_YAW_PITCH] = hyp;
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        out->stiffness[j] = p->stiffness;
    out->support = w->level <= 0.0f ? -1 : sinf(w->period) < 0.0f ? CB_FOOT_RIGHT : CB_FOOT_LEFT;
}

static int sine_can_stop(const void *state, const void *params)
{
    const struct cb_sine_walk *w = state;
    (void)params;
    return w->level <= 0.0f;
}

const struct cb_motion_engine cb_sine_engine = {"sine", sine_init, sine_step, sine_can_stop, sine_can_stop};
