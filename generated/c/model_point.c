/* generated from derive/model_point.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "model_point.h"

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
#ifndef PHOTOTRI_SQRT2_DEFINED
#define PHOTOTRI_SQRT2_DEFINED

/* Square roots of both lanes, correctly rounded as sqrt's (IEEE 754), so the plain loop's
 * values; with SSE2 one sqrtpd, which leaves errno alone where sqrt would set EDOM (a
 * negative argument: the same NaN either way). */
static inline phototri_v2d phototri_sqrt2(phototri_v2d x) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(x);
#else
  const phototri_v2d r = {sqrt(x[0]), sqrt(x[1])};
  return r;
#endif
}
#endif
#endif

/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_aok: Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), alpha-omega-kappa angles, paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. Angles: alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega)
 * R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (alpha, omega, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 56 add/sub, 124 mul, 1 div, 1 sqrt, 12 sin/cos/atan
 */
void phototri_model_point_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double h0 = -a3_l*f_;
  const double h1 = f_*t2;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = f_*t11;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t18 = N*m_;
    const phototri_v2d q1 = t18*u1;
    const phototri_v2d q2 = t18*u2;
    const phototri_v2d q3 = t18*u3;
    const phototri_v2d nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t18 = N*m_;
      const double q1 = t18*u1;
      const double q2 = t18*u2;
      const double q3 = t18*u3;
      const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
      const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
      T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
      T_D_obs[12*i + 2] = X1*dN_dxr;
      T_D_obs[12*i + 3] = X1*dN_dyr;
      T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
      T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
      T_D_obs[12*i + 6] = Y1*dN_dxr;
      T_D_obs[12*i + 7] = Y1*dN_dyr;
      T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
      T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
      T_D_obs[12*i + 10] = Z1*dN_dxr;
      T_D_obs[12*i + 11] = Z1*dN_dyr;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t18 = N*m_;
    const double q1 = t18*u1;
    const double q2 = t18*u2;
    const double q3 = t18*u3;
    const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_aok_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_aok_casadi_n_in(void) { return 5; }
long long int phototri_model_point_aok_casadi_n_out(void) { return 1; }

const char *phototri_model_point_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_aok_casadi_sp_in0;
    case 1: return phototri_model_point_aok_casadi_sp_in1;
    case 2: return phototri_model_point_aok_casadi_sp_in2;
    case 3: return phototri_model_point_aok_casadi_sp_in3;
    case 4: return phototri_model_point_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_aok_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = -N*Z1 + X1*dN_dalpha_l;
    res[2][1] = Y1*dN_dalpha_l;
    res[2][2] = N*X1 + Z1*dN_dalpha_l;
    res[2][3] = N*dX1_domega_l + X1*dN_domega_l;
    res[2][4] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][5] = N*dZ1_domega_l + Z1*dN_domega_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = -X1*g2;
    res[3][1] = -Y1*g2;
    res[3][2] = -Z1*g2;
    res[3][3] = X1*dN_domega_r;
    res[3][4] = Y1*dN_domega_r;
    res[3][5] = Z1*dN_domega_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_aok_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_aok_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_aok_casadi_sp_in0;
    case 1: return jac_phototri_model_point_aok_casadi_sp_in1;
    case 2: return jac_phototri_model_point_aok_casadi_sp_in2;
    case 3: return jac_phototri_model_point_aok_casadi_sp_in3;
    case 4: return jac_phototri_model_point_aok_casadi_sp_in4;
    case 5: return jac_phototri_model_point_aok_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_aok_casadi_sp_out0;
    case 1: return jac_phototri_model_point_aok_casadi_sp_out1;
    case 2: return jac_phototri_model_point_aok_casadi_sp_out2;
    case 3: return jac_phototri_model_point_aok_casadi_sp_out3;
    case 4: return jac_phototri_model_point_aok_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_full_aok: Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), alpha-omega-kappa angles, paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. Angles: alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega)
 * R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (alpha, omega, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[39]    3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
 * Operations: 82 add/sub, 192 mul, 1 div, 1 sqrt, 12 sin/cos/atan
 */
void phototri_model_point_full_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  const double t19 = N*X1;
  const double t20 = N*Z1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, t19, N*Y1);
  T[2] = t20;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_dalpha_l - t20, N*dX1_domega_l + X1*dN_domega_l);
  phototri_store2(T_D_all + 6, N*dX1_dkappa_l + X1*dN_dkappa_l, -X1*g2);
  phototri_store2(T_D_all + 8, X1*dN_domega_r, X1*dN_dkappa_r);
  phototri_store2(T_D_all + 10, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 12, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 14, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 16, Y1*dN_dyr, Y1*dN_dalpha_l);
  phototri_store2(T_D_all + 18, N*dY1_domega_l + Y1*dN_domega_l, N*dY1_dkappa_l + Y1*dN_dkappa_l);
  phototri_store2(T_D_all + 20, -Y1*g2, Y1*dN_domega_r);
  phototri_store2(T_D_all + 22, Y1*dN_dkappa_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 24, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 26, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 28, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 30, Z1*dN_dalpha_l + t19, N*dZ1_domega_l + Z1*dN_domega_l);
  phototri_store2(T_D_all + 32, N*dZ1_dkappa_l + Z1*dN_dkappa_l, -Z1*g2);
  phototri_store2(T_D_all + 34, Z1*dN_domega_r, Z1*dN_dkappa_r);
  phototri_store2(T_D_all + 36, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[38] = Z1*dN_dbz;
#else
  T[0] = t19;
  T[1] = N*Y1;
  T[2] = t20;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_dalpha_l - t20;
  T_D_all[5] = N*dX1_domega_l + X1*dN_domega_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = -X1*g2;
  T_D_all[8] = X1*dN_domega_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*b1_l + Y1*dN_dx;
  T_D_all[14] = N*b2_l + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_dalpha_l;
  T_D_all[18] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = -Y1*g2;
  T_D_all[21] = Y1*dN_domega_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*c1_l + Z1*dN_dx;
  T_D_all[27] = N*c2_l + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = Z1*dN_dalpha_l + t19;
  T_D_all[31] = N*dZ1_domega_l + Z1*dN_domega_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = -Z1*g2;
  T_D_all[34] = Z1*dN_domega_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
#endif
}

void phototri_model_point_full_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double h0 = -a3_l*f_;
  const double h1 = f_*t2;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = f_*t11;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 72, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d dX1_domega_l = -Y1*t3;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d dX1_dkappa_l = -Y1*c3_l - Z1*t2;
    const phototri_v2d dY1_domega_l = X1*t3 - Z1*t0;
    const phototri_v2d dY1_dkappa_l = X1*c3_l - Z1*a3_l;
    const phototri_v2d dZ1_domega_l = Y1*t0;
    const phototri_v2d dZ1_dkappa_l = X1*t2 + Y1*a3_l;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t18 = N*m_;
    const phototri_v2d q1 = t18*u1;
    const phototri_v2d q2 = t18*u2;
    const phototri_v2d q3 = t18*u3;
    const phototri_v2d nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d g1 = Y2*nZ2 - Z2*nY2;
    const phototri_v2d g2 = -X2*nZ2 + Z2*nX2;
    const phototri_v2d g3 = X2*nY2 - Y2*nX2;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dbx = Y2*p3 - Z2*p2;
    const phototri_v2d dN_dby = -X2*p3 + Z2*p1;
    const phototri_v2d dN_dbz = X2*p2 - Y2*p1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_domega_r = g1*t9 + g3*t12;
    const phototri_v2d dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
    const phototri_v2d dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
    const phototri_v2d dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const phototri_v2d t19 = N*X1;
    const phototri_v2d t20 = N*Z1;
    const phototri_v2d o0 = t19;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = t20;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_dalpha_l - t20;
    const phototri_v2d o8 = N*dX1_domega_l + X1*dN_domega_l;
    const phototri_v2d o9 = N*dX1_dkappa_l + X1*dN_dkappa_l;
    const phototri_v2d o10 = -X1*g2;
    const phototri_v2d o11 = X1*dN_domega_r;
    const phototri_v2d o12 = X1*dN_dkappa_r;
    const phototri_v2d o13 = X1*dN_dbx;
    const phototri_v2d o14 = X1*dN_dby;
    const phototri_v2d o15 = X1*dN_dbz;
    const phototri_v2d o16 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o17 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o18 = Y1*dN_dxr;
    const phototri_v2d o19 = Y1*dN_dyr;
    const phototri_v2d o20 = Y1*dN_dalpha_l;
    const phototri_v2d o21 = N*dY1_domega_l + Y1*dN_domega_l;
    const phototri_v2d o22 = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    const phototri_v2d o23 = -Y1*g2;
    const phototri_v2d o24 = Y1*dN_domega_r;
    const phototri_v2d o25 = Y1*dN_dkappa_r;
    const phototri_v2d o26 = Y1*dN_dbx;
    const phototri_v2d o27 = Y1*dN_dby;
    const phototri_v2d o28 = Y1*dN_dbz;
    const phototri_v2d o29 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o30 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o31 = Z1*dN_dxr;
    const phototri_v2d o32 = Z1*dN_dyr;
    const phototri_v2d o33 = Z1*dN_dalpha_l + t19;
    const phototri_v2d o34 = N*dZ1_domega_l + Z1*dN_domega_l;
    const phototri_v2d o35 = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    const phototri_v2d o36 = -Z1*g2;
    const phototri_v2d o37 = Z1*dN_domega_r;
    const phototri_v2d o38 = Z1*dN_dkappa_r;
    const phototri_v2d o39 = Z1*dN_dbx;
    const phototri_v2d o40 = Z1*dN_dby;
    const phototri_v2d o41 = Z1*dN_dbz;
    phototri_store2(T_D_all + 39*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 39*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 39*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 39*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 39*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 39*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 39*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 39*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 39*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 39*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 39*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 39*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 39*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 39*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 39*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 39*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 39*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 39*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 39*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 39*i + 38, o41[0], o3[1]);
    phototri_store2(T_D_all + 39*i + 40, o4[1], o5[1]);
    phototri_store2(T_D_all + 39*i + 42, o6[1], o7[1]);
    phototri_store2(T_D_all + 39*i + 44, o8[1], o9[1]);
    phototri_store2(T_D_all + 39*i + 46, o10[1], o11[1]);
    phototri_store2(T_D_all + 39*i + 48, o12[1], o13[1]);
    phototri_store2(T_D_all + 39*i + 50, o14[1], o15[1]);
    phototri_store2(T_D_all + 39*i + 52, o16[1], o17[1]);
    phototri_store2(T_D_all + 39*i + 54, o18[1], o19[1]);
    phototri_store2(T_D_all + 39*i + 56, o20[1], o21[1]);
    phototri_store2(T_D_all + 39*i + 58, o22[1], o23[1]);
    phototri_store2(T_D_all + 39*i + 60, o24[1], o25[1]);
    phototri_store2(T_D_all + 39*i + 62, o26[1], o27[1]);
    phototri_store2(T_D_all + 39*i + 64, o28[1], o29[1]);
    phototri_store2(T_D_all + 39*i + 66, o30[1], o31[1]);
    phototri_store2(T_D_all + 39*i + 68, o32[1], o33[1]);
    phototri_store2(T_D_all + 39*i + 70, o34[1], o35[1]);
    phototri_store2(T_D_all + 39*i + 72, o36[1], o37[1]);
    phototri_store2(T_D_all + 39*i + 74, o38[1], o39[1]);
    phototri_store2(T_D_all + 39*i + 76, o40[1], o41[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double dX1_domega_l = -Y1*t3;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
      const double dY1_domega_l = X1*t3 - Z1*t0;
      const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
      const double dZ1_domega_l = Y1*t0;
      const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t18 = N*m_;
      const double q1 = t18*u1;
      const double q2 = t18*u2;
      const double q3 = t18*u3;
      const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double g1 = Y2*nZ2 - Z2*nY2;
      const double g2 = -X2*nZ2 + Z2*nX2;
      const double g3 = X2*nY2 - Y2*nX2;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dbx = Y2*p3 - Z2*p2;
      const double dN_dby = -X2*p3 + Z2*p1;
      const double dN_dbz = X2*p2 - Y2*p1;
      const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
      const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
      const double dN_domega_r = g1*t9 + g3*t12;
      const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
      const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
      const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
      const double t19 = N*X1;
      const double t20 = N*Z1;
      T[3*i + 0] = t19;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = t20;
      T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
      T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
      T_D_all[39*i + 2] = X1*dN_dxr;
      T_D_all[39*i + 3] = X1*dN_dyr;
      T_D_all[39*i + 4] = X1*dN_dalpha_l - t20;
      T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
      T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
      T_D_all[39*i + 7] = -X1*g2;
      T_D_all[39*i + 8] = X1*dN_domega_r;
      T_D_all[39*i + 9] = X1*dN_dkappa_r;
      T_D_all[39*i + 10] = X1*dN_dbx;
      T_D_all[39*i + 11] = X1*dN_dby;
      T_D_all[39*i + 12] = X1*dN_dbz;
      T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
      T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
      T_D_all[39*i + 15] = Y1*dN_dxr;
      T_D_all[39*i + 16] = Y1*dN_dyr;
      T_D_all[39*i + 17] = Y1*dN_dalpha_l;
      T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
      T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
      T_D_all[39*i + 20] = -Y1*g2;
      T_D_all[39*i + 21] = Y1*dN_domega_r;
      T_D_all[39*i + 22] = Y1*dN_dkappa_r;
      T_D_all[39*i + 23] = Y1*dN_dbx;
      T_D_all[39*i + 24] = Y1*dN_dby;
      T_D_all[39*i + 25] = Y1*dN_dbz;
      T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
      T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
      T_D_all[39*i + 28] = Z1*dN_dxr;
      T_D_all[39*i + 29] = Z1*dN_dyr;
      T_D_all[39*i + 30] = Z1*dN_dalpha_l + t19;
      T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
      T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
      T_D_all[39*i + 33] = -Z1*g2;
      T_D_all[39*i + 34] = Z1*dN_domega_r;
      T_D_all[39*i + 35] = Z1*dN_dkappa_r;
      T_D_all[39*i + 36] = Z1*dN_dbx;
      T_D_all[39*i + 37] = Z1*dN_dby;
      T_D_all[39*i + 38] = Z1*dN_dbz;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double dX1_domega_l = -Y1*t3;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
    const double dY1_domega_l = X1*t3 - Z1*t0;
    const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
    const double dZ1_domega_l = Y1*t0;
    const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t18 = N*m_;
    const double q1 = t18*u1;
    const double q2 = t18*u2;
    const double q3 = t18*u3;
    const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double g1 = Y2*nZ2 - Z2*nY2;
    const double g2 = -X2*nZ2 + Z2*nX2;
    const double g3 = X2*nY2 - Y2*nX2;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dbx = Y2*p3 - Z2*p2;
    const double dN_dby = -X2*p3 + Z2*p1;
    const double dN_dbz = X2*p2 - Y2*p1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_domega_r = g1*t9 + g3*t12;
    const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
    const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
    const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const double t19 = N*X1;
    const double t20 = N*Z1;
    T[3*i + 0] = t19;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = t20;
    T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_dalpha_l - t20;
    T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = -X1*g2;
    T_D_all[39*i + 8] = X1*dN_domega_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
    T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_dalpha_l;
    T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = -Y1*g2;
    T_D_all[39*i + 21] = Y1*dN_domega_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
    T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = Z1*dN_dalpha_l + t19;
    T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = -Z1*g2;
    T_D_all[39*i + 34] = Z1*dN_domega_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
}

void phototri_model_point_full_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_full_aok_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 39;
  }
}

static const long long int phototri_model_point_full_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_full_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_full_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_full_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_full_aok_casadi_n_in(void) { return 5; }
long long int phototri_model_point_full_aok_casadi_n_out(void) { return 1; }

const char *phototri_model_point_full_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_full_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_full_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_aok_casadi_sp_in0;
    case 1: return phototri_model_point_full_aok_casadi_sp_in1;
    case 2: return phototri_model_point_full_aok_casadi_sp_in2;
    case 3: return phototri_model_point_full_aok_casadi_sp_in3;
    case 4: return phototri_model_point_full_aok_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_full_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_aok_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_full_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_full_aok_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_full_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = -N*Z1 + X1*dN_dalpha_l;
    res[2][1] = Y1*dN_dalpha_l;
    res[2][2] = N*X1 + Z1*dN_dalpha_l;
    res[2][3] = N*dX1_domega_l + X1*dN_domega_l;
    res[2][4] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][5] = N*dZ1_domega_l + Z1*dN_domega_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = -X1*g2;
    res[3][1] = -Y1*g2;
    res[3][2] = -Z1*g2;
    res[3][3] = X1*dN_domega_r;
    res[3][4] = Y1*dN_domega_r;
    res[3][5] = Z1*dN_domega_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_full_aok_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_full_aok_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_full_aok_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_full_aok_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_aok_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_aok_casadi_sp_in0;
    case 1: return jac_phototri_model_point_full_aok_casadi_sp_in1;
    case 2: return jac_phototri_model_point_full_aok_casadi_sp_in2;
    case 3: return jac_phototri_model_point_full_aok_casadi_sp_in3;
    case 4: return jac_phototri_model_point_full_aok_casadi_sp_in4;
    case 5: return jac_phototri_model_point_full_aok_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_aok_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_aok_casadi_sp_out0;
    case 1: return jac_phototri_model_point_full_aok_casadi_sp_out1;
    case 2: return jac_phototri_model_point_full_aok_casadi_sp_out2;
    case 3: return jac_phototri_model_point_full_aok_casadi_sp_out3;
    case 4: return jac_phototri_model_point_full_aok_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_full_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_opk: Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), omega-phi-kappa angles, paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi)
 * R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (omega, phi, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 56 add/sub, 124 mul, 1 div, 1 sqrt, 12 sin/cos/atan
 */
void phototri_model_point_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double h0 = -f_*t3;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -f_*t12;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t18 = N*m_;
    const phototri_v2d q1 = t18*u1;
    const phototri_v2d q2 = t18*u2;
    const phototri_v2d q3 = t18*u3;
    const phototri_v2d nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t18 = N*m_;
      const double q1 = t18*u1;
      const double q2 = t18*u2;
      const double q3 = t18*u3;
      const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
      const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
      T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
      T_D_obs[12*i + 2] = X1*dN_dxr;
      T_D_obs[12*i + 3] = X1*dN_dyr;
      T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
      T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
      T_D_obs[12*i + 6] = Y1*dN_dxr;
      T_D_obs[12*i + 7] = Y1*dN_dyr;
      T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
      T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
      T_D_obs[12*i + 10] = Z1*dN_dxr;
      T_D_obs[12*i + 11] = Z1*dN_dyr;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t18 = N*m_;
    const double q1 = t18*u1;
    const double q2 = t18*u2;
    const double q3 = t18*u3;
    const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_opk_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_opk_casadi_n_in(void) { return 5; }
long long int phototri_model_point_opk_casadi_n_out(void) { return 1; }

const char *phototri_model_point_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_opk_casadi_sp_in0;
    case 1: return phototri_model_point_opk_casadi_sp_in1;
    case 2: return phototri_model_point_opk_casadi_sp_in2;
    case 3: return phototri_model_point_opk_casadi_sp_in3;
    case 4: return phototri_model_point_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_opk_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = -N*Z1 + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*g1;
    res[3][1] = Y1*g1;
    res[3][2] = Z1*g1;
    res[3][3] = X1*dN_dphi_r;
    res[3][4] = Y1*dN_dphi_r;
    res[3][5] = Z1*dN_dphi_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_opk_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_opk_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_opk_casadi_sp_in0;
    case 1: return jac_phototri_model_point_opk_casadi_sp_in1;
    case 2: return jac_phototri_model_point_opk_casadi_sp_in2;
    case 3: return jac_phototri_model_point_opk_casadi_sp_in3;
    case 4: return jac_phototri_model_point_opk_casadi_sp_in4;
    case 5: return jac_phototri_model_point_opk_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_opk_casadi_sp_out0;
    case 1: return jac_phototri_model_point_opk_casadi_sp_out1;
    case 2: return jac_phototri_model_point_opk_casadi_sp_out2;
    case 3: return jac_phototri_model_point_opk_casadi_sp_out3;
    case 4: return jac_phototri_model_point_opk_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_full_opk: Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), omega-phi-kappa angles, paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi)
 * R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (omega, phi, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[39]    3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
 * Operations: 82 add/sub, 192 mul, 1 div, 1 sqrt, 12 sin/cos/atan
 */
void phototri_model_point_full_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  const double t19 = N*Y1;
  const double t20 = N*Z1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, t19);
  T[2] = t20;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_domega_l, N*dX1_dphi_l + X1*dN_dphi_l);
  phototri_store2(T_D_all + 6, N*dX1_dkappa_l + X1*dN_dkappa_l, X1*g1);
  phototri_store2(T_D_all + 8, X1*dN_dphi_r, X1*dN_dkappa_r);
  phototri_store2(T_D_all + 10, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 12, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 14, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 16, Y1*dN_dyr, Y1*dN_domega_l - t20);
  phototri_store2(T_D_all + 18, N*dY1_dphi_l + Y1*dN_dphi_l, N*dY1_dkappa_l + Y1*dN_dkappa_l);
  phototri_store2(T_D_all + 20, Y1*g1, Y1*dN_dphi_r);
  phototri_store2(T_D_all + 22, Y1*dN_dkappa_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 24, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 26, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 28, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 30, Z1*dN_domega_l + t19, N*dZ1_dphi_l + Z1*dN_dphi_l);
  phototri_store2(T_D_all + 32, N*dZ1_dkappa_l + Z1*dN_dkappa_l, Z1*g1);
  phototri_store2(T_D_all + 34, Z1*dN_dphi_r, Z1*dN_dkappa_r);
  phototri_store2(T_D_all + 36, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[38] = Z1*dN_dbz;
#else
  T[0] = N*X1;
  T[1] = t19;
  T[2] = t20;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_domega_l;
  T_D_all[5] = N*dX1_dphi_l + X1*dN_dphi_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*g1;
  T_D_all[8] = X1*dN_dphi_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*b1_l + Y1*dN_dx;
  T_D_all[14] = N*b2_l + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_domega_l - t20;
  T_D_all[18] = N*dY1_dphi_l + Y1*dN_dphi_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*g1;
  T_D_all[21] = Y1*dN_dphi_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*c1_l + Z1*dN_dx;
  T_D_all[27] = N*c2_l + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = Z1*dN_domega_l + t19;
  T_D_all[31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*g1;
  T_D_all[34] = Z1*dN_dphi_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
#endif
}

void phototri_model_point_full_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double h0 = -f_*t3;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -f_*t12;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 72, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d dX1_dphi_l = -Y1*t6 + Z1*t4;
    const phototri_v2d dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
    const phototri_v2d dY1_dphi_l = X1*t6;
    const phototri_v2d dY1_dkappa_l = X1*c3_l - Z1*t3;
    const phototri_v2d dZ1_dphi_l = -X1*t4;
    const phototri_v2d dZ1_dkappa_l = -X1*b3_l + Y1*t3;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t18 = N*m_;
    const phototri_v2d q1 = t18*u1;
    const phototri_v2d q2 = t18*u2;
    const phototri_v2d q3 = t18*u3;
    const phototri_v2d nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d g1 = Y2*nZ2 - Z2*nY2;
    const phototri_v2d g2 = -X2*nZ2 + Z2*nX2;
    const phototri_v2d g3 = X2*nY2 - Y2*nX2;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dbx = Y2*p3 - Z2*p2;
    const phototri_v2d dN_dby = -X2*p3 + Z2*p1;
    const phototri_v2d dN_dbz = X2*p2 - Y2*p1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dphi_r = g2*t13 + g3*t15;
    const phototri_v2d dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
    const phototri_v2d dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
    const phototri_v2d dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const phototri_v2d t19 = N*Y1;
    const phototri_v2d t20 = N*Z1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = t19;
    const phototri_v2d o2 = t20;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_domega_l;
    const phototri_v2d o8 = N*dX1_dphi_l + X1*dN_dphi_l;
    const phototri_v2d o9 = N*dX1_dkappa_l + X1*dN_dkappa_l;
    const phototri_v2d o10 = X1*g1;
    const phototri_v2d o11 = X1*dN_dphi_r;
    const phototri_v2d o12 = X1*dN_dkappa_r;
    const phototri_v2d o13 = X1*dN_dbx;
    const phototri_v2d o14 = X1*dN_dby;
    const phototri_v2d o15 = X1*dN_dbz;
    const phototri_v2d o16 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o17 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o18 = Y1*dN_dxr;
    const phototri_v2d o19 = Y1*dN_dyr;
    const phototri_v2d o20 = Y1*dN_domega_l - t20;
    const phototri_v2d o21 = N*dY1_dphi_l + Y1*dN_dphi_l;
    const phototri_v2d o22 = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    const phototri_v2d o23 = Y1*g1;
    const phototri_v2d o24 = Y1*dN_dphi_r;
    const phototri_v2d o25 = Y1*dN_dkappa_r;
    const phototri_v2d o26 = Y1*dN_dbx;
    const phototri_v2d o27 = Y1*dN_dby;
    const phototri_v2d o28 = Y1*dN_dbz;
    const phototri_v2d o29 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o30 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o31 = Z1*dN_dxr;
    const phototri_v2d o32 = Z1*dN_dyr;
    const phototri_v2d o33 = Z1*dN_domega_l + t19;
    const phototri_v2d o34 = N*dZ1_dphi_l + Z1*dN_dphi_l;
    const phototri_v2d o35 = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    const phototri_v2d o36 = Z1*g1;
    const phototri_v2d o37 = Z1*dN_dphi_r;
    const phototri_v2d o38 = Z1*dN_dkappa_r;
    const phototri_v2d o39 = Z1*dN_dbx;
    const phototri_v2d o40 = Z1*dN_dby;
    const phototri_v2d o41 = Z1*dN_dbz;
    phototri_store2(T_D_all + 39*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 39*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 39*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 39*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 39*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 39*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 39*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 39*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 39*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 39*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 39*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 39*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 39*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 39*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 39*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 39*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 39*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 39*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 39*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 39*i + 38, o41[0], o3[1]);
    phototri_store2(T_D_all + 39*i + 40, o4[1], o5[1]);
    phototri_store2(T_D_all + 39*i + 42, o6[1], o7[1]);
    phototri_store2(T_D_all + 39*i + 44, o8[1], o9[1]);
    phototri_store2(T_D_all + 39*i + 46, o10[1], o11[1]);
    phototri_store2(T_D_all + 39*i + 48, o12[1], o13[1]);
    phototri_store2(T_D_all + 39*i + 50, o14[1], o15[1]);
    phototri_store2(T_D_all + 39*i + 52, o16[1], o17[1]);
    phototri_store2(T_D_all + 39*i + 54, o18[1], o19[1]);
    phototri_store2(T_D_all + 39*i + 56, o20[1], o21[1]);
    phototri_store2(T_D_all + 39*i + 58, o22[1], o23[1]);
    phototri_store2(T_D_all + 39*i + 60, o24[1], o25[1]);
    phototri_store2(T_D_all + 39*i + 62, o26[1], o27[1]);
    phototri_store2(T_D_all + 39*i + 64, o28[1], o29[1]);
    phototri_store2(T_D_all + 39*i + 66, o30[1], o31[1]);
    phototri_store2(T_D_all + 39*i + 68, o32[1], o33[1]);
    phototri_store2(T_D_all + 39*i + 70, o34[1], o35[1]);
    phototri_store2(T_D_all + 39*i + 72, o36[1], o37[1]);
    phototri_store2(T_D_all + 39*i + 74, o38[1], o39[1]);
    phototri_store2(T_D_all + 39*i + 76, o40[1], o41[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double dX1_dphi_l = -Y1*t6 + Z1*t4;
      const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
      const double dY1_dphi_l = X1*t6;
      const double dY1_dkappa_l = X1*c3_l - Z1*t3;
      const double dZ1_dphi_l = -X1*t4;
      const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t18 = N*m_;
      const double q1 = t18*u1;
      const double q2 = t18*u2;
      const double q3 = t18*u3;
      const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double g1 = Y2*nZ2 - Z2*nY2;
      const double g2 = -X2*nZ2 + Z2*nX2;
      const double g3 = X2*nY2 - Y2*nX2;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dbx = Y2*p3 - Z2*p2;
      const double dN_dby = -X2*p3 + Z2*p1;
      const double dN_dbz = X2*p2 - Y2*p1;
      const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
      const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
      const double dN_dphi_r = g2*t13 + g3*t15;
      const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
      const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
      const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
      const double t19 = N*Y1;
      const double t20 = N*Z1;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = t19;
      T[3*i + 2] = t20;
      T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
      T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
      T_D_all[39*i + 2] = X1*dN_dxr;
      T_D_all[39*i + 3] = X1*dN_dyr;
      T_D_all[39*i + 4] = X1*dN_domega_l;
      T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
      T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
      T_D_all[39*i + 7] = X1*g1;
      T_D_all[39*i + 8] = X1*dN_dphi_r;
      T_D_all[39*i + 9] = X1*dN_dkappa_r;
      T_D_all[39*i + 10] = X1*dN_dbx;
      T_D_all[39*i + 11] = X1*dN_dby;
      T_D_all[39*i + 12] = X1*dN_dbz;
      T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
      T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
      T_D_all[39*i + 15] = Y1*dN_dxr;
      T_D_all[39*i + 16] = Y1*dN_dyr;
      T_D_all[39*i + 17] = Y1*dN_domega_l - t20;
      T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
      T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
      T_D_all[39*i + 20] = Y1*g1;
      T_D_all[39*i + 21] = Y1*dN_dphi_r;
      T_D_all[39*i + 22] = Y1*dN_dkappa_r;
      T_D_all[39*i + 23] = Y1*dN_dbx;
      T_D_all[39*i + 24] = Y1*dN_dby;
      T_D_all[39*i + 25] = Y1*dN_dbz;
      T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
      T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
      T_D_all[39*i + 28] = Z1*dN_dxr;
      T_D_all[39*i + 29] = Z1*dN_dyr;
      T_D_all[39*i + 30] = Z1*dN_domega_l + t19;
      T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
      T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
      T_D_all[39*i + 33] = Z1*g1;
      T_D_all[39*i + 34] = Z1*dN_dphi_r;
      T_D_all[39*i + 35] = Z1*dN_dkappa_r;
      T_D_all[39*i + 36] = Z1*dN_dbx;
      T_D_all[39*i + 37] = Z1*dN_dby;
      T_D_all[39*i + 38] = Z1*dN_dbz;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double dX1_dphi_l = -Y1*t6 + Z1*t4;
    const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
    const double dY1_dphi_l = X1*t6;
    const double dY1_dkappa_l = X1*c3_l - Z1*t3;
    const double dZ1_dphi_l = -X1*t4;
    const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t18 = N*m_;
    const double q1 = t18*u1;
    const double q2 = t18*u2;
    const double q3 = t18*u3;
    const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double g1 = Y2*nZ2 - Z2*nY2;
    const double g2 = -X2*nZ2 + Z2*nX2;
    const double g3 = X2*nY2 - Y2*nX2;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dbx = Y2*p3 - Z2*p2;
    const double dN_dby = -X2*p3 + Z2*p1;
    const double dN_dbz = X2*p2 - Y2*p1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dphi_r = g2*t13 + g3*t15;
    const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
    const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
    const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const double t19 = N*Y1;
    const double t20 = N*Z1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = t19;
    T[3*i + 2] = t20;
    T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_domega_l;
    T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*g1;
    T_D_all[39*i + 8] = X1*dN_dphi_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
    T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_domega_l - t20;
    T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*g1;
    T_D_all[39*i + 21] = Y1*dN_dphi_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
    T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = Z1*dN_domega_l + t19;
    T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*g1;
    T_D_all[39*i + 34] = Z1*dN_dphi_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
}

void phototri_model_point_full_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_full_opk_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 39;
  }
}

static const long long int phototri_model_point_full_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_full_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_full_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_full_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_full_opk_casadi_n_in(void) { return 5; }
long long int phototri_model_point_full_opk_casadi_n_out(void) { return 1; }

const char *phototri_model_point_full_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_full_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_full_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_opk_casadi_sp_in0;
    case 1: return phototri_model_point_full_opk_casadi_sp_in1;
    case 2: return phototri_model_point_full_opk_casadi_sp_in2;
    case 3: return phototri_model_point_full_opk_casadi_sp_in3;
    case 4: return phototri_model_point_full_opk_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_full_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_opk_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_full_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_full_opk_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_full_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t18 = N*m_;
  const double q1 = t18*u1;
  const double q2 = t18*u2;
  const double q3 = t18*u3;
  const double nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = -N*Z1 + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*g1;
    res[3][1] = Y1*g1;
    res[3][2] = Z1*g1;
    res[3][3] = X1*dN_dphi_r;
    res[3][4] = Y1*dN_dphi_r;
    res[3][5] = Z1*dN_dphi_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_full_opk_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_full_opk_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_full_opk_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_full_opk_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_opk_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_opk_casadi_sp_in0;
    case 1: return jac_phototri_model_point_full_opk_casadi_sp_in1;
    case 2: return jac_phototri_model_point_full_opk_casadi_sp_in2;
    case 3: return jac_phototri_model_point_full_opk_casadi_sp_in3;
    case 4: return jac_phototri_model_point_full_opk_casadi_sp_in4;
    case 5: return jac_phototri_model_point_full_opk_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_opk_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_opk_casadi_sp_out0;
    case 1: return jac_phototri_model_point_full_opk_casadi_sp_out1;
    case 2: return jac_phototri_model_point_full_opk_casadi_sp_out2;
    case 3: return jac_phototri_model_point_full_opk_casadi_sp_out3;
    case 4: return jac_phototri_model_point_full_opk_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_full_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_rot: Model point and alpha_i (eqs 13-16) from the two rotation matrices, paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. The rotations belong to the model: compute them once with rotation_aok /
 * rotation_opk, then call this per point (no sines or cosines).
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   M_left[9]      [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   M_right[9]     [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 48 add/sub, 98 mul, 1 div, 1 sqrt
 */
void phototri_model_point_rot(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t0 = N*m_;
  const double q1 = t0*u1;
  const double q2 = t0*u2;
  const double q3 = t0*u3;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_rot_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t0 = N*m_;
    const phototri_v2d q1 = t0*u1;
    const phototri_v2d q2 = t0*u2;
    const phototri_v2d q3 = t0*u3;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const phototri_v2d dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t0 = N*m_;
      const double q1 = t0*u1;
      const double q2 = t0*u2;
      const double q3 = t0*u3;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
      const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
      T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
      T_D_obs[12*i + 2] = X1*dN_dxr;
      T_D_obs[12*i + 3] = X1*dN_dyr;
      T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
      T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
      T_D_obs[12*i + 6] = Y1*dN_dxr;
      T_D_obs[12*i + 7] = Y1*dN_dyr;
      T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
      T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
      T_D_obs[12*i + 10] = Z1*dN_dxr;
      T_D_obs[12*i + 11] = Z1*dN_dyr;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t0 = N*m_;
    const double q1 = t0*u1;
    const double q2 = t0*u2;
    const double q3 = t0*u3;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_rot_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_rot_batch(c, obs, f + s * 1, M_left + s * 9, M_right + s * 9, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_rot_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_rot_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_rot_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_rot_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_rot_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_rot_casadi_n_in(void) { return 5; }
long long int phototri_model_point_rot_casadi_n_out(void) { return 1; }

const char *phototri_model_point_rot_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_rot_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_casadi_sp_in0;
    case 1: return phototri_model_point_rot_casadi_sp_in1;
    case 2: return phototri_model_point_rot_casadi_sp_in2;
    case 3: return phototri_model_point_rot_casadi_sp_in3;
    case 4: return phototri_model_point_rot_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_rot_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_rot_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_rot_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_rot_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_rot_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_casadi_sp_out2[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_casadi_sp_out3[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_rot_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t0 = N*m_;
  const double q1 = t0*u1;
  const double q2 = t0*u2;
  const double q3 = t0*u3;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_da1_l + t1;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t2;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t3;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t1;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t2;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t3;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t1;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t2;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t3;
  }
  if (res[3]) {
    res[3][0] = X1*dN_da1_r;
    res[3][1] = Y1*dN_da1_r;
    res[3][2] = Z1*dN_da1_r;
    res[3][3] = X1*dN_da2_r;
    res[3][4] = Y1*dN_da2_r;
    res[3][5] = Z1*dN_da2_r;
    res[3][6] = X1*dN_da3_r;
    res[3][7] = Y1*dN_da3_r;
    res[3][8] = Z1*dN_da3_r;
    res[3][9] = X1*dN_db1_r;
    res[3][10] = Y1*dN_db1_r;
    res[3][11] = Z1*dN_db1_r;
    res[3][12] = X1*dN_db2_r;
    res[3][13] = Y1*dN_db2_r;
    res[3][14] = Z1*dN_db2_r;
    res[3][15] = X1*dN_db3_r;
    res[3][16] = Y1*dN_db3_r;
    res[3][17] = Z1*dN_db3_r;
    res[3][18] = X1*dN_dc1_r;
    res[3][19] = Y1*dN_dc1_r;
    res[3][20] = Z1*dN_dc1_r;
    res[3][21] = X1*dN_dc2_r;
    res[3][22] = Y1*dN_dc2_r;
    res[3][23] = Z1*dN_dc2_r;
    res[3][24] = X1*dN_dc3_r;
    res[3][25] = Y1*dN_dc3_r;
    res[3][26] = Z1*dN_dc3_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_rot_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_rot_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_rot_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_rot_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_M_left";
    case 3: return "jac_T_M_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_casadi_sp_in0;
    case 1: return jac_phototri_model_point_rot_casadi_sp_in1;
    case 2: return jac_phototri_model_point_rot_casadi_sp_in2;
    case 3: return jac_phototri_model_point_rot_casadi_sp_in3;
    case 4: return jac_phototri_model_point_rot_casadi_sp_in4;
    case 5: return jac_phototri_model_point_rot_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_casadi_sp_out0;
    case 1: return jac_phototri_model_point_rot_casadi_sp_out1;
    case 2: return jac_phototri_model_point_rot_casadi_sp_out2;
    case 3: return jac_phototri_model_point_rot_casadi_sp_out3;
    case 4: return jac_phototri_model_point_rot_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_rot_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_rot_full: Model point and its Jacobian w.r.t. the image coordinates, both rotation matrices and the base (eqs 13-16), paper scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
 * x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
 * of the base. The rotations belong to the model: compute them once with rotation_aok /
 * rotation_opk, then call this per point (no sines or cosines). T_D_all takes the nine
 * elements of each matrix as independent variables, so dT/d(angles_left) = T_D_all[:,
 * 4:13] M_D_angles(left) and dT/d(angles_right) = T_D_all[:, 13:22] M_D_angles(right),
 * with M_D_angles from rotation_aok / rotation_opk once per model.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   M_left[9]      [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   M_right[9]     [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[75]    3x25 Jacobian, row-major: [25*i + j] = d T[i] / d col j; 3x25: columns x, y, x', y', the nine elements of M_left (row-major), the nine of M_right, X0, Y0, Z0
 * Operations: 60 add/sub, 188 mul, 1 div, 1 sqrt
 */
void phototri_model_point_rot_full(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t0 = N*m_;
  const double q1 = t0*u1;
  const double q2 = t0*u2;
  const double q3 = t0*u3;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_da1_l + t1, X1*dN_da2_l + t2);
  phototri_store2(T_D_all + 6, X1*dN_da3_l - t3, X1*dN_db1_l);
  phototri_store2(T_D_all + 8, X1*dN_db2_l, X1*dN_db3_l);
  phototri_store2(T_D_all + 10, X1*dN_dc1_l, X1*dN_dc2_l);
  phototri_store2(T_D_all + 12, X1*dN_dc3_l, X1*dN_da1_r);
  phototri_store2(T_D_all + 14, X1*dN_da2_r, X1*dN_da3_r);
  phototri_store2(T_D_all + 16, X1*dN_db1_r, X1*dN_db2_r);
  phototri_store2(T_D_all + 18, X1*dN_db3_r, X1*dN_dc1_r);
  phototri_store2(T_D_all + 20, X1*dN_dc2_r, X1*dN_dc3_r);
  phototri_store2(T_D_all + 22, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 24, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 26, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 28, Y1*dN_dyr, Y1*dN_da1_l);
  phototri_store2(T_D_all + 30, Y1*dN_da2_l, Y1*dN_da3_l);
  phototri_store2(T_D_all + 32, Y1*dN_db1_l + t1, Y1*dN_db2_l + t2);
  phototri_store2(T_D_all + 34, Y1*dN_db3_l - t3, Y1*dN_dc1_l);
  phototri_store2(T_D_all + 36, Y1*dN_dc2_l, Y1*dN_dc3_l);
  phototri_store2(T_D_all + 38, Y1*dN_da1_r, Y1*dN_da2_r);
  phototri_store2(T_D_all + 40, Y1*dN_da3_r, Y1*dN_db1_r);
  phototri_store2(T_D_all + 42, Y1*dN_db2_r, Y1*dN_db3_r);
  phototri_store2(T_D_all + 44, Y1*dN_dc1_r, Y1*dN_dc2_r);
  phototri_store2(T_D_all + 46, Y1*dN_dc3_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 48, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 50, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 52, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 54, Z1*dN_da1_l, Z1*dN_da2_l);
  phototri_store2(T_D_all + 56, Z1*dN_da3_l, Z1*dN_db1_l);
  phototri_store2(T_D_all + 58, Z1*dN_db2_l, Z1*dN_db3_l);
  phototri_store2(T_D_all + 60, Z1*dN_dc1_l + t1, Z1*dN_dc2_l + t2);
  phototri_store2(T_D_all + 62, Z1*dN_dc3_l - t3, Z1*dN_da1_r);
  phototri_store2(T_D_all + 64, Z1*dN_da2_r, Z1*dN_da3_r);
  phototri_store2(T_D_all + 66, Z1*dN_db1_r, Z1*dN_db2_r);
  phototri_store2(T_D_all + 68, Z1*dN_db3_r, Z1*dN_dc1_r);
  phototri_store2(T_D_all + 70, Z1*dN_dc2_r, Z1*dN_dc3_r);
  phototri_store2(T_D_all + 72, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[74] = Z1*dN_dbz;
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_da1_l + t1;
  T_D_all[5] = X1*dN_da2_l + t2;
  T_D_all[6] = X1*dN_da3_l - t3;
  T_D_all[7] = X1*dN_db1_l;
  T_D_all[8] = X1*dN_db2_l;
  T_D_all[9] = X1*dN_db3_l;
  T_D_all[10] = X1*dN_dc1_l;
  T_D_all[11] = X1*dN_dc2_l;
  T_D_all[12] = X1*dN_dc3_l;
  T_D_all[13] = X1*dN_da1_r;
  T_D_all[14] = X1*dN_da2_r;
  T_D_all[15] = X1*dN_da3_r;
  T_D_all[16] = X1*dN_db1_r;
  T_D_all[17] = X1*dN_db2_r;
  T_D_all[18] = X1*dN_db3_r;
  T_D_all[19] = X1*dN_dc1_r;
  T_D_all[20] = X1*dN_dc2_r;
  T_D_all[21] = X1*dN_dc3_r;
  T_D_all[22] = X1*dN_dbx;
  T_D_all[23] = X1*dN_dby;
  T_D_all[24] = X1*dN_dbz;
  T_D_all[25] = N*b1_l + Y1*dN_dx;
  T_D_all[26] = N*b2_l + Y1*dN_dy;
  T_D_all[27] = Y1*dN_dxr;
  T_D_all[28] = Y1*dN_dyr;
  T_D_all[29] = Y1*dN_da1_l;
  T_D_all[30] = Y1*dN_da2_l;
  T_D_all[31] = Y1*dN_da3_l;
  T_D_all[32] = Y1*dN_db1_l + t1;
  T_D_all[33] = Y1*dN_db2_l + t2;
  T_D_all[34] = Y1*dN_db3_l - t3;
  T_D_all[35] = Y1*dN_dc1_l;
  T_D_all[36] = Y1*dN_dc2_l;
  T_D_all[37] = Y1*dN_dc3_l;
  T_D_all[38] = Y1*dN_da1_r;
  T_D_all[39] = Y1*dN_da2_r;
  T_D_all[40] = Y1*dN_da3_r;
  T_D_all[41] = Y1*dN_db1_r;
  T_D_all[42] = Y1*dN_db2_r;
  T_D_all[43] = Y1*dN_db3_r;
  T_D_all[44] = Y1*dN_dc1_r;
  T_D_all[45] = Y1*dN_dc2_r;
  T_D_all[46] = Y1*dN_dc3_r;
  T_D_all[47] = Y1*dN_dbx;
  T_D_all[48] = Y1*dN_dby;
  T_D_all[49] = Y1*dN_dbz;
  T_D_all[50] = N*c1_l + Z1*dN_dx;
  T_D_all[51] = N*c2_l + Z1*dN_dy;
  T_D_all[52] = Z1*dN_dxr;
  T_D_all[53] = Z1*dN_dyr;
  T_D_all[54] = Z1*dN_da1_l;
  T_D_all[55] = Z1*dN_da2_l;
  T_D_all[56] = Z1*dN_da3_l;
  T_D_all[57] = Z1*dN_db1_l;
  T_D_all[58] = Z1*dN_db2_l;
  T_D_all[59] = Z1*dN_db3_l;
  T_D_all[60] = Z1*dN_dc1_l + t1;
  T_D_all[61] = Z1*dN_dc2_l + t2;
  T_D_all[62] = Z1*dN_dc3_l - t3;
  T_D_all[63] = Z1*dN_da1_r;
  T_D_all[64] = Z1*dN_da2_r;
  T_D_all[65] = Z1*dN_da3_r;
  T_D_all[66] = Z1*dN_db1_r;
  T_D_all[67] = Z1*dN_db2_r;
  T_D_all[68] = Z1*dN_db3_r;
  T_D_all[69] = Z1*dN_dc1_r;
  T_D_all[70] = Z1*dN_dc2_r;
  T_D_all[71] = Z1*dN_dc3_r;
  T_D_all[72] = Z1*dN_dbx;
  T_D_all[73] = Z1*dN_dby;
  T_D_all[74] = Z1*dN_dbz;
#endif
}

void phototri_model_point_rot_full_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 72, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 80, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 88, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 96, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 104, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 112, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 120, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 128, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 136, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 144, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h1;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h2;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h3;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h4;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h5;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d V = (v1*v1) + (v2*v2) + (v3*v3);
    const phototri_v2d P = U*V;
    const phototri_v2d root0 = phototri_sqrt2(P);
    const phototri_v2d s = root0;
    const phototri_v2d r = (1.0/P);
    const phototri_v2d w_ = r*s;
    const phototri_v2d N = V*w_;
    const phototri_v2d m_ = V*r;
    const phototri_v2d p1 = v1*w_;
    const phototri_v2d p2 = v2*w_;
    const phototri_v2d p3 = v3*w_;
    const phototri_v2d t0 = N*m_;
    const phototri_v2d q1 = t0*u1;
    const phototri_v2d q2 = t0*u2;
    const phototri_v2d q3 = t0*u3;
    const phototri_v2d dN_dX1 = -Y2*q3 + Z2*q2;
    const phototri_v2d dN_dY1 = X2*q3 - Z2*q1;
    const phototri_v2d dN_dZ1 = -X2*q2 + Y2*q1;
    const phototri_v2d dN_dbx = Y2*p3 - Z2*p2;
    const phototri_v2d dN_dby = -X2*p3 + Z2*p1;
    const phototri_v2d dN_dbz = X2*p2 - Y2*p1;
    const phototri_v2d dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const phototri_v2d dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const phototri_v2d dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const phototri_v2d dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const phototri_v2d dN_da1_l = dN_dX1*x;
    const phototri_v2d dN_da2_l = dN_dX1*y;
    const phototri_v2d dN_da3_l = -dN_dX1*f_;
    const phototri_v2d dN_db1_l = dN_dY1*x;
    const phototri_v2d dN_db2_l = dN_dY1*y;
    const phototri_v2d dN_db3_l = -dN_dY1*f_;
    const phototri_v2d dN_dc1_l = dN_dZ1*x;
    const phototri_v2d dN_dc2_l = dN_dZ1*y;
    const phototri_v2d dN_dc3_l = -dN_dZ1*f_;
    const phototri_v2d dN_da1_r = dN_dX2*xr;
    const phototri_v2d dN_da2_r = dN_dX2*yr;
    const phototri_v2d dN_da3_r = -dN_dX2*f_;
    const phototri_v2d dN_db1_r = dN_dY2*xr;
    const phototri_v2d dN_db2_r = dN_dY2*yr;
    const phototri_v2d dN_db3_r = -dN_dY2*f_;
    const phototri_v2d dN_dc1_r = dN_dZ2*xr;
    const phototri_v2d dN_dc2_r = dN_dZ2*yr;
    const phototri_v2d dN_dc3_r = -dN_dZ2*f_;
    const phototri_v2d t1 = N*x;
    const phototri_v2d t2 = N*y;
    const phototri_v2d t3 = N*f_;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_da1_l + t1;
    const phototri_v2d o8 = X1*dN_da2_l + t2;
    const phototri_v2d o9 = X1*dN_da3_l - t3;
    const phototri_v2d o10 = X1*dN_db1_l;
    const phototri_v2d o11 = X1*dN_db2_l;
    const phototri_v2d o12 = X1*dN_db3_l;
    const phototri_v2d o13 = X1*dN_dc1_l;
    const phototri_v2d o14 = X1*dN_dc2_l;
    const phototri_v2d o15 = X1*dN_dc3_l;
    const phototri_v2d o16 = X1*dN_da1_r;
    const phototri_v2d o17 = X1*dN_da2_r;
    const phototri_v2d o18 = X1*dN_da3_r;
    const phototri_v2d o19 = X1*dN_db1_r;
    const phototri_v2d o20 = X1*dN_db2_r;
    const phototri_v2d o21 = X1*dN_db3_r;
    const phototri_v2d o22 = X1*dN_dc1_r;
    const phototri_v2d o23 = X1*dN_dc2_r;
    const phototri_v2d o24 = X1*dN_dc3_r;
    const phototri_v2d o25 = X1*dN_dbx;
    const phototri_v2d o26 = X1*dN_dby;
    const phototri_v2d o27 = X1*dN_dbz;
    const phototri_v2d o28 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o29 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o30 = Y1*dN_dxr;
    const phototri_v2d o31 = Y1*dN_dyr;
    const phototri_v2d o32 = Y1*dN_da1_l;
    const phototri_v2d o33 = Y1*dN_da2_l;
    const phototri_v2d o34 = Y1*dN_da3_l;
    const phototri_v2d o35 = Y1*dN_db1_l + t1;
    const phototri_v2d o36 = Y1*dN_db2_l + t2;
    const phototri_v2d o37 = Y1*dN_db3_l - t3;
    const phototri_v2d o38 = Y1*dN_dc1_l;
    const phototri_v2d o39 = Y1*dN_dc2_l;
    const phototri_v2d o40 = Y1*dN_dc3_l;
    const phototri_v2d o41 = Y1*dN_da1_r;
    const phototri_v2d o42 = Y1*dN_da2_r;
    const phototri_v2d o43 = Y1*dN_da3_r;
    const phototri_v2d o44 = Y1*dN_db1_r;
    const phototri_v2d o45 = Y1*dN_db2_r;
    const phototri_v2d o46 = Y1*dN_db3_r;
    const phototri_v2d o47 = Y1*dN_dc1_r;
    const phototri_v2d o48 = Y1*dN_dc2_r;
    const phototri_v2d o49 = Y1*dN_dc3_r;
    const phototri_v2d o50 = Y1*dN_dbx;
    const phototri_v2d o51 = Y1*dN_dby;
    const phototri_v2d o52 = Y1*dN_dbz;
    const phototri_v2d o53 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o54 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o55 = Z1*dN_dxr;
    const phototri_v2d o56 = Z1*dN_dyr;
    const phototri_v2d o57 = Z1*dN_da1_l;
    const phototri_v2d o58 = Z1*dN_da2_l;
    const phototri_v2d o59 = Z1*dN_da3_l;
    const phototri_v2d o60 = Z1*dN_db1_l;
    const phototri_v2d o61 = Z1*dN_db2_l;
    const phototri_v2d o62 = Z1*dN_db3_l;
    const phototri_v2d o63 = Z1*dN_dc1_l + t1;
    const phototri_v2d o64 = Z1*dN_dc2_l + t2;
    const phototri_v2d o65 = Z1*dN_dc3_l - t3;
    const phototri_v2d o66 = Z1*dN_da1_r;
    const phototri_v2d o67 = Z1*dN_da2_r;
    const phototri_v2d o68 = Z1*dN_da3_r;
    const phototri_v2d o69 = Z1*dN_db1_r;
    const phototri_v2d o70 = Z1*dN_db2_r;
    const phototri_v2d o71 = Z1*dN_db3_r;
    const phototri_v2d o72 = Z1*dN_dc1_r;
    const phototri_v2d o73 = Z1*dN_dc2_r;
    const phototri_v2d o74 = Z1*dN_dc3_r;
    const phototri_v2d o75 = Z1*dN_dbx;
    const phototri_v2d o76 = Z1*dN_dby;
    const phototri_v2d o77 = Z1*dN_dbz;
    phototri_store2(T_D_all + 75*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 75*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 75*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 75*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 75*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 75*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 75*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 75*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 75*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 75*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 75*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 75*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 75*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 75*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 75*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 75*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 75*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 75*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 75*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 75*i + 38, o41[0], o42[0]);
    phototri_store2(T_D_all + 75*i + 40, o43[0], o44[0]);
    phototri_store2(T_D_all + 75*i + 42, o45[0], o46[0]);
    phototri_store2(T_D_all + 75*i + 44, o47[0], o48[0]);
    phototri_store2(T_D_all + 75*i + 46, o49[0], o50[0]);
    phototri_store2(T_D_all + 75*i + 48, o51[0], o52[0]);
    phototri_store2(T_D_all + 75*i + 50, o53[0], o54[0]);
    phototri_store2(T_D_all + 75*i + 52, o55[0], o56[0]);
    phototri_store2(T_D_all + 75*i + 54, o57[0], o58[0]);
    phototri_store2(T_D_all + 75*i + 56, o59[0], o60[0]);
    phototri_store2(T_D_all + 75*i + 58, o61[0], o62[0]);
    phototri_store2(T_D_all + 75*i + 60, o63[0], o64[0]);
    phototri_store2(T_D_all + 75*i + 62, o65[0], o66[0]);
    phototri_store2(T_D_all + 75*i + 64, o67[0], o68[0]);
    phototri_store2(T_D_all + 75*i + 66, o69[0], o70[0]);
    phototri_store2(T_D_all + 75*i + 68, o71[0], o72[0]);
    phototri_store2(T_D_all + 75*i + 70, o73[0], o74[0]);
    phototri_store2(T_D_all + 75*i + 72, o75[0], o76[0]);
    phototri_store2(T_D_all + 75*i + 74, o77[0], o3[1]);
    phototri_store2(T_D_all + 75*i + 76, o4[1], o5[1]);
    phototri_store2(T_D_all + 75*i + 78, o6[1], o7[1]);
    phototri_store2(T_D_all + 75*i + 80, o8[1], o9[1]);
    phototri_store2(T_D_all + 75*i + 82, o10[1], o11[1]);
    phototri_store2(T_D_all + 75*i + 84, o12[1], o13[1]);
    phototri_store2(T_D_all + 75*i + 86, o14[1], o15[1]);
    phototri_store2(T_D_all + 75*i + 88, o16[1], o17[1]);
    phototri_store2(T_D_all + 75*i + 90, o18[1], o19[1]);
    phototri_store2(T_D_all + 75*i + 92, o20[1], o21[1]);
    phototri_store2(T_D_all + 75*i + 94, o22[1], o23[1]);
    phototri_store2(T_D_all + 75*i + 96, o24[1], o25[1]);
    phototri_store2(T_D_all + 75*i + 98, o26[1], o27[1]);
    phototri_store2(T_D_all + 75*i + 100, o28[1], o29[1]);
    phototri_store2(T_D_all + 75*i + 102, o30[1], o31[1]);
    phototri_store2(T_D_all + 75*i + 104, o32[1], o33[1]);
    phototri_store2(T_D_all + 75*i + 106, o34[1], o35[1]);
    phototri_store2(T_D_all + 75*i + 108, o36[1], o37[1]);
    phototri_store2(T_D_all + 75*i + 110, o38[1], o39[1]);
    phototri_store2(T_D_all + 75*i + 112, o40[1], o41[1]);
    phototri_store2(T_D_all + 75*i + 114, o42[1], o43[1]);
    phototri_store2(T_D_all + 75*i + 116, o44[1], o45[1]);
    phototri_store2(T_D_all + 75*i + 118, o46[1], o47[1]);
    phototri_store2(T_D_all + 75*i + 120, o48[1], o49[1]);
    phototri_store2(T_D_all + 75*i + 122, o50[1], o51[1]);
    phototri_store2(T_D_all + 75*i + 124, o52[1], o53[1]);
    phototri_store2(T_D_all + 75*i + 126, o54[1], o55[1]);
    phototri_store2(T_D_all + 75*i + 128, o56[1], o57[1]);
    phototri_store2(T_D_all + 75*i + 130, o58[1], o59[1]);
    phototri_store2(T_D_all + 75*i + 132, o60[1], o61[1]);
    phototri_store2(T_D_all + 75*i + 134, o62[1], o63[1]);
    phototri_store2(T_D_all + 75*i + 136, o64[1], o65[1]);
    phototri_store2(T_D_all + 75*i + 138, o66[1], o67[1]);
    phototri_store2(T_D_all + 75*i + 140, o68[1], o69[1]);
    phototri_store2(T_D_all + 75*i + 142, o70[1], o71[1]);
    phototri_store2(T_D_all + 75*i + 144, o72[1], o73[1]);
    phototri_store2(T_D_all + 75*i + 146, o74[1], o75[1]);
    phototri_store2(T_D_all + 75*i + 148, o76[1], o77[1]);
  }
#elif (defined(__SSE2__) || defined(__AVX__)) && !defined(PHOTOTRI_NO_CHUNKS)
  /* Where the target has vectors but the compiler not GCC's vector extension (or with
   * PHOTOTRI_NO_VECTORS): whole chunks of PHOTOTRI_CHUNK points, the square roots in a
   * pass of their own, so that the compiler can vectorise the other two passes
   * (sqrt's errno path is a library call, and a loop with a call is not vectorised). The
   * passes have a constant trip count, which gcc's -O2 (very cheap) cost model needs; the
   * points after the last whole chunk go through the plain loop below. The same
   * expressions as the plain loop: bit-identical results. */
  size_t j;
  double root0[PHOTOTRI_CHUNK];
  for (i0 = 0; n - i0 >= PHOTOTRI_CHUNK; i0 += PHOTOTRI_CHUNK) {
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      root0[j] = P;
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      root0[j] = sqrt(root0[j]);
    }
    for (j = 0; j < PHOTOTRI_CHUNK; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double U = (u1*u1) + (u2*u2) + (u3*u3);
      const double V = (v1*v1) + (v2*v2) + (v3*v3);
      const double P = U*V;
      const double s = root0_j;
      const double r = (1.0/P);
      const double w_ = r*s;
      const double N = V*w_;
      const double m_ = V*r;
      const double p1 = v1*w_;
      const double p2 = v2*w_;
      const double p3 = v3*w_;
      const double t0 = N*m_;
      const double q1 = t0*u1;
      const double q2 = t0*u2;
      const double q3 = t0*u3;
      const double dN_dX1 = -Y2*q3 + Z2*q2;
      const double dN_dY1 = X2*q3 - Z2*q1;
      const double dN_dZ1 = -X2*q2 + Y2*q1;
      const double dN_dbx = Y2*p3 - Z2*p2;
      const double dN_dby = -X2*p3 + Z2*p1;
      const double dN_dbz = X2*p2 - Y2*p1;
      const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
      const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
      const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
      const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
      const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
      const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
      const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
      const double dN_da1_l = dN_dX1*x;
      const double dN_da2_l = dN_dX1*y;
      const double dN_da3_l = -dN_dX1*f_;
      const double dN_db1_l = dN_dY1*x;
      const double dN_db2_l = dN_dY1*y;
      const double dN_db3_l = -dN_dY1*f_;
      const double dN_dc1_l = dN_dZ1*x;
      const double dN_dc2_l = dN_dZ1*y;
      const double dN_dc3_l = -dN_dZ1*f_;
      const double dN_da1_r = dN_dX2*xr;
      const double dN_da2_r = dN_dX2*yr;
      const double dN_da3_r = -dN_dX2*f_;
      const double dN_db1_r = dN_dY2*xr;
      const double dN_db2_r = dN_dY2*yr;
      const double dN_db3_r = -dN_dY2*f_;
      const double dN_dc1_r = dN_dZ2*xr;
      const double dN_dc2_r = dN_dZ2*yr;
      const double dN_dc3_r = -dN_dZ2*f_;
      const double t1 = N*x;
      const double t2 = N*y;
      const double t3 = N*f_;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
      T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
      T_D_all[75*i + 2] = X1*dN_dxr;
      T_D_all[75*i + 3] = X1*dN_dyr;
      T_D_all[75*i + 4] = X1*dN_da1_l + t1;
      T_D_all[75*i + 5] = X1*dN_da2_l + t2;
      T_D_all[75*i + 6] = X1*dN_da3_l - t3;
      T_D_all[75*i + 7] = X1*dN_db1_l;
      T_D_all[75*i + 8] = X1*dN_db2_l;
      T_D_all[75*i + 9] = X1*dN_db3_l;
      T_D_all[75*i + 10] = X1*dN_dc1_l;
      T_D_all[75*i + 11] = X1*dN_dc2_l;
      T_D_all[75*i + 12] = X1*dN_dc3_l;
      T_D_all[75*i + 13] = X1*dN_da1_r;
      T_D_all[75*i + 14] = X1*dN_da2_r;
      T_D_all[75*i + 15] = X1*dN_da3_r;
      T_D_all[75*i + 16] = X1*dN_db1_r;
      T_D_all[75*i + 17] = X1*dN_db2_r;
      T_D_all[75*i + 18] = X1*dN_db3_r;
      T_D_all[75*i + 19] = X1*dN_dc1_r;
      T_D_all[75*i + 20] = X1*dN_dc2_r;
      T_D_all[75*i + 21] = X1*dN_dc3_r;
      T_D_all[75*i + 22] = X1*dN_dbx;
      T_D_all[75*i + 23] = X1*dN_dby;
      T_D_all[75*i + 24] = X1*dN_dbz;
      T_D_all[75*i + 25] = N*b1_l + Y1*dN_dx;
      T_D_all[75*i + 26] = N*b2_l + Y1*dN_dy;
      T_D_all[75*i + 27] = Y1*dN_dxr;
      T_D_all[75*i + 28] = Y1*dN_dyr;
      T_D_all[75*i + 29] = Y1*dN_da1_l;
      T_D_all[75*i + 30] = Y1*dN_da2_l;
      T_D_all[75*i + 31] = Y1*dN_da3_l;
      T_D_all[75*i + 32] = Y1*dN_db1_l + t1;
      T_D_all[75*i + 33] = Y1*dN_db2_l + t2;
      T_D_all[75*i + 34] = Y1*dN_db3_l - t3;
      T_D_all[75*i + 35] = Y1*dN_dc1_l;
      T_D_all[75*i + 36] = Y1*dN_dc2_l;
      T_D_all[75*i + 37] = Y1*dN_dc3_l;
      T_D_all[75*i + 38] = Y1*dN_da1_r;
      T_D_all[75*i + 39] = Y1*dN_da2_r;
      T_D_all[75*i + 40] = Y1*dN_da3_r;
      T_D_all[75*i + 41] = Y1*dN_db1_r;
      T_D_all[75*i + 42] = Y1*dN_db2_r;
      T_D_all[75*i + 43] = Y1*dN_db3_r;
      T_D_all[75*i + 44] = Y1*dN_dc1_r;
      T_D_all[75*i + 45] = Y1*dN_dc2_r;
      T_D_all[75*i + 46] = Y1*dN_dc3_r;
      T_D_all[75*i + 47] = Y1*dN_dbx;
      T_D_all[75*i + 48] = Y1*dN_dby;
      T_D_all[75*i + 49] = Y1*dN_dbz;
      T_D_all[75*i + 50] = N*c1_l + Z1*dN_dx;
      T_D_all[75*i + 51] = N*c2_l + Z1*dN_dy;
      T_D_all[75*i + 52] = Z1*dN_dxr;
      T_D_all[75*i + 53] = Z1*dN_dyr;
      T_D_all[75*i + 54] = Z1*dN_da1_l;
      T_D_all[75*i + 55] = Z1*dN_da2_l;
      T_D_all[75*i + 56] = Z1*dN_da3_l;
      T_D_all[75*i + 57] = Z1*dN_db1_l;
      T_D_all[75*i + 58] = Z1*dN_db2_l;
      T_D_all[75*i + 59] = Z1*dN_db3_l;
      T_D_all[75*i + 60] = Z1*dN_dc1_l + t1;
      T_D_all[75*i + 61] = Z1*dN_dc2_l + t2;
      T_D_all[75*i + 62] = Z1*dN_dc3_l - t3;
      T_D_all[75*i + 63] = Z1*dN_da1_r;
      T_D_all[75*i + 64] = Z1*dN_da2_r;
      T_D_all[75*i + 65] = Z1*dN_da3_r;
      T_D_all[75*i + 66] = Z1*dN_db1_r;
      T_D_all[75*i + 67] = Z1*dN_db2_r;
      T_D_all[75*i + 68] = Z1*dN_db3_r;
      T_D_all[75*i + 69] = Z1*dN_dc1_r;
      T_D_all[75*i + 70] = Z1*dN_dc2_r;
      T_D_all[75*i + 71] = Z1*dN_dc3_r;
      T_D_all[75*i + 72] = Z1*dN_dbx;
      T_D_all[75*i + 73] = Z1*dN_dby;
      T_D_all[75*i + 74] = Z1*dN_dbz;
    }
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h1;
    const double Z1 = c1_l*x + c2_l*y + h2;
    const double X2 = a1_r*xr + a2_r*yr + h3;
    const double Y2 = b1_r*xr + b2_r*yr + h4;
    const double Z2 = c1_r*xr + c2_r*yr + h5;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double V = (v1*v1) + (v2*v2) + (v3*v3);
    const double P = U*V;
    const double s = sqrt(P);
    const double r = (1.0/P);
    const double w_ = r*s;
    const double N = V*w_;
    const double m_ = V*r;
    const double p1 = v1*w_;
    const double p2 = v2*w_;
    const double p3 = v3*w_;
    const double t0 = N*m_;
    const double q1 = t0*u1;
    const double q2 = t0*u2;
    const double q3 = t0*u3;
    const double dN_dX1 = -Y2*q3 + Z2*q2;
    const double dN_dY1 = X2*q3 - Z2*q1;
    const double dN_dZ1 = -X2*q2 + Y2*q1;
    const double dN_dbx = Y2*p3 - Z2*p2;
    const double dN_dby = -X2*p3 + Z2*p1;
    const double dN_dbz = X2*p2 - Y2*p1;
    const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
    const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
    const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const double dN_da1_l = dN_dX1*x;
    const double dN_da2_l = dN_dX1*y;
    const double dN_da3_l = -dN_dX1*f_;
    const double dN_db1_l = dN_dY1*x;
    const double dN_db2_l = dN_dY1*y;
    const double dN_db3_l = -dN_dY1*f_;
    const double dN_dc1_l = dN_dZ1*x;
    const double dN_dc2_l = dN_dZ1*y;
    const double dN_dc3_l = -dN_dZ1*f_;
    const double dN_da1_r = dN_dX2*xr;
    const double dN_da2_r = dN_dX2*yr;
    const double dN_da3_r = -dN_dX2*f_;
    const double dN_db1_r = dN_dY2*xr;
    const double dN_db2_r = dN_dY2*yr;
    const double dN_db3_r = -dN_dY2*f_;
    const double dN_dc1_r = dN_dZ2*xr;
    const double dN_dc2_r = dN_dZ2*yr;
    const double dN_dc3_r = -dN_dZ2*f_;
    const double t1 = N*x;
    const double t2 = N*y;
    const double t3 = N*f_;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[75*i + 2] = X1*dN_dxr;
    T_D_all[75*i + 3] = X1*dN_dyr;
    T_D_all[75*i + 4] = X1*dN_da1_l + t1;
    T_D_all[75*i + 5] = X1*dN_da2_l + t2;
    T_D_all[75*i + 6] = X1*dN_da3_l - t3;
    T_D_all[75*i + 7] = X1*dN_db1_l;
    T_D_all[75*i + 8] = X1*dN_db2_l;
    T_D_all[75*i + 9] = X1*dN_db3_l;
    T_D_all[75*i + 10] = X1*dN_dc1_l;
    T_D_all[75*i + 11] = X1*dN_dc2_l;
    T_D_all[75*i + 12] = X1*dN_dc3_l;
    T_D_all[75*i + 13] = X1*dN_da1_r;
    T_D_all[75*i + 14] = X1*dN_da2_r;
    T_D_all[75*i + 15] = X1*dN_da3_r;
    T_D_all[75*i + 16] = X1*dN_db1_r;
    T_D_all[75*i + 17] = X1*dN_db2_r;
    T_D_all[75*i + 18] = X1*dN_db3_r;
    T_D_all[75*i + 19] = X1*dN_dc1_r;
    T_D_all[75*i + 20] = X1*dN_dc2_r;
    T_D_all[75*i + 21] = X1*dN_dc3_r;
    T_D_all[75*i + 22] = X1*dN_dbx;
    T_D_all[75*i + 23] = X1*dN_dby;
    T_D_all[75*i + 24] = X1*dN_dbz;
    T_D_all[75*i + 25] = N*b1_l + Y1*dN_dx;
    T_D_all[75*i + 26] = N*b2_l + Y1*dN_dy;
    T_D_all[75*i + 27] = Y1*dN_dxr;
    T_D_all[75*i + 28] = Y1*dN_dyr;
    T_D_all[75*i + 29] = Y1*dN_da1_l;
    T_D_all[75*i + 30] = Y1*dN_da2_l;
    T_D_all[75*i + 31] = Y1*dN_da3_l;
    T_D_all[75*i + 32] = Y1*dN_db1_l + t1;
    T_D_all[75*i + 33] = Y1*dN_db2_l + t2;
    T_D_all[75*i + 34] = Y1*dN_db3_l - t3;
    T_D_all[75*i + 35] = Y1*dN_dc1_l;
    T_D_all[75*i + 36] = Y1*dN_dc2_l;
    T_D_all[75*i + 37] = Y1*dN_dc3_l;
    T_D_all[75*i + 38] = Y1*dN_da1_r;
    T_D_all[75*i + 39] = Y1*dN_da2_r;
    T_D_all[75*i + 40] = Y1*dN_da3_r;
    T_D_all[75*i + 41] = Y1*dN_db1_r;
    T_D_all[75*i + 42] = Y1*dN_db2_r;
    T_D_all[75*i + 43] = Y1*dN_db3_r;
    T_D_all[75*i + 44] = Y1*dN_dc1_r;
    T_D_all[75*i + 45] = Y1*dN_dc2_r;
    T_D_all[75*i + 46] = Y1*dN_dc3_r;
    T_D_all[75*i + 47] = Y1*dN_dbx;
    T_D_all[75*i + 48] = Y1*dN_dby;
    T_D_all[75*i + 49] = Y1*dN_dbz;
    T_D_all[75*i + 50] = N*c1_l + Z1*dN_dx;
    T_D_all[75*i + 51] = N*c2_l + Z1*dN_dy;
    T_D_all[75*i + 52] = Z1*dN_dxr;
    T_D_all[75*i + 53] = Z1*dN_dyr;
    T_D_all[75*i + 54] = Z1*dN_da1_l;
    T_D_all[75*i + 55] = Z1*dN_da2_l;
    T_D_all[75*i + 56] = Z1*dN_da3_l;
    T_D_all[75*i + 57] = Z1*dN_db1_l;
    T_D_all[75*i + 58] = Z1*dN_db2_l;
    T_D_all[75*i + 59] = Z1*dN_db3_l;
    T_D_all[75*i + 60] = Z1*dN_dc1_l + t1;
    T_D_all[75*i + 61] = Z1*dN_dc2_l + t2;
    T_D_all[75*i + 62] = Z1*dN_dc3_l - t3;
    T_D_all[75*i + 63] = Z1*dN_da1_r;
    T_D_all[75*i + 64] = Z1*dN_da2_r;
    T_D_all[75*i + 65] = Z1*dN_da3_r;
    T_D_all[75*i + 66] = Z1*dN_db1_r;
    T_D_all[75*i + 67] = Z1*dN_db2_r;
    T_D_all[75*i + 68] = Z1*dN_db3_r;
    T_D_all[75*i + 69] = Z1*dN_dc1_r;
    T_D_all[75*i + 70] = Z1*dN_dc2_r;
    T_D_all[75*i + 71] = Z1*dN_dc3_r;
    T_D_all[75*i + 72] = Z1*dN_dbx;
    T_D_all[75*i + 73] = Z1*dN_dby;
    T_D_all[75*i + 74] = Z1*dN_dbz;
  }
}

void phototri_model_point_rot_full_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_rot_full_batch(c, obs, f + s * 1, M_left + s * 9, M_right + s * 9, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 75;
  }
}

static const long long int phototri_model_point_rot_full_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_rot_full_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_rot_full_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_full_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_full_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_rot_full_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_rot_full_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_rot_full_casadi_n_in(void) { return 5; }
long long int phototri_model_point_rot_full_casadi_n_out(void) { return 1; }

const char *phototri_model_point_rot_full_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_rot_full_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_full_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_full_casadi_sp_in0;
    case 1: return phototri_model_point_rot_full_casadi_sp_in1;
    case 2: return phototri_model_point_rot_full_casadi_sp_in2;
    case 3: return phototri_model_point_rot_full_casadi_sp_in3;
    case 4: return phototri_model_point_rot_full_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_full_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_full_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_rot_full_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_rot_full_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_out2[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_out3[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_rot_full_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double V = (v1*v1) + (v2*v2) + (v3*v3);
  const double P = U*V;
  const double s = sqrt(P);
  const double r = (1.0/P);
  const double w_ = r*s;
  const double N = V*w_;
  const double m_ = V*r;
  const double p1 = v1*w_;
  const double p2 = v2*w_;
  const double p3 = v3*w_;
  const double t0 = N*m_;
  const double q1 = t0*u1;
  const double q2 = t0*u2;
  const double q3 = t0*u3;
  const double dN_dX1 = -Y2*q3 + Z2*q2;
  const double dN_dY1 = X2*q3 - Z2*q1;
  const double dN_dZ1 = -X2*q2 + Y2*q1;
  const double dN_dbx = Y2*p3 - Z2*p2;
  const double dN_dby = -X2*p3 + Z2*p1;
  const double dN_dbz = X2*p2 - Y2*p1;
  const double dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2;
  const double dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1;
  const double dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_da1_l + t1;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t2;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t3;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t1;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t2;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t3;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t1;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t2;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t3;
  }
  if (res[3]) {
    res[3][0] = X1*dN_da1_r;
    res[3][1] = Y1*dN_da1_r;
    res[3][2] = Z1*dN_da1_r;
    res[3][3] = X1*dN_da2_r;
    res[3][4] = Y1*dN_da2_r;
    res[3][5] = Z1*dN_da2_r;
    res[3][6] = X1*dN_da3_r;
    res[3][7] = Y1*dN_da3_r;
    res[3][8] = Z1*dN_da3_r;
    res[3][9] = X1*dN_db1_r;
    res[3][10] = Y1*dN_db1_r;
    res[3][11] = Z1*dN_db1_r;
    res[3][12] = X1*dN_db2_r;
    res[3][13] = Y1*dN_db2_r;
    res[3][14] = Z1*dN_db2_r;
    res[3][15] = X1*dN_db3_r;
    res[3][16] = Y1*dN_db3_r;
    res[3][17] = Z1*dN_db3_r;
    res[3][18] = X1*dN_dc1_r;
    res[3][19] = Y1*dN_dc1_r;
    res[3][20] = Z1*dN_dc1_r;
    res[3][21] = X1*dN_dc2_r;
    res[3][22] = Y1*dN_dc2_r;
    res[3][23] = Z1*dN_dc2_r;
    res[3][24] = X1*dN_dc3_r;
    res[3][25] = Y1*dN_dc3_r;
    res[3][26] = Z1*dN_dc3_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_rot_full_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_rot_full_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_rot_full_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_rot_full_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_M_left";
    case 3: return "jac_T_M_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_full_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_full_casadi_sp_in0;
    case 1: return jac_phototri_model_point_rot_full_casadi_sp_in1;
    case 2: return jac_phototri_model_point_rot_full_casadi_sp_in2;
    case 3: return jac_phototri_model_point_rot_full_casadi_sp_in3;
    case 4: return jac_phototri_model_point_rot_full_casadi_sp_in4;
    case 5: return jac_phototri_model_point_rot_full_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_full_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_full_casadi_sp_out0;
    case 1: return jac_phototri_model_point_rot_full_casadi_sp_out1;
    case 2: return jac_phototri_model_point_rot_full_casadi_sp_out2;
    case 3: return jac_phototri_model_point_rot_full_casadi_sp_out3;
    case 4: return jac_phototri_model_point_rot_full_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_rot_full_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_aok_closest: Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), alpha-omega-kappa angles, closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. Angles: alpha-omega-kappa (the paper's system): M =
 * R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
 * cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (alpha, omega, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 59 add/sub, 124 mul, 1 div, 12 sin/cos/atan
 */
void phototri_model_point_aok_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double h0 = -a3_l*f_;
  const double h4 = f_*t2;
  const double h5 = -c3_l*f_;
  const double h6 = -a3_r*f_;
  const double h7 = f_*t11;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t18 = 2.0*N;
    const phototri_v2d h1 = -k1*t18 + v1*w_;
    const phototri_v2d h2 = -k2*t18 + v2*w_;
    const phototri_v2d h3 = -k3*t18 + v3*w_;
    const phototri_v2d nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t18 = 2.0*N;
    const double h1 = -k1*t18 + v1*w_;
    const double h2 = -k2*t18 + v2*w_;
    const double h3 = -k3*t18 + v3*w_;
    const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_aok_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_aok_closest_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_aok_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_aok_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_aok_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_aok_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_aok_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_aok_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_aok_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_aok_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_aok_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_aok_closest_casadi_sp_in0;
    case 1: return phototri_model_point_aok_closest_casadi_sp_in1;
    case 2: return phototri_model_point_aok_closest_casadi_sp_in2;
    case 3: return phototri_model_point_aok_closest_casadi_sp_in3;
    case 4: return phototri_model_point_aok_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_aok_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_aok_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_aok_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = -N*Z1 + X1*dN_dalpha_l;
    res[2][1] = Y1*dN_dalpha_l;
    res[2][2] = N*X1 + Z1*dN_dalpha_l;
    res[2][3] = N*dX1_domega_l + X1*dN_domega_l;
    res[2][4] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][5] = N*dZ1_domega_l + Z1*dN_domega_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = -X1*g2;
    res[3][1] = -Y1*g2;
    res[3][2] = -Z1*g2;
    res[3][3] = X1*dN_domega_r;
    res[3][4] = Y1*dN_domega_r;
    res[3][5] = Z1*dN_domega_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_aok_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_aok_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_aok_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_aok_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_aok_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_aok_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_aok_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_aok_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_aok_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_aok_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_aok_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_aok_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_aok_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_aok_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_aok_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_aok_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_aok_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_full_aok_closest: Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), alpha-omega-kappa angles, closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. Angles: alpha-omega-kappa (the paper's system): M =
 * R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
 * cos]].
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (alpha, omega, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (alpha, omega, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[39]    3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
 * Operations: 85 add/sub, 192 mul, 1 div, 12 sin/cos/atan
 */
void phototri_model_point_full_aok_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  const double t19 = N*X1;
  const double t20 = N*Z1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, t19, N*Y1);
  T[2] = t20;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_dalpha_l - t20, N*dX1_domega_l + X1*dN_domega_l);
  phototri_store2(T_D_all + 6, N*dX1_dkappa_l + X1*dN_dkappa_l, -X1*g2);
  phototri_store2(T_D_all + 8, X1*dN_domega_r, X1*dN_dkappa_r);
  phototri_store2(T_D_all + 10, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 12, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 14, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 16, Y1*dN_dyr, Y1*dN_dalpha_l);
  phototri_store2(T_D_all + 18, N*dY1_domega_l + Y1*dN_domega_l, N*dY1_dkappa_l + Y1*dN_dkappa_l);
  phototri_store2(T_D_all + 20, -Y1*g2, Y1*dN_domega_r);
  phototri_store2(T_D_all + 22, Y1*dN_dkappa_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 24, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 26, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 28, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 30, Z1*dN_dalpha_l + t19, N*dZ1_domega_l + Z1*dN_domega_l);
  phototri_store2(T_D_all + 32, N*dZ1_dkappa_l + Z1*dN_dkappa_l, -Z1*g2);
  phototri_store2(T_D_all + 34, Z1*dN_domega_r, Z1*dN_dkappa_r);
  phototri_store2(T_D_all + 36, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[38] = Z1*dN_dbz;
#else
  T[0] = t19;
  T[1] = N*Y1;
  T[2] = t20;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_dalpha_l - t20;
  T_D_all[5] = N*dX1_domega_l + X1*dN_domega_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = -X1*g2;
  T_D_all[8] = X1*dN_domega_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*b1_l + Y1*dN_dx;
  T_D_all[14] = N*b2_l + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_dalpha_l;
  T_D_all[18] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = -Y1*g2;
  T_D_all[21] = Y1*dN_domega_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*c1_l + Z1*dN_dx;
  T_D_all[27] = N*c2_l + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = Z1*dN_dalpha_l + t19;
  T_D_all[31] = N*dZ1_domega_l + Z1*dN_domega_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = -Z1*g2;
  T_D_all[34] = Z1*dN_domega_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
#endif
}

void phototri_model_point_full_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double h0 = -a3_l*f_;
  const double h4 = f_*t2;
  const double h5 = -c3_l*f_;
  const double h6 = -a3_r*f_;
  const double h7 = f_*t11;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 72, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d dX1_domega_l = -Y1*t3;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d dX1_dkappa_l = -Y1*c3_l - Z1*t2;
    const phototri_v2d dY1_domega_l = X1*t3 - Z1*t0;
    const phototri_v2d dY1_dkappa_l = X1*c3_l - Z1*a3_l;
    const phototri_v2d dZ1_domega_l = Y1*t0;
    const phototri_v2d dZ1_dkappa_l = X1*t2 + Y1*a3_l;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t18 = 2.0*N;
    const phototri_v2d h1 = -k1*t18 + v1*w_;
    const phototri_v2d h2 = -k2*t18 + v2*w_;
    const phototri_v2d h3 = -k3*t18 + v3*w_;
    const phototri_v2d nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d g1 = Y2*nZ2 - Z2*nY2;
    const phototri_v2d g2 = -X2*nZ2 + Z2*nX2;
    const phototri_v2d g3 = X2*nY2 - Y2*nX2;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dbx = Y2*k3 - Z2*k2;
    const phototri_v2d dN_dby = -X2*k3 + Z2*k1;
    const phototri_v2d dN_dbz = X2*k2 - Y2*k1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_domega_r = g1*t9 + g3*t12;
    const phototri_v2d dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
    const phototri_v2d dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
    const phototri_v2d dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const phototri_v2d t19 = N*X1;
    const phototri_v2d t20 = N*Z1;
    const phototri_v2d o0 = t19;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = t20;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_dalpha_l - t20;
    const phototri_v2d o8 = N*dX1_domega_l + X1*dN_domega_l;
    const phototri_v2d o9 = N*dX1_dkappa_l + X1*dN_dkappa_l;
    const phototri_v2d o10 = -X1*g2;
    const phototri_v2d o11 = X1*dN_domega_r;
    const phototri_v2d o12 = X1*dN_dkappa_r;
    const phototri_v2d o13 = X1*dN_dbx;
    const phototri_v2d o14 = X1*dN_dby;
    const phototri_v2d o15 = X1*dN_dbz;
    const phototri_v2d o16 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o17 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o18 = Y1*dN_dxr;
    const phototri_v2d o19 = Y1*dN_dyr;
    const phototri_v2d o20 = Y1*dN_dalpha_l;
    const phototri_v2d o21 = N*dY1_domega_l + Y1*dN_domega_l;
    const phototri_v2d o22 = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    const phototri_v2d o23 = -Y1*g2;
    const phototri_v2d o24 = Y1*dN_domega_r;
    const phototri_v2d o25 = Y1*dN_dkappa_r;
    const phototri_v2d o26 = Y1*dN_dbx;
    const phototri_v2d o27 = Y1*dN_dby;
    const phototri_v2d o28 = Y1*dN_dbz;
    const phototri_v2d o29 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o30 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o31 = Z1*dN_dxr;
    const phototri_v2d o32 = Z1*dN_dyr;
    const phototri_v2d o33 = Z1*dN_dalpha_l + t19;
    const phototri_v2d o34 = N*dZ1_domega_l + Z1*dN_domega_l;
    const phototri_v2d o35 = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    const phototri_v2d o36 = -Z1*g2;
    const phototri_v2d o37 = Z1*dN_domega_r;
    const phototri_v2d o38 = Z1*dN_dkappa_r;
    const phototri_v2d o39 = Z1*dN_dbx;
    const phototri_v2d o40 = Z1*dN_dby;
    const phototri_v2d o41 = Z1*dN_dbz;
    phototri_store2(T_D_all + 39*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 39*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 39*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 39*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 39*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 39*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 39*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 39*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 39*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 39*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 39*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 39*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 39*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 39*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 39*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 39*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 39*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 39*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 39*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 39*i + 38, o41[0], o3[1]);
    phototri_store2(T_D_all + 39*i + 40, o4[1], o5[1]);
    phototri_store2(T_D_all + 39*i + 42, o6[1], o7[1]);
    phototri_store2(T_D_all + 39*i + 44, o8[1], o9[1]);
    phototri_store2(T_D_all + 39*i + 46, o10[1], o11[1]);
    phototri_store2(T_D_all + 39*i + 48, o12[1], o13[1]);
    phototri_store2(T_D_all + 39*i + 50, o14[1], o15[1]);
    phototri_store2(T_D_all + 39*i + 52, o16[1], o17[1]);
    phototri_store2(T_D_all + 39*i + 54, o18[1], o19[1]);
    phototri_store2(T_D_all + 39*i + 56, o20[1], o21[1]);
    phototri_store2(T_D_all + 39*i + 58, o22[1], o23[1]);
    phototri_store2(T_D_all + 39*i + 60, o24[1], o25[1]);
    phototri_store2(T_D_all + 39*i + 62, o26[1], o27[1]);
    phototri_store2(T_D_all + 39*i + 64, o28[1], o29[1]);
    phototri_store2(T_D_all + 39*i + 66, o30[1], o31[1]);
    phototri_store2(T_D_all + 39*i + 68, o32[1], o33[1]);
    phototri_store2(T_D_all + 39*i + 70, o34[1], o35[1]);
    phototri_store2(T_D_all + 39*i + 72, o36[1], o37[1]);
    phototri_store2(T_D_all + 39*i + 74, o38[1], o39[1]);
    phototri_store2(T_D_all + 39*i + 76, o40[1], o41[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double dX1_domega_l = -Y1*t3;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
    const double dY1_domega_l = X1*t3 - Z1*t0;
    const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
    const double dZ1_domega_l = Y1*t0;
    const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t18 = 2.0*N;
    const double h1 = -k1*t18 + v1*w_;
    const double h2 = -k2*t18 + v2*w_;
    const double h3 = -k3*t18 + v3*w_;
    const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double g1 = Y2*nZ2 - Z2*nY2;
    const double g2 = -X2*nZ2 + Z2*nX2;
    const double g3 = X2*nY2 - Y2*nX2;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dbx = Y2*k3 - Z2*k2;
    const double dN_dby = -X2*k3 + Z2*k1;
    const double dN_dbz = X2*k2 - Y2*k1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_domega_r = g1*t9 + g3*t12;
    const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
    const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
    const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const double t19 = N*X1;
    const double t20 = N*Z1;
    T[3*i + 0] = t19;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = t20;
    T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_dalpha_l - t20;
    T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = -X1*g2;
    T_D_all[39*i + 8] = X1*dN_domega_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
    T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_dalpha_l;
    T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = -Y1*g2;
    T_D_all[39*i + 21] = Y1*dN_domega_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
    T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = Z1*dN_dalpha_l + t19;
    T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = -Z1*g2;
    T_D_all[39*i + 34] = Z1*dN_domega_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
}

void phototri_model_point_full_aok_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_full_aok_closest_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 39;
  }
}

static const long long int phototri_model_point_full_aok_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_full_aok_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_full_aok_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_aok_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_full_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_full_aok_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_full_aok_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_full_aok_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_full_aok_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_full_aok_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_aok_closest_casadi_sp_in0;
    case 1: return phototri_model_point_full_aok_closest_casadi_sp_in1;
    case 2: return phototri_model_point_full_aok_closest_casadi_sp_in2;
    case 3: return phototri_model_point_full_aok_closest_casadi_sp_in3;
    case 4: return phototri_model_point_full_aok_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_full_aok_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_aok_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_full_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_aok_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_full_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(alpha_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(kappa_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(kappa_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(omega_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(alpha_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(alpha_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(kappa_l));
  const double t2 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t3 = PHOTOTRI_TRIG(sincos_s, 0, sin(alpha_l));
  const double t4 = PHOTOTRI_TRIG(sincos_s, 1, sin(kappa_l));
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(kappa_r));
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(omega_r));
  const double t12 = PHOTOTRI_TRIG(sincos_s, 5, sin(alpha_r));
  const double t13 = PHOTOTRI_TRIG(sincos_s, 3, sin(kappa_r));
  const double t14 = t12*t13;
  const double t9 = PHOTOTRI_TRIG(sincos_c, 5, cos(alpha_r));
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = PHOTOTRI_TRIG(sincos_c, 4, cos(omega_r));
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double dX1_domega_l = -Y1*t3;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dkappa_l = -Y1*c3_l - Z1*t2;
  const double dY1_domega_l = X1*t3 - Z1*t0;
  const double dY1_dkappa_l = X1*c3_l - Z1*a3_l;
  const double dZ1_domega_l = Y1*t0;
  const double dZ1_dkappa_l = X1*t2 + Y1*a3_l;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11;
  const double dN_domega_r = g1*t9 + g3*t12;
  const double dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held;
  const double dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1;
  const double dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = -N*Z1 + X1*dN_dalpha_l;
    res[2][1] = Y1*dN_dalpha_l;
    res[2][2] = N*X1 + Z1*dN_dalpha_l;
    res[2][3] = N*dX1_domega_l + X1*dN_domega_l;
    res[2][4] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][5] = N*dZ1_domega_l + Z1*dN_domega_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = -X1*g2;
    res[3][1] = -Y1*g2;
    res[3][2] = -Z1*g2;
    res[3][3] = X1*dN_domega_r;
    res[3][4] = Y1*dN_domega_r;
    res[3][5] = Z1*dN_domega_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_full_aok_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_full_aok_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_full_aok_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_full_aok_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_aok_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_aok_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_full_aok_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_full_aok_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_full_aok_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_full_aok_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_full_aok_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_aok_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_aok_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_full_aok_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_full_aok_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_full_aok_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_full_aok_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_full_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_opk_closest: Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), omega-phi-kappa angles, closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega)
 * R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (omega, phi, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 59 add/sub, 124 mul, 1 div, 12 sin/cos/atan
 */
void phototri_model_point_opk_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double h0 = -f_*t3;
  const double h4 = -b3_l*f_;
  const double h5 = -c3_l*f_;
  const double h6 = -f_*t12;
  const double h7 = -b3_r*f_;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t18 = 2.0*N;
    const phototri_v2d h1 = -k1*t18 + v1*w_;
    const phototri_v2d h2 = -k2*t18 + v2*w_;
    const phototri_v2d h3 = -k3*t18 + v3*w_;
    const phototri_v2d nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t18 = 2.0*N;
    const double h1 = -k1*t18 + v1*w_;
    const double h2 = -k2*t18 + v2*w_;
    const double h3 = -k3*t18 + v3*w_;
    const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_opk_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_opk_closest_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_opk_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_opk_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_opk_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_opk_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_opk_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_opk_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_opk_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_opk_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_opk_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_opk_closest_casadi_sp_in0;
    case 1: return phototri_model_point_opk_closest_casadi_sp_in1;
    case 2: return phototri_model_point_opk_closest_casadi_sp_in2;
    case 3: return phototri_model_point_opk_closest_casadi_sp_in3;
    case 4: return phototri_model_point_opk_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_opk_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_opk_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_opk_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = -N*Z1 + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*g1;
    res[3][1] = Y1*g1;
    res[3][2] = Z1*g1;
    res[3][3] = X1*dN_dphi_r;
    res[3][4] = Y1*dN_dphi_r;
    res[3][5] = Z1*dN_dphi_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_opk_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_opk_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_opk_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_opk_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_opk_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_opk_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_opk_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_opk_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_opk_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_opk_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_opk_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_opk_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_opk_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_opk_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_opk_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_opk_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_opk_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_full_opk_closest: Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), omega-phi-kappa angles, closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega)
 * R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   angles_left[3] [rad] left photo's angles (omega, phi, kappa) in the model frame
 *   angles_right[3] [rad] right photo's angles (omega, phi, kappa) in the model frame
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[39]    3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
 * Operations: 85 add/sub, 192 mul, 1 div, 12 sin/cos/atan
 */
void phototri_model_point_full_opk_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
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
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  const double t19 = N*Y1;
  const double t20 = N*Z1;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, t19);
  T[2] = t20;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_domega_l, N*dX1_dphi_l + X1*dN_dphi_l);
  phototri_store2(T_D_all + 6, N*dX1_dkappa_l + X1*dN_dkappa_l, X1*g1);
  phototri_store2(T_D_all + 8, X1*dN_dphi_r, X1*dN_dkappa_r);
  phototri_store2(T_D_all + 10, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 12, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 14, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 16, Y1*dN_dyr, Y1*dN_domega_l - t20);
  phototri_store2(T_D_all + 18, N*dY1_dphi_l + Y1*dN_dphi_l, N*dY1_dkappa_l + Y1*dN_dkappa_l);
  phototri_store2(T_D_all + 20, Y1*g1, Y1*dN_dphi_r);
  phototri_store2(T_D_all + 22, Y1*dN_dkappa_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 24, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 26, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 28, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 30, Z1*dN_domega_l + t19, N*dZ1_dphi_l + Z1*dN_dphi_l);
  phototri_store2(T_D_all + 32, N*dZ1_dkappa_l + Z1*dN_dkappa_l, Z1*g1);
  phototri_store2(T_D_all + 34, Z1*dN_dphi_r, Z1*dN_dkappa_r);
  phototri_store2(T_D_all + 36, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[38] = Z1*dN_dbz;
#else
  T[0] = N*X1;
  T[1] = t19;
  T[2] = t20;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_domega_l;
  T_D_all[5] = N*dX1_dphi_l + X1*dN_dphi_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*g1;
  T_D_all[8] = X1*dN_dphi_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*b1_l + Y1*dN_dx;
  T_D_all[14] = N*b2_l + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_domega_l - t20;
  T_D_all[18] = N*dY1_dphi_l + Y1*dN_dphi_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*g1;
  T_D_all[21] = Y1*dN_dphi_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*c1_l + Z1*dN_dx;
  T_D_all[27] = N*c2_l + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = Z1*dN_domega_l + t19;
  T_D_all[31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*g1;
  T_D_all[34] = Z1*dN_dphi_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
#endif
}

void phototri_model_point_full_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double h0 = -f_*t3;
  const double h4 = -b3_l*f_;
  const double h5 = -c3_l*f_;
  const double h6 = -f_*t12;
  const double h7 = -b3_r*f_;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 39*(i + PHOTOTRI_AHEAD) + 72, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d dX1_dphi_l = -Y1*t6 + Z1*t4;
    const phototri_v2d dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
    const phototri_v2d dY1_dphi_l = X1*t6;
    const phototri_v2d dY1_dkappa_l = X1*c3_l - Z1*t3;
    const phototri_v2d dZ1_dphi_l = -X1*t4;
    const phototri_v2d dZ1_dkappa_l = -X1*b3_l + Y1*t3;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t18 = 2.0*N;
    const phototri_v2d h1 = -k1*t18 + v1*w_;
    const phototri_v2d h2 = -k2*t18 + v2*w_;
    const phototri_v2d h3 = -k3*t18 + v3*w_;
    const phototri_v2d nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d g1 = Y2*nZ2 - Z2*nY2;
    const phototri_v2d g2 = -X2*nZ2 + Z2*nX2;
    const phototri_v2d g3 = X2*nY2 - Y2*nX2;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dbx = Y2*k3 - Z2*k2;
    const phototri_v2d dN_dby = -X2*k3 + Z2*k1;
    const phototri_v2d dN_dbz = X2*k2 - Y2*k1;
    const phototri_v2d dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const phototri_v2d dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const phototri_v2d dN_dphi_r = g2*t13 + g3*t15;
    const phototri_v2d dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
    const phototri_v2d dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
    const phototri_v2d dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const phototri_v2d t19 = N*Y1;
    const phototri_v2d t20 = N*Z1;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = t19;
    const phototri_v2d o2 = t20;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_domega_l;
    const phototri_v2d o8 = N*dX1_dphi_l + X1*dN_dphi_l;
    const phototri_v2d o9 = N*dX1_dkappa_l + X1*dN_dkappa_l;
    const phototri_v2d o10 = X1*g1;
    const phototri_v2d o11 = X1*dN_dphi_r;
    const phototri_v2d o12 = X1*dN_dkappa_r;
    const phototri_v2d o13 = X1*dN_dbx;
    const phototri_v2d o14 = X1*dN_dby;
    const phototri_v2d o15 = X1*dN_dbz;
    const phototri_v2d o16 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o17 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o18 = Y1*dN_dxr;
    const phototri_v2d o19 = Y1*dN_dyr;
    const phototri_v2d o20 = Y1*dN_domega_l - t20;
    const phototri_v2d o21 = N*dY1_dphi_l + Y1*dN_dphi_l;
    const phototri_v2d o22 = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    const phototri_v2d o23 = Y1*g1;
    const phototri_v2d o24 = Y1*dN_dphi_r;
    const phototri_v2d o25 = Y1*dN_dkappa_r;
    const phototri_v2d o26 = Y1*dN_dbx;
    const phototri_v2d o27 = Y1*dN_dby;
    const phototri_v2d o28 = Y1*dN_dbz;
    const phototri_v2d o29 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o30 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o31 = Z1*dN_dxr;
    const phototri_v2d o32 = Z1*dN_dyr;
    const phototri_v2d o33 = Z1*dN_domega_l + t19;
    const phototri_v2d o34 = N*dZ1_dphi_l + Z1*dN_dphi_l;
    const phototri_v2d o35 = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    const phototri_v2d o36 = Z1*g1;
    const phototri_v2d o37 = Z1*dN_dphi_r;
    const phototri_v2d o38 = Z1*dN_dkappa_r;
    const phototri_v2d o39 = Z1*dN_dbx;
    const phototri_v2d o40 = Z1*dN_dby;
    const phototri_v2d o41 = Z1*dN_dbz;
    phototri_store2(T_D_all + 39*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 39*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 39*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 39*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 39*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 39*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 39*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 39*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 39*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 39*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 39*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 39*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 39*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 39*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 39*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 39*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 39*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 39*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 39*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 39*i + 38, o41[0], o3[1]);
    phototri_store2(T_D_all + 39*i + 40, o4[1], o5[1]);
    phototri_store2(T_D_all + 39*i + 42, o6[1], o7[1]);
    phototri_store2(T_D_all + 39*i + 44, o8[1], o9[1]);
    phototri_store2(T_D_all + 39*i + 46, o10[1], o11[1]);
    phototri_store2(T_D_all + 39*i + 48, o12[1], o13[1]);
    phototri_store2(T_D_all + 39*i + 50, o14[1], o15[1]);
    phototri_store2(T_D_all + 39*i + 52, o16[1], o17[1]);
    phototri_store2(T_D_all + 39*i + 54, o18[1], o19[1]);
    phototri_store2(T_D_all + 39*i + 56, o20[1], o21[1]);
    phototri_store2(T_D_all + 39*i + 58, o22[1], o23[1]);
    phototri_store2(T_D_all + 39*i + 60, o24[1], o25[1]);
    phototri_store2(T_D_all + 39*i + 62, o26[1], o27[1]);
    phototri_store2(T_D_all + 39*i + 64, o28[1], o29[1]);
    phototri_store2(T_D_all + 39*i + 66, o30[1], o31[1]);
    phototri_store2(T_D_all + 39*i + 68, o32[1], o33[1]);
    phototri_store2(T_D_all + 39*i + 70, o34[1], o35[1]);
    phototri_store2(T_D_all + 39*i + 72, o36[1], o37[1]);
    phototri_store2(T_D_all + 39*i + 74, o38[1], o39[1]);
    phototri_store2(T_D_all + 39*i + 76, o40[1], o41[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double dX1_dphi_l = -Y1*t6 + Z1*t4;
    const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
    const double dY1_dphi_l = X1*t6;
    const double dY1_dkappa_l = X1*c3_l - Z1*t3;
    const double dZ1_dphi_l = -X1*t4;
    const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t18 = 2.0*N;
    const double h1 = -k1*t18 + v1*w_;
    const double h2 = -k2*t18 + v2*w_;
    const double h3 = -k3*t18 + v3*w_;
    const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double g1 = Y2*nZ2 - Z2*nY2;
    const double g2 = -X2*nZ2 + Z2*nX2;
    const double g3 = X2*nY2 - Y2*nX2;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dbx = Y2*k3 - Z2*k2;
    const double dN_dby = -X2*k3 + Z2*k1;
    const double dN_dbz = X2*k2 - Y2*k1;
    const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
    const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
    const double dN_dphi_r = g2*t13 + g3*t15;
    const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
    const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
    const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
    const double t19 = N*Y1;
    const double t20 = N*Z1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = t19;
    T[3*i + 2] = t20;
    T_D_all[39*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[39*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_domega_l;
    T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*g1;
    T_D_all[39*i + 8] = X1*dN_dphi_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*b1_l + Y1*dN_dx;
    T_D_all[39*i + 14] = N*b2_l + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_domega_l - t20;
    T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*g1;
    T_D_all[39*i + 21] = Y1*dN_dphi_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*c1_l + Z1*dN_dx;
    T_D_all[39*i + 27] = N*c2_l + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = Z1*dN_domega_l + t19;
    T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*g1;
    T_D_all[39*i + 34] = Z1*dN_dphi_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
}

void phototri_model_point_full_opk_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_full_opk_closest_batch(c, obs, f + s * 1, angles_left + s * 3, angles_right + s * 3, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 39;
  }
}

static const long long int phototri_model_point_full_opk_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_full_opk_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_full_opk_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_full_opk_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_full_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_full_opk_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_full_opk_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_full_opk_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_full_opk_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_full_opk_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_opk_closest_casadi_sp_in0;
    case 1: return phototri_model_point_full_opk_closest_casadi_sp_in1;
    case 2: return phototri_model_point_full_opk_closest_casadi_sp_in2;
    case 3: return phototri_model_point_full_opk_closest_casadi_sp_in3;
    case 4: return phototri_model_point_full_opk_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_full_opk_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_full_opk_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_full_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in2[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in3[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_out2[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_out3[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_full_opk_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_full_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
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
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  #if defined(PHOTOTRI_OWN_TRIG)
  double sincos_s[6], sincos_c[6];
  phototri_sincos(kappa_l, &sincos_s[0], &sincos_c[0]);
  phototri_sincos(phi_l, &sincos_s[1], &sincos_c[1]);
  phototri_sincos(omega_l, &sincos_s[2], &sincos_c[2]);
  phototri_sincos(phi_r, &sincos_s[3], &sincos_c[3]);
  phototri_sincos(kappa_r, &sincos_s[4], &sincos_c[4]);
  phototri_sincos(omega_r, &sincos_s[5], &sincos_c[5]);
  #endif
  const double t0 = PHOTOTRI_TRIG(sincos_c, 0, cos(kappa_l));
  const double t1 = PHOTOTRI_TRIG(sincos_c, 1, cos(phi_l));
  const double a1_l = t0*t1;
  const double t2 = PHOTOTRI_TRIG(sincos_s, 0, sin(kappa_l));
  const double a2_l = -t1*t2;
  const double t3 = PHOTOTRI_TRIG(sincos_s, 1, sin(phi_l));
  const double t4 = PHOTOTRI_TRIG(sincos_c, 2, cos(omega_l));
  const double t5 = t2*t4;
  const double t6 = PHOTOTRI_TRIG(sincos_s, 2, sin(omega_l));
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = PHOTOTRI_TRIG(sincos_c, 3, cos(phi_r));
  const double t9 = PHOTOTRI_TRIG(sincos_c, 4, cos(kappa_r));
  const double a1_r = t10*t9;
  const double t11 = PHOTOTRI_TRIG(sincos_s, 4, sin(kappa_r));
  const double a2_r = -t10*t11;
  const double t12 = PHOTOTRI_TRIG(sincos_s, 3, sin(phi_r));
  const double t13 = PHOTOTRI_TRIG(sincos_c, 5, cos(omega_r));
  const double t14 = t11*t13;
  const double t15 = PHOTOTRI_TRIG(sincos_s, 5, sin(omega_r));
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double dX1_dphi_l = -Y1*t6 + Z1*t4;
  const double dX1_dkappa_l = -Y1*c3_l + Z1*b3_l;
  const double dY1_dphi_l = X1*t6;
  const double dY1_dkappa_l = X1*c3_l - Z1*t3;
  const double dZ1_dphi_l = -X1*t4;
  const double dZ1_dkappa_l = -X1*b3_l + Y1*t3;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t18 = 2.0*N;
  const double h1 = -k1*t18 + v1*w_;
  const double h2 = -k2*t18 + v2*w_;
  const double h3 = -k3*t18 + v3*w_;
  const double nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double g1 = Y2*nZ2 - Z2*nY2;
  const double g2 = -X2*nZ2 + Z2*nX2;
  const double g3 = X2*nY2 - Y2*nX2;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2;
  const double dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2;
  const double dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12;
  const double dN_dphi_r = g2*t13 + g3*t15;
  const double dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held;
  const double dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1;
  const double dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l;
  const double dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = -N*Z1 + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*g1;
    res[3][1] = Y1*g1;
    res[3][2] = Z1*g1;
    res[3][3] = X1*dN_dphi_r;
    res[3][4] = Y1*dN_dphi_r;
    res[3][5] = Z1*dN_dphi_r;
    res[3][6] = X1*dN_dkappa_r;
    res[3][7] = Y1*dN_dkappa_r;
    res[3][8] = Z1*dN_dkappa_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_full_opk_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_full_opk_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_full_opk_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "angles_left";
    case 3: return "angles_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_full_opk_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_angles_left";
    case 3: return "jac_T_angles_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_opk_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_opk_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_full_opk_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_full_opk_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_full_opk_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_full_opk_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_full_opk_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_full_opk_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_full_opk_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_full_opk_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_full_opk_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_full_opk_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_full_opk_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_full_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_rot_closest: Model point and alpha_i (eqs 13-16) from the two rotation matrices, closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. The rotations belong to the model: compute them once with
 * rotation_aok / rotation_opk, then call this per point (no sines or cosines).
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   M_left[9]      [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   M_right[9]     [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_obs[12]    3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
 * Operations: 51 add/sub, 98 mul, 1 div
 */
void phototri_model_point_rot_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t0 = 2.0*N;
  const double h1 = -k1*t0 + v1*w_;
  const double h2 = -k2*t0 + v2*w_;
  const double h3 = -k3*t0 + v3*w_;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_obs, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_obs + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_obs + 4, N*b1_l + Y1*dN_dx, N*b2_l + Y1*dN_dy);
  phototri_store2(T_D_obs + 6, Y1*dN_dxr, Y1*dN_dyr);
  phototri_store2(T_D_obs + 8, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_obs + 10, Z1*dN_dxr, Z1*dN_dyr);
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_obs[0] = N*a1_l + X1*dN_dx;
  T_D_obs[1] = N*a2_l + X1*dN_dy;
  T_D_obs[2] = X1*dN_dxr;
  T_D_obs[3] = X1*dN_dyr;
  T_D_obs[4] = N*b1_l + Y1*dN_dx;
  T_D_obs[5] = N*b2_l + Y1*dN_dy;
  T_D_obs[6] = Y1*dN_dxr;
  T_D_obs[7] = Y1*dN_dyr;
  T_D_obs[8] = N*c1_l + Z1*dN_dx;
  T_D_obs[9] = N*c2_l + Z1*dN_dy;
  T_D_obs[10] = Z1*dN_dxr;
  T_D_obs[11] = Z1*dN_dyr;
#endif
}

void phototri_model_point_rot_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  const double h0 = -a3_l*f_;
  const double h4 = -b3_l*f_;
  const double h5 = -c3_l*f_;
  const double h6 = -a3_r*f_;
  const double h7 = -b3_r*f_;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_obs + 12*(i + PHOTOTRI_AHEAD) + 16, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t0 = 2.0*N;
    const phototri_v2d h1 = -k1*t0 + v1*w_;
    const phototri_v2d h2 = -k2*t0 + v2*w_;
    const phototri_v2d h3 = -k3*t0 + v3*w_;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const phototri_v2d dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o8 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o9 = Y1*dN_dxr;
    const phototri_v2d o10 = Y1*dN_dyr;
    const phototri_v2d o11 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o12 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o13 = Z1*dN_dxr;
    const phototri_v2d o14 = Z1*dN_dyr;
    phototri_store2(T_D_obs + 12*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_obs + 12*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_obs + 12*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_obs + 12*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_obs + 12*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_obs + 12*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_obs + 12*i + 12, o3[1], o4[1]);
    phototri_store2(T_D_obs + 12*i + 14, o5[1], o6[1]);
    phototri_store2(T_D_obs + 12*i + 16, o7[1], o8[1]);
    phototri_store2(T_D_obs + 12*i + 18, o9[1], o10[1]);
    phototri_store2(T_D_obs + 12*i + 20, o11[1], o12[1]);
    phototri_store2(T_D_obs + 12*i + 22, o13[1], o14[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t0 = 2.0*N;
    const double h1 = -k1*t0 + v1*w_;
    const double h2 = -k2*t0 + v2*w_;
    const double h3 = -k3*t0 + v3*w_;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_obs[12*i + 0] = N*a1_l + X1*dN_dx;
    T_D_obs[12*i + 1] = N*a2_l + X1*dN_dy;
    T_D_obs[12*i + 2] = X1*dN_dxr;
    T_D_obs[12*i + 3] = X1*dN_dyr;
    T_D_obs[12*i + 4] = N*b1_l + Y1*dN_dx;
    T_D_obs[12*i + 5] = N*b2_l + Y1*dN_dy;
    T_D_obs[12*i + 6] = Y1*dN_dxr;
    T_D_obs[12*i + 7] = Y1*dN_dyr;
    T_D_obs[12*i + 8] = N*c1_l + Z1*dN_dx;
    T_D_obs[12*i + 9] = N*c2_l + Z1*dN_dy;
    T_D_obs[12*i + 10] = Z1*dN_dxr;
    T_D_obs[12*i + 11] = Z1*dN_dyr;
  }
}

void phototri_model_point_rot_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_rot_closest_batch(c, obs, f + s * 1, M_left + s * 9, M_right + s * 9, base + s * 3, T, T_D_obs);
    obs += c * 4;
    T += c * 3;
    T_D_obs += c * 12;
  }
}

static const long long int phototri_model_point_rot_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_rot_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_rot_closest_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_closest_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_rot_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_rot_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_rot_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_rot_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_rot_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_rot_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_closest_casadi_sp_in0;
    case 1: return phototri_model_point_rot_closest_casadi_sp_in1;
    case 2: return phototri_model_point_rot_closest_casadi_sp_in2;
    case 3: return phototri_model_point_rot_closest_casadi_sp_in3;
    case 4: return phototri_model_point_rot_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_rot_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_out2[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_out3[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_rot_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t0 = 2.0*N;
  const double h1 = -k1*t0 + v1*w_;
  const double h2 = -k2*t0 + v2*w_;
  const double h3 = -k3*t0 + v3*w_;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_da1_l + t1;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t2;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t3;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t1;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t2;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t3;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t1;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t2;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t3;
  }
  if (res[3]) {
    res[3][0] = X1*dN_da1_r;
    res[3][1] = Y1*dN_da1_r;
    res[3][2] = Z1*dN_da1_r;
    res[3][3] = X1*dN_da2_r;
    res[3][4] = Y1*dN_da2_r;
    res[3][5] = Z1*dN_da2_r;
    res[3][6] = X1*dN_da3_r;
    res[3][7] = Y1*dN_da3_r;
    res[3][8] = Z1*dN_da3_r;
    res[3][9] = X1*dN_db1_r;
    res[3][10] = Y1*dN_db1_r;
    res[3][11] = Z1*dN_db1_r;
    res[3][12] = X1*dN_db2_r;
    res[3][13] = Y1*dN_db2_r;
    res[3][14] = Z1*dN_db2_r;
    res[3][15] = X1*dN_db3_r;
    res[3][16] = Y1*dN_db3_r;
    res[3][17] = Z1*dN_db3_r;
    res[3][18] = X1*dN_dc1_r;
    res[3][19] = Y1*dN_dc1_r;
    res[3][20] = Z1*dN_dc1_r;
    res[3][21] = X1*dN_dc2_r;
    res[3][22] = Y1*dN_dc2_r;
    res[3][23] = Z1*dN_dc2_r;
    res[3][24] = X1*dN_dc3_r;
    res[3][25] = Y1*dN_dc3_r;
    res[3][26] = Z1*dN_dc3_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_rot_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_rot_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_rot_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_rot_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_M_left";
    case 3: return "jac_T_M_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_rot_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_rot_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_rot_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_rot_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_rot_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_rot_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_rot_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_rot_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_rot_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_rot_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}


/* ---------------------------------------------------------------------------------- */
/**
 * phototri_model_point_rot_full_closest: Model point and its Jacobian w.r.t. the image coordinates, both rotation matrices and the base (eqs 13-16), closest scale.
 *
 * Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
 * r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
 * handed, units of the base. The rotations belong to the model: compute them once with
 * rotation_aok / rotation_opk, then call this per point (no sines or cosines). T_D_all
 * takes the nine elements of each matrix as independent variables, so dT/d(angles_left) =
 * T_D_all[:, 4:13] M_D_angles(left) and dT/d(angles_right) = T_D_all[:, 13:22]
 * M_D_angles(right), with M_D_angles from rotation_aok / rotation_opk once per model.
 *
 * Inputs (const double *, row-major):
 *   obs[4]         [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign (per point)
 *   f[1]           [mm] focal length (principal distance), the same for both photos
 *   M_left[9]      [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   M_right[9]     [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
 *   base[3]        [model units] base (X0, Y0, Z0): the right projection centre in the model frame
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   T_D_all[75]    3x25 Jacobian, row-major: [25*i + j] = d T[i] / d col j; 3x25: columns x, y, x', y', the nine elements of M_left (row-major), the nine of M_right, X0, Y0, Z0
 * Operations: 63 add/sub, 188 mul, 1 div
 */
void phototri_model_point_rot_full_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  /* inputs */
  const double x = obs[0];
  const double y = obs[1];
  const double xr = obs[2];
  const double yr = obs[3];
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  /* intermediate terms */
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t0 = 2.0*N;
  const double h1 = -k1*t0 + v1*w_;
  const double h2 = -k2*t0 + v2*w_;
  const double h3 = -k3*t0 + v3*w_;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  /* outputs */
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  phototri_store2(T, N*X1, N*Y1);
  T[2] = N*Z1;
  phototri_store2(T_D_all, N*a1_l + X1*dN_dx, N*a2_l + X1*dN_dy);
  phototri_store2(T_D_all + 2, X1*dN_dxr, X1*dN_dyr);
  phototri_store2(T_D_all + 4, X1*dN_da1_l + t1, X1*dN_da2_l + t2);
  phototri_store2(T_D_all + 6, X1*dN_da3_l - t3, X1*dN_db1_l);
  phototri_store2(T_D_all + 8, X1*dN_db2_l, X1*dN_db3_l);
  phototri_store2(T_D_all + 10, X1*dN_dc1_l, X1*dN_dc2_l);
  phototri_store2(T_D_all + 12, X1*dN_dc3_l, X1*dN_da1_r);
  phototri_store2(T_D_all + 14, X1*dN_da2_r, X1*dN_da3_r);
  phototri_store2(T_D_all + 16, X1*dN_db1_r, X1*dN_db2_r);
  phototri_store2(T_D_all + 18, X1*dN_db3_r, X1*dN_dc1_r);
  phototri_store2(T_D_all + 20, X1*dN_dc2_r, X1*dN_dc3_r);
  phototri_store2(T_D_all + 22, X1*dN_dbx, X1*dN_dby);
  phototri_store2(T_D_all + 24, X1*dN_dbz, N*b1_l + Y1*dN_dx);
  phototri_store2(T_D_all + 26, N*b2_l + Y1*dN_dy, Y1*dN_dxr);
  phototri_store2(T_D_all + 28, Y1*dN_dyr, Y1*dN_da1_l);
  phototri_store2(T_D_all + 30, Y1*dN_da2_l, Y1*dN_da3_l);
  phototri_store2(T_D_all + 32, Y1*dN_db1_l + t1, Y1*dN_db2_l + t2);
  phototri_store2(T_D_all + 34, Y1*dN_db3_l - t3, Y1*dN_dc1_l);
  phototri_store2(T_D_all + 36, Y1*dN_dc2_l, Y1*dN_dc3_l);
  phototri_store2(T_D_all + 38, Y1*dN_da1_r, Y1*dN_da2_r);
  phototri_store2(T_D_all + 40, Y1*dN_da3_r, Y1*dN_db1_r);
  phototri_store2(T_D_all + 42, Y1*dN_db2_r, Y1*dN_db3_r);
  phototri_store2(T_D_all + 44, Y1*dN_dc1_r, Y1*dN_dc2_r);
  phototri_store2(T_D_all + 46, Y1*dN_dc3_r, Y1*dN_dbx);
  phototri_store2(T_D_all + 48, Y1*dN_dby, Y1*dN_dbz);
  phototri_store2(T_D_all + 50, N*c1_l + Z1*dN_dx, N*c2_l + Z1*dN_dy);
  phototri_store2(T_D_all + 52, Z1*dN_dxr, Z1*dN_dyr);
  phototri_store2(T_D_all + 54, Z1*dN_da1_l, Z1*dN_da2_l);
  phototri_store2(T_D_all + 56, Z1*dN_da3_l, Z1*dN_db1_l);
  phototri_store2(T_D_all + 58, Z1*dN_db2_l, Z1*dN_db3_l);
  phototri_store2(T_D_all + 60, Z1*dN_dc1_l + t1, Z1*dN_dc2_l + t2);
  phototri_store2(T_D_all + 62, Z1*dN_dc3_l - t3, Z1*dN_da1_r);
  phototri_store2(T_D_all + 64, Z1*dN_da2_r, Z1*dN_da3_r);
  phototri_store2(T_D_all + 66, Z1*dN_db1_r, Z1*dN_db2_r);
  phototri_store2(T_D_all + 68, Z1*dN_db3_r, Z1*dN_dc1_r);
  phototri_store2(T_D_all + 70, Z1*dN_dc2_r, Z1*dN_dc3_r);
  phototri_store2(T_D_all + 72, Z1*dN_dbx, Z1*dN_dby);
  T_D_all[74] = Z1*dN_dbz;
#else
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_da1_l + t1;
  T_D_all[5] = X1*dN_da2_l + t2;
  T_D_all[6] = X1*dN_da3_l - t3;
  T_D_all[7] = X1*dN_db1_l;
  T_D_all[8] = X1*dN_db2_l;
  T_D_all[9] = X1*dN_db3_l;
  T_D_all[10] = X1*dN_dc1_l;
  T_D_all[11] = X1*dN_dc2_l;
  T_D_all[12] = X1*dN_dc3_l;
  T_D_all[13] = X1*dN_da1_r;
  T_D_all[14] = X1*dN_da2_r;
  T_D_all[15] = X1*dN_da3_r;
  T_D_all[16] = X1*dN_db1_r;
  T_D_all[17] = X1*dN_db2_r;
  T_D_all[18] = X1*dN_db3_r;
  T_D_all[19] = X1*dN_dc1_r;
  T_D_all[20] = X1*dN_dc2_r;
  T_D_all[21] = X1*dN_dc3_r;
  T_D_all[22] = X1*dN_dbx;
  T_D_all[23] = X1*dN_dby;
  T_D_all[24] = X1*dN_dbz;
  T_D_all[25] = N*b1_l + Y1*dN_dx;
  T_D_all[26] = N*b2_l + Y1*dN_dy;
  T_D_all[27] = Y1*dN_dxr;
  T_D_all[28] = Y1*dN_dyr;
  T_D_all[29] = Y1*dN_da1_l;
  T_D_all[30] = Y1*dN_da2_l;
  T_D_all[31] = Y1*dN_da3_l;
  T_D_all[32] = Y1*dN_db1_l + t1;
  T_D_all[33] = Y1*dN_db2_l + t2;
  T_D_all[34] = Y1*dN_db3_l - t3;
  T_D_all[35] = Y1*dN_dc1_l;
  T_D_all[36] = Y1*dN_dc2_l;
  T_D_all[37] = Y1*dN_dc3_l;
  T_D_all[38] = Y1*dN_da1_r;
  T_D_all[39] = Y1*dN_da2_r;
  T_D_all[40] = Y1*dN_da3_r;
  T_D_all[41] = Y1*dN_db1_r;
  T_D_all[42] = Y1*dN_db2_r;
  T_D_all[43] = Y1*dN_db3_r;
  T_D_all[44] = Y1*dN_dc1_r;
  T_D_all[45] = Y1*dN_dc2_r;
  T_D_all[46] = Y1*dN_dc3_r;
  T_D_all[47] = Y1*dN_dbx;
  T_D_all[48] = Y1*dN_dby;
  T_D_all[49] = Y1*dN_dbz;
  T_D_all[50] = N*c1_l + Z1*dN_dx;
  T_D_all[51] = N*c2_l + Z1*dN_dy;
  T_D_all[52] = Z1*dN_dxr;
  T_D_all[53] = Z1*dN_dyr;
  T_D_all[54] = Z1*dN_da1_l;
  T_D_all[55] = Z1*dN_da2_l;
  T_D_all[56] = Z1*dN_da3_l;
  T_D_all[57] = Z1*dN_db1_l;
  T_D_all[58] = Z1*dN_db2_l;
  T_D_all[59] = Z1*dN_db3_l;
  T_D_all[60] = Z1*dN_dc1_l + t1;
  T_D_all[61] = Z1*dN_dc2_l + t2;
  T_D_all[62] = Z1*dN_dc3_l - t3;
  T_D_all[63] = Z1*dN_da1_r;
  T_D_all[64] = Z1*dN_da2_r;
  T_D_all[65] = Z1*dN_da3_r;
  T_D_all[66] = Z1*dN_db1_r;
  T_D_all[67] = Z1*dN_db2_r;
  T_D_all[68] = Z1*dN_db3_r;
  T_D_all[69] = Z1*dN_dc1_r;
  T_D_all[70] = Z1*dN_dc2_r;
  T_D_all[71] = Z1*dN_dc3_r;
  T_D_all[72] = Z1*dN_dbx;
  T_D_all[73] = Z1*dN_dby;
  T_D_all[74] = Z1*dN_dbz;
#endif
}

void phototri_model_point_rot_full_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i, i0 = 0;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double a1_l = M_left[0];
  const double a2_l = M_left[1];
  const double a3_l = M_left[2];
  const double b1_l = M_left[3];
  const double b2_l = M_left[4];
  const double b3_l = M_left[5];
  const double c1_l = M_left[6];
  const double c2_l = M_left[7];
  const double c3_l = M_left[8];
  const double a1_r = M_right[0];
  const double a2_r = M_right[1];
  const double a3_r = M_right[2];
  const double b1_r = M_right[3];
  const double b2_r = M_right[4];
  const double b3_r = M_right[5];
  const double c1_r = M_right[6];
  const double c2_r = M_right[7];
  const double c3_r = M_right[8];
  const double bx = base[0];
  const double by = base[1];
  const double bz = base[2];
  const double h0 = -a3_l*f_;
  const double h4 = -b3_l*f_;
  const double h5 = -c3_l*f_;
  const double h6 = -a3_r*f_;
  const double h7 = -b3_r*f_;
  const double h8 = -c3_r*f_;
#if defined(__GNUC__) && !defined(PHOTOTRI_NO_VECTORS)
  /* Two points at a time on vectors of two doubles (phototri_v2d): the plain loop's
   * expressions, lane by lane, so bit-identical results; the points after the last pair
   * go through the plain loop below. */
  for (; n - i0 >= 2; i0 += 2) {
    i = i0;
    if (n - i > PHOTOTRI_AHEAD + 1) {
      __builtin_prefetch(T + 3*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD), 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 8, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 16, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 24, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 32, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 40, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 48, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 56, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 64, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 72, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 80, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 88, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 96, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 104, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 112, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 120, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 128, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 136, 1);
      __builtin_prefetch(T_D_all + 75*(i + PHOTOTRI_AHEAD) + 144, 1);
    }
    const phototri_v2d x = {obs[4*i + 0], obs[4*i + 4]};
    const phototri_v2d y = {obs[4*i + 1], obs[4*i + 5]};
    const phototri_v2d xr = {obs[4*i + 2], obs[4*i + 6]};
    const phototri_v2d yr = {obs[4*i + 3], obs[4*i + 7]};
    const phototri_v2d X1 = a1_l*x + a2_l*y + h0;
    const phototri_v2d Y1 = b1_l*x + b2_l*y + h4;
    const phototri_v2d Z1 = c1_l*x + c2_l*y + h5;
    const phototri_v2d X2 = a1_r*xr + a2_r*yr + h6;
    const phototri_v2d Y2 = b1_r*xr + b2_r*yr + h7;
    const phototri_v2d Z2 = c1_r*xr + c2_r*yr + h8;
    const phototri_v2d u1 = Y1*Z2 - Y2*Z1;
    const phototri_v2d u2 = -X1*Z2 + X2*Z1;
    const phototri_v2d u3 = X1*Y2 - X2*Y1;
    const phototri_v2d v1 = -Y2*bz + Z2*by;
    const phototri_v2d v2 = X2*bz - Z2*bx;
    const phototri_v2d v3 = -X2*by + Y2*bx;
    const phototri_v2d U = (u1*u1) + (u2*u2) + (u3*u3);
    const phototri_v2d w_ = (1.0/U);
    const phototri_v2d N = w_*(u1*v1 + u2*v2 + u3*v3);
    const phototri_v2d k1 = u1*w_;
    const phototri_v2d k2 = u2*w_;
    const phototri_v2d k3 = u3*w_;
    const phototri_v2d t0 = 2.0*N;
    const phototri_v2d h1 = -k1*t0 + v1*w_;
    const phototri_v2d h2 = -k2*t0 + v2*w_;
    const phototri_v2d h3 = -k3*t0 + v3*w_;
    const phototri_v2d dN_dX1 = Y2*h3 - Z2*h2;
    const phototri_v2d dN_dY1 = -X2*h3 + Z2*h1;
    const phototri_v2d dN_dZ1 = X2*h2 - Y2*h1;
    const phototri_v2d dN_dbx = Y2*k3 - Z2*k2;
    const phototri_v2d dN_dby = -X2*k3 + Z2*k1;
    const phototri_v2d dN_dbz = X2*k2 - Y2*k1;
    const phototri_v2d dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const phototri_v2d dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const phototri_v2d dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const phototri_v2d dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const phototri_v2d dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const phototri_v2d dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const phototri_v2d dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const phototri_v2d dN_da1_l = dN_dX1*x;
    const phototri_v2d dN_da2_l = dN_dX1*y;
    const phototri_v2d dN_da3_l = -dN_dX1*f_;
    const phototri_v2d dN_db1_l = dN_dY1*x;
    const phototri_v2d dN_db2_l = dN_dY1*y;
    const phototri_v2d dN_db3_l = -dN_dY1*f_;
    const phototri_v2d dN_dc1_l = dN_dZ1*x;
    const phototri_v2d dN_dc2_l = dN_dZ1*y;
    const phototri_v2d dN_dc3_l = -dN_dZ1*f_;
    const phototri_v2d dN_da1_r = dN_dX2*xr;
    const phototri_v2d dN_da2_r = dN_dX2*yr;
    const phototri_v2d dN_da3_r = -dN_dX2*f_;
    const phototri_v2d dN_db1_r = dN_dY2*xr;
    const phototri_v2d dN_db2_r = dN_dY2*yr;
    const phototri_v2d dN_db3_r = -dN_dY2*f_;
    const phototri_v2d dN_dc1_r = dN_dZ2*xr;
    const phototri_v2d dN_dc2_r = dN_dZ2*yr;
    const phototri_v2d dN_dc3_r = -dN_dZ2*f_;
    const phototri_v2d t1 = N*x;
    const phototri_v2d t2 = N*y;
    const phototri_v2d t3 = N*f_;
    const phototri_v2d o0 = N*X1;
    const phototri_v2d o1 = N*Y1;
    const phototri_v2d o2 = N*Z1;
    phototri_store2(T + 3*i + 0, o0[0], o1[0]);
    phototri_store2(T + 3*i + 2, o2[0], o0[1]);
    phototri_store2(T + 3*i + 4, o1[1], o2[1]);
    const phototri_v2d o3 = N*a1_l + X1*dN_dx;
    const phototri_v2d o4 = N*a2_l + X1*dN_dy;
    const phototri_v2d o5 = X1*dN_dxr;
    const phototri_v2d o6 = X1*dN_dyr;
    const phototri_v2d o7 = X1*dN_da1_l + t1;
    const phototri_v2d o8 = X1*dN_da2_l + t2;
    const phototri_v2d o9 = X1*dN_da3_l - t3;
    const phototri_v2d o10 = X1*dN_db1_l;
    const phototri_v2d o11 = X1*dN_db2_l;
    const phototri_v2d o12 = X1*dN_db3_l;
    const phototri_v2d o13 = X1*dN_dc1_l;
    const phototri_v2d o14 = X1*dN_dc2_l;
    const phototri_v2d o15 = X1*dN_dc3_l;
    const phototri_v2d o16 = X1*dN_da1_r;
    const phototri_v2d o17 = X1*dN_da2_r;
    const phototri_v2d o18 = X1*dN_da3_r;
    const phototri_v2d o19 = X1*dN_db1_r;
    const phototri_v2d o20 = X1*dN_db2_r;
    const phototri_v2d o21 = X1*dN_db3_r;
    const phototri_v2d o22 = X1*dN_dc1_r;
    const phototri_v2d o23 = X1*dN_dc2_r;
    const phototri_v2d o24 = X1*dN_dc3_r;
    const phototri_v2d o25 = X1*dN_dbx;
    const phototri_v2d o26 = X1*dN_dby;
    const phototri_v2d o27 = X1*dN_dbz;
    const phototri_v2d o28 = N*b1_l + Y1*dN_dx;
    const phototri_v2d o29 = N*b2_l + Y1*dN_dy;
    const phototri_v2d o30 = Y1*dN_dxr;
    const phototri_v2d o31 = Y1*dN_dyr;
    const phototri_v2d o32 = Y1*dN_da1_l;
    const phototri_v2d o33 = Y1*dN_da2_l;
    const phototri_v2d o34 = Y1*dN_da3_l;
    const phototri_v2d o35 = Y1*dN_db1_l + t1;
    const phototri_v2d o36 = Y1*dN_db2_l + t2;
    const phototri_v2d o37 = Y1*dN_db3_l - t3;
    const phototri_v2d o38 = Y1*dN_dc1_l;
    const phototri_v2d o39 = Y1*dN_dc2_l;
    const phototri_v2d o40 = Y1*dN_dc3_l;
    const phototri_v2d o41 = Y1*dN_da1_r;
    const phototri_v2d o42 = Y1*dN_da2_r;
    const phototri_v2d o43 = Y1*dN_da3_r;
    const phototri_v2d o44 = Y1*dN_db1_r;
    const phototri_v2d o45 = Y1*dN_db2_r;
    const phototri_v2d o46 = Y1*dN_db3_r;
    const phototri_v2d o47 = Y1*dN_dc1_r;
    const phototri_v2d o48 = Y1*dN_dc2_r;
    const phototri_v2d o49 = Y1*dN_dc3_r;
    const phototri_v2d o50 = Y1*dN_dbx;
    const phototri_v2d o51 = Y1*dN_dby;
    const phototri_v2d o52 = Y1*dN_dbz;
    const phototri_v2d o53 = N*c1_l + Z1*dN_dx;
    const phototri_v2d o54 = N*c2_l + Z1*dN_dy;
    const phototri_v2d o55 = Z1*dN_dxr;
    const phototri_v2d o56 = Z1*dN_dyr;
    const phototri_v2d o57 = Z1*dN_da1_l;
    const phototri_v2d o58 = Z1*dN_da2_l;
    const phototri_v2d o59 = Z1*dN_da3_l;
    const phototri_v2d o60 = Z1*dN_db1_l;
    const phototri_v2d o61 = Z1*dN_db2_l;
    const phototri_v2d o62 = Z1*dN_db3_l;
    const phototri_v2d o63 = Z1*dN_dc1_l + t1;
    const phototri_v2d o64 = Z1*dN_dc2_l + t2;
    const phototri_v2d o65 = Z1*dN_dc3_l - t3;
    const phototri_v2d o66 = Z1*dN_da1_r;
    const phototri_v2d o67 = Z1*dN_da2_r;
    const phototri_v2d o68 = Z1*dN_da3_r;
    const phototri_v2d o69 = Z1*dN_db1_r;
    const phototri_v2d o70 = Z1*dN_db2_r;
    const phototri_v2d o71 = Z1*dN_db3_r;
    const phototri_v2d o72 = Z1*dN_dc1_r;
    const phototri_v2d o73 = Z1*dN_dc2_r;
    const phototri_v2d o74 = Z1*dN_dc3_r;
    const phototri_v2d o75 = Z1*dN_dbx;
    const phototri_v2d o76 = Z1*dN_dby;
    const phototri_v2d o77 = Z1*dN_dbz;
    phototri_store2(T_D_all + 75*i + 0, o3[0], o4[0]);
    phototri_store2(T_D_all + 75*i + 2, o5[0], o6[0]);
    phototri_store2(T_D_all + 75*i + 4, o7[0], o8[0]);
    phototri_store2(T_D_all + 75*i + 6, o9[0], o10[0]);
    phototri_store2(T_D_all + 75*i + 8, o11[0], o12[0]);
    phototri_store2(T_D_all + 75*i + 10, o13[0], o14[0]);
    phototri_store2(T_D_all + 75*i + 12, o15[0], o16[0]);
    phototri_store2(T_D_all + 75*i + 14, o17[0], o18[0]);
    phototri_store2(T_D_all + 75*i + 16, o19[0], o20[0]);
    phototri_store2(T_D_all + 75*i + 18, o21[0], o22[0]);
    phototri_store2(T_D_all + 75*i + 20, o23[0], o24[0]);
    phototri_store2(T_D_all + 75*i + 22, o25[0], o26[0]);
    phototri_store2(T_D_all + 75*i + 24, o27[0], o28[0]);
    phototri_store2(T_D_all + 75*i + 26, o29[0], o30[0]);
    phototri_store2(T_D_all + 75*i + 28, o31[0], o32[0]);
    phototri_store2(T_D_all + 75*i + 30, o33[0], o34[0]);
    phototri_store2(T_D_all + 75*i + 32, o35[0], o36[0]);
    phototri_store2(T_D_all + 75*i + 34, o37[0], o38[0]);
    phototri_store2(T_D_all + 75*i + 36, o39[0], o40[0]);
    phototri_store2(T_D_all + 75*i + 38, o41[0], o42[0]);
    phototri_store2(T_D_all + 75*i + 40, o43[0], o44[0]);
    phototri_store2(T_D_all + 75*i + 42, o45[0], o46[0]);
    phototri_store2(T_D_all + 75*i + 44, o47[0], o48[0]);
    phototri_store2(T_D_all + 75*i + 46, o49[0], o50[0]);
    phototri_store2(T_D_all + 75*i + 48, o51[0], o52[0]);
    phototri_store2(T_D_all + 75*i + 50, o53[0], o54[0]);
    phototri_store2(T_D_all + 75*i + 52, o55[0], o56[0]);
    phototri_store2(T_D_all + 75*i + 54, o57[0], o58[0]);
    phototri_store2(T_D_all + 75*i + 56, o59[0], o60[0]);
    phototri_store2(T_D_all + 75*i + 58, o61[0], o62[0]);
    phototri_store2(T_D_all + 75*i + 60, o63[0], o64[0]);
    phototri_store2(T_D_all + 75*i + 62, o65[0], o66[0]);
    phototri_store2(T_D_all + 75*i + 64, o67[0], o68[0]);
    phototri_store2(T_D_all + 75*i + 66, o69[0], o70[0]);
    phototri_store2(T_D_all + 75*i + 68, o71[0], o72[0]);
    phototri_store2(T_D_all + 75*i + 70, o73[0], o74[0]);
    phototri_store2(T_D_all + 75*i + 72, o75[0], o76[0]);
    phototri_store2(T_D_all + 75*i + 74, o77[0], o3[1]);
    phototri_store2(T_D_all + 75*i + 76, o4[1], o5[1]);
    phototri_store2(T_D_all + 75*i + 78, o6[1], o7[1]);
    phototri_store2(T_D_all + 75*i + 80, o8[1], o9[1]);
    phototri_store2(T_D_all + 75*i + 82, o10[1], o11[1]);
    phototri_store2(T_D_all + 75*i + 84, o12[1], o13[1]);
    phototri_store2(T_D_all + 75*i + 86, o14[1], o15[1]);
    phototri_store2(T_D_all + 75*i + 88, o16[1], o17[1]);
    phototri_store2(T_D_all + 75*i + 90, o18[1], o19[1]);
    phototri_store2(T_D_all + 75*i + 92, o20[1], o21[1]);
    phototri_store2(T_D_all + 75*i + 94, o22[1], o23[1]);
    phototri_store2(T_D_all + 75*i + 96, o24[1], o25[1]);
    phototri_store2(T_D_all + 75*i + 98, o26[1], o27[1]);
    phototri_store2(T_D_all + 75*i + 100, o28[1], o29[1]);
    phototri_store2(T_D_all + 75*i + 102, o30[1], o31[1]);
    phototri_store2(T_D_all + 75*i + 104, o32[1], o33[1]);
    phototri_store2(T_D_all + 75*i + 106, o34[1], o35[1]);
    phototri_store2(T_D_all + 75*i + 108, o36[1], o37[1]);
    phototri_store2(T_D_all + 75*i + 110, o38[1], o39[1]);
    phototri_store2(T_D_all + 75*i + 112, o40[1], o41[1]);
    phototri_store2(T_D_all + 75*i + 114, o42[1], o43[1]);
    phototri_store2(T_D_all + 75*i + 116, o44[1], o45[1]);
    phototri_store2(T_D_all + 75*i + 118, o46[1], o47[1]);
    phototri_store2(T_D_all + 75*i + 120, o48[1], o49[1]);
    phototri_store2(T_D_all + 75*i + 122, o50[1], o51[1]);
    phototri_store2(T_D_all + 75*i + 124, o52[1], o53[1]);
    phototri_store2(T_D_all + 75*i + 126, o54[1], o55[1]);
    phototri_store2(T_D_all + 75*i + 128, o56[1], o57[1]);
    phototri_store2(T_D_all + 75*i + 130, o58[1], o59[1]);
    phototri_store2(T_D_all + 75*i + 132, o60[1], o61[1]);
    phototri_store2(T_D_all + 75*i + 134, o62[1], o63[1]);
    phototri_store2(T_D_all + 75*i + 136, o64[1], o65[1]);
    phototri_store2(T_D_all + 75*i + 138, o66[1], o67[1]);
    phototri_store2(T_D_all + 75*i + 140, o68[1], o69[1]);
    phototri_store2(T_D_all + 75*i + 142, o70[1], o71[1]);
    phototri_store2(T_D_all + 75*i + 144, o72[1], o73[1]);
    phototri_store2(T_D_all + 75*i + 146, o74[1], o75[1]);
    phototri_store2(T_D_all + 75*i + 148, o76[1], o77[1]);
  }
#endif
  for (i = i0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = a1_l*x + a2_l*y + h0;
    const double Y1 = b1_l*x + b2_l*y + h4;
    const double Z1 = c1_l*x + c2_l*y + h5;
    const double X2 = a1_r*xr + a2_r*yr + h6;
    const double Y2 = b1_r*xr + b2_r*yr + h7;
    const double Z2 = c1_r*xr + c2_r*yr + h8;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double u2 = -X1*Z2 + X2*Z1;
    const double u3 = X1*Y2 - X2*Y1;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double U = (u1*u1) + (u2*u2) + (u3*u3);
    const double w_ = (1.0/U);
    const double N = w_*(u1*v1 + u2*v2 + u3*v3);
    const double k1 = u1*w_;
    const double k2 = u2*w_;
    const double k3 = u3*w_;
    const double t0 = 2.0*N;
    const double h1 = -k1*t0 + v1*w_;
    const double h2 = -k2*t0 + v2*w_;
    const double h3 = -k3*t0 + v3*w_;
    const double dN_dX1 = Y2*h3 - Z2*h2;
    const double dN_dY1 = -X2*h3 + Z2*h1;
    const double dN_dZ1 = X2*h2 - Y2*h1;
    const double dN_dbx = Y2*k3 - Z2*k2;
    const double dN_dby = -X2*k3 + Z2*k1;
    const double dN_dbz = X2*k2 - Y2*k1;
    const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
    const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
    const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
    const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
    const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
    const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
    const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
    const double dN_da1_l = dN_dX1*x;
    const double dN_da2_l = dN_dX1*y;
    const double dN_da3_l = -dN_dX1*f_;
    const double dN_db1_l = dN_dY1*x;
    const double dN_db2_l = dN_dY1*y;
    const double dN_db3_l = -dN_dY1*f_;
    const double dN_dc1_l = dN_dZ1*x;
    const double dN_dc2_l = dN_dZ1*y;
    const double dN_dc3_l = -dN_dZ1*f_;
    const double dN_da1_r = dN_dX2*xr;
    const double dN_da2_r = dN_dX2*yr;
    const double dN_da3_r = -dN_dX2*f_;
    const double dN_db1_r = dN_dY2*xr;
    const double dN_db2_r = dN_dY2*yr;
    const double dN_db3_r = -dN_dY2*f_;
    const double dN_dc1_r = dN_dZ2*xr;
    const double dN_dc2_r = dN_dZ2*yr;
    const double dN_dc3_r = -dN_dZ2*f_;
    const double t1 = N*x;
    const double t2 = N*y;
    const double t3 = N*f_;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[75*i + 2] = X1*dN_dxr;
    T_D_all[75*i + 3] = X1*dN_dyr;
    T_D_all[75*i + 4] = X1*dN_da1_l + t1;
    T_D_all[75*i + 5] = X1*dN_da2_l + t2;
    T_D_all[75*i + 6] = X1*dN_da3_l - t3;
    T_D_all[75*i + 7] = X1*dN_db1_l;
    T_D_all[75*i + 8] = X1*dN_db2_l;
    T_D_all[75*i + 9] = X1*dN_db3_l;
    T_D_all[75*i + 10] = X1*dN_dc1_l;
    T_D_all[75*i + 11] = X1*dN_dc2_l;
    T_D_all[75*i + 12] = X1*dN_dc3_l;
    T_D_all[75*i + 13] = X1*dN_da1_r;
    T_D_all[75*i + 14] = X1*dN_da2_r;
    T_D_all[75*i + 15] = X1*dN_da3_r;
    T_D_all[75*i + 16] = X1*dN_db1_r;
    T_D_all[75*i + 17] = X1*dN_db2_r;
    T_D_all[75*i + 18] = X1*dN_db3_r;
    T_D_all[75*i + 19] = X1*dN_dc1_r;
    T_D_all[75*i + 20] = X1*dN_dc2_r;
    T_D_all[75*i + 21] = X1*dN_dc3_r;
    T_D_all[75*i + 22] = X1*dN_dbx;
    T_D_all[75*i + 23] = X1*dN_dby;
    T_D_all[75*i + 24] = X1*dN_dbz;
    T_D_all[75*i + 25] = N*b1_l + Y1*dN_dx;
    T_D_all[75*i + 26] = N*b2_l + Y1*dN_dy;
    T_D_all[75*i + 27] = Y1*dN_dxr;
    T_D_all[75*i + 28] = Y1*dN_dyr;
    T_D_all[75*i + 29] = Y1*dN_da1_l;
    T_D_all[75*i + 30] = Y1*dN_da2_l;
    T_D_all[75*i + 31] = Y1*dN_da3_l;
    T_D_all[75*i + 32] = Y1*dN_db1_l + t1;
    T_D_all[75*i + 33] = Y1*dN_db2_l + t2;
    T_D_all[75*i + 34] = Y1*dN_db3_l - t3;
    T_D_all[75*i + 35] = Y1*dN_dc1_l;
    T_D_all[75*i + 36] = Y1*dN_dc2_l;
    T_D_all[75*i + 37] = Y1*dN_dc3_l;
    T_D_all[75*i + 38] = Y1*dN_da1_r;
    T_D_all[75*i + 39] = Y1*dN_da2_r;
    T_D_all[75*i + 40] = Y1*dN_da3_r;
    T_D_all[75*i + 41] = Y1*dN_db1_r;
    T_D_all[75*i + 42] = Y1*dN_db2_r;
    T_D_all[75*i + 43] = Y1*dN_db3_r;
    T_D_all[75*i + 44] = Y1*dN_dc1_r;
    T_D_all[75*i + 45] = Y1*dN_dc2_r;
    T_D_all[75*i + 46] = Y1*dN_dc3_r;
    T_D_all[75*i + 47] = Y1*dN_dbx;
    T_D_all[75*i + 48] = Y1*dN_dby;
    T_D_all[75*i + 49] = Y1*dN_dbz;
    T_D_all[75*i + 50] = N*c1_l + Z1*dN_dx;
    T_D_all[75*i + 51] = N*c2_l + Z1*dN_dy;
    T_D_all[75*i + 52] = Z1*dN_dxr;
    T_D_all[75*i + 53] = Z1*dN_dyr;
    T_D_all[75*i + 54] = Z1*dN_da1_l;
    T_D_all[75*i + 55] = Z1*dN_da2_l;
    T_D_all[75*i + 56] = Z1*dN_da3_l;
    T_D_all[75*i + 57] = Z1*dN_db1_l;
    T_D_all[75*i + 58] = Z1*dN_db2_l;
    T_D_all[75*i + 59] = Z1*dN_db3_l;
    T_D_all[75*i + 60] = Z1*dN_dc1_l + t1;
    T_D_all[75*i + 61] = Z1*dN_dc2_l + t2;
    T_D_all[75*i + 62] = Z1*dN_dc3_l - t3;
    T_D_all[75*i + 63] = Z1*dN_da1_r;
    T_D_all[75*i + 64] = Z1*dN_da2_r;
    T_D_all[75*i + 65] = Z1*dN_da3_r;
    T_D_all[75*i + 66] = Z1*dN_db1_r;
    T_D_all[75*i + 67] = Z1*dN_db2_r;
    T_D_all[75*i + 68] = Z1*dN_db3_r;
    T_D_all[75*i + 69] = Z1*dN_dc1_r;
    T_D_all[75*i + 70] = Z1*dN_dc2_r;
    T_D_all[75*i + 71] = Z1*dN_dc3_r;
    T_D_all[75*i + 72] = Z1*dN_dbx;
    T_D_all[75*i + 73] = Z1*dN_dby;
    T_D_all[75*i + 74] = Z1*dN_dbz;
  }
}

void phototri_model_point_rot_full_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t s;
  for (s = 0; s < n_seg; ++s) {
    const size_t c = counts[s];
    phototri_model_point_rot_full_closest_batch(c, obs, f + s * 1, M_left + s * 9, M_right + s * 9, base + s * 3, T, T_D_all);
    obs += c * 4;
    T += c * 3;
    T_D_all += c * 75;
  }
}

static const long long int phototri_model_point_rot_full_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int phototri_model_point_rot_full_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int phototri_model_point_rot_full_closest_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_full_closest_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int phototri_model_point_rot_full_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int phototri_model_point_rot_full_closest_casadi_sp_out0[7] = {3, 1, 0, 3, 0, 1, 2};

int phototri_model_point_rot_full_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  if (res[0]) {
    res[0][0] = N*X1;
    res[0][1] = N*Y1;
    res[0][2] = N*Z1;
  }
  return 0;
}

long long int phototri_model_point_rot_full_closest_casadi_n_in(void) { return 5; }
long long int phototri_model_point_rot_full_closest_casadi_n_out(void) { return 1; }

const char *phototri_model_point_rot_full_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    default: return 0;
  }
}

const char *phototri_model_point_rot_full_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "T";
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_full_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_full_closest_casadi_sp_in0;
    case 1: return phototri_model_point_rot_full_closest_casadi_sp_in1;
    case 2: return phototri_model_point_rot_full_closest_casadi_sp_in2;
    case 3: return phototri_model_point_rot_full_closest_casadi_sp_in3;
    case 4: return phototri_model_point_rot_full_closest_casadi_sp_in4;
    default: return 0;
  }
}

const long long int *phototri_model_point_rot_full_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return phototri_model_point_rot_full_closest_casadi_sp_out0;
    default: return 0;
  }
}

int phototri_model_point_rot_full_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in0[8] = {4, 1, 0, 4, 0, 1, 2, 3};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in1[5] = {1, 1, 0, 1, 0};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in2[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in3[13] = {9, 1, 0, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in4[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_in5[4] = {3, 1, 0, 0};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_out0[19] = {3, 4, 0, 3, 6, 9, 12, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_out1[7] = {3, 1, 0, 3, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_out2[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_out3[39] = {3, 9, 0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2};
static const long long int jac_phototri_model_point_rot_full_closest_casadi_sp_out4[15] = {3, 3, 0, 3, 6, 9, 0, 1, 2, 0, 1, 2, 0, 1, 2};

int jac_phototri_model_point_rot_full_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem) {
  (void)iw;
  (void)w;
  (void)mem;
  const double x = arg[0] ? arg[0][0] : 0.0;
  const double y = arg[0] ? arg[0][1] : 0.0;
  const double xr = arg[0] ? arg[0][2] : 0.0;
  const double yr = arg[0] ? arg[0][3] : 0.0;
  const double f_ = arg[1] ? arg[1][0] : 0.0;
  const double a1_l = arg[2] ? arg[2][0] : 0.0;
  const double a2_l = arg[2] ? arg[2][1] : 0.0;
  const double a3_l = arg[2] ? arg[2][2] : 0.0;
  const double b1_l = arg[2] ? arg[2][3] : 0.0;
  const double b2_l = arg[2] ? arg[2][4] : 0.0;
  const double b3_l = arg[2] ? arg[2][5] : 0.0;
  const double c1_l = arg[2] ? arg[2][6] : 0.0;
  const double c2_l = arg[2] ? arg[2][7] : 0.0;
  const double c3_l = arg[2] ? arg[2][8] : 0.0;
  const double a1_r = arg[3] ? arg[3][0] : 0.0;
  const double a2_r = arg[3] ? arg[3][1] : 0.0;
  const double a3_r = arg[3] ? arg[3][2] : 0.0;
  const double b1_r = arg[3] ? arg[3][3] : 0.0;
  const double b2_r = arg[3] ? arg[3][4] : 0.0;
  const double b3_r = arg[3] ? arg[3][5] : 0.0;
  const double c1_r = arg[3] ? arg[3][6] : 0.0;
  const double c2_r = arg[3] ? arg[3][7] : 0.0;
  const double c3_r = arg[3] ? arg[3][8] : 0.0;
  const double bx = arg[4] ? arg[4][0] : 0.0;
  const double by = arg[4] ? arg[4][1] : 0.0;
  const double bz = arg[4] ? arg[4][2] : 0.0;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double u2 = -X1*Z2 + X2*Z1;
  const double u3 = X1*Y2 - X2*Y1;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double U = (u1*u1) + (u2*u2) + (u3*u3);
  const double w_ = (1.0/U);
  const double N = w_*(u1*v1 + u2*v2 + u3*v3);
  const double k1 = u1*w_;
  const double k2 = u2*w_;
  const double k3 = u3*w_;
  const double t0 = 2.0*N;
  const double h1 = -k1*t0 + v1*w_;
  const double h2 = -k2*t0 + v2*w_;
  const double h3 = -k3*t0 + v3*w_;
  const double dN_dX1 = Y2*h3 - Z2*h2;
  const double dN_dY1 = -X2*h3 + Z2*h1;
  const double dN_dZ1 = X2*h2 - Y2*h1;
  const double dN_dbx = Y2*k3 - Z2*k2;
  const double dN_dby = -X2*k3 + Z2*k1;
  const double dN_dbz = X2*k2 - Y2*k1;
  const double dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2;
  const double dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1;
  const double dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1;
  const double dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1;
  const double dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1;
  const double dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2;
  const double dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2;
  const double dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2;
  const double dN_da1_l = dN_dX1*x;
  const double dN_da2_l = dN_dX1*y;
  const double dN_da3_l = -dN_dX1*f_;
  const double dN_db1_l = dN_dY1*x;
  const double dN_db2_l = dN_dY1*y;
  const double dN_db3_l = -dN_dY1*f_;
  const double dN_dc1_l = dN_dZ1*x;
  const double dN_dc2_l = dN_dZ1*y;
  const double dN_dc3_l = -dN_dZ1*f_;
  const double dN_da1_r = dN_dX2*xr;
  const double dN_da2_r = dN_dX2*yr;
  const double dN_da3_r = -dN_dX2*f_;
  const double dN_db1_r = dN_dY2*xr;
  const double dN_db2_r = dN_dY2*yr;
  const double dN_db3_r = -dN_dY2*f_;
  const double dN_dc1_r = dN_dZ2*xr;
  const double dN_dc2_r = dN_dZ2*yr;
  const double dN_dc3_r = -dN_dZ2*f_;
  const double t1 = N*x;
  const double t2 = N*y;
  const double t3 = N*f_;
  if (res[0]) {
    res[0][0] = N*a1_l + X1*dN_dx;
    res[0][1] = N*b1_l + Y1*dN_dx;
    res[0][2] = N*c1_l + Z1*dN_dx;
    res[0][3] = N*a2_l + X1*dN_dy;
    res[0][4] = N*b2_l + Y1*dN_dy;
    res[0][5] = N*c2_l + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*a3_l + X1*dN_df;
    res[1][1] = -N*b3_l + Y1*dN_df;
    res[1][2] = -N*c3_l + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_da1_l + t1;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t2;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t3;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t1;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t2;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t3;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t1;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t2;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t3;
  }
  if (res[3]) {
    res[3][0] = X1*dN_da1_r;
    res[3][1] = Y1*dN_da1_r;
    res[3][2] = Z1*dN_da1_r;
    res[3][3] = X1*dN_da2_r;
    res[3][4] = Y1*dN_da2_r;
    res[3][5] = Z1*dN_da2_r;
    res[3][6] = X1*dN_da3_r;
    res[3][7] = Y1*dN_da3_r;
    res[3][8] = Z1*dN_da3_r;
    res[3][9] = X1*dN_db1_r;
    res[3][10] = Y1*dN_db1_r;
    res[3][11] = Z1*dN_db1_r;
    res[3][12] = X1*dN_db2_r;
    res[3][13] = Y1*dN_db2_r;
    res[3][14] = Z1*dN_db2_r;
    res[3][15] = X1*dN_db3_r;
    res[3][16] = Y1*dN_db3_r;
    res[3][17] = Z1*dN_db3_r;
    res[3][18] = X1*dN_dc1_r;
    res[3][19] = Y1*dN_dc1_r;
    res[3][20] = Z1*dN_dc1_r;
    res[3][21] = X1*dN_dc2_r;
    res[3][22] = Y1*dN_dc2_r;
    res[3][23] = Z1*dN_dc2_r;
    res[3][24] = X1*dN_dc3_r;
    res[3][25] = Y1*dN_dc3_r;
    res[3][26] = Z1*dN_dc3_r;
  }
  if (res[4]) {
    res[4][0] = X1*dN_dbx;
    res[4][1] = Y1*dN_dbx;
    res[4][2] = Z1*dN_dbx;
    res[4][3] = X1*dN_dby;
    res[4][4] = Y1*dN_dby;
    res[4][5] = Z1*dN_dby;
    res[4][6] = X1*dN_dbz;
    res[4][7] = Y1*dN_dbz;
    res[4][8] = Z1*dN_dbz;
  }
  return 0;
}

long long int jac_phototri_model_point_rot_full_closest_casadi_n_in(void) { return 6; }
long long int jac_phototri_model_point_rot_full_closest_casadi_n_out(void) { return 5; }

const char *jac_phototri_model_point_rot_full_closest_casadi_name_in(long long int i) {
  switch (i) {
    case 0: return "obs";
    case 1: return "f";
    case 2: return "M_left";
    case 3: return "M_right";
    case 4: return "base";
    case 5: return "out_T";
    default: return 0;
  }
}

const char *jac_phototri_model_point_rot_full_closest_casadi_name_out(long long int i) {
  switch (i) {
    case 0: return "jac_T_obs";
    case 1: return "jac_T_f";
    case 2: return "jac_T_M_left";
    case 3: return "jac_T_M_right";
    case 4: return "jac_T_base";
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_full_closest_casadi_sparsity_in(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_full_closest_casadi_sp_in0;
    case 1: return jac_phototri_model_point_rot_full_closest_casadi_sp_in1;
    case 2: return jac_phototri_model_point_rot_full_closest_casadi_sp_in2;
    case 3: return jac_phototri_model_point_rot_full_closest_casadi_sp_in3;
    case 4: return jac_phototri_model_point_rot_full_closest_casadi_sp_in4;
    case 5: return jac_phototri_model_point_rot_full_closest_casadi_sp_in5;
    default: return 0;
  }
}

const long long int *jac_phototri_model_point_rot_full_closest_casadi_sparsity_out(long long int i) {
  switch (i) {
    case 0: return jac_phototri_model_point_rot_full_closest_casadi_sp_out0;
    case 1: return jac_phototri_model_point_rot_full_closest_casadi_sp_out1;
    case 2: return jac_phototri_model_point_rot_full_closest_casadi_sp_out2;
    case 3: return jac_phototri_model_point_rot_full_closest_casadi_sp_out3;
    case 4: return jac_phototri_model_point_rot_full_closest_casadi_sp_out4;
    default: return 0;
  }
}

int jac_phototri_model_point_rot_full_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 5;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

