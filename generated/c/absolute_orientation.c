/* generated from derive/absolute_orientation.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "absolute_orientation.h"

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
 * phototri_absolute_orientation_aok: Model coordinates of a ground point and B_i (eqs 19-20), alpha-omega-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]]. Ground frame right-handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 17 add/sub, 44 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  /* inputs */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double alpha_0 = angles[0];
  const double omega_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  const double XG = P_G[0];
  const double YG = P_G[1];
  const double ZG = P_G[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = a3_0*t_;
  const double dZ_dDY = -t_*t2;
  const double dZ_dDZ = c3_0*t_;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*a3_0 - DY*t2 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  const double dX_dalpha_0 = Ym*t2 + Zm*b2_0;
  const double dX_domega_0 = Zm*t4;
  const double dY_dalpha_0 = -Xm*t2 - Zm*b1_0;
  const double dY_domega_0 = Zm*t1;
  const double dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0;
  const double dZ_domega_0 = -Xm*t4 - Ym*t1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, Xm, Ym);
  T[2] = Zm;
  phototri_store2(B, -dX_dDX, -dX_dDY);
  phototri_store2(B + 2, -dX_dDZ, dX_dalpha_0);
  phototri_store2(B + 4, dX_domega_0, Ym);
  phototri_store2(B + 6, u1, dX_dDX);
  phototri_store2(B + 8, dX_dDY, dX_dDZ);
  phototri_store2(B + 10, -dY_dDX, -dY_dDY);
  phototri_store2(B + 12, -dY_dDZ, dY_dalpha_0);
  phototri_store2(B + 14, dY_domega_0, -Xm);
  phototri_store2(B + 16, u2, dY_dDX);
  phototri_store2(B + 18, dY_dDY, dY_dDZ);
  phototri_store2(B + 20, -dZ_dDX, -dZ_dDY);
  phototri_store2(B + 22, -dZ_dDZ, dZ_dalpha_0);
  phototri_store2(B + 24, dZ_domega_0, 0);
  phototri_store2(B + 26, u3, dZ_dDX);
  phototri_store2(B + 28, dZ_dDY, dZ_dDZ);
#else
  T[0] = Xm;
  T[1] = Ym;
  T[2] = Zm;
  B[0] = -dX_dDX;
  B[1] = -dX_dDY;
  B[2] = -dX_dDZ;
  B[3] = dX_dalpha_0;
  B[4] = dX_domega_0;
  B[5] = Ym;
  B[6] = u1;
  B[7] = dX_dDX;
  B[8] = dX_dDY;
  B[9] = dX_dDZ;
  B[10] = -dY_dDX;
  B[11] = -dY_dDY;
  B[12] = -dY_dDZ;
  B[13] = dY_dalpha_0;
  B[14] = dY_domega_0;
  B[15] = -Xm;
  B[16] = u2;
  B[17] = dY_dDX;
  B[18] = dY_dDY;
  B[19] = dY_dDZ;
  B[20] = -dZ_dDX;
  B[21] = -dZ_dDY;
  B[22] = -dZ_dDZ;
  B[23] = dZ_dalpha_0;
  B[24] = dZ_domega_0;
  B[25] = 0;
  B[26] = u3;
  B[27] = dZ_dDX;
  B[28] = dZ_dDY;
  B[29] = dZ_dDZ;
#endif
}

void phototri_absolute_orientation_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double alpha_0 = angles[0];
  const double omega_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = a3_0*t_;
  const double dZ_dDY = -t_*t2;
  const double dZ_dDZ = c3_0*t_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 56, 1);
    }
    const phototri_v2d XG = {P_G[3*i + 0], P_G[3*i + 3]};
    const phototri_v2d YG = {P_G[3*i + 1], P_G[3*i + 4]};
    const phototri_v2d ZG = {P_G[3*i + 2], P_G[3*i + 5]};
    const phototri_v2d DX = XG - XH;
    const phototri_v2d DY = YG - YH;
    const phototri_v2d DZ = ZG - ZH;
    const phototri_v2d u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
    const phototri_v2d u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
    const phototri_v2d u3 = DX*a3_0 - DY*t2 + DZ*c3_0;
    const phototri_v2d Xm = t_*u1;
    const phototri_v2d Ym = t_*u2;
    const phototri_v2d Zm = t_*u3;
    const phototri_v2d dX_dalpha_0 = Ym*t2 + Zm*b2_0;
    const phototri_v2d dX_domega_0 = Zm*t4;
    const phototri_v2d dY_dalpha_0 = -Xm*t2 - Zm*b1_0;
    const phototri_v2d dY_domega_0 = Zm*t1;
    const phototri_v2d dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0;
    const phototri_v2d dZ_domega_0 = -Xm*t4 - Ym*t1;
    const phototri_v2d o0 = Xm;
    const phototri_v2d o1 = Ym;
    const phototri_v2d o2 = Zm;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = dX_dalpha_0;
    const phototri_v2d o4 = dX_domega_0;
    const phototri_v2d o5 = Ym;
    const phototri_v2d o6 = u1;
    const phototri_v2d o7 = dY_dalpha_0;
    const phototri_v2d o8 = dY_domega_0;
    const phototri_v2d o9 = -Xm;
    const phototri_v2d o10 = u2;
    const phototri_v2d o11 = dZ_dalpha_0;
    const phototri_v2d o12 = dZ_domega_0;
    const phototri_v2d o13 = u3;
    phototri_store2(B + 30*i + 0, -dX_dDX, -dX_dDY);
    phototri_store2(B + 30*i + 2, -dX_dDZ, o3[0]);
    phototri_store2(B + 30*i + 4, o4[0], o5[0]);
    phototri_store2(B + 30*i + 6, o6[0], dX_dDX);
    phototri_store2(B + 30*i + 8, dX_dDY, dX_dDZ);
    phototri_store2(B + 30*i + 10, -dY_dDX, -dY_dDY);
    phototri_store2(B + 30*i + 12, -dY_dDZ, o7[0]);
    phototri_store2(B + 30*i + 14, o8[0], o9[0]);
    phototri_store2(B + 30*i + 16, o10[0], dY_dDX);
    phototri_store2(B + 30*i + 18, dY_dDY, dY_dDZ);
    phototri_store2(B + 30*i + 20, -dZ_dDX, -dZ_dDY);
    phototri_store2(B + 30*i + 22, -dZ_dDZ, o11[0]);
    phototri_store2(B + 30*i + 24, o12[0], 0);
    phototri_store2(B + 30*i + 26, o13[0], dZ_dDX);
    phototri_store2(B + 30*i + 28, dZ_dDY, dZ_dDZ);
    phototri_store2(B + 30*i + 30, -dX_dDX, -dX_dDY);
    phototri_store2(B + 30*i + 32, -dX_dDZ, o3[1]);
    phototri_store2(B + 30*i + 34, o4[1], o5[1]);
    phototri_store2(B + 30*i + 36, o6[1], dX_dDX);
    phototri_store2(B + 30*i + 38, dX_dDY, dX_dDZ);
    phototri_store2(B + 30*i + 40, -dY_dDX, -dY_dDY);
    phototri_store2(B + 30*i + 42, -dY_dDZ, o7[1]);
    phototri_store2(B + 30*i + 44, o8[1], o9[1]);
    phototri_store2(B + 30*i + 46, o10[1], dY_dDX);
    phototri_store2(B + 30*i + 48, dY_dDY, dY_dDZ);
    phototri_store2(B + 30*i + 50, -dZ_dDX, -dZ_dDY);
    phototri_store2(B + 30*i + 52, -dZ_dDZ, o11[1]);
    phototri_store2(B + 30*i + 54, o12[1], 0);
    phototri_store2(B + 30*i + 56, o13[1], dZ_dDX);
    phototri_store2(B + 30*i + 58, dZ_dDY, dZ_dDZ);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double XG = P_G[3*i + 0];
    const double YG = P_G[3*i + 1];
    const double ZG = P_G[3*i + 2];
    const double DX = XG - XH;
    const double DY = YG - YH;
    const double DZ = ZG - ZH;
    const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
    const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
    const double u3 = DX*a3_0 - DY*t2 + DZ*c3_0;
    const double Xm = t_*u1;
    const double Ym = t_*u2;
    const double Zm = t_*u3;
    const double dX_dalpha_0 = Ym*t2 + Zm*b2_0;
    const double dX_domega_0 = Zm*t4;
    const double dY_dalpha_0 = -Xm*t2 - Zm*b1_0;
    const double dY_domega_0 = Zm*t1;
    const double dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0;
    const double dZ_domega_0 = -Xm*t4 - Ym*t1;
    T[3*i + 0] = Xm;
    T[3*i + 1] = Ym;
    T[3*i + 2] = Zm;
    B[30*i + 0] = -dX_dDX;
    B[30*i + 1] = -dX_dDY;
    B[30*i + 2] = -dX_dDZ;
    B[30*i + 3] = dX_dalpha_0;
    B[30*i + 4] = dX_domega_0;
    B[30*i + 5] = Ym;
    B[30*i + 6] = u1;
    B[30*i + 7] = dX_dDX;
    B[30*i + 8] = dX_dDY;
    B[30*i + 9] = dX_dDZ;
    B[30*i + 10] = -dY_dDX;
    B[30*i + 11] = -dY_dDY;
    B[30*i + 12] = -dY_dDZ;
    B[30*i + 13] = dY_dalpha_0;
    B[30*i + 14] = dY_domega_0;
    B[30*i + 15] = -Xm;
    B[30*i + 16] = u2;
    B[30*i + 17] = dY_dDX;
    B[30*i + 18] = dY_dDY;
    B[30*i + 19] = dY_dDZ;
    B[30*i + 20] = -dZ_dDX;
    B[30*i + 21] = -dZ_dDY;
    B[30*i + 22] = -dZ_dDZ;
    B[30*i + 23] = dZ_dalpha_0;
    B[30*i + 24] = dZ_domega_0;
    B[30*i + 25] = 0;
    B[30*i + 26] = u3;
    B[30*i + 27] = dZ_dDX;
    B[30*i + 28] = dZ_dDY;
    B[30*i + 29] = dZ_dDZ;
  }
}

void phototri_absolute_orientation_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_absolute_orientation_aok_batch(c, P_H + s * 3, angles + s * 3, t + s * 1, P_G, T, B);
    P_G += c * 3;
    T += c * 3;
    B += c * 30;
  }
}

static const long long int phototri_absolute_orientation_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_aok_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int phototri_absolute_orientation_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_aok_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_absolute_orientation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double alpha_0 = arg[1] ? arg[1][0] : 0.0;
  const double omega_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double XG = arg[3] ? arg[3][0] : 0.0;
  const double YG = arg[3] ? arg[3][1] : 0.0;
  const double ZG = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*a3_0 - DY*t2 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  if (res[0]) {
    res[0][0] = Xm;
    res[0][1] = Ym;
    res[0][2] = Zm;
  }
  return 0;
}

long long int phototri_absolute_orientation_aok_casadi_n_in(void) { return 4; }
long long int phototri_absolute_orientation_aok_casadi_n_out(void) { return 1; }

const char *phototri_absolute_orientation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "P_G";
    default: return 0;
  }
}

const char *phototri_absolute_orientation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_absolute_orientation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_absolute_orientation_aok_casadi_sp_in0;
    case 1: return phototri_absolute_orientation_aok_casadi_sp_in1;
    case 2: return phototri_absolute_orientation_aok_casadi_sp_in2;
    case 3: return phototri_absolute_orientation_aok_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_absolute_orientation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_absolute_orientation_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_absolute_orientation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_in4[4] = {3, 1, 0, 0};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_out0[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_out1[14] = {3, 3, 0, 3, 6, 8, 0, 1, 2, 0, 1, 2, 0, 1};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_out2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_aok_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_absolute_orientation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double alpha_0 = arg[1] ? arg[1][0] : 0.0;
  const double omega_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double XG = arg[3] ? arg[3][0] : 0.0;
  const double YG = arg[3] ? arg[3][1] : 0.0;
  const double ZG = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = a3_0*t_;
  const double dZ_dDY = -t_*t2;
  const double dZ_dDZ = c3_0*t_;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*a3_0 - DY*t2 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  const double dX_dalpha_0 = Ym*t2 + Zm*b2_0;
  const double dX_domega_0 = Zm*t4;
  const double dY_dalpha_0 = -Xm*t2 - Zm*b1_0;
  const double dY_domega_0 = Zm*t1;
  const double dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0;
  const double dZ_domega_0 = -Xm*t4 - Ym*t1;
  if (res[0]) {
    res[0][0] = -dX_dDX;
    res[0][1] = -dY_dDX;
    res[0][2] = -dZ_dDX;
    res[0][3] = -dX_dDY;
    res[0][4] = -dY_dDY;
    res[0][5] = -dZ_dDY;
    res[0][6] = -dX_dDZ;
    res[0][7] = -dY_dDZ;
    res[0][8] = -dZ_dDZ;
  }
  if (res[1]) {
    res[1][0] = dX_dalpha_0;
    res[1][1] = dY_dalpha_0;
    res[1][2] = dZ_dalpha_0;
    res[1][3] = dX_domega_0;
    res[1][4] = dY_domega_0;
    res[1][5] = dZ_domega_0;
    res[1][6] = Ym;
    res[1][7] = -Xm;
  }
  if (res[2]) {
    res[2][0] = u1;
    res[2][1] = u2;
    res[2][2] = u3;
  }
  if (res[3]) {
    res[3][0] = dX_dDX;
    res[3][1] = dY_dDX;
    res[3][2] = dZ_dDX;
    res[3][3] = dX_dDY;
    res[3][4] = dY_dDY;
    res[3][5] = dZ_dDY;
    res[3][6] = dX_dDZ;
    res[3][7] = dY_dDZ;
    res[3][8] = dZ_dDZ;
  }
  return 0;
}

long long int jac_phototri_absolute_orientation_aok_casadi_n_in(void) { return 5; }
long long int jac_phototri_absolute_orientation_aok_casadi_n_out(void) { return 4; }

const char *jac_phototri_absolute_orientation_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "P_G";
    case 4: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_absolute_orientation_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_P_H";
    case 1: return "jac_T_angles";
    case 2: return "jac_T_t";
    case 3: return "jac_T_P_G";
    default: return 0;
  }
}

const long long int *jac_phototri_absolute_orientation_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_absolute_orientation_aok_casadi_sp_in0;
    case 1: return jac_phototri_absolute_orientation_aok_casadi_sp_in1;
    case 2: return jac_phototri_absolute_orientation_aok_casadi_sp_in2;
    case 3: return jac_phototri_absolute_orientation_aok_casadi_sp_in3;
    case 4: return jac_phototri_absolute_orientation_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_absolute_orientation_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_absolute_orientation_aok_casadi_sp_out0;
    case 1: return jac_phototri_absolute_orientation_aok_casadi_sp_out1;
    case 2: return jac_phototri_absolute_orientation_aok_casadi_sp_out2;
    case 3: return jac_phototri_absolute_orientation_aok_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_absolute_orientation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_ground_from_model_aok: Ground coordinates of a model point (eq 19 solved for P_G), alpha-omega-kappa angles.
 *
 * P_G = P_H + M0 T / t, the inverse of absolute_orientation_aok. Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   T[3]           [model units] model coordinates (X, Y, Z) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   P_G[3]         3 values [m]: ground coordinates (X_G, Y_G, Z_G)
 *   P_G_D_T[9]     3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
 * Operations: 13 add/sub, 34 mul, 1 div, 6 sin/cos/atan
 */
void phototri_ground_from_model_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  /* inputs */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double alpha_0 = angles[0];
  const double omega_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  const double Xm = T[0];
  const double Ym = T[1];
  const double Zm = T[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double t9 = (1.0/t_);
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(P_G, XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0), YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2));
  P_G[2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  phototri_store2(P_G_D_T, a1_0*t9, a2_0*t9);
  phototri_store2(P_G_D_T + 2, a3_0*t9, b1_0*t9);
  phototri_store2(P_G_D_T + 4, b2_0*t9, -t2*t9);
  phototri_store2(P_G_D_T + 6, c1_0*t9, c2_0*t9);
  P_G_D_T[8] = c3_0*t9;
#else
  P_G[0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0);
  P_G[1] = YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2);
  P_G[2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  P_G_D_T[0] = a1_0*t9;
  P_G_D_T[1] = a2_0*t9;
  P_G_D_T[2] = a3_0*t9;
  P_G_D_T[3] = b1_0*t9;
  P_G_D_T[4] = b2_0*t9;
  P_G_D_T[5] = -t2*t9;
  P_G_D_T[6] = c1_0*t9;
  P_G_D_T[7] = c2_0*t9;
  P_G_D_T[8] = c3_0*t9;
#endif
}

void phototri_ground_from_model_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double alpha_0 = angles[0];
  const double omega_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double t9 = (1.0/t_);
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(P_G + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d Xm = {T[3*i + 0], T[3*i + 3]};
    const phototri_v2d Ym = {T[3*i + 1], T[3*i + 4]};
    const phototri_v2d Zm = {T[3*i + 2], T[3*i + 5]};
    const phototri_v2d o0 = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0);
    const phototri_v2d o1 = YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2);
    const phototri_v2d o2 = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
    phototri_store2(P_G + 3*i + 0, o0[0], o1[0]);
    phototri_store2(P_G + 3*i + 2, o2[0], o0[1]);
    phototri_store2(P_G + 3*i + 4, o1[1], o2[1]);
    phototri_store2(P_G_D_T + 9*i + 0, a1_0*t9, a2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 2, a3_0*t9, b1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 4, b2_0*t9, -t2*t9);
    phototri_store2(P_G_D_T + 9*i + 6, c1_0*t9, c2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 8, c3_0*t9, a1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 10, a2_0*t9, a3_0*t9);
    phototri_store2(P_G_D_T + 9*i + 12, b1_0*t9, b2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 14, -t2*t9, c1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 16, c2_0*t9, c3_0*t9);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double Xm = T[3*i + 0];
    const double Ym = T[3*i + 1];
    const double Zm = T[3*i + 2];
    P_G[3*i + 0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0);
    P_G[3*i + 1] = YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2);
    P_G[3*i + 2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
    P_G_D_T[9*i + 0] = a1_0*t9;
    P_G_D_T[9*i + 1] = a2_0*t9;
    P_G_D_T[9*i + 2] = a3_0*t9;
    P_G_D_T[9*i + 3] = b1_0*t9;
    P_G_D_T[9*i + 4] = b2_0*t9;
    P_G_D_T[9*i + 5] = -t2*t9;
    P_G_D_T[9*i + 6] = c1_0*t9;
    P_G_D_T[9*i + 7] = c2_0*t9;
    P_G_D_T[9*i + 8] = c3_0*t9;
  }
}

void phototri_ground_from_model_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_ground_from_model_aok_batch(c, P_H + s * 3, angles + s * 3, t + s * 1, T, P_G, P_G_D_T);
    T += c * 3;
    P_G += c * 3;
    P_G_D_T += c * 9;
  }
}

static const long long int phototri_ground_from_model_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_aok_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int phototri_ground_from_model_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_aok_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_ground_from_model_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double alpha_0 = arg[1] ? arg[1][0] : 0.0;
  const double omega_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double Xm = arg[3] ? arg[3][0] : 0.0;
  const double Ym = arg[3] ? arg[3][1] : 0.0;
  const double Zm = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t5 = t3*t4;
  const double a1_0 = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_0 = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double a3_0 = -t3*t8;
  const double b1_0 = t4*t8;
  const double b2_0 = t1*t8;
  const double c1_0 = t2*t6 + t7;
  const double c2_0 = t0*t1*t2 - t5;
  const double c3_0 = t0*t8;
  const double t9 = (1.0/t_);
  if (res[0]) {
    res[0][0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0);
    res[0][1] = YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2);
    res[0][2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  }
  return 0;
}

long long int phototri_ground_from_model_aok_casadi_n_in(void) { return 4; }
long long int phototri_ground_from_model_aok_casadi_n_out(void) { return 1; }

const char *phototri_ground_from_model_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "T";
    default: return 0;
  }
}

const char *phototri_ground_from_model_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "P_G";
    default: return 0;
  }
}

const long long int *phototri_ground_from_model_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_ground_from_model_aok_casadi_sp_in0;
    case 1: return phototri_ground_from_model_aok_casadi_sp_in1;
    case 2: return phototri_ground_from_model_aok_casadi_sp_in2;
    case 3: return phototri_ground_from_model_aok_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_ground_from_model_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_ground_from_model_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_ground_from_model_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_ground_from_model_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_in4[4] = {3, 1, 0, 0};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_out0[9] = {3, 3, 0, 1, 2, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_out1[14] = {3, 3, 0, 2, 5, 8, 0, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_out2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_aok_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_ground_from_model_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double alpha_0 = arg[1] ? arg[1][0] : 0.0;
  const double omega_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double Xm = arg[3] ? arg[3][0] : 0.0;
  const double Ym = arg[3] ? arg[3][1] : 0.0;
  const double Zm = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_0));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha_0));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa_0));
  const double t5 = t3*t4;
  const double da1_0_domega_0 = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa_0));
  const double t8 = t1*t3;
  const double da2_0_domega_0 = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_0));
  const double da3_0_domega_0 = t2*t3;
  const double db1_0_domega_0 = -t2*t4;
  const double db2_0_domega_0 = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha_0));
  const double t9 = t0*t4;
  const double dc1_0_domega_0 = t12*t9;
  const double t14 = t0*t1;
  const double dc2_0_domega_0 = t12*t14;
  const double dc3_0_domega_0 = -t0*t2;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t21 = (1.0/t_);
  const double t25 = (1.0/(t_*t_));
  const double t22 = Xm*t21;
  const double t23 = Ym*t21;
  const double t24 = Zm*t21;
  if (res[0]) {
    res[0][0] = 1;
    res[0][1] = 1;
    res[0][2] = 1;
  }
  if (res[1]) {
    res[1][0] = -t10*t22 + t15*t23 - t17*t24;
    res[1][1] = t13*t23 + t16*t24 - t22*t6;
    res[1][2] = da1_0_domega_0*t22 + da2_0_domega_0*t23 + da3_0_domega_0*t24;
    res[1][3] = db1_0_domega_0*t22 + db2_0_domega_0*t23 - t12*t24;
    res[1][4] = dc1_0_domega_0*t22 + dc2_0_domega_0*t23 + dc3_0_domega_0*t24;
    res[1][5] = t13*t22 + t23*t6;
    res[1][6] = -t18*t23 + t19*t22;
    res[1][7] = -t10*t23 - t15*t22;
  }
  if (res[2]) {
    res[2][0] = -t25*(-Xm*t6 + Ym*t13 + Zm*t16);
    res[2][1] = -t25*(Xm*t18 + Ym*t19 - Zm*t2);
    res[2][2] = -t25*(Xm*t10 - Ym*t15 + Zm*t17);
  }
  if (res[3]) {
    res[3][0] = -t21*t6;
    res[3][1] = t18*t21;
    res[3][2] = t10*t21;
    res[3][3] = t13*t21;
    res[3][4] = t19*t21;
    res[3][5] = -t15*t21;
    res[3][6] = t16*t21;
    res[3][7] = -t2*t21;
    res[3][8] = t17*t21;
  }
  return 0;
}

long long int jac_phototri_ground_from_model_aok_casadi_n_in(void) { return 5; }
long long int jac_phototri_ground_from_model_aok_casadi_n_out(void) { return 4; }

const char *jac_phototri_ground_from_model_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "T";
    case 4: return "out_P_G";
    default: return 0;
  }
}

const char *jac_phototri_ground_from_model_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_P_G_P_H";
    case 1: return "jac_P_G_angles";
    case 2: return "jac_P_G_t";
    case 3: return "jac_P_G_T";
    default: return 0;
  }
}

const long long int *jac_phototri_ground_from_model_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_ground_from_model_aok_casadi_sp_in0;
    case 1: return jac_phototri_ground_from_model_aok_casadi_sp_in1;
    case 2: return jac_phototri_ground_from_model_aok_casadi_sp_in2;
    case 3: return jac_phototri_ground_from_model_aok_casadi_sp_in3;
    case 4: return jac_phototri_ground_from_model_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_ground_from_model_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_ground_from_model_aok_casadi_sp_out0;
    case 1: return jac_phototri_ground_from_model_aok_casadi_sp_out1;
    case 2: return jac_phototri_ground_from_model_aok_casadi_sp_out2;
    case 3: return jac_phototri_ground_from_model_aok_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_ground_from_model_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_absolute_orientation_opk: Model coordinates of a ground point and B_i (eqs 19-20), omega-phi-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed. Ground frame
 * right-handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (omega, phi, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 17 add/sub, 44 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  /* inputs */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double omega_0 = angles[0];
  const double phi_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  const double XG = P_G[0];
  const double YG = P_G[1];
  const double ZG = P_G[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = t_*t3;
  const double dZ_dDY = b3_0*t_;
  const double dZ_dDZ = c3_0*t_;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*t3 + DY*b3_0 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  const double dX_domega_0 = Ym*t3 - Zm*a2_0;
  const double dX_dphi_0 = -Zm*t0;
  const double dY_domega_0 = -Xm*t3 + Zm*a1_0;
  const double dY_dphi_0 = Zm*t2;
  const double dZ_domega_0 = Xm*a2_0 - Ym*a1_0;
  const double dZ_dphi_0 = Xm*t0 - Ym*t2;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, Xm, Ym);
  T[2] = Zm;
  phototri_store2(B, -dX_dDX, -dX_dDY);
  phototri_store2(B + 2, -dX_dDZ, dX_domega_0);
  phototri_store2(B + 4, dX_dphi_0, Ym);
  phototri_store2(B + 6, u1, dX_dDX);
  phototri_store2(B + 8, dX_dDY, dX_dDZ);
  phototri_store2(B + 10, -dY_dDX, -dY_dDY);
  phototri_store2(B + 12, -dY_dDZ, dY_domega_0);
  phototri_store2(B + 14, dY_dphi_0, -Xm);
  phototri_store2(B + 16, u2, dY_dDX);
  phototri_store2(B + 18, dY_dDY, dY_dDZ);
  phototri_store2(B + 20, -dZ_dDX, -dZ_dDY);
  phototri_store2(B + 22, -dZ_dDZ, dZ_domega_0);
  phototri_store2(B + 24, dZ_dphi_0, 0);
  phototri_store2(B + 26, u3, dZ_dDX);
  phototri_store2(B + 28, dZ_dDY, dZ_dDZ);
#else
  T[0] = Xm;
  T[1] = Ym;
  T[2] = Zm;
  B[0] = -dX_dDX;
  B[1] = -dX_dDY;
  B[2] = -dX_dDZ;
  B[3] = dX_domega_0;
  B[4] = dX_dphi_0;
  B[5] = Ym;
  B[6] = u1;
  B[7] = dX_dDX;
  B[8] = dX_dDY;
  B[9] = dX_dDZ;
  B[10] = -dY_dDX;
  B[11] = -dY_dDY;
  B[12] = -dY_dDZ;
  B[13] = dY_domega_0;
  B[14] = dY_dphi_0;
  B[15] = -Xm;
  B[16] = u2;
  B[17] = dY_dDX;
  B[18] = dY_dDY;
  B[19] = dY_dDZ;
  B[20] = -dZ_dDX;
  B[21] = -dZ_dDY;
  B[22] = -dZ_dDZ;
  B[23] = dZ_domega_0;
  B[24] = dZ_dphi_0;
  B[25] = 0;
  B[26] = u3;
  B[27] = dZ_dDX;
  B[28] = dZ_dDY;
  B[29] = dZ_dDZ;
#endif
}

void phototri_absolute_orientation_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double omega_0 = angles[0];
  const double phi_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = t_*t3;
  const double dZ_dDY = b3_0*t_;
  const double dZ_dDZ = c3_0*t_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(B + 30*(i + PHOTOTRI_AHEAD) + 56, 1);
    }
    const phototri_v2d XG = {P_G[3*i + 0], P_G[3*i + 3]};
    const phototri_v2d YG = {P_G[3*i + 1], P_G[3*i + 4]};
    const phototri_v2d ZG = {P_G[3*i + 2], P_G[3*i + 5]};
    const phototri_v2d DX = XG - XH;
    const phototri_v2d DY = YG - YH;
    const phototri_v2d DZ = ZG - ZH;
    const phototri_v2d u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
    const phototri_v2d u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
    const phototri_v2d u3 = DX*t3 + DY*b3_0 + DZ*c3_0;
    const phototri_v2d Xm = t_*u1;
    const phototri_v2d Ym = t_*u2;
    const phototri_v2d Zm = t_*u3;
    const phototri_v2d dX_domega_0 = Ym*t3 - Zm*a2_0;
    const phototri_v2d dX_dphi_0 = -Zm*t0;
    const phototri_v2d dY_domega_0 = -Xm*t3 + Zm*a1_0;
    const phototri_v2d dY_dphi_0 = Zm*t2;
    const phototri_v2d dZ_domega_0 = Xm*a2_0 - Ym*a1_0;
    const phototri_v2d dZ_dphi_0 = Xm*t0 - Ym*t2;
    const phototri_v2d o0 = Xm;
    const phototri_v2d o1 = Ym;
    const phototri_v2d o2 = Zm;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = dX_domega_0;
    const phototri_v2d o4 = dX_dphi_0;
    const phototri_v2d o5 = Ym;
    const phototri_v2d o6 = u1;
    const phototri_v2d o7 = dY_domega_0;
    const phototri_v2d o8 = dY_dphi_0;
    const phototri_v2d o9 = -Xm;
    const phototri_v2d o10 = u2;
    const phototri_v2d o11 = dZ_domega_0;
    const phototri_v2d o12 = dZ_dphi_0;
    const phototri_v2d o13 = u3;
    phototri_store2(B + 30*i + 0, -dX_dDX, -dX_dDY);
    phototri_store2(B + 30*i + 2, -dX_dDZ, o3[0]);
    phototri_store2(B + 30*i + 4, o4[0], o5[0]);
    phototri_store2(B + 30*i + 6, o6[0], dX_dDX);
    phototri_store2(B + 30*i + 8, dX_dDY, dX_dDZ);
    phototri_store2(B + 30*i + 10, -dY_dDX, -dY_dDY);
    phototri_store2(B + 30*i + 12, -dY_dDZ, o7[0]);
    phototri_store2(B + 30*i + 14, o8[0], o9[0]);
    phototri_store2(B + 30*i + 16, o10[0], dY_dDX);
    phototri_store2(B + 30*i + 18, dY_dDY, dY_dDZ);
    phototri_store2(B + 30*i + 20, -dZ_dDX, -dZ_dDY);
    phototri_store2(B + 30*i + 22, -dZ_dDZ, o11[0]);
    phototri_store2(B + 30*i + 24, o12[0], 0);
    phototri_store2(B + 30*i + 26, o13[0], dZ_dDX);
    phototri_store2(B + 30*i + 28, dZ_dDY, dZ_dDZ);
    phototri_store2(B + 30*i + 30, -dX_dDX, -dX_dDY);
    phototri_store2(B + 30*i + 32, -dX_dDZ, o3[1]);
    phototri_store2(B + 30*i + 34, o4[1], o5[1]);
    phototri_store2(B + 30*i + 36, o6[1], dX_dDX);
    phototri_store2(B + 30*i + 38, dX_dDY, dX_dDZ);
    phototri_store2(B + 30*i + 40, -dY_dDX, -dY_dDY);
    phototri_store2(B + 30*i + 42, -dY_dDZ, o7[1]);
    phototri_store2(B + 30*i + 44, o8[1], o9[1]);
    phototri_store2(B + 30*i + 46, o10[1], dY_dDX);
    phototri_store2(B + 30*i + 48, dY_dDY, dY_dDZ);
    phototri_store2(B + 30*i + 50, -dZ_dDX, -dZ_dDY);
    phototri_store2(B + 30*i + 52, -dZ_dDZ, o11[1]);
    phototri_store2(B + 30*i + 54, o12[1], 0);
    phototri_store2(B + 30*i + 56, o13[1], dZ_dDX);
    phototri_store2(B + 30*i + 58, dZ_dDY, dZ_dDZ);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double XG = P_G[3*i + 0];
    const double YG = P_G[3*i + 1];
    const double ZG = P_G[3*i + 2];
    const double DX = XG - XH;
    const double DY = YG - YH;
    const double DZ = ZG - ZH;
    const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
    const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
    const double u3 = DX*t3 + DY*b3_0 + DZ*c3_0;
    const double Xm = t_*u1;
    const double Ym = t_*u2;
    const double Zm = t_*u3;
    const double dX_domega_0 = Ym*t3 - Zm*a2_0;
    const double dX_dphi_0 = -Zm*t0;
    const double dY_domega_0 = -Xm*t3 + Zm*a1_0;
    const double dY_dphi_0 = Zm*t2;
    const double dZ_domega_0 = Xm*a2_0 - Ym*a1_0;
    const double dZ_dphi_0 = Xm*t0 - Ym*t2;
    T[3*i + 0] = Xm;
    T[3*i + 1] = Ym;
    T[3*i + 2] = Zm;
    B[30*i + 0] = -dX_dDX;
    B[30*i + 1] = -dX_dDY;
    B[30*i + 2] = -dX_dDZ;
    B[30*i + 3] = dX_domega_0;
    B[30*i + 4] = dX_dphi_0;
    B[30*i + 5] = Ym;
    B[30*i + 6] = u1;
    B[30*i + 7] = dX_dDX;
    B[30*i + 8] = dX_dDY;
    B[30*i + 9] = dX_dDZ;
    B[30*i + 10] = -dY_dDX;
    B[30*i + 11] = -dY_dDY;
    B[30*i + 12] = -dY_dDZ;
    B[30*i + 13] = dY_domega_0;
    B[30*i + 14] = dY_dphi_0;
    B[30*i + 15] = -Xm;
    B[30*i + 16] = u2;
    B[30*i + 17] = dY_dDX;
    B[30*i + 18] = dY_dDY;
    B[30*i + 19] = dY_dDZ;
    B[30*i + 20] = -dZ_dDX;
    B[30*i + 21] = -dZ_dDY;
    B[30*i + 22] = -dZ_dDZ;
    B[30*i + 23] = dZ_domega_0;
    B[30*i + 24] = dZ_dphi_0;
    B[30*i + 25] = 0;
    B[30*i + 26] = u3;
    B[30*i + 27] = dZ_dDX;
    B[30*i + 28] = dZ_dDY;
    B[30*i + 29] = dZ_dDZ;
  }
}

void phototri_absolute_orientation_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_absolute_orientation_opk_batch(c, P_H + s * 3, angles + s * 3, t + s * 1, P_G, T, B);
    P_G += c * 3;
    T += c * 3;
    B += c * 30;
  }
}

static const long long int phototri_absolute_orientation_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_opk_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int phototri_absolute_orientation_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_absolute_orientation_opk_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_absolute_orientation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double omega_0 = arg[1] ? arg[1][0] : 0.0;
  const double phi_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double XG = arg[3] ? arg[3][0] : 0.0;
  const double YG = arg[3] ? arg[3][1] : 0.0;
  const double ZG = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*t3 + DY*b3_0 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  if (res[0]) {
    res[0][0] = Xm;
    res[0][1] = Ym;
    res[0][2] = Zm;
  }
  return 0;
}

long long int phototri_absolute_orientation_opk_casadi_n_in(void) { return 4; }
long long int phototri_absolute_orientation_opk_casadi_n_out(void) { return 1; }

const char *phototri_absolute_orientation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "P_G";
    default: return 0;
  }
}

const char *phototri_absolute_orientation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_absolute_orientation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_absolute_orientation_opk_casadi_sp_in0;
    case 1: return phototri_absolute_orientation_opk_casadi_sp_in1;
    case 2: return phototri_absolute_orientation_opk_casadi_sp_in2;
    case 3: return phototri_absolute_orientation_opk_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_absolute_orientation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_absolute_orientation_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_absolute_orientation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_in4[4] = {3, 1, 0, 0};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_out0[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_out1[14] = {3, 3, 0, 3, 6, 8, 0, 1, 2, 0, 1, 2, 0, 1};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_out2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_absolute_orientation_opk_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_absolute_orientation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double omega_0 = arg[1] ? arg[1][0] : 0.0;
  const double phi_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double XG = arg[3] ? arg[3][0] : 0.0;
  const double YG = arg[3] ? arg[3][1] : 0.0;
  const double ZG = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double dX_dDX = a1_0*t_;
  const double dX_dDY = b1_0*t_;
  const double dX_dDZ = c1_0*t_;
  const double dY_dDX = a2_0*t_;
  const double dY_dDY = b2_0*t_;
  const double dY_dDZ = c2_0*t_;
  const double dZ_dDX = t_*t3;
  const double dZ_dDY = b3_0*t_;
  const double dZ_dDZ = c3_0*t_;
  const double DX = XG - XH;
  const double DY = YG - YH;
  const double DZ = ZG - ZH;
  const double u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0;
  const double u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0;
  const double u3 = DX*t3 + DY*b3_0 + DZ*c3_0;
  const double Xm = t_*u1;
  const double Ym = t_*u2;
  const double Zm = t_*u3;
  const double dX_domega_0 = Ym*t3 - Zm*a2_0;
  const double dX_dphi_0 = -Zm*t0;
  const double dY_domega_0 = -Xm*t3 + Zm*a1_0;
  const double dY_dphi_0 = Zm*t2;
  const double dZ_domega_0 = Xm*a2_0 - Ym*a1_0;
  const double dZ_dphi_0 = Xm*t0 - Ym*t2;
  if (res[0]) {
    res[0][0] = -dX_dDX;
    res[0][1] = -dY_dDX;
    res[0][2] = -dZ_dDX;
    res[0][3] = -dX_dDY;
    res[0][4] = -dY_dDY;
    res[0][5] = -dZ_dDY;
    res[0][6] = -dX_dDZ;
    res[0][7] = -dY_dDZ;
    res[0][8] = -dZ_dDZ;
  }
  if (res[1]) {
    res[1][0] = dX_domega_0;
    res[1][1] = dY_domega_0;
    res[1][2] = dZ_domega_0;
    res[1][3] = dX_dphi_0;
    res[1][4] = dY_dphi_0;
    res[1][5] = dZ_dphi_0;
    res[1][6] = Ym;
    res[1][7] = -Xm;
  }
  if (res[2]) {
    res[2][0] = u1;
    res[2][1] = u2;
    res[2][2] = u3;
  }
  if (res[3]) {
    res[3][0] = dX_dDX;
    res[3][1] = dY_dDX;
    res[3][2] = dZ_dDX;
    res[3][3] = dX_dDY;
    res[3][4] = dY_dDY;
    res[3][5] = dZ_dDY;
    res[3][6] = dX_dDZ;
    res[3][7] = dY_dDZ;
    res[3][8] = dZ_dDZ;
  }
  return 0;
}

long long int jac_phototri_absolute_orientation_opk_casadi_n_in(void) { return 5; }
long long int jac_phototri_absolute_orientation_opk_casadi_n_out(void) { return 4; }

const char *jac_phototri_absolute_orientation_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "P_G";
    case 4: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_absolute_orientation_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_P_H";
    case 1: return "jac_T_angles";
    case 2: return "jac_T_t";
    case 3: return "jac_T_P_G";
    default: return 0;
  }
}

const long long int *jac_phototri_absolute_orientation_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_absolute_orientation_opk_casadi_sp_in0;
    case 1: return jac_phototri_absolute_orientation_opk_casadi_sp_in1;
    case 2: return jac_phototri_absolute_orientation_opk_casadi_sp_in2;
    case 3: return jac_phototri_absolute_orientation_opk_casadi_sp_in3;
    case 4: return jac_phototri_absolute_orientation_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_absolute_orientation_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_absolute_orientation_opk_casadi_sp_out0;
    case 1: return jac_phototri_absolute_orientation_opk_casadi_sp_out1;
    case 2: return jac_phototri_absolute_orientation_opk_casadi_sp_out2;
    case 3: return jac_phototri_absolute_orientation_opk_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_absolute_orientation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_ground_from_model_opk: Ground coordinates of a model point (eq 19 solved for P_G), omega-phi-kappa angles.
 *
 * P_G = P_H + M0 T / t, the inverse of absolute_orientation_opk. Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (omega, phi, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   T[3]           [model units] model coordinates (X, Y, Z) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   P_G[3]         3 values [m]: ground coordinates (X_G, Y_G, Z_G)
 *   P_G_D_T[9]     3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
 * Operations: 13 add/sub, 34 mul, 1 div, 6 sin/cos/atan
 */
void phototri_ground_from_model_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  /* inputs */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double omega_0 = angles[0];
  const double phi_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  const double Xm = T[0];
  const double Ym = T[1];
  const double Zm = T[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double t9 = (1.0/t_);
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(P_G, XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3), YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0));
  P_G[2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  phototri_store2(P_G_D_T, a1_0*t9, a2_0*t9);
  phototri_store2(P_G_D_T + 2, t3*t9, b1_0*t9);
  phototri_store2(P_G_D_T + 4, b2_0*t9, b3_0*t9);
  phototri_store2(P_G_D_T + 6, c1_0*t9, c2_0*t9);
  P_G_D_T[8] = c3_0*t9;
#else
  P_G[0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3);
  P_G[1] = YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0);
  P_G[2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  P_G_D_T[0] = a1_0*t9;
  P_G_D_T[1] = a2_0*t9;
  P_G_D_T[2] = t3*t9;
  P_G_D_T[3] = b1_0*t9;
  P_G_D_T[4] = b2_0*t9;
  P_G_D_T[5] = b3_0*t9;
  P_G_D_T[6] = c1_0*t9;
  P_G_D_T[7] = c2_0*t9;
  P_G_D_T[8] = c3_0*t9;
#endif
}

void phototri_ground_from_model_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XH = P_H[0];
  const double YH = P_H[1];
  const double ZH = P_H[2];
  const double omega_0 = angles[0];
  const double phi_0 = angles[1];
  const double kappa_0 = angles[2];
  const double t_ = t[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double t9 = (1.0/t_);
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(P_G + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(P_G_D_T + 9*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d Xm = {T[3*i + 0], T[3*i + 3]};
    const phototri_v2d Ym = {T[3*i + 1], T[3*i + 4]};
    const phototri_v2d Zm = {T[3*i + 2], T[3*i + 5]};
    const phototri_v2d o0 = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3);
    const phototri_v2d o1 = YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0);
    const phototri_v2d o2 = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
    phototri_store2(P_G + 3*i + 0, o0[0], o1[0]);
    phototri_store2(P_G + 3*i + 2, o2[0], o0[1]);
    phototri_store2(P_G + 3*i + 4, o1[1], o2[1]);
    phototri_store2(P_G_D_T + 9*i + 0, a1_0*t9, a2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 2, t3*t9, b1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 4, b2_0*t9, b3_0*t9);
    phototri_store2(P_G_D_T + 9*i + 6, c1_0*t9, c2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 8, c3_0*t9, a1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 10, a2_0*t9, t3*t9);
    phototri_store2(P_G_D_T + 9*i + 12, b1_0*t9, b2_0*t9);
    phototri_store2(P_G_D_T + 9*i + 14, b3_0*t9, c1_0*t9);
    phototri_store2(P_G_D_T + 9*i + 16, c2_0*t9, c3_0*t9);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double Xm = T[3*i + 0];
    const double Ym = T[3*i + 1];
    const double Zm = T[3*i + 2];
    P_G[3*i + 0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3);
    P_G[3*i + 1] = YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0);
    P_G[3*i + 2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
    P_G_D_T[9*i + 0] = a1_0*t9;
    P_G_D_T[9*i + 1] = a2_0*t9;
    P_G_D_T[9*i + 2] = t3*t9;
    P_G_D_T[9*i + 3] = b1_0*t9;
    P_G_D_T[9*i + 4] = b2_0*t9;
    P_G_D_T[9*i + 5] = b3_0*t9;
    P_G_D_T[9*i + 6] = c1_0*t9;
    P_G_D_T[9*i + 7] = c2_0*t9;
    P_G_D_T[9*i + 8] = c3_0*t9;
  }
}

void phototri_ground_from_model_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_ground_from_model_opk_batch(c, P_H + s * 3, angles + s * 3, t + s * 1, T, P_G, P_G_D_T);
    T += c * 3;
    P_G += c * 3;
    P_G_D_T += c * 9;
  }
}

static const long long int phototri_ground_from_model_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_opk_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int phototri_ground_from_model_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_ground_from_model_opk_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_ground_from_model_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XH = arg[0] ? arg[0][0] : 0.0;
  const double YH = arg[0] ? arg[0][1] : 0.0;
  const double ZH = arg[0] ? arg[0][2] : 0.0;
  const double omega_0 = arg[1] ? arg[1][0] : 0.0;
  const double phi_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double Xm = arg[3] ? arg[3][0] : 0.0;
  const double Ym = arg[3] ? arg[3][1] : 0.0;
  const double Zm = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_0));
  const double a1_0 = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_0));
  const double a2_0 = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_0));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_0));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_0));
  const double t7 = t0*t6;
  const double b1_0 = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_0 = t0*t4 - t3*t8;
  const double b3_0 = -t1*t6;
  const double c1_0 = -t0*t3*t4 + t8;
  const double c2_0 = t3*t5 + t7;
  const double c3_0 = t1*t4;
  const double t9 = (1.0/t_);
  if (res[0]) {
    res[0][0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3);
    res[0][1] = YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0);
    res[0][2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0);
  }
  return 0;
}

long long int phototri_ground_from_model_opk_casadi_n_in(void) { return 4; }
long long int phototri_ground_from_model_opk_casadi_n_out(void) { return 1; }

const char *phototri_ground_from_model_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "T";
    default: return 0;
  }
}

const char *phototri_ground_from_model_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "P_G";
    default: return 0;
  }
}

const long long int *phototri_ground_from_model_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_ground_from_model_opk_casadi_sp_in0;
    case 1: return phototri_ground_from_model_opk_casadi_sp_in1;
    case 2: return phototri_ground_from_model_opk_casadi_sp_in2;
    case 3: return phototri_ground_from_model_opk_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_ground_from_model_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_ground_from_model_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_ground_from_model_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_ground_from_model_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_in2[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_in4[4] = {3, 1, 0, 0};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_out0[9] = {3, 3, 0, 1, 2, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_out1[14] = {3, 3, 0, 2, 5, 8, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_out2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_ground_from_model_opk_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_ground_from_model_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double omega_0 = arg[1] ? arg[1][0] : 0.0;
  const double phi_0 = arg[1] ? arg[1][1] : 0.0;
  const double kappa_0 = arg[1] ? arg[1][2] : 0.0;
  const double t_ = arg[2] ? arg[2][0] : 0.0;
  const double Xm = arg[3] ? arg[3][0] : 0.0;
  const double Ym = arg[3] ? arg[3][1] : 0.0;
  const double Zm = arg[3] ? arg[3][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_0, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_0, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_0, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_0));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_0));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_0));
  const double t2 = t0*t1;
  const double db1_0_dphi_0 = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_0));
  const double t6 = t1*t5;
  const double db2_0_dphi_0 = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_0));
  const double db3_0_dphi_0 = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_0));
  const double dc1_0_dphi_0 = -t2*t9;
  const double dc2_0_dphi_0 = t6*t9;
  const double dc3_0_dphi_0 = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  const double t18 = (1.0/t_);
  const double t22 = (1.0/(t_*t_));
  const double t19 = Xm*t18;
  const double t20 = Ym*t18;
  const double t21 = Zm*t18;
  if (res[0]) {
    res[0][0] = 1;
    res[0][1] = 1;
    res[0][2] = 1;
  }
  if (res[1]) {
    res[1][0] = -t12*t19 - t15*t20 - t17*t21;
    res[1][1] = t11*t19 + t14*t20 + t16*t21;
    res[1][2] = t1*t21 - t19*t4 + t20*t8;
    res[1][3] = db1_0_dphi_0*t19 + db2_0_dphi_0*t20 + db3_0_dphi_0*t21;
    res[1][4] = dc1_0_dphi_0*t19 + dc2_0_dphi_0*t20 + dc3_0_dphi_0*t21;
    res[1][5] = -t19*t6 - t2*t20;
    res[1][6] = -t11*t20 + t14*t19;
    res[1][7] = -t12*t20 + t15*t19;
  }
  if (res[2]) {
    res[2][0] = -t22*(Xm*t2 - Ym*t6 + Zm*t3);
    res[2][1] = -t22*(Xm*t11 + Ym*t14 + Zm*t16);
    res[2][2] = -t22*(Xm*t12 + Ym*t15 + Zm*t17);
  }
  if (res[3]) {
    res[3][0] = t18*t2;
    res[3][1] = t11*t18;
    res[3][2] = t12*t18;
    res[3][3] = -t18*t6;
    res[3][4] = t14*t18;
    res[3][5] = t15*t18;
    res[3][6] = t18*t3;
    res[3][7] = t16*t18;
    res[3][8] = t17*t18;
  }
  return 0;
}

long long int jac_phototri_ground_from_model_opk_casadi_n_in(void) { return 5; }
long long int jac_phototri_ground_from_model_opk_casadi_n_out(void) { return 4; }

const char *jac_phototri_ground_from_model_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_H";
    case 1: return "angles";
    case 2: return "t";
    case 3: return "T";
    case 4: return "out_P_G";
    default: return 0;
  }
}

const char *jac_phototri_ground_from_model_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_P_G_P_H";
    case 1: return "jac_P_G_angles";
    case 2: return "jac_P_G_t";
    case 3: return "jac_P_G_T";
    default: return 0;
  }
}

const long long int *jac_phototri_ground_from_model_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_ground_from_model_opk_casadi_sp_in0;
    case 1: return jac_phototri_ground_from_model_opk_casadi_sp_in1;
    case 2: return jac_phototri_ground_from_model_opk_casadi_sp_in2;
    case 3: return jac_phototri_ground_from_model_opk_casadi_sp_in3;
    case 4: return jac_phototri_ground_from_model_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_ground_from_model_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_ground_from_model_opk_casadi_sp_out0;
    case 1: return jac_phototri_ground_from_model_opk_casadi_sp_out1;
    case 2: return jac_phototri_ground_from_model_opk_casadi_sp_out2;
    case 3: return jac_phototri_ground_from_model_opk_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_ground_from_model_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

