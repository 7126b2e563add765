/* The attack drill (sim_drill.h). */
#include "sim_drill.h"

#include <math.h>
#include <string.h>

#include "cb/field.h"
#include "cb/gc_packet.h"

/* s the robot stays off for its return: the GameController's 2 Hz packets
 * must tell it it was penalised, so it takes its re-entry pose. */
#define RETURN_S 1.5
/* Spots: the home goal area's depth and 0.4 m kept clear of the lines. */
#define SPOT_X_MIN -2.0
#define SPOT_X_MAX 2.5
#define SPOT_Y_MAX 1.6

enum { PLACE, RETURNING, RUNNING, DONE };

static double uniform(uint64_t *rng)
{
    *rng = *rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*rng >> 11) * (1.0 / 9007199254740992.0);
}

void sim_drill_init(struct sim_drill *d, uint64_t seed, int trials, double trial_s)
{
    memset(d, 0, sizeof *d);
    d->trials = trials;
    d->trial_s = trial_s;
    d->rng = seed ^ 0x9e3779b97f4a7c15ULL;
    d->phase = trials > 0 ? PLACE : DONE;
}

void sim_drill_next_spot(uint64_t *rng, double out[2])
{
    out[0] = SPOT_X_MIN + (SPOT_X_MAX - SPOT_X_MIN) * uniform(rng);
    out[1] = SPOT_Y_MAX * (2.0 * uniform(rng) - 1.0);
}

enum sim_drill_outcome sim_drill_classify(const double b[2])
{
    /* The referee's goal: the whole ball over the line, between the posts. */
    const struct cb_field *f = &cb_field_2008;
    double over = 0.5 * f->length + f->ball_radius;
    if (fabs(b[1]) >= 0.5 * f->goal_width - f->post_radius)
        return SIM_DRILL_NONE;
    if (b[0] > over)
        return SIM_DRILL_GOAL;
    if (b[0] < -over)
        return SIM_DRILL_OWN_GOAL;
    return SIM_DRILL_NONE;
}

static void hold_off(struct sim_referee *ref, struct sim_world *w, const int *team)
{
    for (int r = 0; r < w->n_robots; r++)
        if (team[r] == 1 && ref->robots[r].penalty_left_s < 2.0)
            sim_referee_remove(ref, w, r, SIM_PENALTY_MANUAL);
}

static void end_trial(struct sim_drill *d, enum sim_drill_outcome o, double now_s, FILE *trace)
{
    double s = now_s - d->start_s;
    if (o == SIM_DRILL_GOAL) {
        d->goals++;
        d->goal_s_sum += s;
    }
    d->own_goals += o == SIM_DRILL_OWN_GOAL;
    if (trace)
        fprintf(trace, "trial: index=%d spot=%.2f,%.2f result=%s s=%.1f\n", d->trial, d->spot[0], d->spot[1],
                o == SIM_DRILL_GOAL ? "goal" : o == SIM_DRILL_OWN_GOAL ? "own_goal" : "timeout", s);
    d->trial++;
    d->phase = d->trial >= d->trials ? DONE : PLACE;
}

int sim_drill_step(struct sim_drill *d, struct sim_referee *ref, struct sim_world *w, const int *team, int home,
                   double now_s, FILE *trace)
{
    if (d->phase == DONE)
        return 1;
    hold_off(ref, w, team);
    if (ref->state != CB_GC_PLAYING || !ref->first_half || home < 0)
        return 0;
    double b[2];
    sim_ball_pos(w, b);
    if (d->phase == RUNNING) {
        enum sim_drill_outcome o = sim_drill_classify(b);
        if (o != SIM_DRILL_NONE || now_s - d->start_s >= d->trial_s)
            end_trial(d, o, now_s, trace); /* and on at once: the referee must not see a ball in a goal */
    }
    if (d->phase == PLACE) {
        sim_drill_next_spot(&d->rng, d->spot);
        sim_ball_place(w, d->spot[0], d->spot[1]);
        sim_referee_remove(ref, w, home, SIM_PENALTY_MANUAL);
        ref->robots[home].penalty_left_s = RETURN_S;
        d->phase = RETURNING;
    } else if (d->phase == RETURNING && !ref->robots[home].penalty) {
        d->start_s = now_s;
        d->phase = RUNNING;
    }
    return d->phase == DONE;
}

void sim_drill_result(const struct sim_drill *d, struct sim_drill_result *r)
{
    r->trials = d->trial;
    r->goals = d->goals;
    r->own_goals = d->own_goals;
    r->timeouts = d->trial - d->goals - d->own_goals;
    r->goal_s_mean = d->goals ? d->goal_s_sum / d->goals : 0.0;
    /* A trial that did not score cost its whole time (an own goal too: the
     * ball has to come back from there in a match). */
    r->trial_s_mean = d->trial ? (d->goal_s_sum + d->trial_s * (d->trial - d->goals)) / d->trial : 0.0;
}
