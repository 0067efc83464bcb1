/* generated from derive/rotation.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "rotation.h"

#include <math.h>

/* Points per chunk of a batch loop that takes square roots (see the batch functions). */
#define PHOTOTRI_CHUNK 64

#ifndef PHOTOTRI_SINCOS_DEFINED
#define PHOTOTRI_SINCOS_DEFINED
/* The kernels' sines and cosines; see derive/trig.py. phototri_sincos is inlined where a
 * kernel's angles are first used: the angles' sines and cosines then overlap one another
 * and the arithmetic, where each libm call makes the caller save and restore every live
 * floating-point register (bench/trig_share.py measures the difference). |x| <= pi/4, as
 * every angle of a near-vertical photo, needs no reduction; beyond it r = x - k pi/2 (pi/2
 * in three parts, the first two of 33 bits, so k P1 and k P2 are exact; the rounding error
 * of the subtraction recovered by Fast2Sum), k = +-1 or +-2 found by a branch up to
 * 5 pi/4 (every angle in (-pi, pi], kappa of a strip along an axis among them), else by
 * rounding x 2/pi (the sum with 1.5 * 2^52, round to nearest assumed) up to 1024.0 rad.
 * sin r and cos r by degree-5 polynomials in r^2 on |r| <= pi/4, then the quadrant k
 * mod 4; within 1.5 ulp (tests/test_trig.py). Larger |x|, NaN and infinity: libm.
 * PHOTOTRI_TRIG(values, k, call) is then entry k of the values; under -ffast-math (which
 * may reassociate the reduction and the recovered errors) or with PHOTOTRI_LIBM_TRIG
 * defined, it is the libm call, in the code's own order. */
#if !defined(__FAST_MATH__) && !defined(PHOTOTRI_LIBM_TRIG)
#define PHOTOTRI_OWN_TRIG 1
#define PHOTOTRI_TRIG(values, k, call) ((values)[k])
#if defined(__GNUC__) || defined(__clang__)
#define PHOTOTRI_SINCOS_INLINE __attribute__((always_inline)) inline
#else
#define PHOTOTRI_SINCOS_INLINE inline
#endif

/* sin r and cos r for |r| <= pi/4 */
static PHOTOTRI_SINCOS_INLINE void phototri_sincos_reduced(double r, double *PHOTOTRI_RESTRICT s, double *PHOTOTRI_RESTRICT c) {
  const double z = r*r;
  const double z2 = z*z;
  const double z4 = z2*z2;
  /* 1 - z/2 rounded, its rounding error recovered exactly and added with the rest */
  const double hz = 0.5*z;
  const double one_hz = 1.0 - hz;
  *s = r + r*z*((-0.16666666666666666 + z*0.008333333333330948) + z2*(-0.00019841269836758574 + z*2.755731610255244e-06) + z4*(-2.5051131845003624e-08 + z*1.5918129294866608e-10));
  *c = one_hz + (((1.0 - one_hz) - hz) + z2*((0.041666666666666664 + z*-0.0013888888888887398) + z2*(2.480158729876569e-05 + z*-2.7557317271729793e-07) + z4*(2.08761462684032e-09 + z*-1.1382632425521717e-11)));
}

/* sin x and cos x from r = x - k pi/2: y and w exact; r1 = y - w rounded, e its rounding
 * error (exact: Fast2Sum, or y - w exact by Sterbenz); the third part and e added once,
 * at the end; then the quadrant k mod 4 (two's complement: k = -1 is quadrant 3) */
static PHOTOTRI_SINCOS_INLINE void phototri_sincos_quadrant(double x, double k, double *PHOTOTRI_RESTRICT s, double *PHOTOTRI_RESTRICT c) {
  const double y = x - k*1.5707963267341256;
  const double w = k*6.077100506303966e-11;
  const double r1 = y - w;
  const double e = (y - r1) - w;
  double sr, cr;
  phototri_sincos_reduced(r1 + (e - k*2.0222662487959506e-21), &sr, &cr);
  switch ((int)k & 3) {
  case 0: *s = sr; *c = cr; break;
  case 1: *s = cr; *c = -sr; break;
  case 2: *s = -sr; *c = -cr; break;
  default: *s = -cr; *c = sr; break;
  }
}

static PHOTOTRI_SINCOS_INLINE void phototri_sincos(double x, double *PHOTOTRI_RESTRICT s, double *PHOTOTRI_RESTRICT c) {
  const double ax = fabs(x);
  if (ax <= 0.7853981633974483) {
    phototri_sincos_reduced(x, s, c);
  } else if (ax <= 2.356194490192345) {
    /* k by a branch: r does not wait for x 2/pi to be rounded */
    phototri_sincos_quadrant(x, x > 0.0 ? 1.0 : -1.0, s, c);
  } else if (ax <= 3.9269908169872414) {
    phototri_sincos_quadrant(x, x > 0.0 ? 2.0 : -2.0, s, c);
  } else if (ax <= 1024.0) {
    phototri_sincos_quadrant(x, (x*0.6366197723675814 + 6755399441055744.0) - 6755399441055744.0, s, c);
  } else {
    *s = sin(x);
    *c = cos(x);
  }
}
#else
#define PHOTOTRI_TRIG(values, k, call) (call)
#endif
#endif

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
 * phototri_rotation_aok: Direction-cosine matrix M of a photo or model, alpha-omega-kappa angles.
 *
 * alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha)
 * = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]. M maps camera (or model) coordinates to
 * object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is
 * element (i, j). Eq 13 (M), docs/paper.md 'Angles'.
 *
 * Inputs (const double *, row-major):
 *   angles[3]      [rad] (alpha, omega, kappa)
 * Outputs (double *, row-major, all written):
 *   M[9]           9 values [1]: direction-cosine matrix, row-major
 *   M_D_angles[27] 9x3 Jacobian, row-major: [3*i + j] = d M[i] / d col j; 9x3: row 3*i + j is d M(i, j) / d(angles)
 * Operations: 4 add/sub, 21 mul, 6 sin/cos/atan
 */
void phototri_rotation_aok(const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles) {
  /* inputs */
  const double alpha = angles[0];
  const double omega = angles[1];
  const double kappa = angles[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa));
  const double t5 = t3*t4;
  const double da1_domega = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa));
  const double t8 = t1*t3;
  const double da2_domega = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega));
  const double da3_domega = t2*t3;
  const double db1_domega = -t2*t4;
  const double db2_domega = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha));
  const double t9 = t0*t4;
  const double dc1_domega = t12*t9;
  const double t14 = t0*t1;
  const double dc2_domega = t12*t14;
  const double dc3_domega = -t0*t2;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(M, -t6, t13);
  phototri_store2(M + 2, t16, t18);
  phototri_store2(M + 4, t19, -t2);
  phototri_store2(M + 6, t10, -t15);
  M[8] = t17;
  phototri_store2(M_D_angles, -t10, da1_domega);
  phototri_store2(M_D_angles + 2, t13, t15);
  phototri_store2(M_D_angles + 4, da2_domega, t6);
  phototri_store2(M_D_angles + 6, -t17, da3_domega);
  phototri_store2(M_D_angles + 8, 0, 0);
  phototri_store2(M_D_angles + 10, db1_domega, t19);
  phototri_store2(M_D_angles + 12, 0, db2_domega);
  phototri_store2(M_D_angles + 14, -t18, 0);
  phototri_store2(M_D_angles + 16, -t12, 0);
  phototri_store2(M_D_angles + 18, -t6, dc1_domega);
  phototri_store2(M_D_angles + 20, -t15, t13);
  phototri_store2(M_D_angles + 22, dc2_domega, -t10);
  phototri_store2(M_D_angles + 24, t16, dc3_domega);
  M_D_angles[26] = 0;
#else
  M[0] = -t6;
  M[1] = t13;
  M[2] = t16;
  M[3] = t18;
  M[4] = t19;
  M[5] = -t2;
  M[6] = t10;
  M[7] = -t15;
  M[8] = t17;
  M_D_angles[0] = -t10;
  M_D_angles[1] = da1_domega;
  M_D_angles[2] = t13;
  M_D_angles[3] = t15;
  M_D_angles[4] = da2_domega;
  M_D_angles[5] = t6;
  M_D_angles[6] = -t17;
  M_D_angles[7] = da3_domega;
  M_D_angles[8] = 0;
  M_D_angles[9] = 0;
  M_D_angles[10] = db1_domega;
  M_D_angles[11] = t19;
  M_D_angles[12] = 0;
  M_D_angles[13] = db2_domega;
  M_D_angles[14] = -t18;
  M_D_angles[15] = 0;
  M_D_angles[16] = -t12;
  M_D_angles[17] = 0;
  M_D_angles[18] = -t6;
  M_D_angles[19] = dc1_domega;
  M_D_angles[20] = -t15;
  M_D_angles[21] = t13;
  M_D_angles[22] = dc2_domega;
  M_D_angles[23] = -t10;
  M_D_angles[24] = t16;
  M_D_angles[25] = dc3_domega;
  M_D_angles[26] = 0;
#endif
}

void phototri_rotation_aok_rows(size_t n, const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles) {
  size_t i;
  for (i = 0; i < n; ++i) {
    phototri_rotation_aok(angles + i * 3, M + i * 9, M_D_angles + i * 27);
  }
}

static const long long int phototri_rotation_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_rotation_aok_casadi_sp_out0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};

int phototri_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double alpha = arg[0] ? arg[0][0] : 0.0;
  const double omega = arg[0] ? arg[0][1] : 0.0;
  const double kappa = arg[0] ? arg[0][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa));
  const double t5 = t3*t4;
  const double a1 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega));
  const double a3 = -t3*t8;
  const double b1 = t4*t8;
  const double b2 = t1*t8;
  const double c1 = t2*t6 + t7;
  const double c2 = t0*t1*t2 - t5;
  const double c3 = t0*t8;
  if (res[0]) {
    res[0][0] = a1;
    res[0][1] = a2;
    res[0][2] = a3;
    res[0][3] = b1;
    res[0][4] = b2;
    res[0][5] = -t2;
    res[0][6] = c1;
    res[0][7] = c2;
    res[0][8] = c3;
  }
  return 0;
}

long long int phototri_rotation_aok_casadi_n_in(void) { return 1; }
long long int phototri_rotation_aok_casadi_n_out(void) { return 1; }

const char *phototri_rotation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "angles";
    default: return 0;
  }
}

const char *phototri_rotation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

const long long int *phototri_rotation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_rotation_aok_casadi_sp_in0;
    default: return 0;
  }
}

const long long int *phototri_rotation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_rotation_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_rotation_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_rotation_aok_casadi_sp_in1[4] = {9, 1, 0, 0};
static const long long int jac_phototri_rotation_aok_casadi_sp_out0[27] = {9, 3, 0, 6, 15, 21, 0, 1, 2, 6, 7, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8, 0, 1, 3, 4, 6, 7};

int jac_phototri_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double alpha = arg[0] ? arg[0][0] : 0.0;
  const double omega = arg[0] ? arg[0][1] : 0.0;
  const double kappa = arg[0] ? arg[0][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa));
  const double t5 = t3*t4;
  const double da1_domega = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa));
  const double t8 = t1*t3;
  const double da2_domega = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega));
  const double da3_domega = t2*t3;
  const double db1_domega = -t2*t4;
  const double db2_domega = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha));
  const double t9 = t0*t4;
  const double dc1_domega = t12*t9;
  const double t14 = t0*t1;
  const double dc2_domega = t12*t14;
  const double dc3_domega = -t0*t2;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  if (res[0]) {
    res[0][0] = -t10;
    res[0][1] = t15;
    res[0][2] = -t17;
    res[0][3] = -t6;
    res[0][4] = t13;
    res[0][5] = t16;
    res[0][6] = da1_domega;
    res[0][7] = da2_domega;
    res[0][8] = da3_domega;
    res[0][9] = db1_domega;
    res[0][10] = db2_domega;
    res[0][11] = -t12;
    res[0][12] = dc1_domega;
    res[0][13] = dc2_domega;
    res[0][14] = dc3_domega;
    res[0][15] = t13;
    res[0][16] = t6;
    res[0][17] = t19;
    res[0][18] = -t18;
    res[0][19] = -t15;
    res[0][20] = -t10;
  }
  return 0;
}

long long int jac_phototri_rotation_aok_casadi_n_in(void) { return 2; }
long long int jac_phototri_rotation_aok_casadi_n_out(void) { return 1; }

const char *jac_phototri_rotation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "angles";
    case 1: return "out_M";
    default: return 0;
  }
}

const char *jac_phototri_rotation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_M_angles";
    default: return 0;
  }
}

const long long int *jac_phototri_rotation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_rotation_aok_casadi_sp_in0;
    case 1: return jac_phototri_rotation_aok_casadi_sp_in1;
    default: return 0;
  }
}

const long long int *jac_phototri_rotation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_rotation_aok_casadi_sp_out0;
    default: return 0;
  }
}

int jac_phototri_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_angles_from_rotation_aok: The alpha-omega-kappa angles of a rotation matrix (inverse of rotation_aok).
 *
 * alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha)
 * = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]. M maps camera (or model) coordinates to
 * object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is
 * element (i, j). The middle angle is asin of one element, so it lies in [-pi/2, pi/2];
 * the others come from atan2 and lie in (-pi, pi]. Undefined at gimbal lock (middle angle
 * = +-pi/2).
 *
 * Inputs (const double *, row-major):
 *   M[9]           [1] rotation matrix, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 * Outputs (double *, row-major, all written):
 *   angles[3]      3 values [rad]: (alpha, omega, kappa)
 * Operations: 3 sin/cos/atan
 */
void phototri_angles_from_rotation_aok(const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles) {
  /* inputs */
  const double a3 = M[2];
  const double b1 = M[3];
  const double b2 = M[4];
  const double b3 = M[5];
  const double c3 = M[8];
  /* intermediate terms */
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(angles, atan2(-a3, c3), -asin(b3));
  angles[2] = atan2(b1, b2);
#else
  angles[0] = atan2(-a3, c3);
  angles[1] = -asin(b3);
  angles[2] = atan2(b1, b2);
#endif
}

void phototri_angles_from_rotation_aok_rows(size_t n, const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles) {
  size_t i;
  for (i = 0; i < n; ++i) {
    phototri_angles_from_rotation_aok(M + i * 9, angles + i * 3);
  }
}

static const long long int phototri_angles_from_rotation_aok_casadi_sp_in0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_angles_from_rotation_aok_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_angles_from_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double a3 = arg[0] ? arg[0][2] : 0.0;
  const double b1 = arg[0] ? arg[0][3] : 0.0;
  const double b2 = arg[0] ? arg[0][4] : 0.0;
  const double b3 = arg[0] ? arg[0][5] : 0.0;
  const double c3 = arg[0] ? arg[0][8] : 0.0;
  if (res[0]) {
    res[0][0] = atan2(-a3, c3);
    res[0][1] = -asin(b3);
    res[0][2] = atan2(b1, b2);
  }
  return 0;
}

long long int phototri_angles_from_rotation_aok_casadi_n_in(void) { return 1; }
long long int phototri_angles_from_rotation_aok_casadi_n_out(void) { return 1; }

const char *phototri_angles_from_rotation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

const char *phototri_angles_from_rotation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "angles";
    default: return 0;
  }
}

const long long int *phototri_angles_from_rotation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_angles_from_rotation_aok_casadi_sp_in0;
    default: return 0;
  }
}

const long long int *phototri_angles_from_rotation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_angles_from_rotation_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_angles_from_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_angles_from_rotation_aok_casadi_sp_in0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_angles_from_rotation_aok_casadi_sp_in1[4] = {3, 1, 0, 0};
static const long long int jac_phototri_angles_from_rotation_aok_casadi_sp_out0[17] = {3, 9, 0, 0, 0, 1, 2, 3, 4, 4, 4, 5, 0, 2, 2, 1, 0};

int jac_phototri_angles_from_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double a3 = arg[0] ? arg[0][2] : 0.0;
  const double b1 = arg[0] ? arg[0][3] : 0.0;
  const double b2 = arg[0] ? arg[0][4] : 0.0;
  const double b3 = arg[0] ? arg[0][5] : 0.0;
  const double c3 = arg[0] ? arg[0][8] : 0.0;
  const double t0 = (1.0/((a3*a3) + (c3*c3)));
  const double t1 = (1.0/((b1*b1) + (b2*b2)));
  if (res[0]) {
    res[0][0] = -c3*t0;
    res[0][1] = b2*t1;
    res[0][2] = -b1*t1;
    res[0][3] = -1/sqrt((1 - (b3*b3)));
    res[0][4] = a3*t0;
  }
  return 0;
}

long long int jac_phototri_angles_from_rotation_aok_casadi_n_in(void) { return 2; }
long long int jac_phototri_angles_from_rotation_aok_casadi_n_out(void) { return 1; }

const char *jac_phototri_angles_from_rotation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "M";
    case 1: return "out_angles";
    default: return 0;
  }
}

const char *jac_phototri_angles_from_rotation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_angles_M";
    default: return 0;
  }
}

const long long int *jac_phototri_angles_from_rotation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_angles_from_rotation_aok_casadi_sp_in0;
    case 1: return jac_phototri_angles_from_rotation_aok_casadi_sp_in1;
    default: return 0;
  }
}

const long long int *jac_phototri_angles_from_rotation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_angles_from_rotation_aok_casadi_sp_out0;
    default: return 0;
  }
}

int jac_phototri_angles_from_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_rotation_opk: Direction-cosine matrix M of a photo or model, omega-phi-kappa angles.
 *
 * omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-
 * handed. M maps camera (or model) coordinates to object coordinates: object = M @ camera.
 * Angles in radians. Row-major: M[3*i + j] is element (i, j). Eq 13 (M), docs/paper.md
 * 'Angles'.
 *
 * Inputs (const double *, row-major):
 *   angles[3]      [rad] (omega, phi, kappa)
 * Outputs (double *, row-major, all written):
 *   M[9]           9 values [1]: direction-cosine matrix, row-major
 *   M_D_angles[27] 9x3 Jacobian, row-major: [3*i + j] = d M[i] / d col j; 9x3: row 3*i + j is d M(i, j) / d(angles)
 * Operations: 4 add/sub, 21 mul, 6 sin/cos/atan
 */
void phototri_rotation_opk(const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles) {
  /* inputs */
  const double omega = angles[0];
  const double phi = angles[1];
  const double kappa = angles[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi));
  const double t2 = t0*t1;
  const double db1_dphi = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa));
  const double t6 = t1*t5;
  const double db2_dphi = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi));
  const double db3_dphi = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega));
  const double dc1_dphi = -t2*t9;
  const double dc2_dphi = t6*t9;
  const double dc3_dphi = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(M, t2, -t6);
  phototri_store2(M + 2, t3, t11);
  phototri_store2(M + 4, t14, t16);
  phototri_store2(M + 6, t12, t15);
  M[8] = t17;
  phototri_store2(M_D_angles, 0, -t4);
  phototri_store2(M_D_angles + 2, -t6, 0);
  phototri_store2(M_D_angles + 4, t8, -t2);
  phototri_store2(M_D_angles + 6, 0, t1);
  phototri_store2(M_D_angles + 8, 0, -t12);
  phototri_store2(M_D_angles + 10, db1_dphi, t14);
  phototri_store2(M_D_angles + 12, -t15, db2_dphi);
  phototri_store2(M_D_angles + 14, -t11, -t17);
  phototri_store2(M_D_angles + 16, db3_dphi, 0);
  phototri_store2(M_D_angles + 18, t11, dc1_dphi);
  phototri_store2(M_D_angles + 20, t15, t14);
  phototri_store2(M_D_angles + 22, dc2_dphi, -t12);
  phototri_store2(M_D_angles + 24, t16, dc3_dphi);
  M_D_angles[26] = 0;
#else
  M[0] = t2;
  M[1] = -t6;
  M[2] = t3;
  M[3] = t11;
  M[4] = t14;
  M[5] = t16;
  M[6] = t12;
  M[7] = t15;
  M[8] = t17;
  M_D_angles[0] = 0;
  M_D_angles[1] = -t4;
  M_D_angles[2] = -t6;
  M_D_angles[3] = 0;
  M_D_angles[4] = t8;
  M_D_angles[5] = -t2;
  M_D_angles[6] = 0;
  M_D_angles[7] = t1;
  M_D_angles[8] = 0;
  M_D_angles[9] = -t12;
  M_D_angles[10] = db1_dphi;
  M_D_angles[11] = t14;
  M_D_angles[12] = -t15;
  M_D_angles[13] = db2_dphi;
  M_D_angles[14] = -t11;
  M_D_angles[15] = -t17;
  M_D_angles[16] = db3_dphi;
  M_D_angles[17] = 0;
  M_D_angles[18] = t11;
  M_D_angles[19] = dc1_dphi;
  M_D_angles[20] = t15;
  M_D_angles[21] = t14;
  M_D_angles[22] = dc2_dphi;
  M_D_angles[23] = -t12;
  M_D_angles[24] = t16;
  M_D_angles[25] = dc3_dphi;
  M_D_angles[26] = 0;
#endif
}

void phototri_rotation_opk_rows(size_t n, const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles) {
  size_t i;
  for (i = 0; i < n; ++i) {
    phototri_rotation_opk(angles + i * 3, M + i * 9, M_D_angles + i * 27);
  }
}

static const long long int phototri_rotation_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_rotation_opk_casadi_sp_out0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};

int phototri_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double omega = arg[0] ? arg[0][0] : 0.0;
  const double phi = arg[0] ? arg[0][1] : 0.0;
  const double kappa = arg[0] ? arg[0][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi));
  const double a1 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa));
  const double a2 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega));
  const double t7 = t0*t6;
  const double b1 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2 = t0*t4 - t3*t8;
  const double b3 = -t1*t6;
  const double c1 = -t0*t3*t4 + t8;
  const double c2 = t3*t5 + t7;
  const double c3 = t1*t4;
  if (res[0]) {
    res[0][0] = a1;
    res[0][1] = a2;
    res[0][2] = t3;
    res[0][3] = b1;
    res[0][4] = b2;
    res[0][5] = b3;
    res[0][6] = c1;
    res[0][7] = c2;
    res[0][8] = c3;
  }
  return 0;
}

long long int phototri_rotation_opk_casadi_n_in(void) { return 1; }
long long int phototri_rotation_opk_casadi_n_out(void) { return 1; }

const char *phototri_rotation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "angles";
    default: return 0;
  }
}

const char *phototri_rotation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

const long long int *phototri_rotation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_rotation_opk_casadi_sp_in0;
    default: return 0;
  }
}

const long long int *phototri_rotation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_rotation_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_rotation_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_rotation_opk_casadi_sp_in1[4] = {9, 1, 0, 0};
static const long long int jac_phototri_rotation_opk_casadi_sp_out0[27] = {9, 3, 0, 6, 15, 21, 3, 4, 5, 6, 7, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8, 0, 1, 3, 4, 6, 7};

int jac_phototri_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double omega = arg[0] ? arg[0][0] : 0.0;
  const double phi = arg[0] ? arg[0][1] : 0.0;
  const double kappa = arg[0] ? arg[0][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi));
  const double t2 = t0*t1;
  const double db1_dphi = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa));
  const double t6 = t1*t5;
  const double db2_dphi = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi));
  const double db3_dphi = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega));
  const double dc1_dphi = -t2*t9;
  const double dc2_dphi = t6*t9;
  const double dc3_dphi = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  if (res[0]) {
    res[0][0] = -t12;
    res[0][1] = -t15;
    res[0][2] = -t17;
    res[0][3] = t11;
    res[0][4] = t14;
    res[0][5] = t16;
    res[0][6] = -t4;
    res[0][7] = t8;
    res[0][8] = t1;
    res[0][9] = db1_dphi;
    res[0][10] = db2_dphi;
    res[0][11] = db3_dphi;
    res[0][12] = dc1_dphi;
    res[0][13] = dc2_dphi;
    res[0][14] = dc3_dphi;
    res[0][15] = -t6;
    res[0][16] = -t2;
    res[0][17] = t14;
    res[0][18] = -t11;
    res[0][19] = t15;
    res[0][20] = -t12;
  }
  return 0;
}

long long int jac_phototri_rotation_opk_casadi_n_in(void) { return 2; }
long long int jac_phototri_rotation_opk_casadi_n_out(void) { return 1; }

const char *jac_phototri_rotation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "angles";
    case 1: return "out_M";
    default: return 0;
  }
}

const char *jac_phototri_rotation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_M_angles";
    default: return 0;
  }
}

const long long int *jac_phototri_rotation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_rotation_opk_casadi_sp_in0;
    case 1: return jac_phototri_rotation_opk_casadi_sp_in1;
    default: return 0;
  }
}

const long long int *jac_phototri_rotation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_rotation_opk_casadi_sp_out0;
    default: return 0;
  }
}

int jac_phototri_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_angles_from_rotation_opk: The omega-phi-kappa angles of a rotation matrix (inverse of rotation_opk).
 *
 * omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-
 * handed. M maps camera (or model) coordinates to object coordinates: object = M @ camera.
 * Angles in radians. Row-major: M[3*i + j] is element (i, j). The middle angle is asin of
 * one element, so it lies in [-pi/2, pi/2]; the others come from atan2 and lie in (-pi,
 * pi]. Undefined at gimbal lock (middle angle = +-pi/2).
 *
 * Inputs (const double *, row-major):
 *   M[9]           [1] rotation matrix, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 * Outputs (double *, row-major, all written):
 *   angles[3]      3 values [rad]: (omega, phi, kappa)
 * Operations: 3 sin/cos/atan
 */
void phototri_angles_from_rotation_opk(const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles) {
  /* inputs */
  const double a1 = M[0];
  const double a2 = M[1];
  const double a3 = M[2];
  const double b3 = M[5];
  const double c3 = M[8];
  /* intermediate terms */
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(angles, atan2(-b3, c3), asin(a3));
  angles[2] = atan2(-a2, a1);
#else
  angles[0] = atan2(-b3, c3);
  angles[1] = asin(a3);
  angles[2] = atan2(-a2, a1);
#endif
}

void phototri_angles_from_rotation_opk_rows(size_t n, const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles) {
  size_t i;
  for (i = 0; i < n; ++i) {
    phototri_angles_from_rotation_opk(M + i * 9, angles + i * 3);
  }
}

static const long long int phototri_angles_from_rotation_opk_casadi_sp_in0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_angles_from_rotation_opk_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_angles_from_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double a1 = arg[0] ? arg[0][0] : 0.0;
  const double a2 = arg[0] ? arg[0][1] : 0.0;
  const double a3 = arg[0] ? arg[0][2] : 0.0;
  const double b3 = arg[0] ? arg[0][5] : 0.0;
  const double c3 = arg[0] ? arg[0][8] : 0.0;
  if (res[0]) {
    res[0][0] = atan2(-b3, c3);
    res[0][1] = asin(a3);
    res[0][2] = atan2(-a2, a1);
  }
  return 0;
}

long long int phototri_angles_from_rotation_opk_casadi_n_in(void) { return 1; }
long long int phototri_angles_from_rotation_opk_casadi_n_out(void) { return 1; }

const char *phototri_angles_from_rotation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

const char *phototri_angles_from_rotation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "angles";
    default: return 0;
  }
}

const long long int *phototri_angles_from_rotation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_angles_from_rotation_opk_casadi_sp_in0;
    default: return 0;
  }
}

const long long int *phototri_angles_from_rotation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_angles_from_rotation_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_angles_from_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_angles_from_rotation_opk_casadi_sp_in0[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_angles_from_rotation_opk_casadi_sp_in1[4] = {3, 1, 0, 0};
static const long long int jac_phototri_angles_from_rotation_opk_casadi_sp_out0[17] = {3, 9, 0, 1, 2, 3, 3, 3, 4, 4, 4, 5, 2, 2, 1, 0, 0};

int jac_phototri_angles_from_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double a1 = arg[0] ? arg[0][0] : 0.0;
  const double a2 = arg[0] ? arg[0][1] : 0.0;
  const double a3 = arg[0] ? arg[0][2] : 0.0;
  const double b3 = arg[0] ? arg[0][5] : 0.0;
  const double c3 = arg[0] ? arg[0][8] : 0.0;
  const double t0 = (1.0/((b3*b3) + (c3*c3)));
  const double t1 = (1.0/((a1*a1) + (a2*a2)));
  if (res[0]) {
    res[0][0] = a2*t1;
    res[0][1] = -a1*t1;
    res[0][2] = (1.0/sqrt((1 - (a3*a3))));
    res[0][3] = -c3*t0;
    res[0][4] = b3*t0;
  }
  return 0;
}

long long int jac_phototri_angles_from_rotation_opk_casadi_n_in(void) { return 2; }
long long int jac_phototri_angles_from_rotation_opk_casadi_n_out(void) { return 1; }

const char *jac_phototri_angles_from_rotation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "M";
    case 1: return "out_angles";
    default: return 0;
  }
}

const char *jac_phototri_angles_from_rotation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_angles_M";
    default: return 0;
  }
}

const long long int *jac_phototri_angles_from_rotation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_angles_from_rotation_opk_casadi_sp_in0;
    case 1: return jac_phototri_angles_from_rotation_opk_casadi_sp_in1;
    default: return 0;
  }
}

const long long int *jac_phototri_angles_from_rotation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_angles_from_rotation_opk_casadi_sp_out0;
    default: return 0;
  }
}

int jac_phototri_angles_from_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

