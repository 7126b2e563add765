/* cerberus-sim --scenario match | tournament (sim_match_cli.h). */
#define _POSIX_C_SOURCE 200809L
#include "sim_match_cli.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cb/plan.h"
#include "sim_match.h"
#include "sim_tournament.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: cerberus-sim --scenario match [options]\n"
            "       cerberus-sim --scenario tournament --games G [options]\n"
            "  --seed N           random seed (default 1; tournament: game i plays N + i, default 1000)\n"
            "  --robots N         robots per team (default 2: 2 v 2, at most 6)\n"
            "  --half-minutes M   minutes of play per half (default 10)\n"
            "  --home B, --away B team behaviours: market | chaser (default market v chaser)\n"
            "  --loss P           team message loss, 0..1 (default 0)\n"
            "  --duration S       stop after S simulated seconds (default: the whole match)\n"
            "  --ready-seconds S  READY's limit (default 20 s; shorter for quick test matches)\n"
            "  --remove-at S      remove the home attacker S s into the first half (takeover_s)\n"
            "  --silence-at S     the home attacker's messages stop S s into the first half, it plays on\n"
            "                     (takeover_s: from its last message to a teammate's attacking)\n"
            "  --width PX         camera image width, 320 or 640 (default 320; 15 frames per s, as the Nao)\n"
            "  --blur             the renderer's motion blur (default off: it costs 10x the frame)\n"
            "  --bodies           draw robots from their ODE links (default: simple robots, own body unseen)\n"
            "  --log FILE         LCM log: telemetry, CB_TRUTH, CB_MATCH\n"
            "  --json             one JSON line instead of the result lines (match)\n"
            "  --games G, --jobs N  tournament: games, processes at once (default 1)\n"
            "  --config DIR, --body FILE, --quiet, --help\n"
            "  --away-config DIR  the away team's player config (default: --config's; e.g. a plan.ini\n"
            "                     variant played against the shipped one)\n"
            "  --drill N          the attack drill instead of a match: the home team's one robot alone (the away\n"
            "                     robots held off), N balls at seeded random spots, one after another; each trial\n"
            "                     ends with a goal or after --drill-seconds (default 60)\n"
            "match prints: result: scenario=match ... score=H-A goals_home goals_away falls loc_err_med msgs_sent crashes ...\n"
            "              and one robot: line per robot.\n"
            "tournament prints a game: line per game and result: scenario=tournament games win_rate draw_rate\n"
            "              goal_diff_mean goal_diff_se loss crashes.\n"
            "the drill adds: drill: trials goals own_goals timeouts goal_rate goal_s_mean trial_s_mean (a timeout\n"
            "              counted as its whole time: the figure to lower), and a trial: line per trial on stderr (no --quiet).\n");
}

int sim_match_cli_wanted(int argc, char **argv)
{
    for (int i = 1; i + 1 < argc; i++)
        if (strcmp(argv[i], "--scenario") == 0)
            return strcmp(argv[i + 1], "match") == 0 || strcmp(argv[i + 1], "tournament") == 0;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--scenario=match") == 0 || strcmp(argv[i], "--scenario=tournament") == 0)
            return 1;
    return 0;
}

static int num(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end || errno || !(v >= lo && v <= hi))
        return -1;
    *out = v;
    return 0;
}

static int behaviour(const char *s, int *out)
{
    if (strcmp(s, "market") == 0)
        *out = CB_PLAN_MARKET;
    else if (strcmp(s, "chaser") == 0)
        *out = CB_PLAN_CHASER;
    else
        return -1;
    return 0;
}

int sim_match_cli_main(int argc, char **argv)
{
    struct sim_match_args a;
    sim_match_default_args(&a);
    int tournament = 0, json = 0, quiet = 0, games = 0, jobs = 1, seed_given = 0, robots_given = 0;
    for (int i = 1; i < argc; i++) {
        const char *opt = argv[i], *val = NULL;
        char name[64];
        const char *eq = strchr(opt, '=');
        if (strcmp(opt, "--help") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(opt, "--blur") == 0 || strcmp(opt, "--bodies") == 0) {
            *(opt[2] == 'b' && opt[3] == 'l' ? &a.blur : &a.bodies) = 1;
            continue;
        }
        if (strcmp(opt, "--json") == 0 || strcmp(opt, "--quiet") == 0) {
            *(opt[2] == 'j' ? &json : &quiet) = 1;
            continue;
        }
        if (eq && (size_t)(eq - opt) < sizeof name) {
            memcpy(name, opt, (size_t)(eq - opt));
            name[eq - opt] = '\0';
            val = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", opt);
            if (i + 1 >= argc) {
                fprintf(stderr, "cerberus-sim: option %s needs a value (see --help)\n", opt);
                return 2;
            }
            val = argv[++i];
        }
        double d;
        int bad = 0;
        if (strcmp(name, "--scenario") == 0)
            tournament = strcmp(val, "tournament") == 0;
        else if (strcmp(name, "--seed") == 0)
            bad = num(val, 0, 1e15, &d) || (a.seed = (uint64_t)d, seed_given = 1, 0);
        else if (strcmp(name, "--robots") == 0)
            bad = num(val, 1, CB_MAX_TEAM, &d) || d != (int)d || (a.per_team = (int)d, robots_given = 1, 0);
        else if (strcmp(name, "--half-minutes") == 0)
            bad = num(val, 0.01, 60, &d) || (a.half_s = 60.0 * d, 0);
        else if (strcmp(name, "--home") == 0)
            bad = behaviour(val, &a.home);
        else if (strcmp(name, "--away") == 0)
            bad = behaviour(val, &a.away);
        else if (strcmp(name, "--loss") == 0)
            bad = num(val, 0, 1, &a.loss);
        else if (strcmp(name, "--duration") == 0)
            bad = num(val, 0.01, 1e6, &a.max_s);
        else if (strcmp(name, "--ready-seconds") == 0)
            bad = num(val, 0.1, 120, &a.ready_s);
        else if (strcmp(name, "--remove-at") == 0)
            bad = num(val, 0.01, 3600, &a.remove_at_s);
        else if (strcmp(name, "--silence-at") == 0)
            bad = num(val, 0.01, 3600, &a.silence_at_s);
        else if (strcmp(name, "--width") == 0)
            bad = num(val, 32, 640, &d) || d != (int)d || ((int)d % 2) || (a.width = (int)d, 0);
        else if (strcmp(name, "--log") == 0)
            a.log = val;
        else if (strcmp(name, "--games") == 0)
            bad = num(val, 1, SIM_TOURNAMENT_MAX_GAMES, &d) || d != (int)d || (games = (int)d, 0);
        else if (strcmp(name, "--jobs") == 0)
            bad = num(val, 1, 64, &d) || d != (int)d || (jobs = (int)d, 0);
        else if (strcmp(name, "--config") == 0)
            a.config_dir = val;
        else if (strcmp(name, "--away-config") == 0)
            a.away_config_dir = val;
        else if (strcmp(name, "--body") == 0)
            a.body_file = val;
        else if (strcmp(name, "--drill") == 0)
            bad = num(val, 1, 100000, &d) || d != (int)d || (a.drill_trials = (int)d, 0);
        else if (strcmp(name, "--drill-seconds") == 0)
            bad = num(val, 1, 3600, &a.drill_trial_s);
        else {
            fprintf(stderr, "cerberus-sim: unknown option '%s' for the match (see --scenario match --help)\n", name);
            return 2;
        }
        if (bad) {
            fprintf(stderr, "cerberus-sim: %s '%s': bad value (see --scenario match --help)\n", name, val);
            return 2;
        }
    }
    char err[512];
    if (a.drill_trials > 0) {
        if (tournament || (robots_given && a.per_team != 1)) {
            fprintf(stderr, "cerberus-sim: --drill plays one robot in a match: no --robots but 1, no tournament\n");
            return 2;
        }
        /* One robot; a first half as long as every trial could take. */
        a.per_team = 1;
        a.half_s = a.drill_trials * (a.drill_trial_s + 2.0) + 60.0;
    }
    if (tournament) {
        char self[4096];
        ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
        if (n <= 0) {
            fprintf(stderr, "cerberus-sim: cannot find my own executable\n");
            return 1;
        }
        self[n] = '\0';
        struct sim_tournament_args t = {self, games ? games : 10, seed_given ? a.seed : 1000, a.half_s / 60.0,
                                        a.per_team, a.home, a.away, a.loss, a.ready_s, jobs, a.config_dir, a.body_file,
                                        a.away_config_dir};
        struct sim_tournament_result r;
        if (sim_tournament_run(&t, &r, stdout, err, sizeof err) != 0) {
            fprintf(stderr, "cerberus-sim: %s\n", err);
            return 1;
        }
        printf("result: scenario=tournament games=%d home=%s away=%s half_minutes=%g robots=%d seed=%llu win_rate=%.3f "
               "draw_rate=%.3f loss_rate=%.3f goal_diff_mean=%.3f goal_diff_se=%.3f loss=%.2f crashes=%d stuck=%d "
               "ball_lost=%d falls=%d falls_home=%d removals=%d own_goals_home=%d own_goals_away=%d mouth_home_s=%d "
               "away_config=%s\n",
               r.games, a.home == CB_PLAN_CHASER ? "chaser" : "market", a.away == CB_PLAN_CHASER ? "chaser" : "market",
               t.half_minutes, t.per_team, (unsigned long long)t.seed, r.win_rate, r.draw_rate,
               r.games ? (double)r.losses / r.games : 0.0, r.goal_diff_mean, r.goal_diff_se, a.loss, r.crashes,
               r.stuck, r.ball_lost, r.falls, r.falls_home, r.removals, r.own_goals_home, r.own_goals_away, r.mouth_home_s,
               a.away_config_dir ? a.away_config_dir : a.config_dir);
        return 0;
    }
    struct sim_match_result r;
    if (sim_match_run(&a, &r, quiet ? NULL : stderr, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-sim: %s\n", err);
        return 1;
    }
    if (json)
        sim_match_print_json(stdout, &a, &r);
    else
        sim_match_print(stdout, "match", &a, &r);
    return 0;
}
