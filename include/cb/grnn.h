/* Colour table training with a General Regression Neural Network (the
 * report's §3.1.1, Specht 1991): a Gaussian-kernel regression from labelled
 * (Y, U, V) samples to the eight one-hot class outputs,
 *     y_c(x) = sum_i w_i [class_i = c] / sum_i w_i,
 *     w_i = exp(-((Y-Y_i)^2 / sy^2 + (U-U_i)^2 / s^2 + (V-V_i)^2 / s^2) / 2),
 * evaluated at the centre of every colour-table cell; the cell takes the
 * argmax class. A cell whose summed kernel weight is below min_weight (no
 * sample within about three kernel widths) stays "none".
 *
 * Speed: the samples are first binned by table cell and class, keeping each
 * bin's count and mean (Y, U, V) (so the samples' position inside a cell
 * survives the table's own quantisation of 4 luma and 16 chroma levels);
 * every non-empty bin then adds its weight to the cells within 3 kernel
 * widths. Training costs O(samples + bins x neighbourhood), independent of
 * the sample count once binned: 100k samples train in well under a second.
 *
 * Fixed memory: the caller provides the samples and a cb_grnn_work (about
 * 2.6 MB; give it static storage or the heap in a tool, never the stack). */
#ifndef CB_GRNN_H
#define CB_GRNN_H

#include <stdint.h>

#include "cb/colortable.h"
#include "cb/samples.h"

#ifdef __cplusplus
extern "C" {
#endif

struct cb_grnn_params {
    float sigma;       /* kernel width along U and V, in 0..255 levels */
    float y_scale;     /* kernel width along Y = sigma * y_scale (luma varies most with light) */
    float min_weight;  /* summed kernel weight below which a cell stays none */
    int balance;       /* 1: weigh every class's samples to the same total (equal priors) */
    float prior[CB_COLOR_NUM]; /* per class, a factor on its samples' weight after balancing (1: none) */
};

struct cb_grnn_bin {
    uint32_t n;            /* samples of this class in this cell */
    uint32_t sy, su, sv;   /* sums of their Y, U, V */
};

struct cb_grnn_work {
    struct cb_grnn_bin bins[CB_COLORTABLE_SIZE][CB_COLOR_NUM];
    float acc[CB_COLORTABLE_SIZE][CB_COLOR_NUM];
    uint32_t class_count[CB_COLOR_NUM];
    struct cb_colortable trial;
};

/* Writes the defaults (sigma 10, y_scale 2, min_weight 0.02, balance 1, every prior 1). */
void cb_grnn_default_params(struct cb_grnn_params *p);

/* Returns 1 when sample i belongs to held-out fold `fold` of k (a fixed hash
 * of i and seed, so the split is deterministic and not tied to file order). */
int cb_grnn_in_fold(int i, int k, int fold, uint32_t seed);

/* Bins the n samples into w. With k > 1 the samples of fold `fold` (see
 * cb_grnn_in_fold) are left out; k <= 1 bins them all. */
void cb_grnn_bin(struct cb_grnn_work *w, const struct cb_sample *samples, int n, int k, int fold, uint32_t seed);

/* Trains table t from the samples binned in w. Returns the number of cells
 * that got a class other than none. */
int cb_grnn_train(const struct cb_grnn_params *p, struct cb_grnn_work *w, struct cb_colortable *t);

/* Per-class and overall accuracy of table t on samples (those of fold `fold`
 * of k when k > 1, else all). */
struct cb_grnn_accuracy {
    int n[CB_COLOR_NUM];          /* samples per labelled class */
    int correct[CB_COLOR_NUM];
    float overall;                /* correct / all */
    float balanced;               /* mean over labelled classes of correct / n */
};
void cb_grnn_accuracy(const struct cb_colortable *t, const struct cb_sample *samples, int n, int k, int fold,
                      uint32_t seed, struct cb_grnn_accuracy *out);

/* Picks the kernel width by held-out accuracy: trains on the samples outside
 * fold 0 of k (k >= 2, e.g. 5: 20 % held out) for every candidate sigma,
 * scores the balanced accuracy on the held-out fold, keeps the best (the
 * smallest sigma on ties), then trains t from all samples with it. p->sigma
 * is set to the winner; accuracy[j] (may be NULL) receives candidate j's
 * held-out balanced accuracy. Returns the index of the winner, or -1 when
 * there are no candidates or no samples. */
int cb_grnn_select_sigma(struct cb_grnn_params *p, const float *sigmas, int n_sigmas, const struct cb_sample *samples,
                         int n, int k, uint32_t seed, struct cb_grnn_work *w, struct cb_colortable *t,
                         float *accuracy);

#ifdef __cplusplus
}
#endif

#endif
