#include "cb/keyframe.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cb/geometry.h"

/* Joint ranges (deg), V3.3 (shared/reference/nao-model.md), enum cb_joint order. */
static const float joint_range_deg[CB_JOINT_COUNT][2] = {
    {-119.5f, 119.5f}, {-38.5f, 29.5f},                                            /* head */
    {-119.5f, 119.5f}, {-18.0f, 76.0f}, {-119.5f, 119.5f}, {-88.5f, -2.0f},        /* left arm */
    {-65.62f, 42.44f}, {-21.74f, 45.29f}, {-88.0f, 27.73f}, {-5.29f, 121.04f}, {-68.15f, 52.86f}, {-22.79f, 44.06f},
    {-65.62f, 42.44f}, {-45.29f, 21.74f}, {-88.0f, 27.73f}, {-5.29f, 121.04f}, {-67.97f, 53.40f}, {-44.06f, 22.79f},
    {-119.5f, 119.5f}, {-76.0f, 18.0f}, {-119.5f, 119.5f}, {2.0f, 88.5f},          /* right arm */
};

static int fail(struct cb_config_error *err, const char *file, int line, const char *key, const char *msg)
{
    if (err) {
        memset(err, 0, sizeof *err);
        snprintf(err->file, sizeof err->file, "%s", file ? file : "?");
        err->line = line;
        snprintf(err->key, sizeof err->key, "%s", key ? key : "");
        snprintf(err->message, sizeof err->message, "%s", msg);
    }
    return -1;
}

#define MAX_TOKENS 32

/* Splits a line (modified in place) into tokens. Returns the count, or -1 when there are too many. */
static int tokenize(char *line, char *tok[MAX_TOKENS])
{
    int n = 0;
    char *s = line;
    for (;;) {
        while (*s && isspace((unsigned char)*s))
            s++;
        if (!*s || *s == '#' || *s == ';')
            return n;
        if (n == MAX_TOKENS)
            return -1;
        tok[n++] = s;
        while (*s && !isspace((unsigned char)*s) && *s != '#' && *s != ';')
            s++;
        if (*s == '#' || *s == ';') {
            *s = '\0';
            return n;
        }
        if (*s)
            *s++ = '\0';
    }
}

static int number(const char *s, double *out)
{
    return cb_config_parse_double(s, out);
}

int cb_keyframe_parse_string(const char *text, const char *name, struct cb_keyframe_motion *m,
                             struct cb_config_error *err)
{
    struct cb_keyframe_motion staged;
    float stiff[CB_JOINT_COUNT];
    char line[CB_CONFIG_MAX_LINE];
    char msg[160];
    int lineno = 0, have_header = 0;
    const char *p = text;
    memset(&staged, 0, sizeof staged);
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        stiff[j] = 1.0f;
    if (!text)
        return fail(err, name, 0, NULL, "no text");
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        lineno++;
        if (len >= sizeof line)
            return fail(err, name, lineno, NULL, "line too long");
        memcpy(line, p, len);
        line[len] = '\0';
        p += len + (eol ? 1 : 0);
        char *tok[MAX_TOKENS];
        int n = tokenize(line, tok);
        if (n < 0)
            return fail(err, name, lineno, NULL, "too many values on the line");
        if (n == 0)
            continue;
        if (!have_header) {
            double v;
            if (strcmp(tok[0], "cerberus-pose") != 0 || n != 2 || number(tok[1], &v) != 0 || v != 1.0)
                return fail(err, name, lineno, tok[0], "expected \"cerberus-pose 1\" first");
            have_header = 1;
        } else if (strcmp(tok[0], "name") == 0) {
            if (n != 2 || strlen(tok[1]) >= sizeof staged.name)
                return fail(err, name, lineno, "name", "expected one name of at most 31 characters");
            snprintf(staged.name, sizeof staged.name, "%s", tok[1]);
        } else if (strcmp(tok[0], "stiffness") == 0) {
            if (n != 2 && n != 1 + CB_JOINT_COUNT)
                return fail(err, name, lineno, "stiffness", "expected 1 or 22 values");
            for (int j = 0; j < CB_JOINT_COUNT; j++) {
                double v;
                const char *s = tok[n == 2 ? 1 : 1 + j];
                if (number(s, &v) != 0 || v < 0.0 || v > 1.0) {
                    snprintf(msg, sizeof msg, "stiffness '%.40s' is not a number in 0..1", s);
                    return fail(err, name, lineno, "stiffness", msg);
                }
                stiff[j] = (float)v;
            }
        } else if (strcmp(tok[0], "frame") == 0) {
            double v;
            if (n != 2 + CB_JOINT_COUNT) {
                snprintf(msg, sizeof msg, "expected a duration and 22 angles, got %d values", n - 1);
                return fail(err, name, lineno, "frame", msg);
            }
            if (staged.n_frames == CB_KEYFRAME_MAX_FRAMES)
                return fail(err, name, lineno, "frame", "too many frames (at most 12)");
            struct cb_keyframe *f = &staged.frames[staged.n_frames];
            if (number(tok[1], &v) != 0 || !(v >= 0.001) || v > 10.0)
                return fail(err, name, lineno, "frame", "duration must be a number of seconds in 0.001..10");
            f->duration = (float)v;
            for (int j = 0; j < CB_JOINT_COUNT; j++) {
                if (number(tok[2 + j], &v) != 0) {
                    snprintf(msg, sizeof msg, "%s: '%.40s' is not a number", cb_joint_name(j), tok[2 + j]);
                    return fail(err, name, lineno, "frame", msg);
                }
                if (v < joint_range_deg[j][0] - 1e-3 || v > joint_range_deg[j][1] + 1e-3) {
                    snprintf(msg, sizeof msg, "%s: %g deg is outside %g..%g", cb_joint_name(j), v,
                             (double)joint_range_deg[j][0], (double)joint_range_deg[j][1]);
                    return fail(err, name, lineno, "frame", msg);
                }
                f->angle[j] = CB_DEG2RAD((float)v);
                f->stiffness[j] = stiff[j];
            }
            if (f->angle[CB_R_HIP_YAW_PITCH] != f->angle[CB_L_HIP_YAW_PITCH])
                return fail(err, name, lineno, "frame", "RHipYawPitch must equal LHipYawPitch (one motor)");
            staged.n_frames++;
        } else {
            snprintf(msg, sizeof msg, "unknown statement '%.40s'", tok[0]);
            return fail(err, name, lineno, tok[0], msg);
        }
    }
    if (!have_header)
        return fail(err, name, lineno, NULL, "empty: expected \"cerberus-pose 1\"");
    if (staged.n_frames == 0)
        return fail(err, name, lineno, NULL, "no frames");
    *m = staged;
    return 0;
}

int cb_keyframe_load_file(const char *path, struct cb_keyframe_motion *m, struct cb_config_error *err)
{
    char text[CB_KEYFRAME_MAX_TEXT + 1];
    FILE *f = fopen(path, "rb");
    if (!f)
        return fail(err, path, 0, NULL, "cannot open");
    size_t n = fread(text, 1, CB_KEYFRAME_MAX_TEXT + 1, f);
    int bad = ferror(f);
    fclose(f);
    if (bad)
        return fail(err, path, 0, NULL, "read error");
    if (n > CB_KEYFRAME_MAX_TEXT)
        return fail(err, path, 0, NULL, "file too large (at most 8192 bytes)");
    text[n] = '\0';
    if (strlen(text) != n)
        return fail(err, path, 0, NULL, "NUL byte in file");
    return cb_keyframe_parse_string(text, path, m, err);
}

void cb_motion_joint_range(int j, float *lo, float *hi)
{
    *lo = CB_DEG2RAD(joint_range_deg[j][0]);
    *hi = CB_DEG2RAD(joint_range_deg[j][1]);
}

float cb_keyframe_duration(const struct cb_keyframe_motion *m)
{
    float t = 0.0f;
    for (int i = 0; i < m->n_frames; i++)
        t += m->frames[i].duration;
    return t;
}

void cb_keyframe_mirror(const float in[CB_JOINT_COUNT], float out[CB_JOINT_COUNT])
{
    /* Partners in enum cb_joint order, and the sign each takes. */
    static const signed char partner[CB_JOINT_COUNT] = {
        CB_HEAD_YAW,         CB_HEAD_PITCH,       CB_R_SHOULDER_PITCH, CB_R_SHOULDER_ROLL,  CB_R_ELBOW_YAW,
        CB_R_ELBOW_ROLL,     CB_R_HIP_YAW_PITCH,  CB_R_HIP_ROLL,       CB_R_HIP_PITCH,      CB_R_KNEE_PITCH,
        CB_R_ANKLE_PITCH,    CB_R_ANKLE_ROLL,     CB_L_HIP_YAW_PITCH,  CB_L_HIP_ROLL,       CB_L_HIP_PITCH,
        CB_L_KNEE_PITCH,     CB_L_ANKLE_PITCH,    CB_L_ANKLE_ROLL,     CB_L_SHOULDER_PITCH, CB_L_SHOULDER_ROLL,
        CB_L_ELBOW_YAW,      CB_L_ELBOW_ROLL};
    static const signed char sign[CB_JOINT_COUNT] = {-1, 1, 1, -1, -1, -1, 1, -1, 1, 1, 1,
                                                     -1, 1, -1, 1, 1, 1, -1, 1, -1, -1, -1};
    float a[CB_JOINT_COUNT];
    for (int j = 0; j < CB_JOINT_COUNT; j++)
        a[j] = (float)sign[j] * in[partner[j]];
    memcpy(out, a, sizeof a);
}

/* Frame f's angles and stiffness as played. */
static void frame_as_played(const struct cb_keyframe_player *k, const struct cb_keyframe *f,
                            float angle[CB_JOINT_COUNT], float stiffness[CB_JOINT_COUNT])
{
    memcpy(angle, f->angle, sizeof f->angle);
    memcpy(stiffness, f->stiffness, sizeof f->stiffness);
    if (k->mirror) {
        cb_keyframe_mirror(angle, angle);
        /* Stiffness has no sign: swap the partners, then undo the signs. */
        cb_keyframe_mirror(stiffness, stiffness);
        for (int j = 0; j < CB_JOINT_COUNT; j++)
            stiffness[j] = fabsf(stiffness[j]);
    }
}

static void kf_init(void *state, const void *params, const float current[CB_JOINT_COUNT])
{
    struct cb_keyframe_player *k = state;
    const struct cb_keyframe_motion *m = params;
    memcpy(k->from, current, sizeof k->from);
    k->frame = 0;
    k->t = 0.0f;
    k->done = m->n_frames == 0;
    k->mirror = 0;
}

static void kf_step(void *state, const void *params, const struct cb_engine_input *in, struct cb_engine_output *out)
{
    struct cb_keyframe_player *k = state;
    const struct cb_keyframe_motion *m = params;
    out->support = -1;
    if (m->n_frames == 0) {
        memcpy(out->position, k->from, sizeof out->position);
        for (int j = 0; j < CB_JOINT_COUNT; j++)
            out->stiffness[j] = 0.0f;
        k->done = 1;
        return;
    }
    if (!k->done)
        k->t += in->dt;
    float angle[CB_JOINT_COUNT], stiffness[CB_JOINT_COUNT];
    while (!k->done && k->t >= m->frames[k->frame].duration) {
        k->t -= m->frames[k->frame].duration;
        frame_as_played(k, &m->frames[k->frame], k->from, stiffness);
        if (k->frame + 1 == m->n_frames) {
            k->done = 1;
            k->t = 0.0f;
        } else {
            k->frame++;
        }
    }
    const struct cb_keyframe *f = &m->frames[k->frame];
    frame_as_played(k, f, angle, stiffness);
    float s = k->done ? 1.0f : cb_motion_smoothstep(k->t / f->duration);
    for (int j = 0; j < CB_JOINT_COUNT; j++) {
        out->position[j] = k->done ? angle[j] : k->from[j] + (angle[j] - k->from[j]) * s;
        out->stiffness[j] = stiffness[j];
    }
}

static int kf_done(const void *state, const void *params)
{
    const struct cb_keyframe_player *k = state;
    (void)params;
    return k->done;
}

const struct cb_motion_engine cb_keyframe_engine = {"keyframe", kf_init, kf_step, kf_done, kf_done};
