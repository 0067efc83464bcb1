/* generated from derive/coplanarity.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "coplanarity.h"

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
 * phototri_coplanarity_independent_aok: Coplanarity condition, independent pair (base along X, angles of both photos), alpha-omega-kappa.
 *
 * F = bx (Y1' Z2' - Z1' Y2'). Angles: alpha-omega-kappa (the paper's system): M =
 * R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
 * cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (alpha, omega, kappa)
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa)
 *   bx[1]          [model units] base component along the model X axis (sets the scale)
 * Outputs (double *, row-major, all written):
 *   F[1]           1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
 *   F_D_angles[6]  1x6 Jacobian, row-major: [6*i + j] = d F[i] / d col j; 1x6: columns the left angles, then the right angles
 *   F_D_obs[4]     1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
 * Operations: 41 add/sub, 102 mul, 12 sin/cos/atan
 */
void phototri_coplanarity_independent_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(alpha_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(omega_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double db1_l_domega_l = -t2*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double db2_l_domega_l = -t1*t2;
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 2, cos(alpha_l));
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(omega_r));
  const double t25 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double db1_r_domega_r = -t23*t25;
  const double t22 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double db2_r_domega_r = -t22*t23;
  const double t21 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double t30 = t21*t25;
  const double t33 = PHOTOTRI_TRIG(sincos_c, 3, cos(omega_r));
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(alpha_l));
  const double t8 = t1*t3;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t5 = t3*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t24 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t26 = t24*t25;
  const double t27 = -t21*t22 + t23*t26;
  const double t29 = t22*t24;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double t42 = Y2*bx_;
  const double t43 = Y1*bx_;
  const double t44 = Z1*bx_;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  phototri_store2(F_D_angles, -X1*t42, Z2*bx_*dY1_domega_l - dZ1_domega_l*t42);
  phototri_store2(F_D_angles + 2, Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42, X2*t43);
  phototri_store2(F_D_angles + 4, -dY2_domega_r*t44 + dZ2_domega_r*t43, -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43);
  phototri_store2(F_D_obs, Z2*bx_*t18 - t10*t42, Z2*bx_*t19 + t15*t42);
  phototri_store2(F_D_obs + 2, t31*t43 - t39*t44, -t36*t43 - t40*t44);
#else
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  F_D_angles[0] = -X1*t42;
  F_D_angles[1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
  F_D_angles[2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
  F_D_angles[3] = X2*t43;
  F_D_angles[4] = -dY2_domega_r*t44 + dZ2_domega_r*t43;
  F_D_angles[5] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
  F_D_obs[0] = Z2*bx_*t18 - t10*t42;
  F_D_obs[1] = Z2*bx_*t19 + t15*t42;
  F_D_obs[2] = t31*t43 - t39*t44;
  F_D_obs[3] = -t36*t43 - t40*t44;
#endif
}

void phototri_coplanarity_independent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(alpha_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(omega_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double db1_l_domega_l = -t2*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double db2_l_domega_l = -t1*t2;
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 2, cos(alpha_l));
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(omega_r));
  const double t25 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double db1_r_domega_r = -t23*t25;
  const double t22 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double db2_r_domega_r = -t22*t23;
  const double t21 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double t30 = t21*t25;
  const double t33 = PHOTOTRI_TRIG(sincos_c, 3, cos(omega_r));
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(alpha_l));
  const double t8 = t1*t3;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t5 = t3*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t24 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t26 = t24*t25;
  const double t27 = -t21*t22 + t23*t26;
  const double t29 = t22*t24;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double h0 = -f_*t16;
  const double h1 = f_*t2;
  const double h2 = f_*t12;
  const double h3 = -f_*t17;
  const double h4 = -dc3_l_domega_l*f_;
  const double h5 = -f_*t37;
  const double h6 = f_*t23;
  const double h7 = f_*t33;
  const double h8 = -f_*t38;
  const double h9 = -dc3_r_domega_r*f_;
  const double h10 = bx_*t18;
  const double h11 = bx_*t19;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(F + 1*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_angles + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_angles + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(F_D_obs + 4*(i + PHOTOTRI_AHEAD), 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = h0 + t13*y - t6*x;
    const phototri_v2d Y1 = h1 + t18*x + t19*y;
    const phototri_v2d dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + h2;
    const phototri_v2d dY1_dkappa_l = -t18*y + t19*x;
    const phototri_v2d Z1 = h3 + t10*x - t15*y;
    const phototri_v2d dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y + h4;
    const phototri_v2d dZ1_dkappa_l = -t10*y - t15*x;
    const phototri_v2d X2 = h5 - t27*xr + t34*yr;
    const phototri_v2d Y2 = h6 + t39*xr + t40*yr;
    const phototri_v2d dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h7;
    const phototri_v2d dY2_dkappa_r = -t39*yr + t40*xr;
    const phototri_v2d Z2 = h8 + t31*xr - t36*yr;
    const phototri_v2d dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h9;
    const phototri_v2d dZ2_dkappa_r = -t31*yr - t36*xr;
    const phototri_v2d t42 = Y2*bx_;
    const phototri_v2d t43 = Y1*bx_;
    const phototri_v2d t44 = Z1*bx_;
    const phototri_v2d o0 = bx_*(Y1*Z2 - Y2*Z1);
    phototri_store2(F + 1*i + 0, o0[0], o0[1]);
    const phototri_v2d o1 = -X1*t42;
    const phototri_v2d o2 = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
    const phototri_v2d o3 = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
    const phototri_v2d o4 = X2*t43;
    const phototri_v2d o5 = -dY2_domega_r*t44 + dZ2_domega_r*t43;
    const phototri_v2d o6 = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
    phototri_store2(F_D_angles + 6*i + 0, o1[0], o2[0]);
    phototri_store2(F_D_angles + 6*i + 2, o3[0], o4[0]);
    phototri_store2(F_D_angles + 6*i + 4, o5[0], o6[0]);
    phototri_store2(F_D_angles + 6*i + 6, o1[1], o2[1]);
    phototri_store2(F_D_angles + 6*i + 8, o3[1], o4[1]);
    phototri_store2(F_D_angles + 6*i + 10, o5[1], o6[1]);
    const phototri_v2d o7 = Z2*h10 - t10*t42;
    const phototri_v2d o8 = Z2*h11 + t15*t42;
    const phototri_v2d o9 = t31*t43 - t39*t44;
    const phototri_v2d o10 = -t36*t43 - t40*t44;
    phototri_store2(F_D_obs + 4*i + 0, o7[0], o8[0]);
    phototri_store2(F_D_obs + 4*i + 2, o9[0], o10[0]);
    phototri_store2(F_D_obs + 4*i + 4, o7[1], o8[1]);
    phototri_store2(F_D_obs + 4*i + 6, o9[1], o10[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = h0 + t13*y - t6*x;
    const double Y1 = h1 + t18*x + t19*y;
    const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + h2;
    const double dY1_dkappa_l = -t18*y + t19*x;
    const double Z1 = h3 + t10*x - t15*y;
    const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y + h4;
    const double dZ1_dkappa_l = -t10*y - t15*x;
    const double X2 = h5 - t27*xr + t34*yr;
    const double Y2 = h6 + t39*xr + t40*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h7;
    const double dY2_dkappa_r = -t39*yr + t40*xr;
    const double Z2 = h8 + t31*xr - t36*yr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h9;
    const double dZ2_dkappa_r = -t31*yr - t36*xr;
    const double t42 = Y2*bx_;
    const double t43 = Y1*bx_;
    const double t44 = Z1*bx_;
    F[1*i + 0] = bx_*(Y1*Z2 - Y2*Z1);
    F_D_angles[6*i + 0] = -X1*t42;
    F_D_angles[6*i + 1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
    F_D_angles[6*i + 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
    F_D_angles[6*i + 3] = X2*t43;
    F_D_angles[6*i + 4] = -dY2_domega_r*t44 + dZ2_domega_r*t43;
    F_D_angles[6*i + 5] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
    F_D_obs[4*i + 0] = Z2*h10 - t10*t42;
    F_D_obs[4*i + 1] = Z2*h11 + t15*t42;
    F_D_obs[4*i + 2] = t31*t43 - t39*t44;
    F_D_obs[4*i + 3] = -t36*t43 - t40*t44;
  }
}

void phototri_coplanarity_independent_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_independent_aok_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, bx + s * 1, F, F_D_angles, F_D_obs);
    obs += c * 4;
    F += c * 1;
    F_D_angles += c * 6;
    F_D_obs += c * 4;
  }
}

static const long long int phototri_coplanarity_independent_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_independent_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_independent_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_independent_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_independent_aok_casadi_sp_in4[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_independent_aok_casadi_sp_out0[5] = {1, 1, 0, 1, 0};

int phototri_coplanarity_independent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_l = arg[2] ? arg[2][0] : 0.0;
  const double omega_l = arg[2] ? arg[2][1] : 0.0;
  const double kappa_l = arg[2] ? arg[2][2] : 0.0;
  const double alpha_r = arg[3] ? arg[3][0] : 0.0;
  const double omega_r = arg[3] ? arg[3][1] : 0.0;
  const double kappa_r = arg[3] ? arg[3][2] : 0.0;
  const double bx_ = arg[4] ? arg[4][0] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(omega_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(alpha_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t4 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double t8 = PHOTOTRI_TRIG(sincos_c, 1, cos(omega_l));
  const double b1_l = t4*t8;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double b2_l = t1*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 1, sin(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 2, cos(alpha_l));
  const double t6 = t0*t4;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(alpha_l));
  const double t7 = t1*t3;
  const double c1_l = t2*t6 + t7;
  const double t5 = t3*t4;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double b1_r = t13*t17;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double b2_r = t10*t17;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double t15 = t13*t9;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t16 = t10*t12;
  const double c1_r = t11*t15 + t16;
  const double t14 = t12*t13;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(Y1*Z2 - Y2*Z1);
  }
  return 0;
}

long long int phototri_coplanarity_independent_aok_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_independent_aok_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_independent_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "bx";
    default: return 0;
  }
}

const char *phototri_coplanarity_independent_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_independent_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_independent_aok_casadi_sp_in0;
    case 1: return phototri_coplanarity_independent_aok_casadi_sp_in1;
    case 2: return phototri_coplanarity_independent_aok_casadi_sp_in2;
    case 3: return phototri_coplanarity_independent_aok_casadi_sp_in3;
    case 4: return phototri_coplanarity_independent_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_independent_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_independent_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_independent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in4[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_in5[4] = {1, 1, 0, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_out0[11] = {1, 4, 0, 1, 2, 3, 4, 0, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_out1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_out2[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_out3[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_aok_casadi_sp_out4[5] = {1, 1, 0, 1, 0};

int jac_phototri_coplanarity_independent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_l = arg[2] ? arg[2][0] : 0.0;
  const double omega_l = arg[2] ? arg[2][1] : 0.0;
  const double kappa_l = arg[2] ? arg[2][2] : 0.0;
  const double alpha_r = arg[3] ? arg[3][0] : 0.0;
  const double omega_r = arg[3] ? arg[3][1] : 0.0;
  const double kappa_r = arg[3] ? arg[3][2] : 0.0;
  const double bx_ = arg[4] ? arg[4][0] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(alpha_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(omega_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double db1_l_domega_l = -t2*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double db2_l_domega_l = -t1*t2;
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 2, cos(alpha_l));
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(omega_r));
  const double t25 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double db1_r_domega_r = -t23*t25;
  const double t22 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double db2_r_domega_r = -t22*t23;
  const double t21 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double t30 = t21*t25;
  const double t33 = PHOTOTRI_TRIG(sincos_c, 3, cos(omega_r));
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(alpha_l));
  const double t8 = t1*t3;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t5 = t3*t4;
  const double t6 = -t0*t1 + t2*t5;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t24 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t26 = t24*t25;
  const double t27 = -t21*t22 + t23*t26;
  const double t29 = t22*t24;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double t42 = Y2*bx_;
  const double t43 = Y1*bx_;
  const double t44 = Z1*bx_;
  if (res[0]) {
    res[0][0] = Z2*bx_*t18 - t10*t42;
    res[0][1] = Z2*bx_*t19 + t15*t42;
    res[0][2] = t31*t43 - t39*t44;
    res[0][3] = -t36*t43 - t40*t44;
  }
  if (res[1]) {
    res[1][0] = Y2*bx_*t17 - Z1*bx_*t23 + Z2*bx_*t2 - t38*t43;
  }
  if (res[2]) {
    res[2][0] = -X1*t42;
    res[2][1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
    res[2][2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
  }
  if (res[3]) {
    res[3][0] = X2*t43;
    res[3][1] = -dY2_domega_r*t44 + dZ2_domega_r*t43;
    res[3][2] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
  }
  if (res[4]) {
    res[4][0] = Y1*Z2 - Y2*Z1;
  }
  return 0;
}

long long int jac_phototri_coplanarity_independent_aok_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_independent_aok_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_independent_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "bx";
    case 5: return "out_F";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_independent_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_F_obs";
    case 1: return "jac_F_f";
    case 2: return "jac_F_angles_left";
    case 3: return "jac_F_angles_right";
    case 4: return "jac_F_bx";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_independent_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_independent_aok_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_independent_aok_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_independent_aok_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_independent_aok_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_independent_aok_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_independent_aok_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_independent_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_independent_aok_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_independent_aok_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_independent_aok_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_independent_aok_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_independent_aok_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_independent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_coplanarity_dependent_aok: Coplanarity condition, dependent pair (left photo fixed; by, bz, right angles), alpha-omega-kappa.
 *
 * F = b . (r1 x r2) with r1 = (x, y, -f). Angles: alpha-omega-kappa (the paper's system):
 * M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
 * cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa)
 *   bx[1]          [model units] base component along X (fixed: sets the scale)
 *   byz[2]         [model units] base components (by, bz)
 * Outputs (double *, row-major, all written):
 *   F[1]           1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
 *   F_D_orientation[5] 1x5 Jacobian, row-major: [5*i + j] = d F[i] / d col j; 1x5: columns by, bz, then the right angles
 *   F_D_obs[4]     1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
 * Operations: 40 add/sub, 81 mul, 6 sin/cos/atan
 */
void phototri_coplanarity_dependent_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa_r));
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa_r));
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha_r));
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double X2 = -f_*t16 + t13*yr - t6*xr;
  const double dX2_dalpha_r = f_*t17 - t10*xr + t15*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t13*xr + t6*yr;
  const double Y2 = f_*t2 + t18*xr + t19*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t12;
  const double dY2_dkappa_r = -t18*yr + t19*xr;
  const double Z2 = -f_*t17 + t10*xr - t15*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t10*yr - t15*xr;
  const double t21 = -X2*f_ - Z2*x;
  const double t22 = -X2*y + Y2*x;
  const double t23 = -by*f_ - bz*y;
  const double t24 = bx_*y - by*x;
  const double t25 = bx_*f_ + bz*x;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  F[0] = bx_*(Y2*f_ + Z2*y) + by*t21 + bz*t22;
  phototri_store2(F_D_orientation, t21, t22);
  phototri_store2(F_D_orientation + 2, X2*t24 + dX2_dalpha_r*t23, dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24);
  F_D_orientation[4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
  phototri_store2(F_D_obs, Y2*bz - Z2*by, -X2*bz + Z2*bx_);
  phototri_store2(F_D_obs + 2, t10*t24 + t18*t25 - t23*t6, t13*t23 - t15*t24 + t19*t25);
#else
  F[0] = bx_*(Y2*f_ + Z2*y) + by*t21 + bz*t22;
  F_D_orientation[0] = t21;
  F_D_orientation[1] = t22;
  F_D_orientation[2] = X2*t24 + dX2_dalpha_r*t23;
  F_D_orientation[3] = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24;
  F_D_orientation[4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
  F_D_obs[0] = Y2*bz - Z2*by;
  F_D_obs[1] = -X2*bz + Z2*bx_;
  F_D_obs[2] = t10*t24 + t18*t25 - t23*t6;
  F_D_obs[3] = t13*t23 - t15*t24 + t19*t25;
#endif
}

void phototri_coplanarity_dependent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa_r));
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa_r));
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha_r));
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double h0 = -f_*t16;
  const double h1 = f_*t17;
  const double h2 = -da3_r_domega_r*f_;
  const double h3 = f_*t2;
  const double h4 = f_*t12;
  const double h5 = -f_*t17;
  const double h6 = -dc3_r_domega_r*f_;
  const double h7 = -by*f_;
  const double h8 = bx_*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(F + 1*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_orientation + 5*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_orientation + 5*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(F_D_obs + 4*(i + PHOTOTRI_AHEAD), 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X2 = h0 + t13*yr - t6*xr;
    const phototri_v2d dX2_dalpha_r = h1 - t10*xr + t15*yr;
    const phototri_v2d dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr + h2;
    const phototri_v2d dX2_dkappa_r = t13*xr + t6*yr;
    const phototri_v2d Y2 = h3 + t18*xr + t19*yr;
    const phototri_v2d dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h4;
    const phototri_v2d dY2_dkappa_r = -t18*yr + t19*xr;
    const phototri_v2d Z2 = h5 + t10*xr - t15*yr;
    const phototri_v2d dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h6;
    const phototri_v2d dZ2_dkappa_r = -t10*yr - t15*xr;
    const phototri_v2d t21 = -X2*f_ - Z2*x;
    const phototri_v2d t22 = -X2*y + Y2*x;
    const phototri_v2d t23 = -bz*y + h7;
    const phototri_v2d t24 = bx_*y - by*x;
    const phototri_v2d t25 = bz*x + h8;
    const phototri_v2d o0 = bx_*(Y2*f_ + Z2*y) + by*t21 + bz*t22;
    phototri_store2(F + 1*i + 0, o0[0], o0[1]);
    const phototri_v2d o1 = t21;
    const phototri_v2d o2 = t22;
    const phototri_v2d o3 = X2*t24 + dX2_dalpha_r*t23;
    const phototri_v2d o4 = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24;
    const phototri_v2d o5 = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
    phototri_store2(F_D_orientation + 5*i + 0, o1[0], o2[0]);
    phototri_store2(F_D_orientation + 5*i + 2, o3[0], o4[0]);
    phototri_store2(F_D_orientation + 5*i + 4, o5[0], o1[1]);
    phototri_store2(F_D_orientation + 5*i + 6, o2[1], o3[1]);
    phototri_store2(F_D_orientation + 5*i + 8, o4[1], o5[1]);
    const phototri_v2d o6 = Y2*bz - Z2*by;
    const phototri_v2d o7 = -X2*bz + Z2*bx_;
    const phototri_v2d o8 = t10*t24 + t18*t25 - t23*t6;
    const phototri_v2d o9 = t13*t23 - t15*t24 + t19*t25;
    phototri_store2(F_D_obs + 4*i + 0, o6[0], o7[0]);
    phototri_store2(F_D_obs + 4*i + 2, o8[0], o9[0]);
    phototri_store2(F_D_obs + 4*i + 4, o6[1], o7[1]);
    phototri_store2(F_D_obs + 4*i + 6, o8[1], o9[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = h0 + t13*yr - t6*xr;
    const double dX2_dalpha_r = h1 - t10*xr + t15*yr;
    const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr + h2;
    const double dX2_dkappa_r = t13*xr + t6*yr;
    const double Y2 = h3 + t18*xr + t19*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h4;
    const double dY2_dkappa_r = -t18*yr + t19*xr;
    const double Z2 = h5 + t10*xr - t15*yr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h6;
    const double dZ2_dkappa_r = -t10*yr - t15*xr;
    const double t21 = -X2*f_ - Z2*x;
    const double t22 = -X2*y + Y2*x;
    const double t23 = -bz*y + h7;
    const double t24 = bx_*y - by*x;
    const double t25 = bz*x + h8;
    F[1*i + 0] = bx_*(Y2*f_ + Z2*y) + by*t21 + bz*t22;
    F_D_orientation[5*i + 0] = t21;
    F_D_orientation[5*i + 1] = t22;
    F_D_orientation[5*i + 2] = X2*t24 + dX2_dalpha_r*t23;
    F_D_orientation[5*i + 3] = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24;
    F_D_orientation[5*i + 4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
    F_D_obs[4*i + 0] = Y2*bz - Z2*by;
    F_D_obs[4*i + 1] = -X2*bz + Z2*bx_;
    F_D_obs[4*i + 2] = t10*t24 + t18*t25 - t23*t6;
    F_D_obs[4*i + 3] = t13*t23 - t15*t24 + t19*t25;
  }
}

void phototri_coplanarity_dependent_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_dependent_aok_batch(c, obs, f + s * 1, angles_right + s * 3, bx + s * 1, byz + s * 2, F, F_D_orientation, F_D_obs);
    obs += c * 4;
    F += c * 1;
    F_D_orientation += c * 5;
    F_D_obs += c * 4;
  }
}

static const long long int phototri_coplanarity_dependent_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_dependent_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_dependent_aok_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_aok_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int phototri_coplanarity_dependent_aok_casadi_sp_out0[5] = {1, 1, 0, 1, 0};

int phototri_coplanarity_dependent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_r = arg[2] ? arg[2][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t5 = t3*t4;
  const double a1_r = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_r = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_r));
  const double a3_r = -t3*t8;
  const double b1_r = t4*t8;
  const double b2_r = t1*t8;
  const double c1_r = t2*t6 + t7;
  const double c2_r = t0*t1*t2 - t5;
  const double c3_r = t0*t8;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t2;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(Y2*f_ + Z2*y) + by*(-X2*f_ - Z2*x) + bz*(-X2*y + Y2*x);
  }
  return 0;
}

long long int phototri_coplanarity_dependent_aok_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_dependent_aok_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_dependent_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    default: return 0;
  }
}

const char *phototri_coplanarity_dependent_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_aok_casadi_sp_in0;
    case 1: return phototri_coplanarity_dependent_aok_casadi_sp_in1;
    case 2: return phototri_coplanarity_dependent_aok_casadi_sp_in2;
    case 3: return phototri_coplanarity_dependent_aok_casadi_sp_in3;
    case 4: return phototri_coplanarity_dependent_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_dependent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_in5[4] = {1, 1, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_out0[11] = {1, 4, 0, 1, 2, 3, 4, 0, 0, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_out1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_out2[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_out3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_aok_casadi_sp_out4[7] = {1, 2, 0, 1, 2, 0, 0};

int jac_phototri_coplanarity_dependent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_r = arg[2] ? arg[2][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa_r));
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa_r));
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha_r));
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double X2 = -f_*t16 + t13*yr - t6*xr;
  const double dX2_dalpha_r = f_*t17 - t10*xr + t15*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t13*xr + t6*yr;
  const double Y2 = f_*t2 + t18*xr + t19*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t12;
  const double dY2_dkappa_r = -t18*yr + t19*xr;
  const double Z2 = -f_*t17 + t10*xr - t15*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t10*yr - t15*xr;
  const double t21 = -by*f_ - bz*y;
  const double t22 = bx_*f_ + bz*x;
  const double t23 = bx_*y - by*x;
  if (res[0]) {
    res[0][0] = Y2*bz - Z2*by;
    res[0][1] = -X2*bz + Z2*bx_;
    res[0][2] = t10*t23 + t18*t22 - t21*t6;
    res[0][3] = t13*t21 - t15*t23 + t19*t22;
  }
  if (res[1]) {
    res[1][0] = -X2*by + Y2*bx_ - t16*t21 - t17*t23 + t2*t22;
  }
  if (res[2]) {
    res[2][0] = X2*t23 + dX2_dalpha_r*t21;
    res[2][1] = dX2_domega_r*t21 + dY2_domega_r*t22 + dZ2_domega_r*t23;
    res[2][2] = dX2_dkappa_r*t21 + dY2_dkappa_r*t22 + dZ2_dkappa_r*t23;
  }
  if (res[3]) {
    res[3][0] = Y2*f_ + Z2*y;
  }
  if (res[4]) {
    res[4][0] = -X2*f_ - Z2*x;
    res[4][1] = -X2*y + Y2*x;
  }
  return 0;
}

long long int jac_phototri_coplanarity_dependent_aok_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_dependent_aok_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_dependent_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    case 5: return "out_F";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_dependent_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_F_obs";
    case 1: return "jac_F_f";
    case 2: return "jac_F_angles_right";
    case 3: return "jac_F_bx";
    case 4: return "jac_F_byz";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_dependent_aok_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_aok_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_dependent_aok_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_dependent_aok_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_dependent_aok_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_dependent_aok_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_dependent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_coplanarity_dependent_gradient_aok: Gradient of the dependent-pair coplanarity condition w.r.t. (by, bz, right angles) and its second derivatives, alpha-omega-kappa.
 *
 * G = dF/d(by, bz, angles_right) with F of coplanarity_dependent; G_D_orientation =
 * d2F/drho2 (5x5, symmetric), G_D_obs = d2F/drho dlambda (5x4): the derivatives behind
 * dg/drho and dg/dlambda of the relative orientation's normal equations. Angles: alpha-
 * omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) =
 * [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa)
 *   bx[1]          [model units] base component along X (fixed: sets the scale)
 *   byz[2]         [model units] base components (by, bz)
 * Outputs (double *, row-major, all written):
 *   G[5]           5 values [model units * mm^2 per unit of (by, bz, angles)]: dF/d(by, bz, angles_right)
 *   G_D_orientation[25] 5x5 Jacobian, row-major: [5*i + j] = d G[i] / d col j; 5x5: columns by, bz, then the right angles
 *   G_D_obs[20]    5x4 Jacobian, row-major: [4*i + j] = d G[i] / d col j; 5x4: columns x, y, x', y'
 * Operations: 85 add/sub, 163 mul, 6 sin/cos/atan
 */
void phototri_coplanarity_dependent_gradient_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t10 = t0*t4;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_r));
  const double t9 = t1*t3;
  const double t17 = t2*t9;
  const double t18 = t10 + t17;
  const double t14 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_r));
  const double t28 = t14*t3;
  const double t5 = t3*t4;
  const double t6 = t2*t5;
  const double t7 = -t0*t1 + t6;
  const double t20 = t10*t14;
  const double t22 = t0*t1;
  const double t26 = t14*t22;
  const double t33 = t0*t2;
  const double t11 = t10*t2;
  const double t12 = t11 + t9;
  const double t23 = -t2*t22;
  const double t24 = t23 + t5;
  const double t15 = t14*t5;
  const double t25 = -t14*t9;
  const double t30 = t0*t14;
  const double t32 = t2*t3;
  const double t34 = t14*t4;
  const double t35 = t2*t4;
  const double t37 = t1*t14;
  const double t39 = -t1*t2;
  const double X2 = f_*t28 - t18*yr - t7*xr;
  const double ddX2_dalpha_r_dalpha_r = -f_*t28 + t18*yr + t7*xr;
  const double ddX2_dalpha_r_domega_r = -f_*t33 - t20*xr - t26*yr;
  const double ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr;
  const double ddX2_domega_r_domega_r = -f_*t28 + t17*yr + t6*xr;
  const double ddX2_domega_r_dkappa_r = t15*yr + t25*xr;
  const double t44 = f_*t30 - t12*xr + t24*yr;
  const double t45 = -f_*t32 - t15*xr + t25*yr;
  const double t46 = -t18*xr + t7*yr;
  const double t47 = f_*t14 - t35*xr + t39*yr;
  const double t48 = -t34*yr + t37*xr;
  const double t50 = f_*t33 + t20*xr + t26*yr;
  const double t51 = -t12*yr - t24*xr;
  const double t52 = -by*f_ - bz*y;
  const double t53 = bx_*y - by*x;
  const double t54 = bx_*f_ + bz*x;
  const double t55 = -X2*x - f_*t44;
  const double t56 = -f_*t45 - t50*x;
  const double t57 = -f_*t46 - t51*x;
  const double t58 = -t44*y;
  const double t59 = -t45*y + t47*x;
  const double t60 = -t46*y + t48*x;
  const double ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr;
  const double Y2 = f_*t2 + t34*xr + t37*yr;
  const double ddY2_domega_r_domega_r = -f_*t2 - t34*xr - t37*yr;
  const double ddY2_domega_r_dkappa_r = t35*yr + t39*xr;
  const double ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr;
  const double Z2 = -f_*t30 + t12*xr - t24*yr;
  const double ddZ2_domega_r_domega_r = f_*t30 - t11*xr + t23*yr;
  const double ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr;
  const double ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(G, -X2*f_ - Z2*x, -X2*y + Y2*x);
  phototri_store2(G + 2, X2*t53 + t44*t52, t45*t52 + t47*t54 + t50*t53);
  G[4] = t46*t52 + t48*t54 + t51*t53;
  phototri_store2(G_D_orientation, 0, 0);
  phototri_store2(G_D_orientation + 2, t55, t56);
  phototri_store2(G_D_orientation + 4, t57, 0);
  phototri_store2(G_D_orientation + 6, 0, t58);
  phototri_store2(G_D_orientation + 8, t59, t60);
  phototri_store2(G_D_orientation + 10, t55, t58);
  phototri_store2(G_D_orientation + 12, ddX2_dalpha_r_dalpha_r*t52 + t44*t53, ddX2_dalpha_r_domega_r*t52 + t45*t53);
  phototri_store2(G_D_orientation + 14, ddX2_dalpha_r_dkappa_r*t52 + t46*t53, t56);
  phototri_store2(G_D_orientation + 16, t59, ddX2_dalpha_r_domega_r*t52 + t45*t53);
  phototri_store2(G_D_orientation + 18, ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53, ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53);
  phototri_store2(G_D_orientation + 20, t57, t60);
  phototri_store2(G_D_orientation + 22, ddX2_dalpha_r_dkappa_r*t52 + t46*t53, ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53);
  G_D_orientation[24] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53;
  phototri_store2(G_D_obs, -Z2, 0);
  phototri_store2(G_D_obs + 2, f_*t7 - t12*x, f_*t18 + t24*x);
  phototri_store2(G_D_obs + 4, Y2, -X2);
  phototri_store2(G_D_obs + 6, t34*x + t7*y, t18*y + t37*x);
  phototri_store2(G_D_obs + 8, -X2*by, X2*bx_ - bz*t44);
  phototri_store2(G_D_obs + 10, -t12*t52 - t53*t7, -t18*t53 + t24*t52);
  phototri_store2(G_D_obs + 12, -by*t50 + bz*t47, bx_*t50 - bz*t45);
  phototri_store2(G_D_obs + 14, -t15*t52 + t20*t53 - t35*t54, t25*t52 + t26*t53 + t39*t54);
  phototri_store2(G_D_obs + 16, -by*t51 + bz*t48, bx_*t51 - bz*t46);
  phototri_store2(G_D_obs + 18, -t18*t52 - t24*t53 + t37*t54, -t12*t53 - t34*t54 + t52*t7);
#else
  G[0] = -X2*f_ - Z2*x;
  G[1] = -X2*y + Y2*x;
  G[2] = X2*t53 + t44*t52;
  G[3] = t45*t52 + t47*t54 + t50*t53;
  G[4] = t46*t52 + t48*t54 + t51*t53;
  G_D_orientation[0] = 0;
  G_D_orientation[1] = 0;
  G_D_orientation[2] = t55;
  G_D_orientation[3] = t56;
  G_D_orientation[4] = t57;
  G_D_orientation[5] = 0;
  G_D_orientation[6] = 0;
  G_D_orientation[7] = t58;
  G_D_orientation[8] = t59;
  G_D_orientation[9] = t60;
  G_D_orientation[10] = t55;
  G_D_orientation[11] = t58;
  G_D_orientation[12] = ddX2_dalpha_r_dalpha_r*t52 + t44*t53;
  G_D_orientation[13] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
  G_D_orientation[14] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
  G_D_orientation[15] = t56;
  G_D_orientation[16] = t59;
  G_D_orientation[17] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
  G_D_orientation[18] = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53;
  G_D_orientation[19] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
  G_D_orientation[20] = t57;
  G_D_orientation[21] = t60;
  G_D_orientation[22] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
  G_D_orientation[23] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
  G_D_orientation[24] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53;
  G_D_obs[0] = -Z2;
  G_D_obs[1] = 0;
  G_D_obs[2] = f_*t7 - t12*x;
  G_D_obs[3] = f_*t18 + t24*x;
  G_D_obs[4] = Y2;
  G_D_obs[5] = -X2;
  G_D_obs[6] = t34*x + t7*y;
  G_D_obs[7] = t18*y + t37*x;
  G_D_obs[8] = -X2*by;
  G_D_obs[9] = X2*bx_ - bz*t44;
  G_D_obs[10] = -t12*t52 - t53*t7;
  G_D_obs[11] = -t18*t53 + t24*t52;
  G_D_obs[12] = -by*t50 + bz*t47;
  G_D_obs[13] = bx_*t50 - bz*t45;
  G_D_obs[14] = -t15*t52 + t20*t53 - t35*t54;
  G_D_obs[15] = t25*t52 + t26*t53 + t39*t54;
  G_D_obs[16] = -by*t51 + bz*t48;
  G_D_obs[17] = bx_*t51 - bz*t46;
  G_D_obs[18] = -t18*t52 - t24*t53 + t37*t54;
  G_D_obs[19] = -t12*t53 - t34*t54 + t52*t7;
#endif
}

void phototri_coplanarity_dependent_gradient_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t10 = t0*t4;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_r));
  const double t9 = t1*t3;
  const double t17 = t2*t9;
  const double t18 = t10 + t17;
  const double t14 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_r));
  const double t28 = t14*t3;
  const double t5 = t3*t4;
  const double t6 = t2*t5;
  const double t7 = -t0*t1 + t6;
  const double t20 = t10*t14;
  const double t22 = t0*t1;
  const double t26 = t14*t22;
  const double t33 = t0*t2;
  const double t11 = t10*t2;
  const double t12 = t11 + t9;
  const double t23 = -t2*t22;
  const double t24 = t23 + t5;
  const double t15 = t14*t5;
  const double t25 = -t14*t9;
  const double t30 = t0*t14;
  const double t32 = t2*t3;
  const double t34 = t14*t4;
  const double t35 = t2*t4;
  const double t37 = t1*t14;
  const double t39 = -t1*t2;
  const double h0 = f_*t28;
  const double h1 = -f_*t28;
  const double h2 = -f_*t33;
  const double h3 = f_*t30;
  const double h4 = -f_*t32;
  const double h5 = f_*t14;
  const double h6 = f_*t33;
  const double h7 = -by*f_;
  const double h8 = bx_*f_;
  const double h9 = f_*t2;
  const double h10 = -f_*t2;
  const double h11 = -f_*t30;
  const double h12 = f_*t7;
  const double h13 = f_*t18;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(G + 5*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G + 5*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 32, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X2 = h0 - t18*yr - t7*xr;
    const phototri_v2d ddX2_dalpha_r_dalpha_r = h1 + t18*yr + t7*xr;
    const phototri_v2d ddX2_dalpha_r_domega_r = h2 - t20*xr - t26*yr;
    const phototri_v2d ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr;
    const phototri_v2d ddX2_domega_r_domega_r = h1 + t17*yr + t6*xr;
    const phototri_v2d ddX2_domega_r_dkappa_r = t15*yr + t25*xr;
    const phototri_v2d t44 = h3 - t12*xr + t24*yr;
    const phototri_v2d t45 = h4 - t15*xr + t25*yr;
    const phototri_v2d t46 = -t18*xr + t7*yr;
    const phototri_v2d t47 = h5 - t35*xr + t39*yr;
    const phototri_v2d t48 = -t34*yr + t37*xr;
    const phototri_v2d t50 = h6 + t20*xr + t26*yr;
    const phototri_v2d t51 = -t12*yr - t24*xr;
    const phototri_v2d t52 = -bz*y + h7;
    const phototri_v2d t53 = bx_*y - by*x;
    const phototri_v2d t54 = bz*x + h8;
    const phototri_v2d t55 = -X2*x - f_*t44;
    const phototri_v2d t56 = -f_*t45 - t50*x;
    const phototri_v2d t57 = -f_*t46 - t51*x;
    const phototri_v2d t58 = -t44*y;
    const phototri_v2d t59 = -t45*y + t47*x;
    const phototri_v2d t60 = -t46*y + t48*x;
    const phototri_v2d ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr;
    const phototri_v2d Y2 = h9 + t34*xr + t37*yr;
    const phototri_v2d ddY2_domega_r_domega_r = h10 - t34*xr - t37*yr;
    const phototri_v2d ddY2_domega_r_dkappa_r = t35*yr + t39*xr;
    const phototri_v2d ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr;
    const phototri_v2d Z2 = h11 + t12*xr - t24*yr;
    const phototri_v2d ddZ2_domega_r_domega_r = h3 - t11*xr + t23*yr;
    const phototri_v2d ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr;
    const phototri_v2d ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr;
    const phototri_v2d o0 = -X2*f_ - Z2*x;
    const phototri_v2d o1 = -X2*y + Y2*x;
    const phototri_v2d o2 = X2*t53 + t44*t52;
    const phototri_v2d o3 = t45*t52 + t47*t54 + t50*t53;
    const phototri_v2d o4 = t46*t52 + t48*t54 + t51*t53;
    phototri_store2(G + 5*i + 0, o0[0], o1[0]);
    phototri_store2(G + 5*i + 2, o2[0], o3[0]);
    phototri_store2(G + 5*i + 4, o4[0], o0[1]);
    phototri_store2(G + 5*i + 6, o1[1], o2[1]);
    phototri_store2(G + 5*i + 8, o3[1], o4[1]);
    const phototri_v2d o5 = t55;
    const phototri_v2d o6 = t56;
    const phototri_v2d o7 = t57;
    const phototri_v2d o8 = t58;
    const phototri_v2d o9 = t59;
    const phototri_v2d o10 = t60;
    const phototri_v2d o11 = t55;
    const phototri_v2d o12 = t58;
    const phototri_v2d o13 = ddX2_dalpha_r_dalpha_r*t52 + t44*t53;
    const phototri_v2d o14 = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    const phototri_v2d o15 = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    const phototri_v2d o16 = t56;
    const phototri_v2d o17 = t59;
    const phototri_v2d o18 = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    const phototri_v2d o19 = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53;
    const phototri_v2d o20 = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    const phototri_v2d o21 = t57;
    const phototri_v2d o22 = t60;
    const phototri_v2d o23 = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    const phototri_v2d o24 = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    const phototri_v2d o25 = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53;
    phototri_store2(G_D_orientation + 25*i + 0, 0, 0);
    phototri_store2(G_D_orientation + 25*i + 2, o5[0], o6[0]);
    phototri_store2(G_D_orientation + 25*i + 4, o7[0], 0);
    phototri_store2(G_D_orientation + 25*i + 6, 0, o8[0]);
    phototri_store2(G_D_orientation + 25*i + 8, o9[0], o10[0]);
    phototri_store2(G_D_orientation + 25*i + 10, o11[0], o12[0]);
    phototri_store2(G_D_orientation + 25*i + 12, o13[0], o14[0]);
    phototri_store2(G_D_orientation + 25*i + 14, o15[0], o16[0]);
    phototri_store2(G_D_orientation + 25*i + 16, o17[0], o18[0]);
    phototri_store2(G_D_orientation + 25*i + 18, o19[0], o20[0]);
    phototri_store2(G_D_orientation + 25*i + 20, o21[0], o22[0]);
    phototri_store2(G_D_orientation + 25*i + 22, o23[0], o24[0]);
    phototri_store2(G_D_orientation + 25*i + 24, o25[0], 0);
    phototri_store2(G_D_orientation + 25*i + 26, 0, o5[1]);
    phototri_store2(G_D_orientation + 25*i + 28, o6[1], o7[1]);
    phototri_store2(G_D_orientation + 25*i + 30, 0, 0);
    phototri_store2(G_D_orientation + 25*i + 32, o8[1], o9[1]);
    phototri_store2(G_D_orientation + 25*i + 34, o10[1], o11[1]);
    phototri_store2(G_D_orientation + 25*i + 36, o12[1], o13[1]);
    phototri_store2(G_D_orientation + 25*i + 38, o14[1], o15[1]);
    phototri_store2(G_D_orientation + 25*i + 40, o16[1], o17[1]);
    phototri_store2(G_D_orientation + 25*i + 42, o18[1], o19[1]);
    phototri_store2(G_D_orientation + 25*i + 44, o20[1], o21[1]);
    phototri_store2(G_D_orientation + 25*i + 46, o22[1], o23[1]);
    phototri_store2(G_D_orientation + 25*i + 48, o24[1], o25[1]);
    const phototri_v2d o26 = -Z2;
    const phototri_v2d o27 = h12 - t12*x;
    const phototri_v2d o28 = h13 + t24*x;
    const phototri_v2d o29 = Y2;
    const phototri_v2d o30 = -X2;
    const phototri_v2d o31 = t34*x + t7*y;
    const phototri_v2d o32 = t18*y + t37*x;
    const phototri_v2d o33 = -X2*by;
    const phototri_v2d o34 = X2*bx_ - bz*t44;
    const phototri_v2d o35 = -t12*t52 - t53*t7;
    const phototri_v2d o36 = -t18*t53 + t24*t52;
    const phototri_v2d o37 = -by*t50 + bz*t47;
    const phototri_v2d o38 = bx_*t50 - bz*t45;
    const phototri_v2d o39 = -t15*t52 + t20*t53 - t35*t54;
    const phototri_v2d o40 = t25*t52 + t26*t53 + t39*t54;
    const phototri_v2d o41 = -by*t51 + bz*t48;
    const phototri_v2d o42 = bx_*t51 - bz*t46;
    const phototri_v2d o43 = -t18*t52 - t24*t53 + t37*t54;
    const phototri_v2d o44 = -t12*t53 - t34*t54 + t52*t7;
    phototri_store2(G_D_obs + 20*i + 0, o26[0], 0);
    phototri_store2(G_D_obs + 20*i + 2, o27[0], o28[0]);
    phototri_store2(G_D_obs + 20*i + 4, o29[0], o30[0]);
    phototri_store2(G_D_obs + 20*i + 6, o31[0], o32[0]);
    phototri_store2(G_D_obs + 20*i + 8, o33[0], o34[0]);
    phototri_store2(G_D_obs + 20*i + 10, o35[0], o36[0]);
    phototri_store2(G_D_obs + 20*i + 12, o37[0], o38[0]);
    phototri_store2(G_D_obs + 20*i + 14, o39[0], o40[0]);
    phototri_store2(G_D_obs + 20*i + 16, o41[0], o42[0]);
    phototri_store2(G_D_obs + 20*i + 18, o43[0], o44[0]);
    phototri_store2(G_D_obs + 20*i + 20, o26[1], 0);
    phototri_store2(G_D_obs + 20*i + 22, o27[1], o28[1]);
    phototri_store2(G_D_obs + 20*i + 24, o29[1], o30[1]);
    phototri_store2(G_D_obs + 20*i + 26, o31[1], o32[1]);
    phototri_store2(G_D_obs + 20*i + 28, o33[1], o34[1]);
    phototri_store2(G_D_obs + 20*i + 30, o35[1], o36[1]);
    phototri_store2(G_D_obs + 20*i + 32, o37[1], o38[1]);
    phototri_store2(G_D_obs + 20*i + 34, o39[1], o40[1]);
    phototri_store2(G_D_obs + 20*i + 36, o41[1], o42[1]);
    phototri_store2(G_D_obs + 20*i + 38, o43[1], o44[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = h0 - t18*yr - t7*xr;
    const double ddX2_dalpha_r_dalpha_r = h1 + t18*yr + t7*xr;
    const double ddX2_dalpha_r_domega_r = h2 - t20*xr - t26*yr;
    const double ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr;
    const double ddX2_domega_r_domega_r = h1 + t17*yr + t6*xr;
    const double ddX2_domega_r_dkappa_r = t15*yr + t25*xr;
    const double t44 = h3 - t12*xr + t24*yr;
    const double t45 = h4 - t15*xr + t25*yr;
    const double t46 = -t18*xr + t7*yr;
    const double t47 = h5 - t35*xr + t39*yr;
    const double t48 = -t34*yr + t37*xr;
    const double t50 = h6 + t20*xr + t26*yr;
    const double t51 = -t12*yr - t24*xr;
    const double t52 = -bz*y + h7;
    const double t53 = bx_*y - by*x;
    const double t54 = bz*x + h8;
    const double t55 = -X2*x - f_*t44;
    const double t56 = -f_*t45 - t50*x;
    const double t57 = -f_*t46 - t51*x;
    const double t58 = -t44*y;
    const double t59 = -t45*y + t47*x;
    const double t60 = -t46*y + t48*x;
    const double ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr;
    const double Y2 = h9 + t34*xr + t37*yr;
    const double ddY2_domega_r_domega_r = h10 - t34*xr - t37*yr;
    const double ddY2_domega_r_dkappa_r = t35*yr + t39*xr;
    const double ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr;
    const double Z2 = h11 + t12*xr - t24*yr;
    const double ddZ2_domega_r_domega_r = h3 - t11*xr + t23*yr;
    const double ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr;
    const double ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr;
    G[5*i + 0] = -X2*f_ - Z2*x;
    G[5*i + 1] = -X2*y + Y2*x;
    G[5*i + 2] = X2*t53 + t44*t52;
    G[5*i + 3] = t45*t52 + t47*t54 + t50*t53;
    G[5*i + 4] = t46*t52 + t48*t54 + t51*t53;
    G_D_orientation[25*i + 0] = 0;
    G_D_orientation[25*i + 1] = 0;
    G_D_orientation[25*i + 2] = t55;
    G_D_orientation[25*i + 3] = t56;
    G_D_orientation[25*i + 4] = t57;
    G_D_orientation[25*i + 5] = 0;
    G_D_orientation[25*i + 6] = 0;
    G_D_orientation[25*i + 7] = t58;
    G_D_orientation[25*i + 8] = t59;
    G_D_orientation[25*i + 9] = t60;
    G_D_orientation[25*i + 10] = t55;
    G_D_orientation[25*i + 11] = t58;
    G_D_orientation[25*i + 12] = ddX2_dalpha_r_dalpha_r*t52 + t44*t53;
    G_D_orientation[25*i + 13] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    G_D_orientation[25*i + 14] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    G_D_orientation[25*i + 15] = t56;
    G_D_orientation[25*i + 16] = t59;
    G_D_orientation[25*i + 17] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    G_D_orientation[25*i + 18] = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53;
    G_D_orientation[25*i + 19] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    G_D_orientation[25*i + 20] = t57;
    G_D_orientation[25*i + 21] = t60;
    G_D_orientation[25*i + 22] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    G_D_orientation[25*i + 23] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    G_D_orientation[25*i + 24] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53;
    G_D_obs[20*i + 0] = -Z2;
    G_D_obs[20*i + 1] = 0;
    G_D_obs[20*i + 2] = h12 - t12*x;
    G_D_obs[20*i + 3] = h13 + t24*x;
    G_D_obs[20*i + 4] = Y2;
    G_D_obs[20*i + 5] = -X2;
    G_D_obs[20*i + 6] = t34*x + t7*y;
    G_D_obs[20*i + 7] = t18*y + t37*x;
    G_D_obs[20*i + 8] = -X2*by;
    G_D_obs[20*i + 9] = X2*bx_ - bz*t44;
    G_D_obs[20*i + 10] = -t12*t52 - t53*t7;
    G_D_obs[20*i + 11] = -t18*t53 + t24*t52;
    G_D_obs[20*i + 12] = -by*t50 + bz*t47;
    G_D_obs[20*i + 13] = bx_*t50 - bz*t45;
    G_D_obs[20*i + 14] = -t15*t52 + t20*t53 - t35*t54;
    G_D_obs[20*i + 15] = t25*t52 + t26*t53 + t39*t54;
    G_D_obs[20*i + 16] = -by*t51 + bz*t48;
    G_D_obs[20*i + 17] = bx_*t51 - bz*t46;
    G_D_obs[20*i + 18] = -t18*t52 - t24*t53 + t37*t54;
    G_D_obs[20*i + 19] = -t12*t53 - t34*t54 + t52*t7;
  }
}

void phototri_coplanarity_dependent_gradient_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_dependent_gradient_aok_batch(c, obs, f + s * 1, angles_right + s * 3, bx + s * 1, byz + s * 2, G, G_D_orientation, G_D_obs);
    obs += c * 4;
    G += c * 5;
    G_D_orientation += c * 25;
    G_D_obs += c * 20;
  }
}

static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int phototri_coplanarity_dependent_gradient_aok_casadi_sp_out0[9] = {5, 1, 0, 5, 0, 1, 2, 3, 4};

int phototri_coplanarity_dependent_gradient_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_r = arg[2] ? arg[2][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(alpha_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(kappa_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t12 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 2, sin(kappa_r));
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(kappa_r));
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(alpha_r));
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double X2 = -f_*t16 + t13*yr - t6*xr;
  const double dX2_dalpha_r = f_*t17 - t10*xr + t15*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t13*xr + t6*yr;
  const double Y2 = f_*t2 + t18*xr + t19*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t12;
  const double dY2_dkappa_r = -t18*yr + t19*xr;
  const double Z2 = -f_*t17 + t10*xr - t15*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t10*yr - t15*xr;
  const double t21 = -by*f_ - bz*y;
  const double t22 = bx_*y - by*x;
  const double t23 = bx_*f_ + bz*x;
  if (res[0]) {
    res[0][0] = -X2*f_ - Z2*x;
    res[0][1] = -X2*y + Y2*x;
    res[0][2] = X2*t22 + dX2_dalpha_r*t21;
    res[0][3] = dX2_domega_r*t21 + dY2_domega_r*t23 + dZ2_domega_r*t22;
    res[0][4] = dX2_dkappa_r*t21 + dY2_dkappa_r*t23 + dZ2_dkappa_r*t22;
  }
  return 0;
}

long long int phototri_coplanarity_dependent_gradient_aok_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_dependent_gradient_aok_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_dependent_gradient_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    default: return 0;
  }
}

const char *phototri_coplanarity_dependent_gradient_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "G";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_in0;
    case 1: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_in1;
    case 2: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_in2;
    case 3: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_in3;
    case 4: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_gradient_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_dependent_gradient_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in5[4] = {5, 1, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out0[26] = {5, 4, 0, 5, 9, 14, 19, 0, 1, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out1[9] = {5, 1, 0, 5, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out2[21] = {5, 3, 0, 5, 10, 15, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out3[7] = {5, 1, 0, 3, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out4[11] = {5, 2, 0, 3, 6, 2, 3, 4, 2, 3, 4};

int jac_phototri_coplanarity_dependent_gradient_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double alpha_r = arg[2] ? arg[2][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(alpha_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_r));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t10 = t0*t4;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_r));
  const double t9 = t1*t3;
  const double t17 = t2*t9;
  const double t18 = t10 + t17;
  const double t14 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_r));
  const double t28 = t14*t3;
  const double t5 = t3*t4;
  const double t6 = t2*t5;
  const double t7 = -t0*t1 + t6;
  const double t20 = t10*t14;
  const double t22 = t0*t1;
  const double t26 = t14*t22;
  const double t33 = t0*t2;
  const double t11 = t10*t2;
  const double t12 = t11 + t9;
  const double t23 = -t2*t22;
  const double t24 = t23 + t5;
  const double t15 = t14*t5;
  const double t25 = -t14*t9;
  const double t30 = t0*t14;
  const double t32 = t2*t3;
  const double t34 = t14*t4;
  const double t35 = t2*t4;
  const double t37 = t1*t14;
  const double t39 = -t1*t2;
  const double X2 = f_*t28 - t18*yr - t7*xr;
  const double ddX2_dalpha_r_dalpha_r = -f_*t28 + t18*yr + t7*xr;
  const double ddX2_dalpha_r_domega_r = -f_*t33 - t20*xr - t26*yr;
  const double ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr;
  const double ddX2_domega_r_domega_r = -f_*t28 + t17*yr + t6*xr;
  const double ddX2_domega_r_dkappa_r = t15*yr + t25*xr;
  const double t44 = f_*t30 - t12*xr + t24*yr;
  const double t45 = -f_*t32 - t15*xr + t25*yr;
  const double t46 = -t18*xr + t7*yr;
  const double t47 = f_*t14 - t35*xr + t39*yr;
  const double t48 = -t34*yr + t37*xr;
  const double t50 = f_*t33 + t20*xr + t26*yr;
  const double t51 = -t12*yr - t24*xr;
  const double t52 = -by*f_ - bz*y;
  const double t53 = bx_*y - by*x;
  const double t54 = bx_*f_ + bz*x;
  const double t55 = -X2*x - f_*t44;
  const double t56 = -f_*t45 - t50*x;
  const double t57 = -f_*t46 - t51*x;
  const double t58 = -t44*y;
  const double t59 = -t45*y + t47*x;
  const double t60 = -t46*y + t48*x;
  const double ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr;
  const double Y2 = f_*t2 + t34*xr + t37*yr;
  const double ddY2_domega_r_domega_r = -f_*t2 - t34*xr - t37*yr;
  const double ddY2_domega_r_dkappa_r = t35*yr + t39*xr;
  const double ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr;
  const double Z2 = -f_*t30 + t12*xr - t24*yr;
  const double ddZ2_domega_r_domega_r = f_*t30 - t11*xr + t23*yr;
  const double ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr;
  const double ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr;
  if (res[0]) {
    res[0][0] = -Z2;
    res[0][1] = Y2;
    res[0][2] = -X2*by;
    res[0][3] = -by*t50 + bz*t47;
    res[0][4] = -by*t51 + bz*t48;
    res[0][5] = -X2;
    res[0][6] = X2*bx_ - bz*t44;
    res[0][7] = bx_*t50 - bz*t45;
    res[0][8] = bx_*t51 - bz*t46;
    res[0][9] = f_*t7 - t12*x;
    res[0][10] = t34*x + t7*y;
    res[0][11] = -t12*t52 - t53*t7;
    res[0][12] = -t15*t52 + t20*t53 - t35*t54;
    res[0][13] = -t18*t52 - t24*t53 + t37*t54;
    res[0][14] = f_*t18 + t24*x;
    res[0][15] = t18*y + t37*x;
    res[0][16] = -t18*t53 + t24*t52;
    res[0][17] = t25*t52 + t26*t53 + t39*t54;
    res[0][18] = -t12*t53 - t34*t54 + t52*t7;
  }
  if (res[1]) {
    res[1][0] = -X2 - f_*t28 + t30*x;
    res[1][1] = t2*x - t28*y;
    res[1][2] = -by*t44 + t28*t53 + t30*t52;
    res[1][3] = bx_*t47 - by*t45 + t14*t54 - t32*t52 + t33*t53;
    res[1][4] = bx_*t48 - by*t46;
  }
  if (res[2]) {
    res[2][0] = t55;
    res[2][1] = t58;
    res[2][2] = ddX2_dalpha_r_dalpha_r*t52 + t44*t53;
    res[2][3] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    res[2][4] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    res[2][5] = t56;
    res[2][6] = t59;
    res[2][7] = ddX2_dalpha_r_domega_r*t52 + t45*t53;
    res[2][8] = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53;
    res[2][9] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    res[2][10] = t57;
    res[2][11] = t60;
    res[2][12] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53;
    res[2][13] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53;
    res[2][14] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53;
  }
  if (res[3]) {
    res[3][0] = X2*y;
    res[3][1] = f_*t47 + t50*y;
    res[3][2] = f_*t48 + t51*y;
  }
  if (res[4]) {
    res[4][0] = t55;
    res[4][1] = t56;
    res[4][2] = t57;
    res[4][3] = t58;
    res[4][4] = t59;
    res[4][5] = t60;
  }
  return 0;
}

long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_dependent_gradient_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    case 5: return "out_G";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_dependent_gradient_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_G_obs";
    case 1: return "jac_G_f";
    case 2: return "jac_G_angles_right";
    case 3: return "jac_G_bx";
    case 4: return "jac_G_byz";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_dependent_gradient_aok_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_dependent_gradient_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_coplanarity_independent_opk: Coplanarity condition, independent pair (base along X, angles of both photos), omega-phi-kappa.
 *
 * F = bx (Y1' Z2' - Z1' Y2'). Angles: omega-phi-kappa (Western practice): M = R_x(omega)
 * R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (omega, phi, kappa)
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa)
 *   bx[1]          [model units] base component along the model X axis (sets the scale)
 * Outputs (double *, row-major, all written):
 *   F[1]           1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
 *   F_D_angles[6]  1x6 Jacobian, row-major: [6*i + j] = d F[i] / d col j; 1x6: columns the left angles, then the right angles
 *   F_D_obs[4]     1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
 * Operations: 43 add/sub, 111 mul, 12 sin/cos/atan
 */
void phototri_coplanarity_independent_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(phi_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_l));
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_l));
  const double db3_l_dphi_l = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t19 = PHOTOTRI_TRIG(sincos_c, 4, cos(phi_r));
  const double t20 = t18*t19;
  const double t28 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double db1_r_dphi_r = t20*t28;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = PHOTOTRI_TRIG(sincos_s, 4, sin(phi_r));
  const double db3_r_dphi_r = t21*t28;
  const double t27 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double t26 = t21*t23;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double t36 = Y2*bx_;
  const double t37 = Y1*bx_;
  const double t38 = Z1*bx_;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  phototri_store2(F_D_angles, -Y1*t36 + Z2*bx_*dY1_domega_l, Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36);
  phototri_store2(F_D_angles + 2, Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36, Y2*t37 - dY2_domega_r*t38);
  phototri_store2(F_D_angles + 4, -dY2_dphi_r*t38 + dZ2_dphi_r*t37, -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37);
  phototri_store2(F_D_obs, Z2*bx_*t11 - t12*t36, Z2*bx_*t14 - t15*t36);
  phototri_store2(F_D_obs + 2, -t29*t38 + t30*t37, -t32*t38 + t33*t37);
#else
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  F_D_angles[0] = -Y1*t36 + Z2*bx_*dY1_domega_l;
  F_D_angles[1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
  F_D_angles[2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
  F_D_angles[3] = Y2*t37 - dY2_domega_r*t38;
  F_D_angles[4] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
  F_D_angles[5] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
  F_D_obs[0] = Z2*bx_*t11 - t12*t36;
  F_D_obs[1] = Z2*bx_*t14 - t15*t36;
  F_D_obs[2] = -t29*t38 + t30*t37;
  F_D_obs[3] = -t32*t38 + t33*t37;
#endif
}

void phototri_coplanarity_independent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(phi_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_l));
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_l));
  const double db3_l_dphi_l = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t19 = PHOTOTRI_TRIG(sincos_c, 4, cos(phi_r));
  const double t20 = t18*t19;
  const double t28 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double db1_r_dphi_r = t20*t28;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = PHOTOTRI_TRIG(sincos_s, 4, sin(phi_r));
  const double db3_r_dphi_r = t21*t28;
  const double t27 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double t26 = t21*t23;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double h0 = -f_*t16;
  const double h1 = f_*t17;
  const double h2 = -db3_l_dphi_l*f_;
  const double h3 = -f_*t17;
  const double h4 = -dc3_l_dphi_l*f_;
  const double h5 = -f_*t34;
  const double h6 = f_*t35;
  const double h7 = -db3_r_dphi_r*f_;
  const double h8 = -f_*t35;
  const double h9 = -dc3_r_dphi_r*f_;
  const double h10 = bx_*t11;
  const double h11 = bx_*t14;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(F + 1*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_angles + 6*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_angles + 6*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(F_D_obs + 4*(i + PHOTOTRI_AHEAD), 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d Y1 = h0 + t11*x + t14*y;
    const phototri_v2d dY1_domega_l = h1 - t12*x - t15*y;
    const phototri_v2d dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y + h2;
    const phototri_v2d dY1_dkappa_l = -t11*y + t14*x;
    const phototri_v2d Z1 = h3 + t12*x + t15*y;
    const phototri_v2d dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y + h4;
    const phototri_v2d dZ1_dkappa_l = -t12*y + t15*x;
    const phototri_v2d Y2 = h5 + t29*xr + t32*yr;
    const phototri_v2d dY2_domega_r = h6 - t30*xr - t33*yr;
    const phototri_v2d dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h7;
    const phototri_v2d dY2_dkappa_r = -t29*yr + t32*xr;
    const phototri_v2d Z2 = h8 + t30*xr + t33*yr;
    const phototri_v2d dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h9;
    const phototri_v2d dZ2_dkappa_r = -t30*yr + t33*xr;
    const phototri_v2d t36 = Y2*bx_;
    const phototri_v2d t37 = Y1*bx_;
    const phototri_v2d t38 = Z1*bx_;
    const phototri_v2d o0 = bx_*(Y1*Z2 - Y2*Z1);
    phototri_store2(F + 1*i + 0, o0[0], o0[1]);
    const phototri_v2d o1 = -Y1*t36 + Z2*bx_*dY1_domega_l;
    const phototri_v2d o2 = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
    const phototri_v2d o3 = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
    const phototri_v2d o4 = Y2*t37 - dY2_domega_r*t38;
    const phototri_v2d o5 = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
    const phototri_v2d o6 = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
    phototri_store2(F_D_angles + 6*i + 0, o1[0], o2[0]);
    phototri_store2(F_D_angles + 6*i + 2, o3[0], o4[0]);
    phototri_store2(F_D_angles + 6*i + 4, o5[0], o6[0]);
    phototri_store2(F_D_angles + 6*i + 6, o1[1], o2[1]);
    phototri_store2(F_D_angles + 6*i + 8, o3[1], o4[1]);
    phototri_store2(F_D_angles + 6*i + 10, o5[1], o6[1]);
    const phototri_v2d o7 = Z2*h10 - t12*t36;
    const phototri_v2d o8 = Z2*h11 - t15*t36;
    const phototri_v2d o9 = -t29*t38 + t30*t37;
    const phototri_v2d o10 = -t32*t38 + t33*t37;
    phototri_store2(F_D_obs + 4*i + 0, o7[0], o8[0]);
    phototri_store2(F_D_obs + 4*i + 2, o9[0], o10[0]);
    phototri_store2(F_D_obs + 4*i + 4, o7[1], o8[1]);
    phototri_store2(F_D_obs + 4*i + 6, o9[1], o10[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double Y1 = h0 + t11*x + t14*y;
    const double dY1_domega_l = h1 - t12*x - t15*y;
    const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y + h2;
    const double dY1_dkappa_l = -t11*y + t14*x;
    const double Z1 = h3 + t12*x + t15*y;
    const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y + h4;
    const double dZ1_dkappa_l = -t12*y + t15*x;
    const double Y2 = h5 + t29*xr + t32*yr;
    const double dY2_domega_r = h6 - t30*xr - t33*yr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h7;
    const double dY2_dkappa_r = -t29*yr + t32*xr;
    const double Z2 = h8 + t30*xr + t33*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h9;
    const double dZ2_dkappa_r = -t30*yr + t33*xr;
    const double t36 = Y2*bx_;
    const double t37 = Y1*bx_;
    const double t38 = Z1*bx_;
    F[1*i + 0] = bx_*(Y1*Z2 - Y2*Z1);
    F_D_angles[6*i + 0] = -Y1*t36 + Z2*bx_*dY1_domega_l;
    F_D_angles[6*i + 1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
    F_D_angles[6*i + 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
    F_D_angles[6*i + 3] = Y2*t37 - dY2_domega_r*t38;
    F_D_angles[6*i + 4] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
    F_D_angles[6*i + 5] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
    F_D_obs[4*i + 0] = Z2*h10 - t12*t36;
    F_D_obs[4*i + 1] = Z2*h11 - t15*t36;
    F_D_obs[4*i + 2] = -t29*t38 + t30*t37;
    F_D_obs[4*i + 3] = -t32*t38 + t33*t37;
  }
}

void phototri_coplanarity_independent_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_independent_opk_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, bx + s * 1, F, F_D_angles, F_D_obs);
    obs += c * 4;
    F += c * 1;
    F_D_angles += c * 6;
    F_D_obs += c * 4;
  }
}

static const long long int phototri_coplanarity_independent_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_independent_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_independent_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_independent_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_independent_opk_casadi_sp_in4[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_independent_opk_casadi_sp_out0[5] = {1, 1, 0, 1, 0};

int phototri_coplanarity_independent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_l = arg[2] ? arg[2][0] : 0.0;
  const double phi_l = arg[2] ? arg[2][1] : 0.0;
  const double kappa_l = arg[2] ? arg[2][2] : 0.0;
  const double omega_r = arg[3] ? arg[3][0] : 0.0;
  const double phi_r = arg[3] ? arg[3][1] : 0.0;
  const double kappa_r = arg[3] ? arg[3][2] : 0.0;
  const double bx_ = arg[4] ? arg[4][0] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(phi_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(phi_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 0, cos(phi_l));
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(Y1*Z2 - Y2*Z1);
  }
  return 0;
}

long long int phototri_coplanarity_independent_opk_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_independent_opk_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_independent_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "bx";
    default: return 0;
  }
}

const char *phototri_coplanarity_independent_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_independent_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_independent_opk_casadi_sp_in0;
    case 1: return phototri_coplanarity_independent_opk_casadi_sp_in1;
    case 2: return phototri_coplanarity_independent_opk_casadi_sp_in2;
    case 3: return phototri_coplanarity_independent_opk_casadi_sp_in3;
    case 4: return phototri_coplanarity_independent_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_independent_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_independent_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_independent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in4[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_in5[4] = {1, 1, 0, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_out0[11] = {1, 4, 0, 1, 2, 3, 4, 0, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_out1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_out2[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_out3[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_independent_opk_casadi_sp_out4[5] = {1, 1, 0, 1, 0};

int jac_phototri_coplanarity_independent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_l = arg[2] ? arg[2][0] : 0.0;
  const double phi_l = arg[2] ? arg[2][1] : 0.0;
  const double kappa_l = arg[2] ? arg[2][2] : 0.0;
  const double omega_r = arg[3] ? arg[3][0] : 0.0;
  const double phi_r = arg[3] ? arg[3][1] : 0.0;
  const double kappa_r = arg[3] ? arg[3][2] : 0.0;
  const double bx_ = arg[4] ? arg[4][0] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(omega_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(phi_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_l));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_l));
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_l));
  const double db3_l_dphi_l = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_l));
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t19 = PHOTOTRI_TRIG(sincos_c, 4, cos(phi_r));
  const double t20 = t18*t19;
  const double t28 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double db1_r_dphi_r = t20*t28;
  const double t23 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = PHOTOTRI_TRIG(sincos_s, 4, sin(phi_r));
  const double db3_r_dphi_r = t21*t28;
  const double t27 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double t8 = t3*t5;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double t26 = t21*t23;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double t36 = Y2*bx_;
  const double t37 = Y1*bx_;
  const double t38 = Z1*bx_;
  if (res[0]) {
    res[0][0] = Z2*bx_*t11 - t12*t36;
    res[0][1] = Z2*bx_*t14 - t15*t36;
    res[0][2] = -t29*t38 + t30*t37;
    res[0][3] = -t32*t38 + t33*t37;
  }
  if (res[1]) {
    res[1][0] = Y2*bx_*t17 + Z1*bx_*t34 - Z2*bx_*t16 - t35*t37;
  }
  if (res[2]) {
    res[2][0] = -Y1*t36 + Z2*bx_*dY1_domega_l;
    res[2][1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
    res[2][2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
  }
  if (res[3]) {
    res[3][0] = Y2*t37 - dY2_domega_r*t38;
    res[3][1] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
    res[3][2] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
  }
  if (res[4]) {
    res[4][0] = Y1*Z2 - Y2*Z1;
  }
  return 0;
}

long long int jac_phototri_coplanarity_independent_opk_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_independent_opk_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_independent_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "bx";
    case 5: return "out_F";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_independent_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_F_obs";
    case 1: return "jac_F_f";
    case 2: return "jac_F_angles_left";
    case 3: return "jac_F_angles_right";
    case 4: return "jac_F_bx";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_independent_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_independent_opk_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_independent_opk_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_independent_opk_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_independent_opk_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_independent_opk_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_independent_opk_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_independent_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_independent_opk_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_independent_opk_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_independent_opk_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_independent_opk_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_independent_opk_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_independent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_coplanarity_dependent_opk: Coplanarity condition, dependent pair (left photo fixed; by, bz, right angles), omega-phi-kappa.
 *
 * F = b . (r1 x r2) with r1 = (x, y, -f). Angles: omega-phi-kappa (Western practice): M =
 * R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa)
 *   bx[1]          [model units] base component along X (fixed: sets the scale)
 *   byz[2]         [model units] base components (by, bz)
 * Outputs (double *, row-major, all written):
 *   F[1]           1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
 *   F_D_orientation[5] 1x5 Jacobian, row-major: [5*i + j] = d F[i] / d col j; 1x5: columns by, bz, then the right angles
 *   F_D_obs[4]     1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
 * Operations: 40 add/sub, 81 mul, 6 sin/cos/atan
 */
void phototri_coplanarity_dependent_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double db1_r_dphi_r = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double db3_r_dphi_r = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double X2 = -f_*t3 + t2*xr - t6*yr;
  const double dX2_dphi_r = -f_*t1 - t4*xr + t8*yr;
  const double dX2_dkappa_r = -t2*yr - t6*xr;
  const double Y2 = -f_*t16 + t11*xr + t14*yr;
  const double dY2_domega_r = f_*t17 - t12*xr - t15*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t11*yr + t14*xr;
  const double Z2 = -f_*t17 + t12*xr + t15*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t12*yr + t15*xr;
  const double t18 = -X2*f_ - Z2*x;
  const double t19 = -X2*y + Y2*x;
  const double t20 = bx_*f_ + bz*x;
  const double t21 = bx_*y - by*x;
  const double t22 = -by*f_ - bz*y;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  F[0] = bx_*(Y2*f_ + Z2*y) + by*t18 + bz*t19;
  phototri_store2(F_D_orientation, t18, t19);
  phototri_store2(F_D_orientation + 2, Y2*t21 + dY2_domega_r*t20, dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21);
  F_D_orientation[4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
  phototri_store2(F_D_obs, Y2*bz - Z2*by, -X2*bz + Z2*bx_);
  phototri_store2(F_D_obs + 2, t11*t20 + t12*t21 + t2*t22, t14*t20 + t15*t21 - t22*t6);
#else
  F[0] = bx_*(Y2*f_ + Z2*y) + by*t18 + bz*t19;
  F_D_orientation[0] = t18;
  F_D_orientation[1] = t19;
  F_D_orientation[2] = Y2*t21 + dY2_domega_r*t20;
  F_D_orientation[3] = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21;
  F_D_orientation[4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
  F_D_obs[0] = Y2*bz - Z2*by;
  F_D_obs[1] = -X2*bz + Z2*bx_;
  F_D_obs[2] = t11*t20 + t12*t21 + t2*t22;
  F_D_obs[3] = t14*t20 + t15*t21 - t22*t6;
#endif
}

void phototri_coplanarity_dependent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double db1_r_dphi_r = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double db3_r_dphi_r = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double h0 = -f_*t3;
  const double h1 = -f_*t1;
  const double h2 = -f_*t16;
  const double h3 = f_*t17;
  const double h4 = -db3_r_dphi_r*f_;
  const double h5 = -f_*t17;
  const double h6 = -dc3_r_dphi_r*f_;
  const double h7 = bx_*f_;
  const double h8 = -by*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(F + 1*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_orientation + 5*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(F_D_orientation + 5*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(F_D_obs + 4*(i + PHOTOTRI_AHEAD), 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X2 = h0 + t2*xr - t6*yr;
    const phototri_v2d dX2_dphi_r = h1 - t4*xr + t8*yr;
    const phototri_v2d dX2_dkappa_r = -t2*yr - t6*xr;
    const phototri_v2d Y2 = h2 + t11*xr + t14*yr;
    const phototri_v2d dY2_domega_r = h3 - t12*xr - t15*yr;
    const phototri_v2d dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h4;
    const phototri_v2d dY2_dkappa_r = -t11*yr + t14*xr;
    const phototri_v2d Z2 = h5 + t12*xr + t15*yr;
    const phototri_v2d dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h6;
    const phototri_v2d dZ2_dkappa_r = -t12*yr + t15*xr;
    const phototri_v2d t18 = -X2*f_ - Z2*x;
    const phototri_v2d t19 = -X2*y + Y2*x;
    const phototri_v2d t20 = bz*x + h7;
    const phototri_v2d t21 = bx_*y - by*x;
    const phototri_v2d t22 = -bz*y + h8;
    const phototri_v2d o0 = bx_*(Y2*f_ + Z2*y) + by*t18 + bz*t19;
    phototri_store2(F + 1*i + 0, o0[0], o0[1]);
    const phototri_v2d o1 = t18;
    const phototri_v2d o2 = t19;
    const phototri_v2d o3 = Y2*t21 + dY2_domega_r*t20;
    const phototri_v2d o4 = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21;
    const phototri_v2d o5 = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
    phototri_store2(F_D_orientation + 5*i + 0, o1[0], o2[0]);
    phototri_store2(F_D_orientation + 5*i + 2, o3[0], o4[0]);
    phototri_store2(F_D_orientation + 5*i + 4, o5[0], o1[1]);
    phototri_store2(F_D_orientation + 5*i + 6, o2[1], o3[1]);
    phototri_store2(F_D_orientation + 5*i + 8, o4[1], o5[1]);
    const phototri_v2d o6 = Y2*bz - Z2*by;
    const phototri_v2d o7 = -X2*bz + Z2*bx_;
    const phototri_v2d o8 = t11*t20 + t12*t21 + t2*t22;
    const phototri_v2d o9 = t14*t20 + t15*t21 - t22*t6;
    phototri_store2(F_D_obs + 4*i + 0, o6[0], o7[0]);
    phototri_store2(F_D_obs + 4*i + 2, o8[0], o9[0]);
    phototri_store2(F_D_obs + 4*i + 4, o6[1], o7[1]);
    phototri_store2(F_D_obs + 4*i + 6, o8[1], o9[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = h0 + t2*xr - t6*yr;
    const double dX2_dphi_r = h1 - t4*xr + t8*yr;
    const double dX2_dkappa_r = -t2*yr - t6*xr;
    const double Y2 = h2 + t11*xr + t14*yr;
    const double dY2_domega_r = h3 - t12*xr - t15*yr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h4;
    const double dY2_dkappa_r = -t11*yr + t14*xr;
    const double Z2 = h5 + t12*xr + t15*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h6;
    const double dZ2_dkappa_r = -t12*yr + t15*xr;
    const double t18 = -X2*f_ - Z2*x;
    const double t19 = -X2*y + Y2*x;
    const double t20 = bz*x + h7;
    const double t21 = bx_*y - by*x;
    const double t22 = -bz*y + h8;
    F[1*i + 0] = bx_*(Y2*f_ + Z2*y) + by*t18 + bz*t19;
    F_D_orientation[5*i + 0] = t18;
    F_D_orientation[5*i + 1] = t19;
    F_D_orientation[5*i + 2] = Y2*t21 + dY2_domega_r*t20;
    F_D_orientation[5*i + 3] = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21;
    F_D_orientation[5*i + 4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
    F_D_obs[4*i + 0] = Y2*bz - Z2*by;
    F_D_obs[4*i + 1] = -X2*bz + Z2*bx_;
    F_D_obs[4*i + 2] = t11*t20 + t12*t21 + t2*t22;
    F_D_obs[4*i + 3] = t14*t20 + t15*t21 - t22*t6;
  }
}

void phototri_coplanarity_dependent_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_dependent_opk_batch(c, obs, f + s * 1, angles_right + s * 3, bx + s * 1, byz + s * 2, F, F_D_orientation, F_D_obs);
    obs += c * 4;
    F += c * 1;
    F_D_orientation += c * 5;
    F_D_obs += c * 4;
  }
}

static const long long int phototri_coplanarity_dependent_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_dependent_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_dependent_opk_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_opk_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int phototri_coplanarity_dependent_opk_casadi_sp_out0[5] = {1, 1, 0, 1, 0};

int phototri_coplanarity_dependent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][0] : 0.0;
  const double phi_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(kappa_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_r));
  const double a1_r = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_r));
  const double a2_r = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_r));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_r));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_r));
  const double t7 = t0*t6;
  const double b1_r = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_r = t0*t4 - t3*t8;
  const double b3_r = -t1*t6;
  const double c1_r = -t0*t3*t4 + t8;
  const double c2_r = t3*t5 + t7;
  const double c3_r = t1*t4;
  const double X2 = a1_r*xr + a2_r*yr - f_*t3;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(Y2*f_ + Z2*y) + by*(-X2*f_ - Z2*x) + bz*(-X2*y + Y2*x);
  }
  return 0;
}

long long int phototri_coplanarity_dependent_opk_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_dependent_opk_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_dependent_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    default: return 0;
  }
}

const char *phototri_coplanarity_dependent_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "F";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_opk_casadi_sp_in0;
    case 1: return phototri_coplanarity_dependent_opk_casadi_sp_in1;
    case 2: return phototri_coplanarity_dependent_opk_casadi_sp_in2;
    case 3: return phototri_coplanarity_dependent_opk_casadi_sp_in3;
    case 4: return phototri_coplanarity_dependent_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_dependent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_in5[4] = {1, 1, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_out0[11] = {1, 4, 0, 1, 2, 3, 4, 0, 0, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_out1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_out2[9] = {1, 3, 0, 1, 2, 3, 0, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_out3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_opk_casadi_sp_out4[7] = {1, 2, 0, 1, 2, 0, 0};

int jac_phototri_coplanarity_dependent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][0] : 0.0;
  const double phi_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double db1_r_dphi_r = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double db3_r_dphi_r = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double X2 = -f_*t3 + t2*xr - t6*yr;
  const double dX2_dphi_r = -f_*t1 - t4*xr + t8*yr;
  const double dX2_dkappa_r = -t2*yr - t6*xr;
  const double Y2 = -f_*t16 + t11*xr + t14*yr;
  const double dY2_domega_r = f_*t17 - t12*xr - t15*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t11*yr + t14*xr;
  const double Z2 = -f_*t17 + t12*xr + t15*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t12*yr + t15*xr;
  const double t18 = -by*f_ - bz*y;
  const double t19 = bx_*f_ + bz*x;
  const double t20 = bx_*y - by*x;
  if (res[0]) {
    res[0][0] = Y2*bz - Z2*by;
    res[0][1] = -X2*bz + Z2*bx_;
    res[0][2] = t11*t19 + t12*t20 + t18*t2;
    res[0][3] = t14*t19 + t15*t20 - t18*t6;
  }
  if (res[1]) {
    res[1][0] = -X2*by + Y2*bx_ - t16*t19 - t17*t20 - t18*t3;
  }
  if (res[2]) {
    res[2][0] = Y2*t20 + dY2_domega_r*t19;
    res[2][1] = dX2_dphi_r*t18 + dY2_dphi_r*t19 + dZ2_dphi_r*t20;
    res[2][2] = dX2_dkappa_r*t18 + dY2_dkappa_r*t19 + dZ2_dkappa_r*t20;
  }
  if (res[3]) {
    res[3][0] = Y2*f_ + Z2*y;
  }
  if (res[4]) {
    res[4][0] = -X2*f_ - Z2*x;
    res[4][1] = -X2*y + Y2*x;
  }
  return 0;
}

long long int jac_phototri_coplanarity_dependent_opk_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_dependent_opk_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_dependent_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    case 5: return "out_F";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_dependent_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_F_obs";
    case 1: return "jac_F_f";
    case 2: return "jac_F_angles_right";
    case 3: return "jac_F_bx";
    case 4: return "jac_F_byz";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_dependent_opk_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_opk_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_dependent_opk_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_dependent_opk_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_dependent_opk_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_dependent_opk_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_dependent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_coplanarity_dependent_gradient_opk: Gradient of the dependent-pair coplanarity condition w.r.t. (by, bz, right angles) and its second derivatives, omega-phi-kappa.
 *
 * G = dF/d(by, bz, angles_right) with F of coplanarity_dependent; G_D_orientation =
 * d2F/drho2 (5x5, symmetric), G_D_obs = d2F/drho dlambda (5x4): the derivatives behind
 * dg/drho and dg/dlambda of the relative orientation's normal equations. Angles: omega-
 * phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa)
 *   bx[1]          [model units] base component along X (fixed: sets the scale)
 *   byz[2]         [model units] base components (by, bz)
 * Outputs (double *, row-major, all written):
 *   G[5]           5 values [model units * mm^2 per unit of (by, bz, angles)]: dF/d(by, bz, angles_right)
 *   G_D_orientation[25] 5x5 Jacobian, row-major: [5*i + j] = d G[i] / d col j; 5x5: columns by, bz, then the right angles
 *   G_D_obs[20]    5x4 Jacobian, row-major: [4*i + j] = d G[i] / d col j; 5x4: columns x, y, x', y'
 * Operations: 84 add/sub, 163 mul, 6 sin/cos/atan
 */
void phototri_coplanarity_dependent_gradient_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t11 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double t4 = t0*t3;
  const double ddc1_r_dphi_r_dphi_r = t11*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t7 = t1*t6;
  const double t10 = t3*t6;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t13 = t12*t4;
  const double t14 = t11*t6 + t13;
  const double t18 = t10*t12;
  const double t19 = -t0*t11 + t18;
  const double t30 = t1*t12;
  const double t15 = -t0*t11*t3 + t12*t6;
  const double t17 = t12*t2;
  const double t22 = t11*t2;
  const double t23 = t10*t11;
  const double t24 = t0*t12 + t23;
  const double t26 = -t12*t7;
  const double t27 = t11*t7;
  const double t32 = t1*t11;
  const double t34 = t12*t3;
  const double t35 = t11*t3;
  const double X2 = -f_*t3 + t2*xr - t7*yr;
  const double ddX2_dphi_r_dphi_r = f_*t3 - t2*xr + t7*yr;
  const double ddX2_dphi_r_dkappa_r = t10*xr + t4*yr;
  const double ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr;
  const double Y2 = f_*t30 + t14*xr - t19*yr;
  const double t38 = -f_*t1 + t10*yr - t4*xr;
  const double t39 = -t2*yr - t7*xr;
  const double t40 = f_*t32 - t15*xr - t24*yr;
  const double t41 = -f_*t34 + t17*xr + t26*yr;
  const double t42 = -t14*yr - t19*xr;
  const double t44 = f_*t35 - t22*xr + t27*yr;
  const double t45 = -t15*yr + t24*xr;
  const double t46 = bx_*f_ + bz*x;
  const double t47 = bx_*y - by*x;
  const double t48 = -by*f_ - bz*y;
  const double t49 = -Y2*x;
  const double t50 = -f_*t38 - t44*x;
  const double t51 = -f_*t39 - t45*x;
  const double t52 = t40*x;
  const double t53 = -t38*y + t41*x;
  const double t54 = -t39*y + t42*x;
  const double ddY2_domega_r_domega_r = -f_*t30 - t14*xr + t19*yr;
  const double ddY2_domega_r_dphi_r = -f_*t35 + t22*xr - t27*yr;
  const double ddY2_domega_r_dkappa_r = t15*yr - t24*xr;
  const double ddY2_dphi_r_dphi_r = -f_*t30 - t13*xr + t18*yr;
  const double ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr;
  const double ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr;
  const double Z2 = -f_*t32 + t15*xr + t24*yr;
  const double ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + f_*t32 - t23*yr;
  const double ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr;
  const double ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(G, -X2*f_ - Z2*x, -X2*y + Y2*x);
  phototri_store2(G + 2, Y2*t47 + t40*t46, t38*t48 + t41*t46 + t44*t47);
  G[4] = t39*t48 + t42*t46 + t45*t47;
  phototri_store2(G_D_orientation, 0, 0);
  phototri_store2(G_D_orientation + 2, t49, t50);
  phototri_store2(G_D_orientation + 4, t51, 0);
  phototri_store2(G_D_orientation + 6, 0, t52);
  phototri_store2(G_D_orientation + 8, t53, t54);
  phototri_store2(G_D_orientation + 10, t49, t52);
  phototri_store2(G_D_orientation + 12, ddY2_domega_r_domega_r*t46 + t40*t47, ddY2_domega_r_dphi_r*t46 + t41*t47);
  phototri_store2(G_D_orientation + 14, ddY2_domega_r_dkappa_r*t46 + t42*t47, t50);
  phototri_store2(G_D_orientation + 16, t53, ddY2_domega_r_dphi_r*t46 + t41*t47);
  phototri_store2(G_D_orientation + 18, ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47, ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47);
  phototri_store2(G_D_orientation + 20, t51, t54);
  phototri_store2(G_D_orientation + 22, ddY2_domega_r_dkappa_r*t46 + t42*t47, ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47);
  G_D_orientation[24] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47;
  phototri_store2(G_D_obs, -Z2, 0);
  phototri_store2(G_D_obs + 2, -f_*t2 - t15*x, f_*t7 - t24*x);
  phototri_store2(G_D_obs + 4, Y2, -X2);
  phototri_store2(G_D_obs + 6, t14*x - t2*y, -t19*x + t7*y);
  phototri_store2(G_D_obs + 8, -Y2*by + bz*t40, Y2*bx_);
  phototri_store2(G_D_obs + 10, t14*t47 - t15*t46, -t19*t47 - t24*t46);
  phototri_store2(G_D_obs + 12, -by*t44 + bz*t41, bx_*t44 - bz*t38);
  phototri_store2(G_D_obs + 14, t17*t46 - t22*t47 - t4*t48, t10*t48 + t26*t46 + t27*t47);
  phototri_store2(G_D_obs + 16, -by*t45 + bz*t42, bx_*t45 - bz*t39);
  phototri_store2(G_D_obs + 18, -t19*t46 + t24*t47 - t48*t7, -t14*t46 - t15*t47 - t2*t48);
#else
  G[0] = -X2*f_ - Z2*x;
  G[1] = -X2*y + Y2*x;
  G[2] = Y2*t47 + t40*t46;
  G[3] = t38*t48 + t41*t46 + t44*t47;
  G[4] = t39*t48 + t42*t46 + t45*t47;
  G_D_orientation[0] = 0;
  G_D_orientation[1] = 0;
  G_D_orientation[2] = t49;
  G_D_orientation[3] = t50;
  G_D_orientation[4] = t51;
  G_D_orientation[5] = 0;
  G_D_orientation[6] = 0;
  G_D_orientation[7] = t52;
  G_D_orientation[8] = t53;
  G_D_orientation[9] = t54;
  G_D_orientation[10] = t49;
  G_D_orientation[11] = t52;
  G_D_orientation[12] = ddY2_domega_r_domega_r*t46 + t40*t47;
  G_D_orientation[13] = ddY2_domega_r_dphi_r*t46 + t41*t47;
  G_D_orientation[14] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
  G_D_orientation[15] = t50;
  G_D_orientation[16] = t53;
  G_D_orientation[17] = ddY2_domega_r_dphi_r*t46 + t41*t47;
  G_D_orientation[18] = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47;
  G_D_orientation[19] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
  G_D_orientation[20] = t51;
  G_D_orientation[21] = t54;
  G_D_orientation[22] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
  G_D_orientation[23] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
  G_D_orientation[24] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47;
  G_D_obs[0] = -Z2;
  G_D_obs[1] = 0;
  G_D_obs[2] = -f_*t2 - t15*x;
  G_D_obs[3] = f_*t7 - t24*x;
  G_D_obs[4] = Y2;
  G_D_obs[5] = -X2;
  G_D_obs[6] = t14*x - t2*y;
  G_D_obs[7] = -t19*x + t7*y;
  G_D_obs[8] = -Y2*by + bz*t40;
  G_D_obs[9] = Y2*bx_;
  G_D_obs[10] = t14*t47 - t15*t46;
  G_D_obs[11] = -t19*t47 - t24*t46;
  G_D_obs[12] = -by*t44 + bz*t41;
  G_D_obs[13] = bx_*t44 - bz*t38;
  G_D_obs[14] = t17*t46 - t22*t47 - t4*t48;
  G_D_obs[15] = t10*t48 + t26*t46 + t27*t47;
  G_D_obs[16] = -by*t45 + bz*t42;
  G_D_obs[17] = bx_*t45 - bz*t39;
  G_D_obs[18] = -t19*t46 + t24*t47 - t48*t7;
  G_D_obs[19] = -t14*t46 - t15*t47 - t2*t48;
#endif
}

void phototri_coplanarity_dependent_gradient_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t11 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double t4 = t0*t3;
  const double ddc1_r_dphi_r_dphi_r = t11*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t7 = t1*t6;
  const double t10 = t3*t6;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t13 = t12*t4;
  const double t14 = t11*t6 + t13;
  const double t18 = t10*t12;
  const double t19 = -t0*t11 + t18;
  const double t30 = t1*t12;
  const double t15 = -t0*t11*t3 + t12*t6;
  const double t17 = t12*t2;
  const double t22 = t11*t2;
  const double t23 = t10*t11;
  const double t24 = t0*t12 + t23;
  const double t26 = -t12*t7;
  const double t27 = t11*t7;
  const double t32 = t1*t11;
  const double t34 = t12*t3;
  const double t35 = t11*t3;
  const double h0 = -f_*t3;
  const double h1 = f_*t3;
  const double h2 = f_*t30;
  const double h3 = -f_*t1;
  const double h4 = f_*t32;
  const double h5 = -f_*t34;
  const double h6 = f_*t35;
  const double h7 = bx_*f_;
  const double h8 = -by*f_;
  const double h9 = -f_*t30;
  const double h10 = -f_*t35;
  const double h11 = -f_*t32;
  const double h12 = -f_*t2;
  const double h13 = f_*t7;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(G + 5*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G + 5*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(G_D_orientation + 25*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(G_D_obs + 20*(i + PHOTOTRI_AHEAD) + 32, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X2 = h0 + t2*xr - t7*yr;
    const phototri_v2d ddX2_dphi_r_dphi_r = h1 - t2*xr + t7*yr;
    const phototri_v2d ddX2_dphi_r_dkappa_r = t10*xr + t4*yr;
    const phototri_v2d ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr;
    const phototri_v2d Y2 = h2 + t14*xr - t19*yr;
    const phototri_v2d t38 = h3 + t10*yr - t4*xr;
    const phototri_v2d t39 = -t2*yr - t7*xr;
    const phototri_v2d t40 = h4 - t15*xr - t24*yr;
    const phototri_v2d t41 = h5 + t17*xr + t26*yr;
    const phototri_v2d t42 = -t14*yr - t19*xr;
    const phototri_v2d t44 = h6 - t22*xr + t27*yr;
    const phototri_v2d t45 = -t15*yr + t24*xr;
    const phototri_v2d t46 = bz*x + h7;
    const phototri_v2d t47 = bx_*y - by*x;
    const phototri_v2d t48 = -bz*y + h8;
    const phototri_v2d t49 = -Y2*x;
    const phototri_v2d t50 = -f_*t38 - t44*x;
    const phototri_v2d t51 = -f_*t39 - t45*x;
    const phototri_v2d t52 = t40*x;
    const phototri_v2d t53 = -t38*y + t41*x;
    const phototri_v2d t54 = -t39*y + t42*x;
    const phototri_v2d ddY2_domega_r_domega_r = h9 - t14*xr + t19*yr;
    const phototri_v2d ddY2_domega_r_dphi_r = h10 + t22*xr - t27*yr;
    const phototri_v2d ddY2_domega_r_dkappa_r = t15*yr - t24*xr;
    const phototri_v2d ddY2_dphi_r_dphi_r = h9 - t13*xr + t18*yr;
    const phototri_v2d ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr;
    const phototri_v2d ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr;
    const phototri_v2d Z2 = h11 + t15*xr + t24*yr;
    const phototri_v2d ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + h4 - t23*yr;
    const phototri_v2d ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr;
    const phototri_v2d ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr;
    const phototri_v2d o0 = -X2*f_ - Z2*x;
    const phototri_v2d o1 = -X2*y + Y2*x;
    const phototri_v2d o2 = Y2*t47 + t40*t46;
    const phototri_v2d o3 = t38*t48 + t41*t46 + t44*t47;
    const phototri_v2d o4 = t39*t48 + t42*t46 + t45*t47;
    phototri_store2(G + 5*i + 0, o0[0], o1[0]);
    phototri_store2(G + 5*i + 2, o2[0], o3[0]);
    phototri_store2(G + 5*i + 4, o4[0], o0[1]);
    phototri_store2(G + 5*i + 6, o1[1], o2[1]);
    phototri_store2(G + 5*i + 8, o3[1], o4[1]);
    const phototri_v2d o5 = t49;
    const phototri_v2d o6 = t50;
    const phototri_v2d o7 = t51;
    const phototri_v2d o8 = t52;
    const phototri_v2d o9 = t53;
    const phototri_v2d o10 = t54;
    const phototri_v2d o11 = t49;
    const phototri_v2d o12 = t52;
    const phototri_v2d o13 = ddY2_domega_r_domega_r*t46 + t40*t47;
    const phototri_v2d o14 = ddY2_domega_r_dphi_r*t46 + t41*t47;
    const phototri_v2d o15 = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    const phototri_v2d o16 = t50;
    const phototri_v2d o17 = t53;
    const phototri_v2d o18 = ddY2_domega_r_dphi_r*t46 + t41*t47;
    const phototri_v2d o19 = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47;
    const phototri_v2d o20 = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    const phototri_v2d o21 = t51;
    const phototri_v2d o22 = t54;
    const phototri_v2d o23 = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    const phototri_v2d o24 = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    const phototri_v2d o25 = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47;
    phototri_store2(G_D_orientation + 25*i + 0, 0, 0);
    phototri_store2(G_D_orientation + 25*i + 2, o5[0], o6[0]);
    phototri_store2(G_D_orientation + 25*i + 4, o7[0], 0);
    phototri_store2(G_D_orientation + 25*i + 6, 0, o8[0]);
    phototri_store2(G_D_orientation + 25*i + 8, o9[0], o10[0]);
    phototri_store2(G_D_orientation + 25*i + 10, o11[0], o12[0]);
    phototri_store2(G_D_orientation + 25*i + 12, o13[0], o14[0]);
    phototri_store2(G_D_orientation + 25*i + 14, o15[0], o16[0]);
    phototri_store2(G_D_orientation + 25*i + 16, o17[0], o18[0]);
    phototri_store2(G_D_orientation + 25*i + 18, o19[0], o20[0]);
    phototri_store2(G_D_orientation + 25*i + 20, o21[0], o22[0]);
    phototri_store2(G_D_orientation + 25*i + 22, o23[0], o24[0]);
    phototri_store2(G_D_orientation + 25*i + 24, o25[0], 0);
    phototri_store2(G_D_orientation + 25*i + 26, 0, o5[1]);
    phototri_store2(G_D_orientation + 25*i + 28, o6[1], o7[1]);
    phototri_store2(G_D_orientation + 25*i + 30, 0, 0);
    phototri_store2(G_D_orientation + 25*i + 32, o8[1], o9[1]);
    phototri_store2(G_D_orientation + 25*i + 34, o10[1], o11[1]);
    phototri_store2(G_D_orientation + 25*i + 36, o12[1], o13[1]);
    phototri_store2(G_D_orientation + 25*i + 38, o14[1], o15[1]);
    phototri_store2(G_D_orientation + 25*i + 40, o16[1], o17[1]);
    phototri_store2(G_D_orientation + 25*i + 42, o18[1], o19[1]);
    phototri_store2(G_D_orientation + 25*i + 44, o20[1], o21[1]);
    phototri_store2(G_D_orientation + 25*i + 46, o22[1], o23[1]);
    phototri_store2(G_D_orientation + 25*i + 48, o24[1], o25[1]);
    const phototri_v2d o26 = -Z2;
    const phototri_v2d o27 = h12 - t15*x;
    const phototri_v2d o28 = h13 - t24*x;
    const phototri_v2d o29 = Y2;
    const phototri_v2d o30 = -X2;
    const phototri_v2d o31 = t14*x - t2*y;
    const phototri_v2d o32 = -t19*x + t7*y;
    const phototri_v2d o33 = -Y2*by + bz*t40;
    const phototri_v2d o34 = Y2*bx_;
    const phototri_v2d o35 = t14*t47 - t15*t46;
    const phototri_v2d o36 = -t19*t47 - t24*t46;
    const phototri_v2d o37 = -by*t44 + bz*t41;
    const phototri_v2d o38 = bx_*t44 - bz*t38;
    const phototri_v2d o39 = t17*t46 - t22*t47 - t4*t48;
    const phototri_v2d o40 = t10*t48 + t26*t46 + t27*t47;
    const phototri_v2d o41 = -by*t45 + bz*t42;
    const phototri_v2d o42 = bx_*t45 - bz*t39;
    const phototri_v2d o43 = -t19*t46 + t24*t47 - t48*t7;
    const phototri_v2d o44 = -t14*t46 - t15*t47 - t2*t48;
    phototri_store2(G_D_obs + 20*i + 0, o26[0], 0);
    phototri_store2(G_D_obs + 20*i + 2, o27[0], o28[0]);
    phototri_store2(G_D_obs + 20*i + 4, o29[0], o30[0]);
    phototri_store2(G_D_obs + 20*i + 6, o31[0], o32[0]);
    phototri_store2(G_D_obs + 20*i + 8, o33[0], o34[0]);
    phototri_store2(G_D_obs + 20*i + 10, o35[0], o36[0]);
    phototri_store2(G_D_obs + 20*i + 12, o37[0], o38[0]);
    phototri_store2(G_D_obs + 20*i + 14, o39[0], o40[0]);
    phototri_store2(G_D_obs + 20*i + 16, o41[0], o42[0]);
    phototri_store2(G_D_obs + 20*i + 18, o43[0], o44[0]);
    phototri_store2(G_D_obs + 20*i + 20, o26[1], 0);
    phototri_store2(G_D_obs + 20*i + 22, o27[1], o28[1]);
    phototri_store2(G_D_obs + 20*i + 24, o29[1], o30[1]);
    phototri_store2(G_D_obs + 20*i + 26, o31[1], o32[1]);
    phototri_store2(G_D_obs + 20*i + 28, o33[1], o34[1]);
    phototri_store2(G_D_obs + 20*i + 30, o35[1], o36[1]);
    phototri_store2(G_D_obs + 20*i + 32, o37[1], o38[1]);
    phototri_store2(G_D_obs + 20*i + 34, o39[1], o40[1]);
    phototri_store2(G_D_obs + 20*i + 36, o41[1], o42[1]);
    phototri_store2(G_D_obs + 20*i + 38, o43[1], o44[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = h0 + t2*xr - t7*yr;
    const double ddX2_dphi_r_dphi_r = h1 - t2*xr + t7*yr;
    const double ddX2_dphi_r_dkappa_r = t10*xr + t4*yr;
    const double ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr;
    const double Y2 = h2 + t14*xr - t19*yr;
    const double t38 = h3 + t10*yr - t4*xr;
    const double t39 = -t2*yr - t7*xr;
    const double t40 = h4 - t15*xr - t24*yr;
    const double t41 = h5 + t17*xr + t26*yr;
    const double t42 = -t14*yr - t19*xr;
    const double t44 = h6 - t22*xr + t27*yr;
    const double t45 = -t15*yr + t24*xr;
    const double t46 = bz*x + h7;
    const double t47 = bx_*y - by*x;
    const double t48 = -bz*y + h8;
    const double t49 = -Y2*x;
    const double t50 = -f_*t38 - t44*x;
    const double t51 = -f_*t39 - t45*x;
    const double t52 = t40*x;
    const double t53 = -t38*y + t41*x;
    const double t54 = -t39*y + t42*x;
    const double ddY2_domega_r_domega_r = h9 - t14*xr + t19*yr;
    const double ddY2_domega_r_dphi_r = h10 + t22*xr - t27*yr;
    const double ddY2_domega_r_dkappa_r = t15*yr - t24*xr;
    const double ddY2_dphi_r_dphi_r = h9 - t13*xr + t18*yr;
    const double ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr;
    const double ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr;
    const double Z2 = h11 + t15*xr + t24*yr;
    const double ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + h4 - t23*yr;
    const double ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr;
    const double ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr;
    G[5*i + 0] = -X2*f_ - Z2*x;
    G[5*i + 1] = -X2*y + Y2*x;
    G[5*i + 2] = Y2*t47 + t40*t46;
    G[5*i + 3] = t38*t48 + t41*t46 + t44*t47;
    G[5*i + 4] = t39*t48 + t42*t46 + t45*t47;
    G_D_orientation[25*i + 0] = 0;
    G_D_orientation[25*i + 1] = 0;
    G_D_orientation[25*i + 2] = t49;
    G_D_orientation[25*i + 3] = t50;
    G_D_orientation[25*i + 4] = t51;
    G_D_orientation[25*i + 5] = 0;
    G_D_orientation[25*i + 6] = 0;
    G_D_orientation[25*i + 7] = t52;
    G_D_orientation[25*i + 8] = t53;
    G_D_orientation[25*i + 9] = t54;
    G_D_orientation[25*i + 10] = t49;
    G_D_orientation[25*i + 11] = t52;
    G_D_orientation[25*i + 12] = ddY2_domega_r_domega_r*t46 + t40*t47;
    G_D_orientation[25*i + 13] = ddY2_domega_r_dphi_r*t46 + t41*t47;
    G_D_orientation[25*i + 14] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    G_D_orientation[25*i + 15] = t50;
    G_D_orientation[25*i + 16] = t53;
    G_D_orientation[25*i + 17] = ddY2_domega_r_dphi_r*t46 + t41*t47;
    G_D_orientation[25*i + 18] = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47;
    G_D_orientation[25*i + 19] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    G_D_orientation[25*i + 20] = t51;
    G_D_orientation[25*i + 21] = t54;
    G_D_orientation[25*i + 22] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    G_D_orientation[25*i + 23] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    G_D_orientation[25*i + 24] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47;
    G_D_obs[20*i + 0] = -Z2;
    G_D_obs[20*i + 1] = 0;
    G_D_obs[20*i + 2] = h12 - t15*x;
    G_D_obs[20*i + 3] = h13 - t24*x;
    G_D_obs[20*i + 4] = Y2;
    G_D_obs[20*i + 5] = -X2;
    G_D_obs[20*i + 6] = t14*x - t2*y;
    G_D_obs[20*i + 7] = -t19*x + t7*y;
    G_D_obs[20*i + 8] = -Y2*by + bz*t40;
    G_D_obs[20*i + 9] = Y2*bx_;
    G_D_obs[20*i + 10] = t14*t47 - t15*t46;
    G_D_obs[20*i + 11] = -t19*t47 - t24*t46;
    G_D_obs[20*i + 12] = -by*t44 + bz*t41;
    G_D_obs[20*i + 13] = bx_*t44 - bz*t38;
    G_D_obs[20*i + 14] = t17*t46 - t22*t47 - t4*t48;
    G_D_obs[20*i + 15] = t10*t48 + t26*t46 + t27*t47;
    G_D_obs[20*i + 16] = -by*t45 + bz*t42;
    G_D_obs[20*i + 17] = bx_*t45 - bz*t39;
    G_D_obs[20*i + 18] = -t19*t46 + t24*t47 - t48*t7;
    G_D_obs[20*i + 19] = -t14*t46 - t15*t47 - t2*t48;
  }
}

void phototri_coplanarity_dependent_gradient_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_coplanarity_dependent_gradient_opk_batch(c, obs, f + s * 1, angles_right + s * 3, bx + s * 1, byz + s * 2, G, G_D_orientation, G_D_obs);
    obs += c * 4;
    G += c * 5;
    G_D_orientation += c * 25;
    G_D_obs += c * 20;
  }
}

static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int phototri_coplanarity_dependent_gradient_opk_casadi_sp_out0[9] = {5, 1, 0, 5, 0, 1, 2, 3, 4};

int phototri_coplanarity_dependent_gradient_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][0] : 0.0;
  const double phi_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t10 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double db1_r_dphi_r = t10*t2;
  const double t5 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double db3_r_dphi_r = t10*t3;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double X2 = -f_*t3 + t2*xr - t6*yr;
  const double dX2_dphi_r = -f_*t1 - t4*xr + t8*yr;
  const double dX2_dkappa_r = -t2*yr - t6*xr;
  const double Y2 = -f_*t16 + t11*xr + t14*yr;
  const double dY2_domega_r = f_*t17 - t12*xr - t15*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t11*yr + t14*xr;
  const double Z2 = -f_*t17 + t12*xr + t15*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t12*yr + t15*xr;
  const double t18 = bx_*f_ + bz*x;
  const double t19 = bx_*y - by*x;
  const double t20 = -by*f_ - bz*y;
  if (res[0]) {
    res[0][0] = -X2*f_ - Z2*x;
    res[0][1] = -X2*y + Y2*x;
    res[0][2] = Y2*t19 + dY2_domega_r*t18;
    res[0][3] = dX2_dphi_r*t20 + dY2_dphi_r*t18 + dZ2_dphi_r*t19;
    res[0][4] = dX2_dkappa_r*t20 + dY2_dkappa_r*t18 + dZ2_dkappa_r*t19;
  }
  return 0;
}

long long int phototri_coplanarity_dependent_gradient_opk_casadi_n_in(void) { return 5; }
long long int phototri_coplanarity_dependent_gradient_opk_casadi_n_out(void) { return 1; }

const char *phototri_coplanarity_dependent_gradient_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    default: return 0;
  }
}

const char *phototri_coplanarity_dependent_gradient_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "G";
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_in0;
    case 1: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_in1;
    case 2: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_in2;
    case 3: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_in3;
    case 4: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_coplanarity_dependent_gradient_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_coplanarity_dependent_gradient_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in3[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in4[6] = {2, 1, 0, 2, 0, 1};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in5[4] = {5, 1, 0, 0};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out0[26] = {5, 4, 0, 5, 9, 14, 19, 0, 1, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out1[9] = {5, 1, 0, 5, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out2[21] = {5, 3, 0, 5, 10, 15, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out3[7] = {5, 1, 0, 3, 2, 3, 4};
static const long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out4[11] = {5, 2, 0, 3, 6, 2, 3, 4, 2, 3, 4};

int jac_phototri_coplanarity_dependent_gradient_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double omega_r = arg[2] ? arg[2][0] : 0.0;
  const double phi_r = arg[2] ? arg[2][1] : 0.0;
  const double kappa_r = arg[2] ? arg[2][2] : 0.0;
  const double bx_ = arg[3] ? arg[3][0] : 0.0;
  const double by = arg[4] ? arg[4][0] : 0.0;
  const double bz = arg[4] ? arg[4][1] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[3], sincos_c[3];
  phototri_sincos(omega_r, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_r, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(phi_r, &sincos_s[2], &sincos_c[2]);
  #endif
  const double t11 = PHOTOTRI_TRIG(sincos_c, 0, cos(omega_r));
  const double t0 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_r));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 2, sin(phi_r));
  const double t4 = t0*t3;
  const double ddc1_r_dphi_r_dphi_r = t11*t4;
  const double t1 = PHOTOTRI_TRIG(sincos_c, 2, cos(phi_r));
  const double t2 = t0*t1;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_r));
  const double t7 = t1*t6;
  const double t10 = t3*t6;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 0, sin(omega_r));
  const double t13 = t12*t4;
  const double t14 = t11*t6 + t13;
  const double t18 = t10*t12;
  const double t19 = -t0*t11 + t18;
  const double t30 = t1*t12;
  const double t15 = -t0*t11*t3 + t12*t6;
  const double t17 = t12*t2;
  const double t22 = t11*t2;
  const double t23 = t10*t11;
  const double t24 = t0*t12 + t23;
  const double t26 = -t12*t7;
  const double t27 = t11*t7;
  const double t32 = t1*t11;
  const double t34 = t12*t3;
  const double t35 = t11*t3;
  const double X2 = -f_*t3 + t2*xr - t7*yr;
  const double ddX2_dphi_r_dphi_r = f_*t3 - t2*xr + t7*yr;
  const double ddX2_dphi_r_dkappa_r = t10*xr + t4*yr;
  const double ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr;
  const double Y2 = f_*t30 + t14*xr - t19*yr;
  const double t38 = -f_*t1 + t10*yr - t4*xr;
  const double t39 = -t2*yr - t7*xr;
  const double t40 = f_*t32 - t15*xr - t24*yr;
  const double t41 = -f_*t34 + t17*xr + t26*yr;
  const double t42 = -t14*yr - t19*xr;
  const double t44 = f_*t35 - t22*xr + t27*yr;
  const double t45 = -t15*yr + t24*xr;
  const double t46 = bx_*f_ + bz*x;
  const double t47 = bx_*y - by*x;
  const double t48 = -by*f_ - bz*y;
  const double t49 = -Y2*x;
  const double t50 = -f_*t38 - t44*x;
  const double t51 = -f_*t39 - t45*x;
  const double t52 = t40*x;
  const double t53 = -t38*y + t41*x;
  const double t54 = -t39*y + t42*x;
  const double ddY2_domega_r_domega_r = -f_*t30 - t14*xr + t19*yr;
  const double ddY2_domega_r_dphi_r = -f_*t35 + t22*xr - t27*yr;
  const double ddY2_domega_r_dkappa_r = t15*yr - t24*xr;
  const double ddY2_dphi_r_dphi_r = -f_*t30 - t13*xr + t18*yr;
  const double ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr;
  const double ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr;
  const double Z2 = -f_*t32 + t15*xr + t24*yr;
  const double ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + f_*t32 - t23*yr;
  const double ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr;
  const double ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr;
  if (res[0]) {
    res[0][0] = -Z2;
    res[0][1] = Y2;
    res[0][2] = -Y2*by + bz*t40;
    res[0][3] = -by*t44 + bz*t41;
    res[0][4] = -by*t45 + bz*t42;
    res[0][5] = -X2;
    res[0][6] = Y2*bx_;
    res[0][7] = bx_*t44 - bz*t38;
    res[0][8] = bx_*t45 - bz*t39;
    res[0][9] = -f_*t2 - t15*x;
    res[0][10] = t14*x - t2*y;
    res[0][11] = t14*t47 - t15*t46;
    res[0][12] = t17*t46 - t22*t47 - t4*t48;
    res[0][13] = -t19*t46 + t24*t47 - t48*t7;
    res[0][14] = f_*t7 - t24*x;
    res[0][15] = -t19*x + t7*y;
    res[0][16] = -t19*t47 - t24*t46;
    res[0][17] = t10*t48 + t26*t46 + t27*t47;
    res[0][18] = -t14*t46 - t15*t47 - t2*t48;
  }
  if (res[1]) {
    res[1][0] = -X2 + f_*t3 + t32*x;
    res[1][1] = t3*y + t30*x;
    res[1][2] = bx_*t40 + t30*t47 + t32*t46;
    res[1][3] = bx_*t41 - by*t38 - t1*t48 - t34*t46 + t35*t47;
    res[1][4] = bx_*t42 - by*t39;
  }
  if (res[2]) {
    res[2][0] = t49;
    res[2][1] = t52;
    res[2][2] = ddY2_domega_r_domega_r*t46 + t40*t47;
    res[2][3] = ddY2_domega_r_dphi_r*t46 + t41*t47;
    res[2][4] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    res[2][5] = t50;
    res[2][6] = t53;
    res[2][7] = ddY2_domega_r_dphi_r*t46 + t41*t47;
    res[2][8] = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47;
    res[2][9] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    res[2][10] = t51;
    res[2][11] = t54;
    res[2][12] = ddY2_domega_r_dkappa_r*t46 + t42*t47;
    res[2][13] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47;
    res[2][14] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47;
  }
  if (res[3]) {
    res[3][0] = Y2*y + f_*t40;
    res[3][1] = f_*t41 + t44*y;
    res[3][2] = f_*t42 + t45*y;
  }
  if (res[4]) {
    res[4][0] = t49;
    res[4][1] = t50;
    res[4][2] = t51;
    res[4][3] = t52;
    res[4][4] = t53;
    res[4][5] = t54;
  }
  return 0;
}

long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_n_in(void) { return 6; }
long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_n_out(void) { return 5; }

const char *jac_phototri_coplanarity_dependent_gradient_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_right";
    case 3: return "bx";
    case 4: return "byz";
    case 5: return "out_G";
    default: return 0;
  }
}

const char *jac_phototri_coplanarity_dependent_gradient_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_G_obs";
    case 1: return "jac_G_f";
    case 2: return "jac_G_angles_right";
    case 3: return "jac_G_bx";
    case 4: return "jac_G_byz";
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in0;
    case 1: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in1;
    case 2: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in2;
    case 3: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in3;
    case 4: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in4;
    case 5: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out0;
    case 1: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out1;
    case 2: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out2;
    case 3: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out3;
    case 4: return jac_phototri_coplanarity_dependent_gradient_opk_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_coplanarity_dependent_gradient_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

