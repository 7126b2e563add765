/* cerberus-sim: the headless ODE simulator's command line (see --help). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim_lola.h"
#include "sim_match_cli.h"
#include "sim_run.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: cerberus-sim [options]\n"
            "  --scenario NAME   scenario to run (default stand):\n");
    for (int i = 0; i < SIM_SCENARIO_NUM; i++)
        fprintf(f, "                      %-6s %s (default %g s)\n", sim_scenarios[i].name, sim_scenarios[i].help,
                sim_scenarios[i].default_duration);
    fprintf(f, "                      %-6s one robot served on the LoLA socket --lola PATH (default %g s)\n", "lola",
            SIM_LOLA_DEFAULT_DURATION);
    fprintf(f,
            "  --seed N          random seed (default 1); same seed and arguments give the same log\n"
            "  --duration S      simulated seconds (default: the scenario's)\n"
            "  --robots N        number of robots (stand: default 6, at most %d; drop: 1; push: one per impulse)\n"
            "  --impulse A[,B..] push: impulse sizes in N s, one robot each (default 0.5,4)\n"
            "  --push-time S     push: when the impulse hits (default 1.5 s)\n"
            "  --step MS         physics step in ms, dividing 10 (default 5)\n"
            "  --iterations N    quickstep solver iterations per physics step (default 12)\n"
            "  --armature KGM2   cap of the joints' reflected rotor inertia added to the links (default 0: none)\n"
"  --vx/--vy/--vturn C  walk: command in [-1, 1] (default 1 0 0)\n"
            "  --engine NAME     walk: cpg | sine | static (default: walk.ini's)\n"
            "  --change-every S  walk: a new random command every S s\n"
            "  --dump-joints F   walk, kick: CSV of the joint targets per 10 ms cycle\n"
            "  --kick-leg SIDE   kick: left | right (default left)\n"
            "  --targets N       targets: how many (default 10)\n"
            "  --evals N         optimize-walk: evaluations (default 360)\n"
            "  --opt-score S     optimize-walk: forward (full forward walk only) | all (default: every direction, stability)\n"
            "  --lola PATH       lola: the Unix socket to serve (cerberus-robot --backend lola --socket PATH)\n"
            "  --start POSE      lola: standing | back | front (lying; default standing)\n"
            "  --pace MODE       lola: realtime (12 ms of wall clock per cycle, default) | lockstep; both\n"
            "                    wait for the client's command for each cycle\n"
            "  --log FILE        write an LCM log (telemetry and CB_TRUTH, simulated-time stamps)\n"
            "  --camera N        the robots get cameras (cognition on rendered frames, 15 fps) and every Nth\n"
            "                    frame of each goes on CB_IMAGE to --log / --lcm (stand, drop, push)\n"
            "  --lcm URL         publish the telemetry live on an LCM bus ('' for LCM's default)\n"
            "  --remote URL      take the Station's CB_COMMAND (walk, special actions, walk.ini parameters)\n"
            "                    from an LCM bus (stand, drop, push)\n"
            "  --realtime        run no faster than the wall clock (for a live Station)\n"
            "  --config DIR      player config directory (default config)\n"
            "  --walk-config F   walk.ini loaded over the config directory's (e.g. config/walk_report.ini)\n"
            "  --body FILE       body config (default config/nao_body.ini)\n"
            "  --quiet           no progress lines on stderr\n"
            "  --help            this text\n"
            "Prints one line: result: scenario=... seed=... robots=... sim_s=... wall_s=... rtf=... cpu_s=... cpu_rtf=... falls=... "
            "and the scenario's figures.\n",
            CB_MAX_ROBOTS);
}

static int bad(const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "cerberus-sim: ");
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, " (see --help)\n");
    return 2;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || v != v)
        return -1;
    *out = v;
    return 0;
}

static int parse_u64(const char *s, uint64_t *out)
{
    char *end;
    errno = 0;
    if (s[0] == '-' || s[0] == '\0')
        return -1;
    unsigned long long v = strtoull(s, &end, 10);
    if (*end != '\0' || errno != 0)
        return -1;
    *out = (uint64_t)v;
    return 0;
}

/* --scenario lola: serves the LoLA socket and prints its result line. */
static int run_lola(const struct sim_run_args *a, const struct sim_lola_args *l, int scenario)
{
    struct sim_lola_result r;
    char err[512];
    if (!scenario)
        return bad("--lola needs --scenario lola%s%s", "", "");
    if (!l->path)
        return bad("--scenario lola needs --lola PATH%s%s", "", "");
    if (a->robots > 1)
        return bad("lola: one robot%s%s", "", "");
    if (sim_lola_run(a, l, &r, a->quiet ? NULL : stderr, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-sim: %s\n", err);
        return 1;
    }
    static const char *const starts[] = {"standing", "back", "front"};
    printf("result: scenario=lola seed=%llu robots=1 sim_s=%.2f wall_s=%.3f rtf=%.2f falls=%d start=%s pace=%s "
           "walked_m=%.3f upright=%d missed_cycles=%llu cycles=%llu commands=%llu late_commands=%llu timeouts=%llu "
           "refused_commands=%llu end_speed_mps=%.3f client_closed=%d mass_kg=%.4f\n",
           (unsigned long long)a->seed, r.sim_s, r.wall_s, r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, r.falls,
           starts[l->start], l->pace == SIM_LOLA_REALTIME ? "realtime" : "lockstep", r.walked_m, r.upright,
           (unsigned long long)r.missed_cycles, (unsigned long long)r.cycles, (unsigned long long)r.commands,
           (unsigned long long)r.late_commands, (unsigned long long)r.timeouts,
           (unsigned long long)r.refused_commands, r.end_speed_mps, r.client_closed, r.mass);
    return 0;
}

int main(int argc, char **argv)
{
    struct sim_run_args a;
    struct sim_run_result r;
    char err[512];
    struct sim_lola_args lola;
    int lola_scenario = 0;
    sim_run_default_args(&a);
    sim_lola_default_args(&lola);
    if (sim_match_cli_wanted(argc, argv))
        return sim_match_cli_main(argc, argv);
    for (int i = 1; i < argc; i++) {
        const char *opt = argv[i];
        const char *val = NULL;
        char name[64];
        const char *eq = strchr(opt, '=');
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(opt, "--quiet") == 0) {
            a.quiet = 1;
            continue;
        }
        if (strcmp(opt, "--realtime") == 0) {
            a.realtime = 1;
            continue;
        }
        if (strncmp(opt, "--", 2) != 0)
            return bad("unexpected argument '%s'%s", opt, "");
        if (eq) {
            size_t len = (size_t)(eq - opt);
            if (len >= sizeof name)
                return bad("unknown option '%s'%s", opt, "");
            memcpy(name, opt, len);
            name[len] = '\0';
            val = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", opt);
            if (i + 1 >= argc)
                return bad("option %s needs a value%s", opt, "");
            val = argv[++i];
        }
        double d;
        if (strcmp(name, "--scenario") == 0 && strcmp(val, "lola") == 0) {
            lola_scenario = 1;
        } else if (strcmp(name, "--scenario") == 0) {
            lola_scenario = 0;
            a.scenario = sim_scenario_from_name(val);
            if (a.scenario < 0)
                return bad("unknown scenario '%s'%s", val, "");
        } else if (strcmp(name, "--seed") == 0) {
            if (parse_u64(val, &a.seed) != 0)
                return bad("--seed '%s': expected a non-negative integer%s", val, "");
        } else if (strcmp(name, "--duration") == 0) {
            if (parse_double(val, &d) != 0 || d <= 0 || d > 1e6)
                return bad("--duration '%s': expected seconds in (0, 1e6]%s", val, "");
            a.duration = d;
        } else if (strcmp(name, "--robots") == 0) {
            if (parse_double(val, &d) != 0 || d != (int)d || d < 1 || d > CB_MAX_ROBOTS)
                return bad("--robots '%s': expected an integer 1..12%s", val, "");
            a.robots = (int)d;
        } else if (strcmp(name, "--impulse") == 0) {
            char buf[256];
            snprintf(buf, sizeof buf, "%s", val);
            a.n_impulses = 0;
            for (char *s = buf, *next; s; s = next) {
                next = strchr(s, ',');
                if (next)
                    *next++ = '\0';
                if (a.n_impulses >= SIM_MAX_IMPULSES || parse_double(s, &d) != 0 || d < 0 || d > 100)
                    return bad("--impulse '%s': expected up to 8 comma-separated sizes in [0, 100] N s%s", val, "");
                a.impulses[a.n_impulses++] = d;
            }
        } else if (strcmp(name, "--push-time") == 0) {
            if (parse_double(val, &d) != 0 || d < 0)
                return bad("--push-time '%s': expected seconds >= 0%s", val, "");
            a.push_time = d;
        } else if (strcmp(name, "--step") == 0) {
            if (parse_double(val, &d) != 0 || d <= 0 || d > 5)
                return bad("--step '%s': expected milliseconds in (0, 5]%s", val, "");
            a.step = d * 1e-3;
        } else if (strcmp(name, "--iterations") == 0) {
            if (parse_double(val, &d) != 0 || d != (int)d || d < 1 || d > 1000)
                return bad("--iterations '%s': expected an integer 1..1000%s", val, "");
            a.iterations = (int)d;
        } else if (strcmp(name, "--armature") == 0) {
            if (parse_double(val, &d) != 0 || d < 0 || d > 1)
                return bad("--armature '%s': expected kg m^2 in [0, 1]%s", val, "");
            a.armature = d;
        } else if (strcmp(name, "--vx") == 0 || strcmp(name, "--vy") == 0 || strcmp(name, "--vturn") == 0) {
            if (parse_double(val, &d) != 0 || d < -1 || d > 1)
                return bad("%s '%s': expected a command in [-1, 1]", name, val);
            *(name[3] == 'x' ? &a.vx : name[3] == 'y' ? &a.vy : &a.vturn) = d;
        } else if (strcmp(name, "--engine") == 0) {
            if (strcmp(val, "cpg") == 0)
                a.engine = CB_WALK_CPG;
            else if (strcmp(val, "sine") == 0)
                a.engine = CB_WALK_SINE;
            else if (strcmp(val, "static") == 0)
                a.engine = CB_WALK_STATIC;
            else
                return bad("--engine '%s': expected cpg, sine or static%s", val, "");
        } else if (strcmp(name, "--change-every") == 0) {
            if (parse_double(val, &d) != 0 || d <= 0)
                return bad("--change-every '%s': expected seconds > 0%s", val, "");
            a.change_every = d;
        } else if (strcmp(name, "--dump-joints") == 0) {
            a.dump_joints = val;
        } else if (strcmp(name, "--kick-leg") == 0) {
            if (strcmp(val, "left") == 0)
                a.kick_leg = CB_FOOT_LEFT;
            else if (strcmp(val, "right") == 0)
                a.kick_leg = CB_FOOT_RIGHT;
            else
                return bad("--kick-leg '%s': expected left or right%s", val, "");
        } else if (strcmp(name, "--targets") == 0) {
            if (parse_double(val, &d) != 0 || d != (int)d || d < 1 || d > 1000)
                return bad("--targets '%s': expected an integer 1..1000%s", val, "");
            a.n_targets = (int)d;
        } else if (strcmp(name, "--evals") == 0) {
            if (parse_double(val, &d) != 0 || d != (int)d || d < 1 || d > 100000)
                return bad("--evals '%s': expected an integer 1..100000%s", val, "");
            a.iterations_opt = (int)d;
        } else if (strcmp(name, "--opt-score") == 0) {
            if (strcmp(val, "forward") == 0)
                a.opt_forward = 1;
            else if (strcmp(val, "all") == 0)
                a.opt_forward = 0;
            else
                return bad("--opt-score '%s': expected forward or all%s", val, "");
        } else if (strcmp(name, "--lola") == 0) {
            lola.path = val;
        } else if (strcmp(name, "--start") == 0) {
            if (strcmp(val, "standing") == 0)
                lola.start = SIM_LOLA_STANDING;
            else if (strcmp(val, "back") == 0)
                lola.start = SIM_LOLA_BACK;
            else if (strcmp(val, "front") == 0)
                lola.start = SIM_LOLA_FRONT;
            else
                return bad("--start '%s': expected standing, back or front%s", val, "");
        } else if (strcmp(name, "--pace") == 0) {
            if (strcmp(val, "realtime") == 0)
                lola.pace = SIM_LOLA_REALTIME;
            else if (strcmp(val, "lockstep") == 0)
                lola.pace = SIM_LOLA_LOCKSTEP;
            else
                return bad("--pace '%s': expected realtime or lockstep%s", val, "");
        } else if (strcmp(name, "--log") == 0) {
            a.log = val;
        } else if (strcmp(name, "--camera") == 0) {
            if (parse_double(val, &d) != 0 || d != (int)d || d < 1 || d > 1000)
                return bad("--camera '%s': expected cognition cycles 1..1000%s", val, "");
            a.camera_every = (int)d;
        } else if (strcmp(name, "--lcm") == 0) {
            a.lcm_url = val;
        } else if (strcmp(name, "--remote") == 0) {
            a.remote_url = val;
        } else if (strcmp(name, "--config") == 0) {
            a.config_dir = val;
        } else if (strcmp(name, "--walk-config") == 0) {
            a.walk_config = val;
        } else if (strcmp(name, "--body") == 0) {
            a.body_file = val;
        } else {
            return bad("unknown option '%s'%s", name, "");
        }
    }
    if (lola_scenario || lola.path)
        return run_lola(&a, &lola, lola_scenario);
    if (a.robots > 0 && a.scenario == SIM_SCENARIO_DROP && a.robots != 1)
        return bad("drop: --robots must be 1%s%s", "", "");
    if (a.robots > 0 && a.scenario == SIM_SCENARIO_PUSH && a.robots != a.n_impulses)
        return bad("push: --robots must equal the number of impulses%s%s", "", "");
    if (sim_run(&a, &r, a.quiet ? NULL : stderr, err, sizeof err) != 0) {
        fprintf(stderr, "cerberus-sim: %s\n", err);
        return 1;
    }
    printf("result: scenario=%s seed=%llu robots=%d sim_s=%.2f wall_s=%.3f rtf=%.1f cpu_s=%.3f cpu_rtf=%.1f falls=%d "
           "step_ms=%g mass_kg=%.4f",
           sim_scenarios[a.scenario].name, (unsigned long long)a.seed, r.robots, r.sim_s, r.wall_s, r.rtf, r.cpu_s,
           r.cpu_rtf, r.falls, r.step_ms, r.mass);
    if (a.scenario == SIM_SCENARIO_STAND)
        printf(" fsr_ratio=%.4f fsr_ratio_min=%.4f fsr_ratio_max=%.4f", r.fsr_ratio, r.fsr_ratio_min, r.fsr_ratio_max);
    if (a.scenario == SIM_SCENARIO_DROP)
        printf(" max_tilt_deg=%.1f", r.max_tilt[0] * 57.29578);
    if (a.scenario == SIM_SCENARIO_PUSH)
        for (int i = 0; i < r.robots; i++)
            printf(" impulse_%d=%g fallen_%d=%d max_tilt_deg_%d=%.1f", i + 1, r.impulse[i], i + 1, r.fallen[i], i + 1,
                   r.max_tilt[i] * 57.29578);
    if (a.scenario == SIM_SCENARIO_WALK)
        printf(" engine=%s vx=%g vy=%g vturn=%g speed_x=%.4f speed_y=%.4f turn_dps=%.2f odo_err_rel=%.4f odo_err_seg=%.4f distance_m=%.2f",
               a.engine == CB_WALK_SINE ? "sine" : a.engine == CB_WALK_STATIC ? "static" : a.engine == CB_WALK_CPG ? "cpg" : "ini",
               a.vx, a.vy, a.vturn, r.speed_x, r.speed_y, r.turn_dps, r.odo_err_rel, r.odo_err_seg, r.distance);
    if (a.scenario == SIM_SCENARIO_GETUP) {
        printf(" getups=%d upright_s=%.2f failures=%d upright_front_s=%.2f upright_back_s=%.2f", r.getups, r.upright_s,
               r.failures, r.upright_side_s[0], r.upright_side_s[1]);
        printf(" turn_front=%.3f turn_back=%.3f odo_turn_err_front=%.3f odo_turn_err_back=%.3f", r.turn_side[0],
               r.turn_side[1], r.odo_turn_err_side[0], r.odo_turn_err_side[1]);
    }
    if (a.scenario == SIM_SCENARIO_KICK)
        printf(" kick_leg=%s ball_travel_m=%.3f", a.kick_leg == CB_FOOT_LEFT ? "left" : "right", r.ball_travel_m);
    if (a.scenario == SIM_SCENARIO_TARGETS)
        printf(" reached=%d of=%d max_miss_m=%.3f", r.reached, r.of, r.max_miss_m);
    if (a.scenario == SIM_SCENARIO_OPTIMIZE_WALK)
        printf(" speed_before=%.4f speed_after=%.4f score_before=%.4f score_after=%.4f", r.speed_before,
               r.speed_after, r.score_before, r.score_after);
    if (a.log)
        printf(" log_events=%lld", (long long)r.log_events);
    if (a.remote_url)
        printf(" commands=%d commands_rejected=%d", r.commands, r.commands_rejected);
    if (r.contacts_dropped)
        printf(" contacts_dropped=%d", r.contacts_dropped);
    printf("\n");
    return 0;
}
