/* generated from derive/strip_polynomial.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "strip_polynomial.h"

#include <math.h>

/* Points per chunk of a batch loop that takes square roots (see the batch functions). */
#define PHOTOTRI_CHUNK 64

#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
#include <string.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
/* once per translation unit: the generated files may be compiled as one (a unity build) */
#ifndef PHOTOTRI_V2D_DEFINED
#define PHOTOTRI_V2D_DEFINED

/* Two doubles: the batch loops' vector, and the single-point functions' stores two at a
 * time (GCC's and Clang's vector extension; arithmetic lane by lane, a double operand used
 * in every lane). */
typedef double phototri_v2d __attribute__((vector_size(16)));

/* Points ahead whose output records the vector loops prefetch for writing: the stores
 * then find their cache lines there, rather than wait for them to be read (a batch that
 * does not stay in cache). */
#define PHOTOTRI_AHEAD 8

/* Two doubles to p[0], p[1] (any alignment). */
static inline void phototri_store2(double *p, double a, double b) {
  const phototri_v2d v = {a, b};
  memcpy(p, &v, sizeof v);
}
#endif
#endif

/* ---------------------------------------------------------------------------------- */
/**
 * phototri_strip_polynomial: Second-degree (conformal planimetric, quadratic height) correction of strip coordinates.
 *
 * X + iY = x + iy + (a0 + i b0) + (a1 + i a2)(x + iy) + (a3 + i a4)(x + iy)^2; Z = z + c0
 * + c1 x + c2 y + c3 x^2 + c4 x y. Coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3,
 * c4); x, y, z reduced strip coordinates.
 *
 * Inputs (const double *, row-major):
 *   p[3]           [reduced strip units] strip coordinates (x, y, z) (per point)
 *   coef[11]       [1] polynomial coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3, c4)
 * Outputs (double *, row-major, all written):
 *   P[3]           3 values [reduced strip units]: corrected coordinates (X, Y, Z)
 *   P_D_coef[33]   3x11 Jacobian, row-major: [11*i + j] = d P[i] / d col j; 3x11: columns in coefficient order
 *   P_D_p[9]       3x3 Jacobian, row-major: [3*i + j] = d P[i] / d col j; 3x3: columns x, y, z
 * Operations: 26 add/sub, 27 mul
 */
void phototri_strip_polynomial(const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p) {
  /* inputs */
  const double xs = p[0];
  const double ys = p[1];
  const double zs = p[2];
  const double a0 = coef[0];
  const double b0 = coef[1];
  const double a1 = coef[2];
  const double a2 = coef[3];
  const double a3 = coef[4];
  const double a4 = coef[5];
  const double c0 = coef[6];
  const double c1 = coef[7];
  const double c2 = coef[8];
  const double c3 = coef[9];
  const double c4 = coef[10];
  /* intermediate terms */
  const double t0 = (xs*xs);
  const double t1 = (ys*ys);
  const double t2 = xs*ys;
  const double t3 = 2.0*t2;
  const double t4 = t0 - t1;
  const double t5 = 2.0*ys;
  const double t6 = 2.0*xs;
  const double t7 = a1 + a3*t6 - a4*t5 + 1;
  const double t8 = a2 + a3*t5 + a4*t6;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(P, a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs, a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys);
  P[2] = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs;
  phototri_store2(P_D_coef, 1, 0);
  phototri_store2(P_D_coef + 2, xs, -ys);
  phototri_store2(P_D_coef + 4, t4, -t3);
  phototri_store2(P_D_coef + 6, 0, 0);
  phototri_store2(P_D_coef + 8, 0, 0);
  phototri_store2(P_D_coef + 10, 0, 0);
  phototri_store2(P_D_coef + 12, 1, ys);
  phototri_store2(P_D_coef + 14, xs, t3);
  phototri_store2(P_D_coef + 16, t4, 0);
  phototri_store2(P_D_coef + 18, 0, 0);
  phototri_store2(P_D_coef + 20, 0, 0);
  phototri_store2(P_D_coef + 22, 0, 0);
  phototri_store2(P_D_coef + 24, 0, 0);
  phototri_store2(P_D_coef + 26, 0, 0);
  phototri_store2(P_D_coef + 28, 1, xs);
  phototri_store2(P_D_coef + 30, ys, t0);
  P_D_coef[32] = t2;
  phototri_store2(P_D_p, t7, -t8);
  phototri_store2(P_D_p + 2, 0, t8);
  phototri_store2(P_D_p + 4, t7, 0);
  phototri_store2(P_D_p + 6, c1 + c3*t6 + c4*ys, c2 + c4*xs);
  P_D_p[8] = 1;
#else
  P[0] = a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs;
  P[1] = a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys;
  P[2] = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs;
  P_D_coef[0] = 1;
  P_D_coef[1] = 0;
  P_D_coef[2] = xs;
  P_D_coef[3] = -ys;
  P_D_coef[4] = t4;
  P_D_coef[5] = -t3;
  P_D_coef[6] = 0;
  P_D_coef[7] = 0;
  P_D_coef[8] = 0;
  P_D_coef[9] = 0;
  P_D_coef[10] = 0;
  P_D_coef[11] = 0;
  P_D_coef[12] = 1;
  P_D_coef[13] = ys;
  P_D_coef[14] = xs;
  P_D_coef[15] = t3;
  P_D_coef[16] = t4;
  P_D_coef[17] = 0;
  P_D_coef[18] = 0;
  P_D_coef[19] = 0;
  P_D_coef[20] = 0;
  P_D_coef[21] = 0;
  P_D_coef[22] = 0;
  P_D_coef[23] = 0;
  P_D_coef[24] = 0;
  P_D_coef[25] = 0;
  P_D_coef[26] = 0;
  P_D_coef[27] = 0;
  P_D_coef[28] = 1;
  P_D_coef[29] = xs;
  P_D_coef[30] = ys;
  P_D_coef[31] = t0;
  P_D_coef[32] = t2;
  P_D_p[0] = t7;
  P_D_p[1] = -t8;
  P_D_p[2] = 0;
  P_D_p[3] = t8;
  P_D_p[4] = t7;
  P_D_p[5] = 0;
  P_D_p[6] = c1 + c3*t6 + c4*ys;
  P_D_p[7] = c2 + c4*xs;
  P_D_p[8] = 1;
#endif
}

void phototri_strip_polynomial_batch(size_t n, const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double a0 = coef[0];
  const double b0 = coef[1];
  const double a1 = coef[2];
  const double a2 = coef[3];
  const double a3 = coef[4];
  const double a4 = coef[5];
  const double c0 = coef[6];
  const double c1 = coef[7];
  const double c2 = coef[8];
  const double c3 = coef[9];
  const double c4 = coef[10];
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(P + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(P_D_coef + 33*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(P_D_p + 9*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_D_p + 9*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(P_D_p + 9*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d xs = {p[3*i + 0], p[3*i + 3]};
    const phototri_v2d ys = {p[3*i + 1], p[3*i + 4]};
    const phototri_v2d zs = {p[3*i + 2], p[3*i + 5]};
    const phototri_v2d t0 = (xs*xs);
    const phototri_v2d t1 = (ys*ys);
    const phototri_v2d t2 = xs*ys;
    const phototri_v2d t3 = 2.0*t2;
    const phototri_v2d t4 = t0 - t1;
    const phototri_v2d t5 = 2.0*ys;
    const phototri_v2d t6 = 2.0*xs;
    const phototri_v2d t7 = a1 + a3*t6 - a4*t5 + 1;
    const phototri_v2d t8 = a2 + a3*t5 + a4*t6;
    const phototri_v2d o0 = a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs;
    const phototri_v2d o1 = a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys;
    const phototri_v2d o2 = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs;
    phototri_store2(P + 3*i + 0, o0[0], o1[0]);
    phototri_store2(P + 3*i + 2, o2[0], o0[1]);
    phototri_store2(P + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = xs;
    const phototri_v2d o4 = -ys;
    const phototri_v2d o5 = t4;
    const phototri_v2d o6 = -t3;
    const phototri_v2d o7 = ys;
    const phototri_v2d o8 = xs;
    const phototri_v2d o9 = t3;
    const phototri_v2d o10 = t4;
    const phototri_v2d o11 = xs;
    const phototri_v2d o12 = ys;
    const phototri_v2d o13 = t0;
    const phototri_v2d o14 = t2;
    phototri_store2(P_D_coef + 33*i + 0, 1, 0);
    phototri_store2(P_D_coef + 33*i + 2, o3[0], o4[0]);
    phototri_store2(P_D_coef + 33*i + 4, o5[0], o6[0]);
    phototri_store2(P_D_coef + 33*i + 6, 0, 0);
    phototri_store2(P_D_coef + 33*i + 8, 0, 0);
    phototri_store2(P_D_coef + 33*i + 10, 0, 0);
    phototri_store2(P_D_coef + 33*i + 12, 1, o7[0]);
    phototri_store2(P_D_coef + 33*i + 14, o8[0], o9[0]);
    phototri_store2(P_D_coef + 33*i + 16, o10[0], 0);
    phototri_store2(P_D_coef + 33*i + 18, 0, 0);
    phototri_store2(P_D_coef + 33*i + 20, 0, 0);
    phototri_store2(P_D_coef + 33*i + 22, 0, 0);
    phototri_store2(P_D_coef + 33*i + 24, 0, 0);
    phototri_store2(P_D_coef + 33*i + 26, 0, 0);
    phototri_store2(P_D_coef + 33*i + 28, 1, o11[0]);
    phototri_store2(P_D_coef + 33*i + 30, o12[0], o13[0]);
    phototri_store2(P_D_coef + 33*i + 32, o14[0], 1);
    phototri_store2(P_D_coef + 33*i + 34, 0, o3[1]);
    phototri_store2(P_D_coef + 33*i + 36, o4[1], o5[1]);
    phototri_store2(P_D_coef + 33*i + 38, o6[1], 0);
    phototri_store2(P_D_coef + 33*i + 40, 0, 0);
    phototri_store2(P_D_coef + 33*i + 42, 0, 0);
    phototri_store2(P_D_coef + 33*i + 44, 0, 1);
    phototri_store2(P_D_coef + 33*i + 46, o7[1], o8[1]);
    phototri_store2(P_D_coef + 33*i + 48, o9[1], o10[1]);
    phototri_store2(P_D_coef + 33*i + 50, 0, 0);
    phototri_store2(P_D_coef + 33*i + 52, 0, 0);
    phototri_store2(P_D_coef + 33*i + 54, 0, 0);
    phototri_store2(P_D_coef + 33*i + 56, 0, 0);
    phototri_store2(P_D_coef + 33*i + 58, 0, 0);
    phototri_store2(P_D_coef + 33*i + 60, 0, 1);
    phototri_store2(P_D_coef + 33*i + 62, o11[1], o12[1]);
    phototri_store2(P_D_coef + 33*i + 64, o13[1], o14[1]);
    const phototri_v2d o15 = t7;
    const phototri_v2d o16 = -t8;
    const phototri_v2d o17 = t8;
    const phototri_v2d o18 = t7;
    const phototri_v2d o19 = c1 + c3*t6 + c4*ys;
    const phototri_v2d o20 = c2 + c4*xs;
    phototri_store2(P_D_p + 9*i + 0, o15[0], o16[0]);
    phototri_store2(P_D_p + 9*i + 2, 0, o17[0]);
    phototri_store2(P_D_p + 9*i + 4, o18[0], 0);
    phototri_store2(P_D_p + 9*i + 6, o19[0], o20[0]);
    phototri_store2(P_D_p + 9*i + 8, 1, o15[1]);
    phototri_store2(P_D_p + 9*i + 10, o16[1], 0);
    phototri_store2(P_D_p + 9*i + 12, o17[1], o18[1]);
    phototri_store2(P_D_p + 9*i + 14, 0, o19[1]);
    phototri_store2(P_D_p + 9*i + 16, o20[1], 1);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double xs = p[3*i + 0];
    const double ys = p[3*i + 1];
    const double zs = p[3*i + 2];
    const double t0 = (xs*xs);
    const double t1 = (ys*ys);
    const double t2 = xs*ys;
    const double t3 = 2.0*t2;
    const double t4 = t0 - t1;
    const double t5 = 2.0*ys;
    const double t6 = 2.0*xs;
    const double t7 = a1 + a3*t6 - a4*t5 + 1;
    const double t8 = a2 + a3*t5 + a4*t6;
    P[3*i + 0] = a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs;
    P[3*i + 1] = a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys;
    P[3*i + 2] = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs;
    P_D_coef[33*i + 0] = 1;
    P_D_coef[33*i + 1] = 0;
    P_D_coef[33*i + 2] = xs;
    P_D_coef[33*i + 3] = -ys;
    P_D_coef[33*i + 4] = t4;
    P_D_coef[33*i + 5] = -t3;
    P_D_coef[33*i + 6] = 0;
    P_D_coef[33*i + 7] = 0;
    P_D_coef[33*i + 8] = 0;
    P_D_coef[33*i + 9] = 0;
    P_D_coef[33*i + 10] = 0;
    P_D_coef[33*i + 11] = 0;
    P_D_coef[33*i + 12] = 1;
    P_D_coef[33*i + 13] = ys;
    P_D_coef[33*i + 14] = xs;
    P_D_coef[33*i + 15] = t3;
    P_D_coef[33*i + 16] = t4;
    P_D_coef[33*i + 17] = 0;
    P_D_coef[33*i + 18] = 0;
    P_D_coef[33*i + 19] = 0;
    P_D_coef[33*i + 20] = 0;
    P_D_coef[33*i + 21] = 0;
    P_D_coef[33*i + 22] = 0;
    P_D_coef[33*i + 23] = 0;
    P_D_coef[33*i + 24] = 0;
    P_D_coef[33*i + 25] = 0;
    P_D_coef[33*i + 26] = 0;
    P_D_coef[33*i + 27] = 0;
    P_D_coef[33*i + 28] = 1;
    P_D_coef[33*i + 29] = xs;
    P_D_coef[33*i + 30] = ys;
    P_D_coef[33*i + 31] = t0;
    P_D_coef[33*i + 32] = t2;
    P_D_p[9*i + 0] = t7;
    P_D_p[9*i + 1] = -t8;
    P_D_p[9*i + 2] = 0;
    P_D_p[9*i + 3] = t8;
    P_D_p[9*i + 4] = t7;
    P_D_p[9*i + 5] = 0;
    P_D_p[9*i + 6] = c1 + c3*t6 + c4*ys;
    P_D_p[9*i + 7] = c2 + c4*xs;
    P_D_p[9*i + 8] = 1;
  }
}

void phototri_strip_polynomial_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_strip_polynomial_batch(c, p, coef + s * 11, P, P_D_coef, P_D_p);
    p += c * 3;
    P += c * 3;
    P_D_coef += c * 33;
    P_D_p += c * 9;
  }
}

static const long long int phototri_strip_polynomial_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_strip_polynomial_casadi_sp_in1[15] = {11, 1, 0, 11, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
static const long long int phototri_strip_polynomial_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_strip_polynomial_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double xs = arg[0] ? arg[0][0] : 0.0;
  const double ys = arg[0] ? arg[0][1] : 0.0;
  const double zs = arg[0] ? arg[0][2] : 0.0;
  const double a0 = arg[1] ? arg[1][0] : 0.0;
  const double b0 = arg[1] ? arg[1][1] : 0.0;
  const double a1 = arg[1] ? arg[1][2] : 0.0;
  const double a2 = arg[1] ? arg[1][3] : 0.0;
  const double a3 = arg[1] ? arg[1][4] : 0.0;
  const double a4 = arg[1] ? arg[1][5] : 0.0;
  const double c0 = arg[1] ? arg[1][6] : 0.0;
  const double c1 = arg[1] ? arg[1][7] : 0.0;
  const double c2 = arg[1] ? arg[1][8] : 0.0;
  const double c3 = arg[1] ? arg[1][9] : 0.0;
  const double c4 = arg[1] ? arg[1][10] : 0.0;
  const double t0 = (xs*xs);
  const double t1 = (ys*ys);
  const double t2 = xs*ys;
  const double t3 = 2.0*t2;
  if (res[0]) {
    res[0][0] = a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs;
    res[0][1] = a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys;
    res[0][2] = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs;
  }
  return 0;
}

long long int phototri_strip_polynomial_casadi_n_in(void) { return 2; }
long long int phototri_strip_polynomial_casadi_n_out(void) { return 1; }

const char *phototri_strip_polynomial_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "p";
    case 1: return "coef";
    default: return 0;
  }
}

const char *phototri_strip_polynomial_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "P";
    default: return 0;
  }
}

const long long int *phototri_strip_polynomial_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_strip_polynomial_casadi_sp_in0;
    case 1: return phototri_strip_polynomial_casadi_sp_in1;
    default: return 0;
  }
}

const long long int *phototri_strip_polynomial_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_strip_polynomial_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_strip_polynomial_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_strip_polynomial_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_strip_polynomial_casadi_sp_in1[15] = {11, 1, 0, 11, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
static const long long int jac_phototri_strip_polynomial_casadi_sp_in2[4] = {3, 1, 0, 0};
static const long long int jac_phototri_strip_polynomial_casadi_sp_out0[13] = {3, 3, 0, 3, 6, 7, 0, 1, 2, 0, 1, 2, 2};
static const long long int jac_phototri_strip_polynomial_casadi_sp_out1[29] = {3, 11, 0, 1, 2, 4, 6, 8, 10, 11, 12, 13, 14, 15, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2, 2};

int jac_phototri_strip_polynomial_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double xs = arg[0] ? arg[0][0] : 0.0;
  const double ys = arg[0] ? arg[0][1] : 0.0;
  const double a1 = arg[1] ? arg[1][2] : 0.0;
  const double a2 = arg[1] ? arg[1][3] : 0.0;
  const double a3 = arg[1] ? arg[1][4] : 0.0;
  const double a4 = arg[1] ? arg[1][5] : 0.0;
  const double c1 = arg[1] ? arg[1][7] : 0.0;
  const double c2 = arg[1] ? arg[1][8] : 0.0;
  const double c3 = arg[1] ? arg[1][9] : 0.0;
  const double c4 = arg[1] ? arg[1][10] : 0.0;
  const double t0 = 2.0*ys;
  const double t1 = 2.0*xs;
  const double t2 = a1 + a3*t1 - a4*t0 + 1;
  const double t3 = a2 + a3*t0 + a4*t1;
  const double t4 = (xs*xs);
  const double t5 = t4 - (ys*ys);
  const double t6 = xs*ys;
  const double t7 = 2.0*t6;
  if (res[0]) {
    res[0][0] = t2;
    res[0][1] = t3;
    res[0][2] = c1 + c3*t1 + c4*ys;
    res[0][3] = -t3;
    res[0][4] = t2;
    res[0][5] = c2 + c4*xs;
    res[0][6] = 1;
  }
  if (res[1]) {
    res[1][0] = 1;
    res[1][1] = 1;
    res[1][2] = xs;
    res[1][3] = ys;
    res[1][4] = -ys;
    res[1][5] = xs;
    res[1][6] = t5;
    res[1][7] = t7;
    res[1][8] = -t7;
    res[1][9] = t5;
    res[1][10] = 1;
    res[1][11] = xs;
    res[1][12] = ys;
    res[1][13] = t4;
    res[1][14] = t6;
  }
  return 0;
}

long long int jac_phototri_strip_polynomial_casadi_n_in(void) { return 3; }
long long int jac_phototri_strip_polynomial_casadi_n_out(void) { return 2; }

const char *jac_phototri_strip_polynomial_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "p";
    case 1: return "coef";
    case 2: return "out_P";
    default: return 0;
  }
}

const char *jac_phototri_strip_polynomial_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_P_p";
    case 1: return "jac_P_coef";
    default: return 0;
  }
}

const long long int *jac_phototri_strip_polynomial_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_strip_polynomial_casadi_sp_in0;
    case 1: return jac_phototri_strip_polynomial_casadi_sp_in1;
    case 2: return jac_phototri_strip_polynomial_casadi_sp_in2;
    default: return 0;
  }
}

const long long int *jac_phototri_strip_polynomial_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_strip_polynomial_casadi_sp_out0;
    case 1: return jac_phototri_strip_polynomial_casadi_sp_out1;
    default: return 0;
  }
}

int jac_phototri_strip_polynomial_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

