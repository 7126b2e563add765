#include "cb/grnn.h"

#include <math.h>
#include <string.h>

void cb_grnn_default_params(struct cb_grnn_params *p)
{
    p->sigma = 10.0f;
    p->y_scale = 2.0f;
    p->min_weight = 0.02f;
    p->balance = 1;
    for (int c = 0; c < CB_COLOR_NUM; c++)
        p->prior[c] = 1.0f;
}

static uint32_t mix32(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

int cb_grnn_in_fold(int i, int k, int fold, uint32_t seed)
{
    if (k <= 1)
        return 0;
    return (int)(mix32((uint32_t)i * 0x9e3779b9u ^ mix32(seed)) % (uint32_t)k) == fold;
}

void cb_grnn_bin(struct cb_grnn_work *w, const struct cb_sample *samples, int n, int k, int fold, uint32_t seed)
{
    memset(w->bins, 0, sizeof w->bins);
    memset(w->class_count, 0, sizeof w->class_count);
    for (int i = 0; i < n; i++) {
        const struct cb_sample *s = &samples[i];
        struct cb_grnn_bin *b;
        if (s->cls >= CB_COLOR_NUM || (k > 1 && cb_grnn_in_fold(i, k, fold, seed)))
            continue;
        b = &w->bins[cb_colortable_index(s->y, s->u, s->v)][s->cls];
        b->n++;
        b->sy += s->y;
        b->su += s->u;
        b->sv += s->v;
        w->class_count[s->cls]++;
    }
}

int cb_grnn_train(const struct cb_grnn_params *p, struct cb_grnn_work *w, struct cb_colortable *t)
{
    const float sy = p->sigma * p->y_scale, suv = p->sigma;
    const float iy = 1.0f / (sy * sy), iuv = 1.0f / (suv * suv);
    /* Cells whose centre lies within 3 kernel widths of a bin's mean. */
    const float reach_y = 3.0f * sy, reach_uv = 3.0f * suv;
    float class_weight[CB_COLOR_NUM];
    uint32_t total = 0;
    int present = 0, labelled = 0;
    for (int c = 0; c < CB_COLOR_NUM; c++) {
        total += w->class_count[c];
        present += w->class_count[c] > 0;
    }
    for (int c = 0; c < CB_COLOR_NUM; c++)
        class_weight[c] = (p->balance && w->class_count[c] > 0)
                              ? (float)total / ((float)present * (float)w->class_count[c])
                              : 1.0f;
    for (int c = 0; c < CB_COLOR_NUM; c++)
        class_weight[c] *= p->prior[c];
    memset(w->acc, 0, sizeof w->acc);
    for (int cell = 0; cell < CB_COLORTABLE_SIZE; cell++) {
        for (int c = 0; c < CB_COLOR_NUM; c++) {
            const struct cb_grnn_bin *b = &w->bins[cell][c];
            float my, mu, mv, wn;
            int y0, y1, u0, u1, v0, v1;
            if (b->n == 0)
                continue;
            my = (float)b->sy / (float)b->n;
            mu = (float)b->su / (float)b->n;
            mv = (float)b->sv / (float)b->n;
            wn = (float)b->n * class_weight[c];
            /* Cell i along Y has its centre at 4i + 1.5; along U/V at 16i + 7.5. */
            y0 = (int)ceilf((my - reach_y - 1.5f) / 4.0f);
            y1 = (int)floorf((my + reach_y - 1.5f) / 4.0f);
            u0 = (int)ceilf((mu - reach_uv - 7.5f) / 16.0f);
            u1 = (int)floorf((mu + reach_uv - 7.5f) / 16.0f);
            v0 = (int)ceilf((mv - reach_uv - 7.5f) / 16.0f);
            v1 = (int)floorf((mv + reach_uv - 7.5f) / 16.0f);
            y0 = y0 < 0 ? 0 : y0;
            u0 = u0 < 0 ? 0 : u0;
            v0 = v0 < 0 ? 0 : v0;
            y1 = y1 > 63 ? 63 : y1;
            u1 = u1 > 15 ? 15 : u1;
            v1 = v1 > 15 ? 15 : v1;
            for (int yi = y0; yi <= y1; yi++) {
                float dy = 4.0f * (float)yi + 1.5f - my;
                float ey = dy * dy * iy;
                for (int ui = u0; ui <= u1; ui++) {
                    float du = 16.0f * (float)ui + 7.5f - mu;
                    float eu = ey + du * du * iuv;
                    for (int vi = v0; vi <= v1; vi++) {
                        float dv = 16.0f * (float)vi + 7.5f - mv;
                        float e = eu + dv * dv * iuv;
                        if (e <= 9.0f)
                            w->acc[(yi << 8) | (ui << 4) | vi][c] += wn * expf(-0.5f * e);
                    }
                }
            }
        }
    }
    for (int cell = 0; cell < CB_COLORTABLE_SIZE; cell++) {
        const float *a = w->acc[cell];
        float sum = 0.0f, best = 0.0f;
        int arg = CB_COLOR_NONE;
        for (int c = 0; c < CB_COLOR_NUM; c++) {
            sum += a[c];
            if (a[c] > best) {
                best = a[c];
                arg = c;
            }
        }
        if (sum < p->min_weight)
            arg = CB_COLOR_NONE;
        t->cls[cell] = (uint8_t)arg;
        labelled += arg != CB_COLOR_NONE;
    }
    return labelled;
}

void cb_grnn_accuracy(const struct cb_colortable *t, const struct cb_sample *samples, int n, int k, int fold,
                      uint32_t seed, struct cb_grnn_accuracy *out)
{
    int all = 0, right = 0, classes = 0;
    float sum = 0.0f;
    memset(out, 0, sizeof *out);
    for (int i = 0; i < n; i++) {
        const struct cb_sample *s = &samples[i];
        if (s->cls >= CB_COLOR_NUM || (k > 1 && !cb_grnn_in_fold(i, k, fold, seed)))
            continue;
        out->n[s->cls]++;
        out->correct[s->cls] += cb_colortable_classify(t, s->y, s->u, s->v) == s->cls;
    }
    for (int c = 0; c < CB_COLOR_NUM; c++) {
        all += out->n[c];
        right += out->correct[c];
        if (out->n[c] > 0) {
            sum += (float)out->correct[c] / (float)out->n[c];
            classes++;
        }
    }
    out->overall = all > 0 ? (float)right / (float)all : 0.0f;
    out->balanced = classes > 0 ? sum / (float)classes : 0.0f;
}

int cb_grnn_select_sigma(struct cb_grnn_params *p, const float *sigmas, int n_sigmas, const struct cb_sample *samples,
                         int n, int k, uint32_t seed, struct cb_grnn_work *w, struct cb_colortable *t,
                         float *accuracy)
{
    struct cb_grnn_params trial = *p;
    struct cb_grnn_accuracy acc;
    float best = -1.0f;
    int winner = -1;
    if (!sigmas || n_sigmas <= 0 || n <= 0)
        return -1;
    if (k < 2)
        k = 2;
    cb_grnn_bin(w, samples, n, k, 0, seed);
    for (int j = 0; j < n_sigmas; j++) {
        trial.sigma = sigmas[j];
        cb_grnn_train(&trial, w, &w->trial);
        cb_grnn_accuracy(&w->trial, samples, n, k, 0, seed, &acc);
        if (accuracy)
            accuracy[j] = acc.balanced;
        if (acc.balanced > best || (acc.balanced == best && sigmas[j] < sigmas[winner])) {
            best = acc.balanced;
            winner = j;
        }
    }
    p->sigma = sigmas[winner];
    cb_grnn_bin(w, samples, n, 0, 0, seed);
    cb_grnn_train(p, w, t);
    return winner;
}
