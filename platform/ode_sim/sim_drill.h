/* The attack drill (cerberus-sim --scenario match --drill N): the home team's
 * one robot plays alone (the away robots are held off the field); the ball is
 * put at a seeded random spot of the field, the robot taken out for a moment
 * and put back at its re-entry pose (as after a penalty, so it knows where it
 * is), and the trial runs until the ball is in a goal or trial_s is over.
 * Then the next spot. It measures what a match measures only through the
 * noise of a whole game: how fast one robot, the real cycle, scores from
 * anywhere (the approach, the line-up, the push, the finish, the search after
 * losing the ball at its feet).
 *
 * The drill runs before the referee each cycle and moves a ball that went in
 * before the referee sees it: no kick-offs, the first half's clock only. */
#ifndef SIM_DRILL_H
#define SIM_DRILL_H

#include <stdint.h>
#include <stdio.h>

#include "sim.h"
#include "sim_referee.h"

enum sim_drill_outcome { SIM_DRILL_NONE = 0, SIM_DRILL_GOAL, SIM_DRILL_OWN_GOAL };

struct sim_drill {
    int trials;          /* wanted */
    double trial_s;      /* s a trial may last */
    uint64_t rng;        /* the spots' generator (seeded) */
    int phase;           /* 0: place the next ball, 1: the robot is being put back, 2: running, 3: done */
    int trial;           /* trials ended */
    int goals, own_goals;
    double start_s;      /* s, simulated: the running trial's start */
    double goal_s_sum;   /* s over the goals' trials */
    double spot[2];      /* m, world frame: the running trial's ball spot */
};

struct sim_drill_result {
    int trials, goals, own_goals, timeouts;
    double goal_s_mean;  /* s from the robot's return to the goal, over the trials that scored; 0: none */
    double trial_s_mean; /* s a trial took, a timeout counted as trial_s: the figure to lower */
};

/* Starts a drill of `trials` trials of at most trial_s each, spots from seed. */
void sim_drill_init(struct sim_drill *d, uint64_t seed, int trials, double trial_s);
/* The next ball spot (world frame, m): uniform over x in [-2, 2.5], |y| <= 1.6,
 * the field less its goal areas' depth at the home end and a margin at the
 * lines. */
void sim_drill_next_spot(uint64_t *rng, double out[2]);
/* Whether the ball at b (world frame, m) is in the away team's goal (the home
 * robot attacks +x in the first half), in the home goal, or in neither, by
 * the referee's rule (the whole ball over the line between the posts). */
enum sim_drill_outcome sim_drill_classify(const double b[2]);
/* One cycle of the drill for home robot `home` at now_s (simulated s): holds
 * every robot of team[] == 1 off the field, places balls, ends trials. Trial
 * lines go to trace (may be NULL). Returns 1 once every trial has ended. */
int sim_drill_step(struct sim_drill *d, struct sim_referee *ref, struct sim_world *w, const int *team, int home,
                   double now_s, FILE *trace);
/* The figures so far. */
void sim_drill_result(const struct sim_drill *d, struct sim_drill_result *r);

#endif
