/* generated from derive/collinearity.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "collinearity.h"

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
 * phototri_collinearity_aok: Image coordinates of a ground point and their partials, alpha-omega-kappa angles.
 *
 * x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   P_G[3]         [m] ground point (X_G, Y_G, Z_G) (per point)
 *   P_S[3]         [m] projection centre (X_S, Y_S, Z_S)
 *   angles[3]      [rad] photo's rotation (alpha, omega, kappa)
 *   interior[3]    [mm] interior orientation (f, x0, y0)
 * Outputs (double *, row-major, all written):
 *   xy[2]          2 values [mm]: image coordinates (x, y)
 *   xy_D_ground[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
 *   xy_D_exterior[12] 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
 *   xy_D_interior[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
 * Operations: 36 add/sub, 96 mul, 2 div, 6 sin/cos/atan
 */
void phototri_collinearity_aok(const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  /* inputs */
  const double XG = P_G[0];
  const double YG = P_G[1];
  const double ZG = P_G[2];
  const double XS = P_S[0];
  const double YS = P_S[1];
  const double ZS = P_S[2];
  const double alpha = angles[0];
  const double omega = angles[1];
  const double kappa = angles[2];
  const double f = interior[0];
  const double x0 = interior[1];
  const double y0_ = interior[2];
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
  const double t10 = t2*t9 + t8;
  const double t18 = t12*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = -DX*t6 + DY*t18 + DZ*t10;
  const double du_dalpha = -DX*t10 - DZ*t6;
  const double du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega;
  const double du_dkappa = DX*t13 + DY*t19 - DZ*t15;
  const double dv_dalpha = DX*t15 + DZ*t13;
  const double dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega;
  const double dv_dkappa = DX*t6 - DY*t18 - DZ*t10;
  const double w_ = DX*t16 - DY*t2 + DZ*t17;
  const double dw_dalpha = -DX*t17 + DZ*t16;
  const double dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega;
  const double t21 = (1.0/w_);
  const double t22 = t21*u;
  const double t23 = du_dkappa*t21;
  const double t24 = f*t21;
  const double t25 = (1.0/(w_*w_));
  const double t26 = -f*t16*t25*u - t24*t6;
  const double t27 = f*t2*t25*u + t18*t24;
  const double t28 = -f*t17*t25*u + t10*t24;
  const double t29 = -du_dkappa*f*t16*t25 + t13*t24;
  const double t30 = du_dkappa*f*t2*t25 + t19*t24;
  const double t31 = -du_dkappa*f*t17*t25 - t15*t24;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(xy, -f*t22 + x0, -f*t23 + y0_);
  phototri_store2(xy_D_ground, -t26, -t27);
  phototri_store2(xy_D_ground + 2, -t28, -t29);
  phototri_store2(xy_D_ground + 4, -t30, -t31);
  phototri_store2(xy_D_exterior, t26, t27);
  phototri_store2(xy_D_exterior + 2, t28, -du_dalpha*t24 + dw_dalpha*f*t25*u);
  phototri_store2(xy_D_exterior + 4, -du_domega*t24 + dw_domega*f*t25*u, -du_dkappa*t24);
  phototri_store2(xy_D_exterior + 6, t29, t30);
  phototri_store2(xy_D_exterior + 8, t31, du_dkappa*dw_dalpha*f*t25 - dv_dalpha*t24);
  phototri_store2(xy_D_exterior + 10, du_dkappa*dw_domega*f*t25 - dv_domega*t24, -dv_dkappa*t24);
  phototri_store2(xy_D_interior, -t22, 1);
  phototri_store2(xy_D_interior + 2, 0, -t23);
  phototri_store2(xy_D_interior + 4, 0, 1);
#else
  xy[0] = -f*t22 + x0;
  xy[1] = -f*t23 + y0_;
  xy_D_ground[0] = -t26;
  xy_D_ground[1] = -t27;
  xy_D_ground[2] = -t28;
  xy_D_ground[3] = -t29;
  xy_D_ground[4] = -t30;
  xy_D_ground[5] = -t31;
  xy_D_exterior[0] = t26;
  xy_D_exterior[1] = t27;
  xy_D_exterior[2] = t28;
  xy_D_exterior[3] = -du_dalpha*t24 + dw_dalpha*f*t25*u;
  xy_D_exterior[4] = -du_domega*t24 + dw_domega*f*t25*u;
  xy_D_exterior[5] = -du_dkappa*t24;
  xy_D_exterior[6] = t29;
  xy_D_exterior[7] = t30;
  xy_D_exterior[8] = t31;
  xy_D_exterior[9] = du_dkappa*dw_dalpha*f*t25 - dv_dalpha*t24;
  xy_D_exterior[10] = du_dkappa*dw_domega*f*t25 - dv_domega*t24;
  xy_D_exterior[11] = -dv_dkappa*t24;
  xy_D_interior[0] = -t22;
  xy_D_interior[1] = 1;
  xy_D_interior[2] = 0;
  xy_D_interior[3] = -t23;
  xy_D_interior[4] = 0;
  xy_D_interior[5] = 1;
#endif
}

void phototri_collinearity_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XS = P_S[0];
  const double YS = P_S[1];
  const double ZS = P_S[2];
  const double alpha = angles[0];
  const double omega = angles[1];
  const double kappa = angles[2];
  const double f = interior[0];
  const double x0 = interior[1];
  const double y0_ = interior[2];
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
  const double t10 = t2*t9 + t8;
  const double t18 = t12*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double h0 = f*t16;
  const double h1 = f*t2;
  const double h2 = f*t17;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(xy + 2*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_ground + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_ground + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(xy_D_interior + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_interior + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
    }
    const phototri_v2d XG = {P_G[3*i + 0], P_G[3*i + 3]};
    const phototri_v2d YG = {P_G[3*i + 1], P_G[3*i + 4]};
    const phototri_v2d ZG = {P_G[3*i + 2], P_G[3*i + 5]};
    const phototri_v2d DX = XG - XS;
    const phototri_v2d DY = YG - YS;
    const phototri_v2d DZ = ZG - ZS;
    const phototri_v2d u = -DX*t6 + DY*t18 + DZ*t10;
    const phototri_v2d du_dalpha = -DX*t10 - DZ*t6;
    const phototri_v2d du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega;
    const phototri_v2d du_dkappa = DX*t13 + DY*t19 - DZ*t15;
    const phototri_v2d dv_dalpha = DX*t15 + DZ*t13;
    const phototri_v2d dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega;
    const phototri_v2d dv_dkappa = DX*t6 - DY*t18 - DZ*t10;
    const phototri_v2d w_ = DX*t16 - DY*t2 + DZ*t17;
    const phototri_v2d dw_dalpha = -DX*t17 + DZ*t16;
    const phototri_v2d dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega;
    const phototri_v2d t21 = (1.0/w_);
    const phototri_v2d t22 = t21*u;
    const phototri_v2d t23 = du_dkappa*t21;
    const phototri_v2d t24 = f*t21;
    const phototri_v2d t25 = (1.0/(w_*w_));
    const phototri_v2d t26 = -h0*t25*u - t24*t6;
    const phototri_v2d t27 = h1*t25*u + t18*t24;
    const phototri_v2d t28 = -h2*t25*u + t10*t24;
    const phototri_v2d t29 = -du_dkappa*h0*t25 + t13*t24;
    const phototri_v2d t30 = du_dkappa*h1*t25 + t19*t24;
    const phototri_v2d t31 = -du_dkappa*h2*t25 - t15*t24;
    const phototri_v2d o0 = -f*t22 + x0;
    const phototri_v2d o1 = -f*t23 + y0_;
    phototri_store2(xy + 2*i + 0, o0[0], o1[0]);
    phototri_store2(xy + 2*i + 2, o0[1], o1[1]);
    const phototri_v2d o2 = -t26;
    const phototri_v2d o3 = -t27;
    const phototri_v2d o4 = -t28;
    const phototri_v2d o5 = -t29;
    const phototri_v2d o6 = -t30;
    const phototri_v2d o7 = -t31;
    phototri_store2(xy_D_ground + 6*i + 0, o2[0], o3[0]);
    phototri_store2(xy_D_ground + 6*i + 2, o4[0], o5[0]);
    phototri_store2(xy_D_ground + 6*i + 4, o6[0], o7[0]);
    phototri_store2(xy_D_ground + 6*i + 6, o2[1], o3[1]);
    phototri_store2(xy_D_ground + 6*i + 8, o4[1], o5[1]);
    phototri_store2(xy_D_ground + 6*i + 10, o6[1], o7[1]);
    const phototri_v2d o8 = t26;
    const phototri_v2d o9 = t27;
    const phototri_v2d o10 = t28;
    const phototri_v2d o11 = -du_dalpha*t24 + dw_dalpha*f*t25*u;
    const phototri_v2d o12 = -du_domega*t24 + dw_domega*f*t25*u;
    const phototri_v2d o13 = -du_dkappa*t24;
    const phototri_v2d o14 = t29;
    const phototri_v2d o15 = t30;
    const phototri_v2d o16 = t31;
    const phototri_v2d o17 = du_dkappa*dw_dalpha*f*t25 - dv_dalpha*t24;
    const phototri_v2d o18 = du_dkappa*dw_domega*f*t25 - dv_domega*t24;
    const phototri_v2d o19 = -dv_dkappa*t24;
    phototri_store2(xy_D_exterior + 12*i + 0, o8[0], o9[0]);
    phototri_store2(xy_D_exterior + 12*i + 2, o10[0], o11[0]);
    phototri_store2(xy_D_exterior + 12*i + 4, o12[0], o13[0]);
    phototri_store2(xy_D_exterior + 12*i + 6, o14[0], o15[0]);
    phototri_store2(xy_D_exterior + 12*i + 8, o16[0], o17[0]);
    phototri_store2(xy_D_exterior + 12*i + 10, o18[0], o19[0]);
    phototri_store2(xy_D_exterior + 12*i + 12, o8[1], o9[1]);
    phototri_store2(xy_D_exterior + 12*i + 14, o10[1], o11[1]);
    phototri_store2(xy_D_exterior + 12*i + 16, o12[1], o13[1]);
    phototri_store2(xy_D_exterior + 12*i + 18, o14[1], o15[1]);
    phototri_store2(xy_D_exterior + 12*i + 20, o16[1], o17[1]);
    phototri_store2(xy_D_exterior + 12*i + 22, o18[1], o19[1]);
    const phototri_v2d o20 = -t22;
    const phototri_v2d o21 = -t23;
    phototri_store2(xy_D_interior + 6*i + 0, o20[0], 1);
    phototri_store2(xy_D_interior + 6*i + 2, 0, o21[0]);
    phototri_store2(xy_D_interior + 6*i + 4, 0, 1);
    phototri_store2(xy_D_interior + 6*i + 6, o20[1], 1);
    phototri_store2(xy_D_interior + 6*i + 8, 0, o21[1]);
    phototri_store2(xy_D_interior + 6*i + 10, 0, 1);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double XG = P_G[3*i + 0];
    const double YG = P_G[3*i + 1];
    const double ZG = P_G[3*i + 2];
    const double DX = XG - XS;
    const double DY = YG - YS;
    const double DZ = ZG - ZS;
    const double u = -DX*t6 + DY*t18 + DZ*t10;
    const double du_dalpha = -DX*t10 - DZ*t6;
    const double du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega;
    const double du_dkappa = DX*t13 + DY*t19 - DZ*t15;
    const double dv_dalpha = DX*t15 + DZ*t13;
    const double dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega;
    const double dv_dkappa = DX*t6 - DY*t18 - DZ*t10;
    const double w_ = DX*t16 - DY*t2 + DZ*t17;
    const double dw_dalpha = -DX*t17 + DZ*t16;
    const double dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega;
    const double t21 = (1.0/w_);
    const double t22 = t21*u;
    const double t23 = du_dkappa*t21;
    const double t24 = f*t21;
    const double t25 = (1.0/(w_*w_));
    const double t26 = -h0*t25*u - t24*t6;
    const double t27 = h1*t25*u + t18*t24;
    const double t28 = -h2*t25*u + t10*t24;
    const double t29 = -du_dkappa*h0*t25 + t13*t24;
    const double t30 = du_dkappa*h1*t25 + t19*t24;
    const double t31 = -du_dkappa*h2*t25 - t15*t24;
    xy[2*i + 0] = -f*t22 + x0;
    xy[2*i + 1] = -f*t23 + y0_;
    xy_D_ground[6*i + 0] = -t26;
    xy_D_ground[6*i + 1] = -t27;
    xy_D_ground[6*i + 2] = -t28;
    xy_D_ground[6*i + 3] = -t29;
    xy_D_ground[6*i + 4] = -t30;
    xy_D_ground[6*i + 5] = -t31;
    xy_D_exterior[12*i + 0] = t26;
    xy_D_exterior[12*i + 1] = t27;
    xy_D_exterior[12*i + 2] = t28;
    xy_D_exterior[12*i + 3] = -du_dalpha*t24 + dw_dalpha*f*t25*u;
    xy_D_exterior[12*i + 4] = -du_domega*t24 + dw_domega*f*t25*u;
    xy_D_exterior[12*i + 5] = -du_dkappa*t24;
    xy_D_exterior[12*i + 6] = t29;
    xy_D_exterior[12*i + 7] = t30;
    xy_D_exterior[12*i + 8] = t31;
    xy_D_exterior[12*i + 9] = du_dkappa*dw_dalpha*f*t25 - dv_dalpha*t24;
    xy_D_exterior[12*i + 10] = du_dkappa*dw_domega*f*t25 - dv_domega*t24;
    xy_D_exterior[12*i + 11] = -dv_dkappa*t24;
    xy_D_interior[6*i + 0] = -t22;
    xy_D_interior[6*i + 1] = 1;
    xy_D_interior[6*i + 2] = 0;
    xy_D_interior[6*i + 3] = -t23;
    xy_D_interior[6*i + 4] = 0;
    xy_D_interior[6*i + 5] = 1;
  }
}

void phototri_collinearity_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_collinearity_aok_batch(c, P_G, P_S + s * 3, angles + s * 3, interior + s * 3, xy, xy_D_ground, xy_D_exterior, xy_D_interior);
    P_G += c * 3;
    xy += c * 2;
    xy_D_ground += c * 6;
    xy_D_exterior += c * 12;
    xy_D_interior += c * 6;
  }
}

static const long long int phototri_collinearity_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_aok_casadi_sp_out0[6] = {2, 1, 0, 2, 0, 1};

int phototri_collinearity_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XG = arg[0] ? arg[0][0] : 0.0;
  const double YG = arg[0] ? arg[0][1] : 0.0;
  const double ZG = arg[0] ? arg[0][2] : 0.0;
  const double XS = arg[1] ? arg[1][0] : 0.0;
  const double YS = arg[1] ? arg[1][1] : 0.0;
  const double ZS = arg[1] ? arg[1][2] : 0.0;
  const double alpha = arg[2] ? arg[2][0] : 0.0;
  const double omega = arg[2] ? arg[2][1] : 0.0;
  const double kappa = arg[2] ? arg[2][2] : 0.0;
  const double f = arg[3] ? arg[3][0] : 0.0;
  const double x0 = arg[3] ? arg[3][1] : 0.0;
  const double y0_ = arg[3] ? arg[3][2] : 0.0;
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
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = DX*a1 + DY*b1 + DZ*c1;
  const double v = DX*a2 + DY*b2 + DZ*c2;
  const double w_ = DX*a3 - DY*t2 + DZ*c3;
  const double t9 = f/w_;
  if (res[0]) {
    res[0][0] = -t9*u + x0;
    res[0][1] = -t9*v + y0_;
  }
  return 0;
}

long long int phototri_collinearity_aok_casadi_n_in(void) { return 4; }
long long int phototri_collinearity_aok_casadi_n_out(void) { return 1; }

const char *phototri_collinearity_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_G";
    case 1: return "P_S";
    case 2: return "angles";
    case 3: return "interior";
    default: return 0;
  }
}

const char *phototri_collinearity_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "xy";
    default: return 0;
  }
}

const long long int *phototri_collinearity_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_collinearity_aok_casadi_sp_in0;
    case 1: return phototri_collinearity_aok_casadi_sp_in1;
    case 2: return phototri_collinearity_aok_casadi_sp_in2;
    case 3: return phototri_collinearity_aok_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_collinearity_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_collinearity_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_collinearity_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_collinearity_aok_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_aok_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_aok_casadi_sp_in4[4] = {2, 1, 0, 0};
static const long long int jac_phototri_collinearity_aok_casadi_sp_out0[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_aok_casadi_sp_out1[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_aok_casadi_sp_out2[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_aok_casadi_sp_out3[10] = {2, 3, 0, 2, 3, 4, 0, 1, 0, 1};

int jac_phototri_collinearity_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XG = arg[0] ? arg[0][0] : 0.0;
  const double YG = arg[0] ? arg[0][1] : 0.0;
  const double ZG = arg[0] ? arg[0][2] : 0.0;
  const double XS = arg[1] ? arg[1][0] : 0.0;
  const double YS = arg[1] ? arg[1][1] : 0.0;
  const double ZS = arg[1] ? arg[1][2] : 0.0;
  const double alpha = arg[2] ? arg[2][0] : 0.0;
  const double omega = arg[2] ? arg[2][1] : 0.0;
  const double kappa = arg[2] ? arg[2][2] : 0.0;
  const double f = arg[3] ? arg[3][0] : 0.0;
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
  const double t10 = t2*t9 + t8;
  const double t18 = t12*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t13 = -t2*t8 - t9;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t16 = -t12*t3;
  const double t17 = t0*t12;
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = -DX*t6 + DY*t18 + DZ*t10;
  const double du_dalpha = -DX*t10 - DZ*t6;
  const double du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega;
  const double du_dkappa = DX*t13 + DY*t19 - DZ*t15;
  const double dv_dalpha = DX*t15 + DZ*t13;
  const double dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega;
  const double dv_dkappa = DX*t6 - DY*t18 - DZ*t10;
  const double w_ = DX*t16 - DY*t2 + DZ*t17;
  const double dw_dalpha = -DX*t17 + DZ*t16;
  const double dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega;
  const double t21 = (1.0/w_);
  const double t22 = f*t21;
  const double t23 = (1.0/(w_*w_));
  const double t24 = -f*t16*t23*u - t22*t6;
  const double t25 = f*t2*t23*u + t18*t22;
  const double t26 = -f*t17*t23*u + t10*t22;
  const double t27 = -du_dkappa*f*t16*t23 + t13*t22;
  const double t28 = du_dkappa*f*t2*t23 + t19*t22;
  const double t29 = -du_dkappa*f*t17*t23 - t15*t22;
  if (res[0]) {
    res[0][0] = -t24;
    res[0][1] = -t27;
    res[0][2] = -t25;
    res[0][3] = -t28;
    res[0][4] = -t26;
    res[0][5] = -t29;
  }
  if (res[1]) {
    res[1][0] = t24;
    res[1][1] = t27;
    res[1][2] = t25;
    res[1][3] = t28;
    res[1][4] = t26;
    res[1][5] = t29;
  }
  if (res[2]) {
    res[2][0] = -du_dalpha*t22 + dw_dalpha*f*t23*u;
    res[2][1] = du_dkappa*dw_dalpha*f*t23 - dv_dalpha*t22;
    res[2][2] = -du_domega*t22 + dw_domega*f*t23*u;
    res[2][3] = du_dkappa*dw_domega*f*t23 - dv_domega*t22;
    res[2][4] = -du_dkappa*t22;
    res[2][5] = -dv_dkappa*t22;
  }
  if (res[3]) {
    res[3][0] = -t21*u;
    res[3][1] = -du_dkappa*t21;
    res[3][2] = 1;
    res[3][3] = 1;
  }
  return 0;
}

long long int jac_phototri_collinearity_aok_casadi_n_in(void) { return 5; }
long long int jac_phototri_collinearity_aok_casadi_n_out(void) { return 4; }

const char *jac_phototri_collinearity_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_G";
    case 1: return "P_S";
    case 2: return "angles";
    case 3: return "interior";
    case 4: return "out_xy";
    default: return 0;
  }
}

const char *jac_phototri_collinearity_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_xy_P_G";
    case 1: return "jac_xy_P_S";
    case 2: return "jac_xy_angles";
    case 3: return "jac_xy_interior";
    default: return 0;
  }
}

const long long int *jac_phototri_collinearity_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_collinearity_aok_casadi_sp_in0;
    case 1: return jac_phototri_collinearity_aok_casadi_sp_in1;
    case 2: return jac_phototri_collinearity_aok_casadi_sp_in2;
    case 3: return jac_phototri_collinearity_aok_casadi_sp_in3;
    case 4: return jac_phototri_collinearity_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_collinearity_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_collinearity_aok_casadi_sp_out0;
    case 1: return jac_phototri_collinearity_aok_casadi_sp_out1;
    case 2: return jac_phototri_collinearity_aok_casadi_sp_out2;
    case 3: return jac_phototri_collinearity_aok_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_collinearity_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_collinearity_opk: Image coordinates of a ground point and their partials, omega-phi-kappa angles.
 *
 * x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   P_G[3]         [m] ground point (X_G, Y_G, Z_G) (per point)
 *   P_S[3]         [m] projection centre (X_S, Y_S, Z_S)
 *   angles[3]      [rad] photo's rotation (omega, phi, kappa)
 *   interior[3]    [mm] interior orientation (f, x0, y0)
 * Outputs (double *, row-major, all written):
 *   xy[2]          2 values [mm]: image coordinates (x, y)
 *   xy_D_ground[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
 *   xy_D_exterior[12] 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
 *   xy_D_interior[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
 * Operations: 36 add/sub, 96 mul, 2 div, 6 sin/cos/atan
 */
void phototri_collinearity_opk(const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  /* inputs */
  const double XG = P_G[0];
  const double YG = P_G[1];
  const double ZG = P_G[2];
  const double XS = P_S[0];
  const double YS = P_S[1];
  const double ZS = P_S[2];
  const double omega = angles[0];
  const double phi = angles[1];
  const double kappa = angles[2];
  const double f = interior[0];
  const double x0 = interior[1];
  const double y0_ = interior[2];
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
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = DX*t2 + DY*t11 + DZ*t12;
  const double du_domega = -DY*t12 + DZ*t11;
  const double du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi;
  const double du_dkappa = -DX*t6 + DY*t14 + DZ*t15;
  const double dv_domega = -DY*t15 + DZ*t14;
  const double dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi;
  const double dv_dkappa = -DX*t2 - DY*t11 - DZ*t12;
  const double w_ = DX*t3 + DY*t16 + DZ*t17;
  const double dw_domega = -DY*t17 + DZ*t16;
  const double dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi;
  const double t18 = (1.0/w_);
  const double t19 = t18*u;
  const double t20 = du_dkappa*t18;
  const double t21 = f*t18;
  const double t22 = (1.0/(w_*w_));
  const double t23 = -f*t22*t3*u + t2*t21;
  const double t24 = -f*t16*t22*u + t11*t21;
  const double t25 = -f*t17*t22*u + t12*t21;
  const double t26 = -du_dkappa*f*t22*t3 - t21*t6;
  const double t27 = -du_dkappa*f*t16*t22 + t14*t21;
  const double t28 = -du_dkappa*f*t17*t22 + t15*t21;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(xy, -f*t19 + x0, -f*t20 + y0_);
  phototri_store2(xy_D_ground, -t23, -t24);
  phototri_store2(xy_D_ground + 2, -t25, -t26);
  phototri_store2(xy_D_ground + 4, -t27, -t28);
  phototri_store2(xy_D_exterior, t23, t24);
  phototri_store2(xy_D_exterior + 2, t25, -du_domega*t21 + dw_domega*f*t22*u);
  phototri_store2(xy_D_exterior + 4, -du_dphi*t21 + dw_dphi*f*t22*u, -du_dkappa*t21);
  phototri_store2(xy_D_exterior + 6, t26, t27);
  phototri_store2(xy_D_exterior + 8, t28, du_dkappa*dw_domega*f*t22 - dv_domega*t21);
  phototri_store2(xy_D_exterior + 10, du_dkappa*dw_dphi*f*t22 - dv_dphi*t21, -dv_dkappa*t21);
  phototri_store2(xy_D_interior, -t19, 1);
  phototri_store2(xy_D_interior + 2, 0, -t20);
  phototri_store2(xy_D_interior + 4, 0, 1);
#else
  xy[0] = -f*t19 + x0;
  xy[1] = -f*t20 + y0_;
  xy_D_ground[0] = -t23;
  xy_D_ground[1] = -t24;
  xy_D_ground[2] = -t25;
  xy_D_ground[3] = -t26;
  xy_D_ground[4] = -t27;
  xy_D_ground[5] = -t28;
  xy_D_exterior[0] = t23;
  xy_D_exterior[1] = t24;
  xy_D_exterior[2] = t25;
  xy_D_exterior[3] = -du_domega*t21 + dw_domega*f*t22*u;
  xy_D_exterior[4] = -du_dphi*t21 + dw_dphi*f*t22*u;
  xy_D_exterior[5] = -du_dkappa*t21;
  xy_D_exterior[6] = t26;
  xy_D_exterior[7] = t27;
  xy_D_exterior[8] = t28;
  xy_D_exterior[9] = du_dkappa*dw_domega*f*t22 - dv_domega*t21;
  xy_D_exterior[10] = du_dkappa*dw_dphi*f*t22 - dv_dphi*t21;
  xy_D_exterior[11] = -dv_dkappa*t21;
  xy_D_interior[0] = -t19;
  xy_D_interior[1] = 1;
  xy_D_interior[2] = 0;
  xy_D_interior[3] = -t20;
  xy_D_interior[4] = 0;
  xy_D_interior[5] = 1;
#endif
}

void phototri_collinearity_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double XS = P_S[0];
  const double YS = P_S[1];
  const double ZS = P_S[2];
  const double omega = angles[0];
  const double phi = angles[1];
  const double kappa = angles[2];
  const double f = interior[0];
  const double x0 = interior[1];
  const double y0_ = interior[2];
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
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  const double h0 = f*t3;
  const double h1 = f*t16;
  const double h2 = f*t17;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(xy + 2*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_ground + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_ground + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(xy_D_exterior + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(xy_D_interior + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(xy_D_interior + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
    }
    const phototri_v2d XG = {P_G[3*i + 0], P_G[3*i + 3]};
    const phototri_v2d YG = {P_G[3*i + 1], P_G[3*i + 4]};
    const phototri_v2d ZG = {P_G[3*i + 2], P_G[3*i + 5]};
    const phototri_v2d DX = XG - XS;
    const phototri_v2d DY = YG - YS;
    const phototri_v2d DZ = ZG - ZS;
    const phototri_v2d u = DX*t2 + DY*t11 + DZ*t12;
    const phototri_v2d du_domega = -DY*t12 + DZ*t11;
    const phototri_v2d du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi;
    const phototri_v2d du_dkappa = -DX*t6 + DY*t14 + DZ*t15;
    const phototri_v2d dv_domega = -DY*t15 + DZ*t14;
    const phototri_v2d dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi;
    const phototri_v2d dv_dkappa = -DX*t2 - DY*t11 - DZ*t12;
    const phototri_v2d w_ = DX*t3 + DY*t16 + DZ*t17;
    const phototri_v2d dw_domega = -DY*t17 + DZ*t16;
    const phototri_v2d dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi;
    const phototri_v2d t18 = (1.0/w_);
    const phototri_v2d t19 = t18*u;
    const phototri_v2d t20 = du_dkappa*t18;
    const phototri_v2d t21 = f*t18;
    const phototri_v2d t22 = (1.0/(w_*w_));
    const phototri_v2d t23 = -h0*t22*u + t2*t21;
    const phototri_v2d t24 = -h1*t22*u + t11*t21;
    const phototri_v2d t25 = -h2*t22*u + t12*t21;
    const phototri_v2d t26 = -du_dkappa*h0*t22 - t21*t6;
    const phototri_v2d t27 = -du_dkappa*h1*t22 + t14*t21;
    const phototri_v2d t28 = -du_dkappa*h2*t22 + t15*t21;
    const phototri_v2d o0 = -f*t19 + x0;
    const phototri_v2d o1 = -f*t20 + y0_;
    phototri_store2(xy + 2*i + 0, o0[0], o1[0]);
    phototri_store2(xy + 2*i + 2, o0[1], o1[1]);
    const phototri_v2d o2 = -t23;
    const phototri_v2d o3 = -t24;
    const phototri_v2d o4 = -t25;
    const phototri_v2d o5 = -t26;
    const phototri_v2d o6 = -t27;
    const phototri_v2d o7 = -t28;
    phototri_store2(xy_D_ground + 6*i + 0, o2[0], o3[0]);
    phototri_store2(xy_D_ground + 6*i + 2, o4[0], o5[0]);
    phototri_store2(xy_D_ground + 6*i + 4, o6[0], o7[0]);
    phototri_store2(xy_D_ground + 6*i + 6, o2[1], o3[1]);
    phototri_store2(xy_D_ground + 6*i + 8, o4[1], o5[1]);
    phototri_store2(xy_D_ground + 6*i + 10, o6[1], o7[1]);
    const phototri_v2d o8 = t23;
    const phototri_v2d o9 = t24;
    const phototri_v2d o10 = t25;
    const phototri_v2d o11 = -du_domega*t21 + dw_domega*f*t22*u;
    const phototri_v2d o12 = -du_dphi*t21 + dw_dphi*f*t22*u;
    const phototri_v2d o13 = -du_dkappa*t21;
    const phototri_v2d o14 = t26;
    const phototri_v2d o15 = t27;
    const phototri_v2d o16 = t28;
    const phototri_v2d o17 = du_dkappa*dw_domega*f*t22 - dv_domega*t21;
    const phototri_v2d o18 = du_dkappa*dw_dphi*f*t22 - dv_dphi*t21;
    const phototri_v2d o19 = -dv_dkappa*t21;
    phototri_store2(xy_D_exterior + 12*i + 0, o8[0], o9[0]);
    phototri_store2(xy_D_exterior + 12*i + 2, o10[0], o11[0]);
    phototri_store2(xy_D_exterior + 12*i + 4, o12[0], o13[0]);
    phototri_store2(xy_D_exterior + 12*i + 6, o14[0], o15[0]);
    phototri_store2(xy_D_exterior + 12*i + 8, o16[0], o17[0]);
    phototri_store2(xy_D_exterior + 12*i + 10, o18[0], o19[0]);
    phototri_store2(xy_D_exterior + 12*i + 12, o8[1], o9[1]);
    phototri_store2(xy_D_exterior + 12*i + 14, o10[1], o11[1]);
    phototri_store2(xy_D_exterior + 12*i + 16, o12[1], o13[1]);
    phototri_store2(xy_D_exterior + 12*i + 18, o14[1], o15[1]);
    phototri_store2(xy_D_exterior + 12*i + 20, o16[1], o17[1]);
    phototri_store2(xy_D_exterior + 12*i + 22, o18[1], o19[1]);
    const phototri_v2d o20 = -t19;
    const phototri_v2d o21 = -t20;
    phototri_store2(xy_D_interior + 6*i + 0, o20[0], 1);
    phototri_store2(xy_D_interior + 6*i + 2, 0, o21[0]);
    phototri_store2(xy_D_interior + 6*i + 4, 0, 1);
    phototri_store2(xy_D_interior + 6*i + 6, o20[1], 1);
    phototri_store2(xy_D_interior + 6*i + 8, 0, o21[1]);
    phototri_store2(xy_D_interior + 6*i + 10, 0, 1);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double XG = P_G[3*i + 0];
    const double YG = P_G[3*i + 1];
    const double ZG = P_G[3*i + 2];
    const double DX = XG - XS;
    const double DY = YG - YS;
    const double DZ = ZG - ZS;
    const double u = DX*t2 + DY*t11 + DZ*t12;
    const double du_domega = -DY*t12 + DZ*t11;
    const double du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi;
    const double du_dkappa = -DX*t6 + DY*t14 + DZ*t15;
    const double dv_domega = -DY*t15 + DZ*t14;
    const double dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi;
    const double dv_dkappa = -DX*t2 - DY*t11 - DZ*t12;
    const double w_ = DX*t3 + DY*t16 + DZ*t17;
    const double dw_domega = -DY*t17 + DZ*t16;
    const double dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi;
    const double t18 = (1.0/w_);
    const double t19 = t18*u;
    const double t20 = du_dkappa*t18;
    const double t21 = f*t18;
    const double t22 = (1.0/(w_*w_));
    const double t23 = -h0*t22*u + t2*t21;
    const double t24 = -h1*t22*u + t11*t21;
    const double t25 = -h2*t22*u + t12*t21;
    const double t26 = -du_dkappa*h0*t22 - t21*t6;
    const double t27 = -du_dkappa*h1*t22 + t14*t21;
    const double t28 = -du_dkappa*h2*t22 + t15*t21;
    xy[2*i + 0] = -f*t19 + x0;
    xy[2*i + 1] = -f*t20 + y0_;
    xy_D_ground[6*i + 0] = -t23;
    xy_D_ground[6*i + 1] = -t24;
    xy_D_ground[6*i + 2] = -t25;
    xy_D_ground[6*i + 3] = -t26;
    xy_D_ground[6*i + 4] = -t27;
    xy_D_ground[6*i + 5] = -t28;
    xy_D_exterior[12*i + 0] = t23;
    xy_D_exterior[12*i + 1] = t24;
    xy_D_exterior[12*i + 2] = t25;
    xy_D_exterior[12*i + 3] = -du_domega*t21 + dw_domega*f*t22*u;
    xy_D_exterior[12*i + 4] = -du_dphi*t21 + dw_dphi*f*t22*u;
    xy_D_exterior[12*i + 5] = -du_dkappa*t21;
    xy_D_exterior[12*i + 6] = t26;
    xy_D_exterior[12*i + 7] = t27;
    xy_D_exterior[12*i + 8] = t28;
    xy_D_exterior[12*i + 9] = du_dkappa*dw_domega*f*t22 - dv_domega*t21;
    xy_D_exterior[12*i + 10] = du_dkappa*dw_dphi*f*t22 - dv_dphi*t21;
    xy_D_exterior[12*i + 11] = -dv_dkappa*t21;
    xy_D_interior[6*i + 0] = -t19;
    xy_D_interior[6*i + 1] = 1;
    xy_D_interior[6*i + 2] = 0;
    xy_D_interior[6*i + 3] = -t20;
    xy_D_interior[6*i + 4] = 0;
    xy_D_interior[6*i + 5] = 1;
  }
}

void phototri_collinearity_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_collinearity_opk_batch(c, P_G, P_S + s * 3, angles + s * 3, interior + s * 3, xy, xy_D_ground, xy_D_exterior, xy_D_interior);
    P_G += c * 3;
    xy += c * 2;
    xy_D_ground += c * 6;
    xy_D_exterior += c * 12;
    xy_D_interior += c * 6;
  }
}

static const long long int phototri_collinearity_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_collinearity_opk_casadi_sp_out0[6] = {2, 1, 0, 2, 0, 1};

int phototri_collinearity_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XG = arg[0] ? arg[0][0] : 0.0;
  const double YG = arg[0] ? arg[0][1] : 0.0;
  const double ZG = arg[0] ? arg[0][2] : 0.0;
  const double XS = arg[1] ? arg[1][0] : 0.0;
  const double YS = arg[1] ? arg[1][1] : 0.0;
  const double ZS = arg[1] ? arg[1][2] : 0.0;
  const double omega = arg[2] ? arg[2][0] : 0.0;
  const double phi = arg[2] ? arg[2][1] : 0.0;
  const double kappa = arg[2] ? arg[2][2] : 0.0;
  const double f = arg[3] ? arg[3][0] : 0.0;
  const double x0 = arg[3] ? arg[3][1] : 0.0;
  const double y0_ = arg[3] ? arg[3][2] : 0.0;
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
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = DX*a1 + DY*b1 + DZ*c1;
  const double v = DX*a2 + DY*b2 + DZ*c2;
  const double w_ = DX*t3 + DY*b3 + DZ*c3;
  const double t9 = f/w_;
  if (res[0]) {
    res[0][0] = -t9*u + x0;
    res[0][1] = -t9*v + y0_;
  }
  return 0;
}

long long int phototri_collinearity_opk_casadi_n_in(void) { return 4; }
long long int phototri_collinearity_opk_casadi_n_out(void) { return 1; }

const char *phototri_collinearity_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_G";
    case 1: return "P_S";
    case 2: return "angles";
    case 3: return "interior";
    default: return 0;
  }
}

const char *phototri_collinearity_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "xy";
    default: return 0;
  }
}

const long long int *phototri_collinearity_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_collinearity_opk_casadi_sp_in0;
    case 1: return phototri_collinearity_opk_casadi_sp_in1;
    case 2: return phototri_collinearity_opk_casadi_sp_in2;
    case 3: return phototri_collinearity_opk_casadi_sp_in3;
    default: return 0;
  }
}

const long long int *phototri_collinearity_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_collinearity_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_collinearity_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_collinearity_opk_casadi_sp_in0[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_opk_casadi_sp_in1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_collinearity_opk_casadi_sp_in4[4] = {2, 1, 0, 0};
static const long long int jac_phototri_collinearity_opk_casadi_sp_out0[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_opk_casadi_sp_out1[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_opk_casadi_sp_out2[12] = {2, 3, 0, 2, 4, 6, 0, 1, 0, 1, 0, 1};
static const long long int jac_phototri_collinearity_opk_casadi_sp_out3[10] = {2, 3, 0, 2, 3, 4, 0, 1, 0, 1};

int jac_phototri_collinearity_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double XG = arg[0] ? arg[0][0] : 0.0;
  const double YG = arg[0] ? arg[0][1] : 0.0;
  const double ZG = arg[0] ? arg[0][2] : 0.0;
  const double XS = arg[1] ? arg[1][0] : 0.0;
  const double YS = arg[1] ? arg[1][1] : 0.0;
  const double ZS = arg[1] ? arg[1][2] : 0.0;
  const double omega = arg[2] ? arg[2][0] : 0.0;
  const double phi = arg[2] ? arg[2][1] : 0.0;
  const double kappa = arg[2] ? arg[2][2] : 0.0;
  const double f = arg[3] ? arg[3][0] : 0.0;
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
  const double t11 = t10*t4 + t5*t9;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t15 = t0*t10 + t8*t9;
  const double t16 = -t1*t10;
  const double t17 = t1*t9;
  const double DX = XG - XS;
  const double DY = YG - YS;
  const double DZ = ZG - ZS;
  const double u = DX*t2 + DY*t11 + DZ*t12;
  const double du_domega = -DY*t12 + DZ*t11;
  const double du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi;
  const double du_dkappa = -DX*t6 + DY*t14 + DZ*t15;
  const double dv_domega = -DY*t15 + DZ*t14;
  const double dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi;
  const double dv_dkappa = -DX*t2 - DY*t11 - DZ*t12;
  const double w_ = DX*t3 + DY*t16 + DZ*t17;
  const double dw_domega = -DY*t17 + DZ*t16;
  const double dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi;
  const double t18 = (1.0/w_);
  const double t19 = f*t18;
  const double t20 = (1.0/(w_*w_));
  const double t21 = -f*t20*t3*u + t19*t2;
  const double t22 = -f*t16*t20*u + t11*t19;
  const double t23 = -f*t17*t20*u + t12*t19;
  const double t24 = -du_dkappa*f*t20*t3 - t19*t6;
  const double t25 = -du_dkappa*f*t16*t20 + t14*t19;
  const double t26 = -du_dkappa*f*t17*t20 + t15*t19;
  if (res[0]) {
    res[0][0] = -t21;
    res[0][1] = -t24;
    res[0][2] = -t22;
    res[0][3] = -t25;
    res[0][4] = -t23;
    res[0][5] = -t26;
  }
  if (res[1]) {
    res[1][0] = t21;
    res[1][1] = t24;
    res[1][2] = t22;
    res[1][3] = t25;
    res[1][4] = t23;
    res[1][5] = t26;
  }
  if (res[2]) {
    res[2][0] = -du_domega*t19 + dw_domega*f*t20*u;
    res[2][1] = du_dkappa*dw_domega*f*t20 - dv_domega*t19;
    res[2][2] = -du_dphi*t19 + dw_dphi*f*t20*u;
    res[2][3] = du_dkappa*dw_dphi*f*t20 - dv_dphi*t19;
    res[2][4] = -du_dkappa*t19;
    res[2][5] = -dv_dkappa*t19;
  }
  if (res[3]) {
    res[3][0] = -t18*u;
    res[3][1] = -du_dkappa*t18;
    res[3][2] = 1;
    res[3][3] = 1;
  }
  return 0;
}

long long int jac_phototri_collinearity_opk_casadi_n_in(void) { return 5; }
long long int jac_phototri_collinearity_opk_casadi_n_out(void) { return 4; }

const char *jac_phototri_collinearity_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "P_G";
    case 1: return "P_S";
    case 2: return "angles";
    case 3: return "interior";
    case 4: return "out_xy";
    default: return 0;
  }
}

const char *jac_phototri_collinearity_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_xy_P_G";
    case 1: return "jac_xy_P_S";
    case 2: return "jac_xy_angles";
    case 3: return "jac_xy_interior";
    default: return 0;
  }
}

const long long int *jac_phototri_collinearity_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_collinearity_opk_casadi_sp_in0;
    case 1: return jac_phototri_collinearity_opk_casadi_sp_in1;
    case 2: return jac_phototri_collinearity_opk_casadi_sp_in2;
    case 3: return jac_phototri_collinearity_opk_casadi_sp_in3;
    case 4: return jac_phototri_collinearity_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *jac_phototri_collinearity_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_collinearity_opk_casadi_sp_out0;
    case 1: return jac_phototri_collinearity_opk_casadi_sp_out1;
    case 2: return jac_phototri_collinearity_opk_casadi_sp_out2;
    case 3: return jac_phototri_collinearity_opk_casadi_sp_out3;
    default: return 0;
  }
}

int jac_phototri_collinearity_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

