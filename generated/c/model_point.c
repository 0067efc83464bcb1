/* generated from derive/model_point.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "model_point.h"

#include <math.h>

/* Points per chunk of a batch loop that takes square roots (see the batch functions). */
#define PHOTOTRI_CHUNK 64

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
 * Operations: 68 add/sub, 153 mul, 3 div, 2 sqrt, 12 sin/cos/atan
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t19 = (1.0/sqrt(t18));
  const double t20 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t19*t20;
  const double t21 = N/t18;
  const double t22 = t21*u1;
  const double t23 = t21*u2;
  const double t24 = t21*u3;
  const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
  const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
  const double t25 = (1.0/t20);
  const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
  const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
  /* outputs */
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
}

void phototri_model_point_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -a3_l*f_;
  const double h1 = f_*t2;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = f_*t11;
  const double h5 = -c3_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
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
      const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t18;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*c1_l + Z2*b1_l;
      const double du1_dy = -Y2*c2_l + Z2*b2_l;
      const double du1_dxr = Y1*c1_r - Z1*b1_r;
      const double du1_dyr = Y1*c2_r - Z1*b2_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*c1_l - Z2*a1_l;
      const double du2_dy = X2*c2_l - Z2*a2_l;
      const double du2_dxr = -X1*c1_r + Z1*a1_r;
      const double du2_dyr = -X1*c2_r + Z1*a2_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*b1_l + Y2*a1_l;
      const double du3_dy = -X2*b2_l + Y2*a2_l;
      const double du3_dxr = X1*b1_r - Y1*a1_r;
      const double du3_dyr = X1*b2_r - Y1*a2_r;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t19 = (1.0/root0_j);
      const double t20 = root1_j;
      const double N = t19*t20;
      const double t21 = N/t18;
      const double t22 = t21*u1;
      const double t23 = t21*u2;
      const double t24 = t21*u3;
      const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
      const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
      const double t25 = (1.0/t20);
      const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
      const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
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
#else
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t19 = (1.0/sqrt(t18));
    const double t20 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t19*t20;
    const double t21 = N/t18;
    const double t22 = t21*u1;
    const double t23 = t21*u2;
    const double t24 = t21*u3;
    const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
    const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
    const double t25 = (1.0/t20);
    const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
    const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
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
#endif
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv1_df = -by*t38 - bz*t23;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv2_df = bx*t38 - bz*t37;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double dv3_df = bx*t23 + by*t37;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_df = -Y1*t38 + Y2*t17 - Z1*t23 + Z2*t2;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_df = X1*t38 - X2*t17 - Z1*t37 + Z2*t16;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_df = X1*t23 - X2*t2 + Y1*t37 - Y2*t16;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t43 = (1.0/sqrt(t42));
  const double t44 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t43*t44;
  const double t45 = N/t42;
  const double t46 = t45*u1;
  const double t47 = t45*u2;
  const double t48 = t45*u3;
  const double dN_dx = -du1_dx*t46 - du2_dx*t47 - du3_dx*t48;
  const double dN_dy = -du1_dy*t46 - du2_dy*t47 - du3_dy*t48;
  const double t49 = (1.0/t44);
  const double dN_dxr = -du1_dxr*t46 - du2_dxr*t47 - du3_dxr*t48 + dv1_dxr*t43*t49*v1 + dv2_dxr*t43*t49*v2 + dv3_dxr*t43*t49*v3;
  const double dN_dyr = -du1_dyr*t46 - du2_dyr*t47 - du3_dyr*t48 + dv1_dyr*t43*t49*v1 + dv2_dyr*t43*t49*v2 + dv3_dyr*t43*t49*v3;
  const double dN_df = -du1_df*t46 - du2_df*t47 - du3_df*t48 + dv1_df*t43*t49*v1 + dv2_df*t43*t49*v2 + dv3_df*t43*t49*v3;
  const double dN_dalpha_l = -du1_dalpha_l*t46 - du2_dalpha_l*t47 - du3_dalpha_l*t48;
  const double dN_domega_l = -du1_domega_l*t46 - du2_domega_l*t47 - du3_domega_l*t48;
  const double dN_dkappa_l = -du1_dkappa_l*t46 - du2_dkappa_l*t47 - du3_dkappa_l*t48;
  const double dN_dalpha_r = -du1_dalpha_r*t46 - du2_dalpha_r*t47 - du3_dalpha_r*t48 + dv1_dalpha_r*t43*t49*v1 + dv2_dalpha_r*t43*t49*v2 + dv3_dalpha_r*t43*t49*v3;
  const double dN_domega_r = -du1_domega_r*t46 - du2_domega_r*t47 - du3_domega_r*t48 + dv1_domega_r*t43*t49*v1 + dv2_domega_r*t43*t49*v2 + dv3_domega_r*t43*t49*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t46 - du2_dkappa_r*t47 - du3_dkappa_r*t48 + dv1_dkappa_r*t43*t49*v1 + dv2_dkappa_r*t43*t49*v2 + dv3_dkappa_r*t43*t49*v3;
  const double t50 = t43*t49;
  const double t51 = t50*v3;
  const double t52 = t50*v2;
  const double dN_dbx = Y2*t51 - Z2*t52;
  const double dN_dby = -X2*t51 + Z2*t43*t49*v1;
  const double dN_dbz = X2*t52 - Y2*t50*v1;
  if (res[0]) {
    res[0][0] = -N*t6 + X1*dN_dx;
    res[0][1] = N*t18 + Y1*dN_dx;
    res[0][2] = N*t10 + Z1*dN_dx;
    res[0][3] = N*t13 + X1*dN_dy;
    res[0][4] = N*t19 + Y1*dN_dy;
    res[0][5] = -N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t16 + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = N*dX1_dalpha_l + X1*dN_dalpha_l;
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
    res[3][0] = X1*dN_dalpha_r;
    res[3][1] = Y1*dN_dalpha_r;
    res[3][2] = Z1*dN_dalpha_r;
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
 * Operations: 143 add/sub, 345 mul, 3 div, 2 sqrt, 12 sin/cos/atan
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t43 = (1.0/sqrt(t42));
  const double t44 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t43*t44;
  const double t45 = N/t42;
  const double t46 = t45*u1;
  const double t47 = t45*u2;
  const double t48 = t45*u3;
  const double dN_dx = -du1_dx*t46 - du2_dx*t47 - du3_dx*t48;
  const double dN_dy = -du1_dy*t46 - du2_dy*t47 - du3_dy*t48;
  const double t49 = (1.0/t44);
  const double dN_dxr = -du1_dxr*t46 - du2_dxr*t47 - du3_dxr*t48 + dv1_dxr*t43*t49*v1 + dv2_dxr*t43*t49*v2 + dv3_dxr*t43*t49*v3;
  const double dN_dyr = -du1_dyr*t46 - du2_dyr*t47 - du3_dyr*t48 + dv1_dyr*t43*t49*v1 + dv2_dyr*t43*t49*v2 + dv3_dyr*t43*t49*v3;
  const double dN_dalpha_l = -du1_dalpha_l*t46 - du2_dalpha_l*t47 - du3_dalpha_l*t48;
  const double dN_domega_l = -du1_domega_l*t46 - du2_domega_l*t47 - du3_domega_l*t48;
  const double dN_dkappa_l = -du1_dkappa_l*t46 - du2_dkappa_l*t47 - du3_dkappa_l*t48;
  const double dN_dalpha_r = -du1_dalpha_r*t46 - du2_dalpha_r*t47 - du3_dalpha_r*t48 + dv1_dalpha_r*t43*t49*v1 + dv2_dalpha_r*t43*t49*v2 + dv3_dalpha_r*t43*t49*v3;
  const double dN_domega_r = -du1_domega_r*t46 - du2_domega_r*t47 - du3_domega_r*t48 + dv1_domega_r*t43*t49*v1 + dv2_domega_r*t43*t49*v2 + dv3_domega_r*t43*t49*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t46 - du2_dkappa_r*t47 - du3_dkappa_r*t48 + dv1_dkappa_r*t43*t49*v1 + dv2_dkappa_r*t43*t49*v2 + dv3_dkappa_r*t43*t49*v3;
  const double t50 = t43*t49;
  const double t51 = t50*v3;
  const double t52 = t50*v2;
  const double dN_dbx = Y2*t51 - Z2*t52;
  const double dN_dby = -X2*t51 + Z2*t43*t49*v1;
  const double dN_dbz = X2*t52 - Y2*t50*v1;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = -N*t6 + X1*dN_dx;
  T_D_all[1] = N*t13 + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = N*dX1_dalpha_l + X1*dN_dalpha_l;
  T_D_all[5] = N*dX1_domega_l + X1*dN_domega_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*dN_dalpha_r;
  T_D_all[8] = X1*dN_domega_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*t18 + Y1*dN_dx;
  T_D_all[14] = N*t19 + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_dalpha_l;
  T_D_all[18] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*dN_dalpha_r;
  T_D_all[21] = Y1*dN_domega_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*t10 + Z1*dN_dx;
  T_D_all[27] = -N*t15 + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = N*X1 + Z1*dN_dalpha_l;
  T_D_all[31] = N*dZ1_domega_l + Z1*dN_domega_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*dN_dalpha_r;
  T_D_all[34] = Z1*dN_domega_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
}

void phototri_model_point_full_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double h0 = -f_*t16;
  const double h1 = f_*t17;
  const double h2 = -da3_l_domega_l*f_;
  const double h3 = f_*t2;
  const double h4 = f_*t12;
  const double h5 = -f_*t17;
  const double h6 = -dc3_l_domega_l*f_;
  const double h7 = -f_*t37;
  const double h8 = f_*t38;
  const double h9 = -da3_r_domega_r*f_;
  const double h10 = f_*t23;
  const double h11 = f_*t33;
  const double h12 = -f_*t38;
  const double h13 = -dc3_r_domega_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = h0 + t13*y - t6*x;
      const double Y1 = h3 + t18*x + t19*y;
      const double Z1 = h5 + t10*x - t15*y;
      const double X2 = h7 - t27*xr + t34*yr;
      const double Y2 = h10 + t39*xr + t40*yr;
      const double Z2 = h12 + t31*xr - t36*yr;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t42;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = h0 + t13*y - t6*x;
      const double dX1_dalpha_l = h1 - t10*x + t15*y;
      const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y + h2;
      const double dX1_dkappa_l = t13*x + t6*y;
      const double Y1 = h3 + t18*x + t19*y;
      const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + h4;
      const double dY1_dkappa_l = -t18*y + t19*x;
      const double Z1 = h5 + t10*x - t15*y;
      const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y + h6;
      const double dZ1_dkappa_l = -t10*y - t15*x;
      const double X2 = h7 - t27*xr + t34*yr;
      const double dX2_dalpha_r = h8 - t31*xr + t36*yr;
      const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr + h9;
      const double dX2_dkappa_r = t27*yr + t34*xr;
      const double Y2 = h10 + t39*xr + t40*yr;
      const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h11;
      const double dY2_dkappa_r = -t39*yr + t40*xr;
      const double Z2 = h12 + t31*xr - t36*yr;
      const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h13;
      const double dZ2_dkappa_r = -t31*yr - t36*xr;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*t10 + Z2*t18;
      const double du1_dy = Y2*t15 + Z2*t19;
      const double du1_dxr = Y1*t31 - Z1*t39;
      const double du1_dyr = -Y1*t36 - Z1*t40;
      const double du1_dalpha_l = -X1*Y2;
      const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
      const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
      const double du1_dalpha_r = X2*Y1;
      const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
      const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*t10 + Z2*t6;
      const double du2_dy = -X2*t15 - Z2*t13;
      const double du2_dxr = -X1*t31 - Z1*t27;
      const double du2_dyr = X1*t36 + Z1*t34;
      const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
      const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
      const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
      const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
      const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
      const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*t18 - Y2*t6;
      const double du3_dy = -X2*t19 + Y2*t13;
      const double du3_dxr = X1*t39 + Y1*t27;
      const double du3_dyr = X1*t40 - Y1*t34;
      const double du3_dalpha_l = Y2*dX1_dalpha_l;
      const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
      const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
      const double du3_dalpha_r = -Y1*dX2_dalpha_r;
      const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
      const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
      const double v1 = -Y2*bz + Z2*by;
      const double dv1_dalpha_r = X2*by;
      const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
      const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
      const double v2 = X2*bz - Z2*bx;
      const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
      const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
      const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
      const double v3 = -X2*by + Y2*bx;
      const double dv3_dalpha_r = -by*dX2_dalpha_r;
      const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
      const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
      const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t43 = (1.0/root0_j);
      const double t44 = root1_j;
      const double N = t43*t44;
      const double t45 = N/t42;
      const double t46 = t45*u1;
      const double t47 = t45*u2;
      const double t48 = t45*u3;
      const double dN_dx = -du1_dx*t46 - du2_dx*t47 - du3_dx*t48;
      const double dN_dy = -du1_dy*t46 - du2_dy*t47 - du3_dy*t48;
      const double t49 = (1.0/t44);
      const double dN_dxr = -du1_dxr*t46 - du2_dxr*t47 - du3_dxr*t48 + dv1_dxr*t43*t49*v1 + dv2_dxr*t43*t49*v2 + dv3_dxr*t43*t49*v3;
      const double dN_dyr = -du1_dyr*t46 - du2_dyr*t47 - du3_dyr*t48 + dv1_dyr*t43*t49*v1 + dv2_dyr*t43*t49*v2 + dv3_dyr*t43*t49*v3;
      const double dN_dalpha_l = -du1_dalpha_l*t46 - du2_dalpha_l*t47 - du3_dalpha_l*t48;
      const double dN_domega_l = -du1_domega_l*t46 - du2_domega_l*t47 - du3_domega_l*t48;
      const double dN_dkappa_l = -du1_dkappa_l*t46 - du2_dkappa_l*t47 - du3_dkappa_l*t48;
      const double dN_dalpha_r = -du1_dalpha_r*t46 - du2_dalpha_r*t47 - du3_dalpha_r*t48 + dv1_dalpha_r*t43*t49*v1 + dv2_dalpha_r*t43*t49*v2 + dv3_dalpha_r*t43*t49*v3;
      const double dN_domega_r = -du1_domega_r*t46 - du2_domega_r*t47 - du3_domega_r*t48 + dv1_domega_r*t43*t49*v1 + dv2_domega_r*t43*t49*v2 + dv3_domega_r*t43*t49*v3;
      const double dN_dkappa_r = -du1_dkappa_r*t46 - du2_dkappa_r*t47 - du3_dkappa_r*t48 + dv1_dkappa_r*t43*t49*v1 + dv2_dkappa_r*t43*t49*v2 + dv3_dkappa_r*t43*t49*v3;
      const double t50 = t43*t49;
      const double t51 = t50*v3;
      const double t52 = t50*v2;
      const double dN_dbx = Y2*t51 - Z2*t52;
      const double dN_dby = -X2*t51 + Z2*t43*t49*v1;
      const double dN_dbz = X2*t52 - Y2*t50*v1;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_all[39*i + 0] = -N*t6 + X1*dN_dx;
      T_D_all[39*i + 1] = N*t13 + X1*dN_dy;
      T_D_all[39*i + 2] = X1*dN_dxr;
      T_D_all[39*i + 3] = X1*dN_dyr;
      T_D_all[39*i + 4] = N*dX1_dalpha_l + X1*dN_dalpha_l;
      T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
      T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
      T_D_all[39*i + 7] = X1*dN_dalpha_r;
      T_D_all[39*i + 8] = X1*dN_domega_r;
      T_D_all[39*i + 9] = X1*dN_dkappa_r;
      T_D_all[39*i + 10] = X1*dN_dbx;
      T_D_all[39*i + 11] = X1*dN_dby;
      T_D_all[39*i + 12] = X1*dN_dbz;
      T_D_all[39*i + 13] = N*t18 + Y1*dN_dx;
      T_D_all[39*i + 14] = N*t19 + Y1*dN_dy;
      T_D_all[39*i + 15] = Y1*dN_dxr;
      T_D_all[39*i + 16] = Y1*dN_dyr;
      T_D_all[39*i + 17] = Y1*dN_dalpha_l;
      T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
      T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
      T_D_all[39*i + 20] = Y1*dN_dalpha_r;
      T_D_all[39*i + 21] = Y1*dN_domega_r;
      T_D_all[39*i + 22] = Y1*dN_dkappa_r;
      T_D_all[39*i + 23] = Y1*dN_dbx;
      T_D_all[39*i + 24] = Y1*dN_dby;
      T_D_all[39*i + 25] = Y1*dN_dbz;
      T_D_all[39*i + 26] = N*t10 + Z1*dN_dx;
      T_D_all[39*i + 27] = -N*t15 + Z1*dN_dy;
      T_D_all[39*i + 28] = Z1*dN_dxr;
      T_D_all[39*i + 29] = Z1*dN_dyr;
      T_D_all[39*i + 30] = N*X1 + Z1*dN_dalpha_l;
      T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
      T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
      T_D_all[39*i + 33] = Z1*dN_dalpha_r;
      T_D_all[39*i + 34] = Z1*dN_domega_r;
      T_D_all[39*i + 35] = Z1*dN_dkappa_r;
      T_D_all[39*i + 36] = Z1*dN_dbx;
      T_D_all[39*i + 37] = Z1*dN_dby;
      T_D_all[39*i + 38] = Z1*dN_dbz;
    }
  }
#else
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = h0 + t13*y - t6*x;
    const double dX1_dalpha_l = h1 - t10*x + t15*y;
    const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y + h2;
    const double dX1_dkappa_l = t13*x + t6*y;
    const double Y1 = h3 + t18*x + t19*y;
    const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + h4;
    const double dY1_dkappa_l = -t18*y + t19*x;
    const double Z1 = h5 + t10*x - t15*y;
    const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y + h6;
    const double dZ1_dkappa_l = -t10*y - t15*x;
    const double X2 = h7 - t27*xr + t34*yr;
    const double dX2_dalpha_r = h8 - t31*xr + t36*yr;
    const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr + h9;
    const double dX2_dkappa_r = t27*yr + t34*xr;
    const double Y2 = h10 + t39*xr + t40*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h11;
    const double dY2_dkappa_r = -t39*yr + t40*xr;
    const double Z2 = h12 + t31*xr - t36*yr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h13;
    const double dZ2_dkappa_r = -t31*yr - t36*xr;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double du1_dx = -Y2*t10 + Z2*t18;
    const double du1_dy = Y2*t15 + Z2*t19;
    const double du1_dxr = Y1*t31 - Z1*t39;
    const double du1_dyr = -Y1*t36 - Z1*t40;
    const double du1_dalpha_l = -X1*Y2;
    const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
    const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
    const double du1_dalpha_r = X2*Y1;
    const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
    const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*t10 + Z2*t6;
    const double du2_dy = -X2*t15 - Z2*t13;
    const double du2_dxr = -X1*t31 - Z1*t27;
    const double du2_dyr = X1*t36 + Z1*t34;
    const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
    const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
    const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
    const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
    const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
    const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*t18 - Y2*t6;
    const double du3_dy = -X2*t19 + Y2*t13;
    const double du3_dxr = X1*t39 + Y1*t27;
    const double du3_dyr = X1*t40 - Y1*t34;
    const double du3_dalpha_l = Y2*dX1_dalpha_l;
    const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
    const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
    const double du3_dalpha_r = -Y1*dX2_dalpha_r;
    const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
    const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
    const double v1 = -Y2*bz + Z2*by;
    const double dv1_dalpha_r = X2*by;
    const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
    const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
    const double v2 = X2*bz - Z2*bx;
    const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
    const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
    const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
    const double v3 = -X2*by + Y2*bx;
    const double dv3_dalpha_r = -by*dX2_dalpha_r;
    const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
    const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
    const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t43 = (1.0/sqrt(t42));
    const double t44 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t43*t44;
    const double t45 = N/t42;
    const double t46 = t45*u1;
    const double t47 = t45*u2;
    const double t48 = t45*u3;
    const double dN_dx = -du1_dx*t46 - du2_dx*t47 - du3_dx*t48;
    const double dN_dy = -du1_dy*t46 - du2_dy*t47 - du3_dy*t48;
    const double t49 = (1.0/t44);
    const double dN_dxr = -du1_dxr*t46 - du2_dxr*t47 - du3_dxr*t48 + dv1_dxr*t43*t49*v1 + dv2_dxr*t43*t49*v2 + dv3_dxr*t43*t49*v3;
    const double dN_dyr = -du1_dyr*t46 - du2_dyr*t47 - du3_dyr*t48 + dv1_dyr*t43*t49*v1 + dv2_dyr*t43*t49*v2 + dv3_dyr*t43*t49*v3;
    const double dN_dalpha_l = -du1_dalpha_l*t46 - du2_dalpha_l*t47 - du3_dalpha_l*t48;
    const double dN_domega_l = -du1_domega_l*t46 - du2_domega_l*t47 - du3_domega_l*t48;
    const double dN_dkappa_l = -du1_dkappa_l*t46 - du2_dkappa_l*t47 - du3_dkappa_l*t48;
    const double dN_dalpha_r = -du1_dalpha_r*t46 - du2_dalpha_r*t47 - du3_dalpha_r*t48 + dv1_dalpha_r*t43*t49*v1 + dv2_dalpha_r*t43*t49*v2 + dv3_dalpha_r*t43*t49*v3;
    const double dN_domega_r = -du1_domega_r*t46 - du2_domega_r*t47 - du3_domega_r*t48 + dv1_domega_r*t43*t49*v1 + dv2_domega_r*t43*t49*v2 + dv3_domega_r*t43*t49*v3;
    const double dN_dkappa_r = -du1_dkappa_r*t46 - du2_dkappa_r*t47 - du3_dkappa_r*t48 + dv1_dkappa_r*t43*t49*v1 + dv2_dkappa_r*t43*t49*v2 + dv3_dkappa_r*t43*t49*v3;
    const double t50 = t43*t49;
    const double t51 = t50*v3;
    const double t52 = t50*v2;
    const double dN_dbx = Y2*t51 - Z2*t52;
    const double dN_dby = -X2*t51 + Z2*t43*t49*v1;
    const double dN_dbz = X2*t52 - Y2*t50*v1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[39*i + 0] = -N*t6 + X1*dN_dx;
    T_D_all[39*i + 1] = N*t13 + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = N*dX1_dalpha_l + X1*dN_dalpha_l;
    T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*dN_dalpha_r;
    T_D_all[39*i + 8] = X1*dN_domega_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*t18 + Y1*dN_dx;
    T_D_all[39*i + 14] = N*t19 + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_dalpha_l;
    T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*dN_dalpha_r;
    T_D_all[39*i + 21] = Y1*dN_domega_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*t10 + Z1*dN_dx;
    T_D_all[39*i + 27] = -N*t15 + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = N*X1 + Z1*dN_dalpha_l;
    T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*dN_dalpha_r;
    T_D_all[39*i + 34] = Z1*dN_domega_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
#endif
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv1_df = -by*t38 - bz*t23;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv2_df = bx*t38 - bz*t37;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double dv3_df = bx*t23 + by*t37;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_df = -Y1*t38 + Y2*t17 - Z1*t23 + Z2*t2;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_df = X1*t38 - X2*t17 - Z1*t37 + Z2*t16;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_df = X1*t23 - X2*t2 + Y1*t37 - Y2*t16;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t43 = (1.0/sqrt(t42));
  const double t44 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t43*t44;
  const double t45 = N/t42;
  const double t46 = t45*u1;
  const double t47 = t45*u2;
  const double t48 = t45*u3;
  const double dN_dx = -du1_dx*t46 - du2_dx*t47 - du3_dx*t48;
  const double dN_dy = -du1_dy*t46 - du2_dy*t47 - du3_dy*t48;
  const double t49 = (1.0/t44);
  const double dN_dxr = -du1_dxr*t46 - du2_dxr*t47 - du3_dxr*t48 + dv1_dxr*t43*t49*v1 + dv2_dxr*t43*t49*v2 + dv3_dxr*t43*t49*v3;
  const double dN_dyr = -du1_dyr*t46 - du2_dyr*t47 - du3_dyr*t48 + dv1_dyr*t43*t49*v1 + dv2_dyr*t43*t49*v2 + dv3_dyr*t43*t49*v3;
  const double dN_df = -du1_df*t46 - du2_df*t47 - du3_df*t48 + dv1_df*t43*t49*v1 + dv2_df*t43*t49*v2 + dv3_df*t43*t49*v3;
  const double dN_dalpha_l = -du1_dalpha_l*t46 - du2_dalpha_l*t47 - du3_dalpha_l*t48;
  const double dN_domega_l = -du1_domega_l*t46 - du2_domega_l*t47 - du3_domega_l*t48;
  const double dN_dkappa_l = -du1_dkappa_l*t46 - du2_dkappa_l*t47 - du3_dkappa_l*t48;
  const double dN_dalpha_r = -du1_dalpha_r*t46 - du2_dalpha_r*t47 - du3_dalpha_r*t48 + dv1_dalpha_r*t43*t49*v1 + dv2_dalpha_r*t43*t49*v2 + dv3_dalpha_r*t43*t49*v3;
  const double dN_domega_r = -du1_domega_r*t46 - du2_domega_r*t47 - du3_domega_r*t48 + dv1_domega_r*t43*t49*v1 + dv2_domega_r*t43*t49*v2 + dv3_domega_r*t43*t49*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t46 - du2_dkappa_r*t47 - du3_dkappa_r*t48 + dv1_dkappa_r*t43*t49*v1 + dv2_dkappa_r*t43*t49*v2 + dv3_dkappa_r*t43*t49*v3;
  const double t50 = t43*t49;
  const double t51 = t50*v3;
  const double t52 = t50*v2;
  const double dN_dbx = Y2*t51 - Z2*t52;
  const double dN_dby = -X2*t51 + Z2*t43*t49*v1;
  const double dN_dbz = X2*t52 - Y2*t50*v1;
  if (res[0]) {
    res[0][0] = -N*t6 + X1*dN_dx;
    res[0][1] = N*t18 + Y1*dN_dx;
    res[0][2] = N*t10 + Z1*dN_dx;
    res[0][3] = N*t13 + X1*dN_dy;
    res[0][4] = N*t19 + Y1*dN_dy;
    res[0][5] = -N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t16 + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = N*dX1_dalpha_l + X1*dN_dalpha_l;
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
    res[3][0] = X1*dN_dalpha_r;
    res[3][1] = Y1*dN_dalpha_r;
    res[3][2] = Z1*dN_dalpha_r;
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
 * Operations: 68 add/sub, 153 mul, 3 div, 2 sqrt, 12 sin/cos/atan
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t19 = (1.0/sqrt(t18));
  const double t20 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t19*t20;
  const double t21 = N/t18;
  const double t22 = t21*u1;
  const double t23 = t21*u2;
  const double t24 = t21*u3;
  const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
  const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
  const double t25 = (1.0/t20);
  const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
  const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
  /* outputs */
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
}

void phototri_model_point_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -f_*t3;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -f_*t12;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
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
      const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t18;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*c1_l + Z2*b1_l;
      const double du1_dy = -Y2*c2_l + Z2*b2_l;
      const double du1_dxr = Y1*c1_r - Z1*b1_r;
      const double du1_dyr = Y1*c2_r - Z1*b2_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*c1_l - Z2*a1_l;
      const double du2_dy = X2*c2_l - Z2*a2_l;
      const double du2_dxr = -X1*c1_r + Z1*a1_r;
      const double du2_dyr = -X1*c2_r + Z1*a2_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*b1_l + Y2*a1_l;
      const double du3_dy = -X2*b2_l + Y2*a2_l;
      const double du3_dxr = X1*b1_r - Y1*a1_r;
      const double du3_dyr = X1*b2_r - Y1*a2_r;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t19 = (1.0/root0_j);
      const double t20 = root1_j;
      const double N = t19*t20;
      const double t21 = N/t18;
      const double t22 = t21*u1;
      const double t23 = t21*u2;
      const double t24 = t21*u3;
      const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
      const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
      const double t25 = (1.0/t20);
      const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
      const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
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
#else
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t18 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t19 = (1.0/sqrt(t18));
    const double t20 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t19*t20;
    const double t21 = N/t18;
    const double t22 = t21*u1;
    const double t23 = t21*u2;
    const double t24 = t21*u3;
    const double dN_dx = -du1_dx*t22 - du2_dx*t23 - du3_dx*t24;
    const double dN_dy = -du1_dy*t22 - du2_dy*t23 - du3_dy*t24;
    const double t25 = (1.0/t20);
    const double dN_dxr = -du1_dxr*t22 - du2_dxr*t23 - du3_dxr*t24 + dv1_dxr*t19*t25*v1 + dv2_dxr*t19*t25*v2 + dv3_dxr*t19*t25*v3;
    const double dN_dyr = -du1_dyr*t22 - du2_dyr*t23 - du3_dyr*t24 + dv1_dyr*t19*t25*v1 + dv2_dyr*t19*t25*v2 + dv3_dyr*t19*t25*v3;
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
#endif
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv1_df = -by*t35 + bz*t34;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv2_df = bx*t35 - bz*t21;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double dv3_df = -bx*t34 + by*t21;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_df = -Y1*t35 + Y2*t17 + Z1*t34 - Z2*t16;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_df = X1*t35 - X2*t17 - Z1*t21 + Z2*t3;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_df = -X1*t34 + X2*t16 + Y1*t21 - Y2*t3;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t37 = (1.0/sqrt(t36));
  const double t38 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t37*t38;
  const double t39 = N/t36;
  const double t40 = t39*u1;
  const double t41 = t39*u2;
  const double t42 = t39*u3;
  const double dN_dx = -du1_dx*t40 - du2_dx*t41 - du3_dx*t42;
  const double dN_dy = -du1_dy*t40 - du2_dy*t41 - du3_dy*t42;
  const double t43 = (1.0/t38);
  const double dN_dxr = -du1_dxr*t40 - du2_dxr*t41 - du3_dxr*t42 + dv1_dxr*t37*t43*v1 + dv2_dxr*t37*t43*v2 + dv3_dxr*t37*t43*v3;
  const double dN_dyr = -du1_dyr*t40 - du2_dyr*t41 - du3_dyr*t42 + dv1_dyr*t37*t43*v1 + dv2_dyr*t37*t43*v2 + dv3_dyr*t37*t43*v3;
  const double dN_df = -du1_df*t40 - du2_df*t41 - du3_df*t42 + dv1_df*t37*t43*v1 + dv2_df*t37*t43*v2 + dv3_df*t37*t43*v3;
  const double dN_domega_l = -du1_domega_l*t40 - du2_domega_l*t41 - du3_domega_l*t42;
  const double dN_dphi_l = -du1_dphi_l*t40 - du2_dphi_l*t41 - du3_dphi_l*t42;
  const double dN_dkappa_l = -du1_dkappa_l*t40 - du2_dkappa_l*t41 - du3_dkappa_l*t42;
  const double dN_domega_r = -du1_domega_r*t40 - du2_domega_r*t41 - du3_domega_r*t42 + dv1_domega_r*t37*t43*v1 + dv2_domega_r*t37*t43*v2 + dv3_domega_r*t37*t43*v3;
  const double dN_dphi_r = -du1_dphi_r*t40 - du2_dphi_r*t41 - du3_dphi_r*t42 + dv1_dphi_r*t37*t43*v1 + dv2_dphi_r*t37*t43*v2 + dv3_dphi_r*t37*t43*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t40 - du2_dkappa_r*t41 - du3_dkappa_r*t42 + dv1_dkappa_r*t37*t43*v1 + dv2_dkappa_r*t37*t43*v2 + dv3_dkappa_r*t37*t43*v3;
  const double t44 = t37*t43;
  const double t45 = t44*v3;
  const double t46 = t44*v2;
  const double dN_dbx = Y2*t45 - Z2*t46;
  const double dN_dby = -X2*t45 + Z2*t37*t43*v1;
  const double dN_dbz = X2*t46 - Y2*t44*v1;
  if (res[0]) {
    res[0][0] = N*t2 + X1*dN_dx;
    res[0][1] = N*t11 + Y1*dN_dx;
    res[0][2] = N*t12 + Z1*dN_dx;
    res[0][3] = -N*t6 + X1*dN_dy;
    res[0][4] = N*t14 + Y1*dN_dy;
    res[0][5] = N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*t16 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*dN_domega_r;
    res[3][1] = Y1*dN_domega_r;
    res[3][2] = Z1*dN_domega_r;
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
 * Operations: 143 add/sub, 345 mul, 3 div, 2 sqrt, 12 sin/cos/atan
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t37 = (1.0/sqrt(t36));
  const double t38 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t37*t38;
  const double t39 = N/t36;
  const double t40 = t39*u1;
  const double t41 = t39*u2;
  const double t42 = t39*u3;
  const double dN_dx = -du1_dx*t40 - du2_dx*t41 - du3_dx*t42;
  const double dN_dy = -du1_dy*t40 - du2_dy*t41 - du3_dy*t42;
  const double t43 = (1.0/t38);
  const double dN_dxr = -du1_dxr*t40 - du2_dxr*t41 - du3_dxr*t42 + dv1_dxr*t37*t43*v1 + dv2_dxr*t37*t43*v2 + dv3_dxr*t37*t43*v3;
  const double dN_dyr = -du1_dyr*t40 - du2_dyr*t41 - du3_dyr*t42 + dv1_dyr*t37*t43*v1 + dv2_dyr*t37*t43*v2 + dv3_dyr*t37*t43*v3;
  const double dN_domega_l = -du1_domega_l*t40 - du2_domega_l*t41 - du3_domega_l*t42;
  const double dN_dphi_l = -du1_dphi_l*t40 - du2_dphi_l*t41 - du3_dphi_l*t42;
  const double dN_dkappa_l = -du1_dkappa_l*t40 - du2_dkappa_l*t41 - du3_dkappa_l*t42;
  const double dN_domega_r = -du1_domega_r*t40 - du2_domega_r*t41 - du3_domega_r*t42 + dv1_domega_r*t37*t43*v1 + dv2_domega_r*t37*t43*v2 + dv3_domega_r*t37*t43*v3;
  const double dN_dphi_r = -du1_dphi_r*t40 - du2_dphi_r*t41 - du3_dphi_r*t42 + dv1_dphi_r*t37*t43*v1 + dv2_dphi_r*t37*t43*v2 + dv3_dphi_r*t37*t43*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t40 - du2_dkappa_r*t41 - du3_dkappa_r*t42 + dv1_dkappa_r*t37*t43*v1 + dv2_dkappa_r*t37*t43*v2 + dv3_dkappa_r*t37*t43*v3;
  const double t44 = t37*t43;
  const double t45 = t44*v3;
  const double t46 = t44*v2;
  const double dN_dbx = Y2*t45 - Z2*t46;
  const double dN_dby = -X2*t45 + Z2*t37*t43*v1;
  const double dN_dbz = X2*t46 - Y2*t44*v1;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*t2 + X1*dN_dx;
  T_D_all[1] = -N*t6 + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_domega_l;
  T_D_all[5] = N*dX1_dphi_l + X1*dN_dphi_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*dN_domega_r;
  T_D_all[8] = X1*dN_dphi_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*t11 + Y1*dN_dx;
  T_D_all[14] = N*t14 + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[18] = N*dY1_dphi_l + Y1*dN_dphi_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*dN_domega_r;
  T_D_all[21] = Y1*dN_dphi_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*t12 + Z1*dN_dx;
  T_D_all[27] = N*t15 + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = N*Y1 + Z1*dN_domega_l;
  T_D_all[31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*dN_domega_r;
  T_D_all[34] = Z1*dN_dphi_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
}

void phototri_model_point_full_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double h0 = -f_*t3;
  const double h1 = -f_*t1;
  const double h2 = -f_*t16;
  const double h3 = f_*t17;
  const double h4 = -db3_l_dphi_l*f_;
  const double h5 = -f_*t17;
  const double h6 = -dc3_l_dphi_l*f_;
  const double h7 = -f_*t21;
  const double h8 = -f_*t19;
  const double h9 = -f_*t34;
  const double h10 = f_*t35;
  const double h11 = -db3_r_dphi_r*f_;
  const double h12 = -f_*t35;
  const double h13 = -dc3_r_dphi_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double X1 = h0 + t2*x - t6*y;
      const double Y1 = h2 + t11*x + t14*y;
      const double Z1 = h5 + t12*x + t15*y;
      const double X2 = h7 + t20*xr - t24*yr;
      const double Y2 = h9 + t29*xr + t32*yr;
      const double Z2 = h12 + t30*xr + t33*yr;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double u2 = -X1*Z2 + X2*Z1;
      const double u3 = X1*Y2 - X2*Y1;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t36;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = h0 + t2*x - t6*y;
      const double dX1_dphi_l = h1 - t4*x + t8*y;
      const double dX1_dkappa_l = -t2*y - t6*x;
      const double Y1 = h2 + t11*x + t14*y;
      const double dY1_domega_l = h3 - t12*x - t15*y;
      const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y + h4;
      const double dY1_dkappa_l = -t11*y + t14*x;
      const double Z1 = h5 + t12*x + t15*y;
      const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y + h6;
      const double dZ1_dkappa_l = -t12*y + t15*x;
      const double X2 = h7 + t20*xr - t24*yr;
      const double dX2_dphi_r = h8 - t22*xr + t26*yr;
      const double dX2_dkappa_r = -t20*yr - t24*xr;
      const double Y2 = h9 + t29*xr + t32*yr;
      const double dY2_domega_r = h10 - t30*xr - t33*yr;
      const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h11;
      const double dY2_dkappa_r = -t29*yr + t32*xr;
      const double Z2 = h12 + t30*xr + t33*yr;
      const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h13;
      const double dZ2_dkappa_r = -t30*yr + t33*xr;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*t12 + Z2*t11;
      const double du1_dy = -Y2*t15 + Z2*t14;
      const double du1_dxr = Y1*t30 - Z1*t29;
      const double du1_dyr = Y1*t33 - Z1*t32;
      const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
      const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
      const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
      const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
      const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
      const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*t12 - Z2*t2;
      const double du2_dy = X2*t15 + Z2*t6;
      const double du2_dxr = -X1*t30 + Z1*t20;
      const double du2_dyr = -X1*t33 - Z1*t24;
      const double du2_domega_l = X2*Y1;
      const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
      const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
      const double du2_domega_r = -X1*Y2;
      const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
      const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*t11 + Y2*t2;
      const double du3_dy = -X2*t14 - Y2*t6;
      const double du3_dxr = X1*t29 - Y1*t20;
      const double du3_dyr = X1*t32 + Y1*t24;
      const double du3_domega_l = -X2*dY1_domega_l;
      const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
      const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
      const double du3_domega_r = X1*dY2_domega_r;
      const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
      const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
      const double v1 = -Y2*bz + Z2*by;
      const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
      const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
      const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
      const double v2 = X2*bz - Z2*bx;
      const double dv2_domega_r = -Y2*bx;
      const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
      const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
      const double v3 = -X2*by + Y2*bx;
      const double dv3_domega_r = bx*dY2_domega_r;
      const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
      const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
      const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t37 = (1.0/root0_j);
      const double t38 = root1_j;
      const double N = t37*t38;
      const double t39 = N/t36;
      const double t40 = t39*u1;
      const double t41 = t39*u2;
      const double t42 = t39*u3;
      const double dN_dx = -du1_dx*t40 - du2_dx*t41 - du3_dx*t42;
      const double dN_dy = -du1_dy*t40 - du2_dy*t41 - du3_dy*t42;
      const double t43 = (1.0/t38);
      const double dN_dxr = -du1_dxr*t40 - du2_dxr*t41 - du3_dxr*t42 + dv1_dxr*t37*t43*v1 + dv2_dxr*t37*t43*v2 + dv3_dxr*t37*t43*v3;
      const double dN_dyr = -du1_dyr*t40 - du2_dyr*t41 - du3_dyr*t42 + dv1_dyr*t37*t43*v1 + dv2_dyr*t37*t43*v2 + dv3_dyr*t37*t43*v3;
      const double dN_domega_l = -du1_domega_l*t40 - du2_domega_l*t41 - du3_domega_l*t42;
      const double dN_dphi_l = -du1_dphi_l*t40 - du2_dphi_l*t41 - du3_dphi_l*t42;
      const double dN_dkappa_l = -du1_dkappa_l*t40 - du2_dkappa_l*t41 - du3_dkappa_l*t42;
      const double dN_domega_r = -du1_domega_r*t40 - du2_domega_r*t41 - du3_domega_r*t42 + dv1_domega_r*t37*t43*v1 + dv2_domega_r*t37*t43*v2 + dv3_domega_r*t37*t43*v3;
      const double dN_dphi_r = -du1_dphi_r*t40 - du2_dphi_r*t41 - du3_dphi_r*t42 + dv1_dphi_r*t37*t43*v1 + dv2_dphi_r*t37*t43*v2 + dv3_dphi_r*t37*t43*v3;
      const double dN_dkappa_r = -du1_dkappa_r*t40 - du2_dkappa_r*t41 - du3_dkappa_r*t42 + dv1_dkappa_r*t37*t43*v1 + dv2_dkappa_r*t37*t43*v2 + dv3_dkappa_r*t37*t43*v3;
      const double t44 = t37*t43;
      const double t45 = t44*v3;
      const double t46 = t44*v2;
      const double dN_dbx = Y2*t45 - Z2*t46;
      const double dN_dby = -X2*t45 + Z2*t37*t43*v1;
      const double dN_dbz = X2*t46 - Y2*t44*v1;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_all[39*i + 0] = N*t2 + X1*dN_dx;
      T_D_all[39*i + 1] = -N*t6 + X1*dN_dy;
      T_D_all[39*i + 2] = X1*dN_dxr;
      T_D_all[39*i + 3] = X1*dN_dyr;
      T_D_all[39*i + 4] = X1*dN_domega_l;
      T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
      T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
      T_D_all[39*i + 7] = X1*dN_domega_r;
      T_D_all[39*i + 8] = X1*dN_dphi_r;
      T_D_all[39*i + 9] = X1*dN_dkappa_r;
      T_D_all[39*i + 10] = X1*dN_dbx;
      T_D_all[39*i + 11] = X1*dN_dby;
      T_D_all[39*i + 12] = X1*dN_dbz;
      T_D_all[39*i + 13] = N*t11 + Y1*dN_dx;
      T_D_all[39*i + 14] = N*t14 + Y1*dN_dy;
      T_D_all[39*i + 15] = Y1*dN_dxr;
      T_D_all[39*i + 16] = Y1*dN_dyr;
      T_D_all[39*i + 17] = N*dY1_domega_l + Y1*dN_domega_l;
      T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
      T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
      T_D_all[39*i + 20] = Y1*dN_domega_r;
      T_D_all[39*i + 21] = Y1*dN_dphi_r;
      T_D_all[39*i + 22] = Y1*dN_dkappa_r;
      T_D_all[39*i + 23] = Y1*dN_dbx;
      T_D_all[39*i + 24] = Y1*dN_dby;
      T_D_all[39*i + 25] = Y1*dN_dbz;
      T_D_all[39*i + 26] = N*t12 + Z1*dN_dx;
      T_D_all[39*i + 27] = N*t15 + Z1*dN_dy;
      T_D_all[39*i + 28] = Z1*dN_dxr;
      T_D_all[39*i + 29] = Z1*dN_dyr;
      T_D_all[39*i + 30] = N*Y1 + Z1*dN_domega_l;
      T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
      T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
      T_D_all[39*i + 33] = Z1*dN_domega_r;
      T_D_all[39*i + 34] = Z1*dN_dphi_r;
      T_D_all[39*i + 35] = Z1*dN_dkappa_r;
      T_D_all[39*i + 36] = Z1*dN_dbx;
      T_D_all[39*i + 37] = Z1*dN_dby;
      T_D_all[39*i + 38] = Z1*dN_dbz;
    }
  }
#else
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = h0 + t2*x - t6*y;
    const double dX1_dphi_l = h1 - t4*x + t8*y;
    const double dX1_dkappa_l = -t2*y - t6*x;
    const double Y1 = h2 + t11*x + t14*y;
    const double dY1_domega_l = h3 - t12*x - t15*y;
    const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y + h4;
    const double dY1_dkappa_l = -t11*y + t14*x;
    const double Z1 = h5 + t12*x + t15*y;
    const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y + h6;
    const double dZ1_dkappa_l = -t12*y + t15*x;
    const double X2 = h7 + t20*xr - t24*yr;
    const double dX2_dphi_r = h8 - t22*xr + t26*yr;
    const double dX2_dkappa_r = -t20*yr - t24*xr;
    const double Y2 = h9 + t29*xr + t32*yr;
    const double dY2_domega_r = h10 - t30*xr - t33*yr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h11;
    const double dY2_dkappa_r = -t29*yr + t32*xr;
    const double Z2 = h12 + t30*xr + t33*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h13;
    const double dZ2_dkappa_r = -t30*yr + t33*xr;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double du1_dx = -Y2*t12 + Z2*t11;
    const double du1_dy = -Y2*t15 + Z2*t14;
    const double du1_dxr = Y1*t30 - Z1*t29;
    const double du1_dyr = Y1*t33 - Z1*t32;
    const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
    const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
    const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
    const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
    const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
    const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*t12 - Z2*t2;
    const double du2_dy = X2*t15 + Z2*t6;
    const double du2_dxr = -X1*t30 + Z1*t20;
    const double du2_dyr = -X1*t33 - Z1*t24;
    const double du2_domega_l = X2*Y1;
    const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
    const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
    const double du2_domega_r = -X1*Y2;
    const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
    const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*t11 + Y2*t2;
    const double du3_dy = -X2*t14 - Y2*t6;
    const double du3_dxr = X1*t29 - Y1*t20;
    const double du3_dyr = X1*t32 + Y1*t24;
    const double du3_domega_l = -X2*dY1_domega_l;
    const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
    const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
    const double du3_domega_r = X1*dY2_domega_r;
    const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
    const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
    const double v1 = -Y2*bz + Z2*by;
    const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
    const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
    const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
    const double v2 = X2*bz - Z2*bx;
    const double dv2_domega_r = -Y2*bx;
    const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
    const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
    const double v3 = -X2*by + Y2*bx;
    const double dv3_domega_r = bx*dY2_domega_r;
    const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
    const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
    const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t37 = (1.0/sqrt(t36));
    const double t38 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t37*t38;
    const double t39 = N/t36;
    const double t40 = t39*u1;
    const double t41 = t39*u2;
    const double t42 = t39*u3;
    const double dN_dx = -du1_dx*t40 - du2_dx*t41 - du3_dx*t42;
    const double dN_dy = -du1_dy*t40 - du2_dy*t41 - du3_dy*t42;
    const double t43 = (1.0/t38);
    const double dN_dxr = -du1_dxr*t40 - du2_dxr*t41 - du3_dxr*t42 + dv1_dxr*t37*t43*v1 + dv2_dxr*t37*t43*v2 + dv3_dxr*t37*t43*v3;
    const double dN_dyr = -du1_dyr*t40 - du2_dyr*t41 - du3_dyr*t42 + dv1_dyr*t37*t43*v1 + dv2_dyr*t37*t43*v2 + dv3_dyr*t37*t43*v3;
    const double dN_domega_l = -du1_domega_l*t40 - du2_domega_l*t41 - du3_domega_l*t42;
    const double dN_dphi_l = -du1_dphi_l*t40 - du2_dphi_l*t41 - du3_dphi_l*t42;
    const double dN_dkappa_l = -du1_dkappa_l*t40 - du2_dkappa_l*t41 - du3_dkappa_l*t42;
    const double dN_domega_r = -du1_domega_r*t40 - du2_domega_r*t41 - du3_domega_r*t42 + dv1_domega_r*t37*t43*v1 + dv2_domega_r*t37*t43*v2 + dv3_domega_r*t37*t43*v3;
    const double dN_dphi_r = -du1_dphi_r*t40 - du2_dphi_r*t41 - du3_dphi_r*t42 + dv1_dphi_r*t37*t43*v1 + dv2_dphi_r*t37*t43*v2 + dv3_dphi_r*t37*t43*v3;
    const double dN_dkappa_r = -du1_dkappa_r*t40 - du2_dkappa_r*t41 - du3_dkappa_r*t42 + dv1_dkappa_r*t37*t43*v1 + dv2_dkappa_r*t37*t43*v2 + dv3_dkappa_r*t37*t43*v3;
    const double t44 = t37*t43;
    const double t45 = t44*v3;
    const double t46 = t44*v2;
    const double dN_dbx = Y2*t45 - Z2*t46;
    const double dN_dby = -X2*t45 + Z2*t37*t43*v1;
    const double dN_dbz = X2*t46 - Y2*t44*v1;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[39*i + 0] = N*t2 + X1*dN_dx;
    T_D_all[39*i + 1] = -N*t6 + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_domega_l;
    T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*dN_domega_r;
    T_D_all[39*i + 8] = X1*dN_dphi_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*t11 + Y1*dN_dx;
    T_D_all[39*i + 14] = N*t14 + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*dN_domega_r;
    T_D_all[39*i + 21] = Y1*dN_dphi_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*t12 + Z1*dN_dx;
    T_D_all[39*i + 27] = N*t15 + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = N*Y1 + Z1*dN_domega_l;
    T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*dN_domega_r;
    T_D_all[39*i + 34] = Z1*dN_dphi_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
  }
#endif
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv1_df = -by*t35 + bz*t34;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv2_df = bx*t35 - bz*t21;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double dv3_df = -bx*t34 + by*t21;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_df = -Y1*t35 + Y2*t17 + Z1*t34 - Z2*t16;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_df = X1*t35 - X2*t17 - Z1*t21 + Z2*t3;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_df = -X1*t34 + X2*t16 + Y1*t21 - Y2*t3;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t37 = (1.0/sqrt(t36));
  const double t38 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t37*t38;
  const double t39 = N/t36;
  const double t40 = t39*u1;
  const double t41 = t39*u2;
  const double t42 = t39*u3;
  const double dN_dx = -du1_dx*t40 - du2_dx*t41 - du3_dx*t42;
  const double dN_dy = -du1_dy*t40 - du2_dy*t41 - du3_dy*t42;
  const double t43 = (1.0/t38);
  const double dN_dxr = -du1_dxr*t40 - du2_dxr*t41 - du3_dxr*t42 + dv1_dxr*t37*t43*v1 + dv2_dxr*t37*t43*v2 + dv3_dxr*t37*t43*v3;
  const double dN_dyr = -du1_dyr*t40 - du2_dyr*t41 - du3_dyr*t42 + dv1_dyr*t37*t43*v1 + dv2_dyr*t37*t43*v2 + dv3_dyr*t37*t43*v3;
  const double dN_df = -du1_df*t40 - du2_df*t41 - du3_df*t42 + dv1_df*t37*t43*v1 + dv2_df*t37*t43*v2 + dv3_df*t37*t43*v3;
  const double dN_domega_l = -du1_domega_l*t40 - du2_domega_l*t41 - du3_domega_l*t42;
  const double dN_dphi_l = -du1_dphi_l*t40 - du2_dphi_l*t41 - du3_dphi_l*t42;
  const double dN_dkappa_l = -du1_dkappa_l*t40 - du2_dkappa_l*t41 - du3_dkappa_l*t42;
  const double dN_domega_r = -du1_domega_r*t40 - du2_domega_r*t41 - du3_domega_r*t42 + dv1_domega_r*t37*t43*v1 + dv2_domega_r*t37*t43*v2 + dv3_domega_r*t37*t43*v3;
  const double dN_dphi_r = -du1_dphi_r*t40 - du2_dphi_r*t41 - du3_dphi_r*t42 + dv1_dphi_r*t37*t43*v1 + dv2_dphi_r*t37*t43*v2 + dv3_dphi_r*t37*t43*v3;
  const double dN_dkappa_r = -du1_dkappa_r*t40 - du2_dkappa_r*t41 - du3_dkappa_r*t42 + dv1_dkappa_r*t37*t43*v1 + dv2_dkappa_r*t37*t43*v2 + dv3_dkappa_r*t37*t43*v3;
  const double t44 = t37*t43;
  const double t45 = t44*v3;
  const double t46 = t44*v2;
  const double dN_dbx = Y2*t45 - Z2*t46;
  const double dN_dby = -X2*t45 + Z2*t37*t43*v1;
  const double dN_dbz = X2*t46 - Y2*t44*v1;
  if (res[0]) {
    res[0][0] = N*t2 + X1*dN_dx;
    res[0][1] = N*t11 + Y1*dN_dx;
    res[0][2] = N*t12 + Z1*dN_dx;
    res[0][3] = -N*t6 + X1*dN_dy;
    res[0][4] = N*t14 + Y1*dN_dy;
    res[0][5] = N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*t16 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*dN_domega_r;
    res[3][1] = Y1*dN_domega_r;
    res[3][2] = Z1*dN_domega_r;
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
 * Operations: 60 add/sub, 127 mul, 3 div, 2 sqrt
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t0 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t1 = (1.0/sqrt(t0));
  const double t2 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t1*t2;
  const double t3 = N/t0;
  const double t4 = t3*u1;
  const double t5 = t3*u2;
  const double t6 = t3*u3;
  const double dN_dx = -du1_dx*t4 - du2_dx*t5 - du3_dx*t6;
  const double dN_dy = -du1_dy*t4 - du2_dy*t5 - du3_dy*t6;
  const double t7 = (1.0/t2);
  const double dN_dxr = -du1_dxr*t4 - du2_dxr*t5 - du3_dxr*t6 + dv1_dxr*t1*t7*v1 + dv2_dxr*t1*t7*v2 + dv3_dxr*t1*t7*v3;
  const double dN_dyr = -du1_dyr*t4 - du2_dyr*t5 - du3_dyr*t6 + dv1_dyr*t1*t7*v1 + dv2_dyr*t1*t7*v2 + dv3_dyr*t1*t7*v3;
  /* outputs */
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
}

void phototri_model_point_rot_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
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
      const double t0 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t0;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*c1_l + Z2*b1_l;
      const double du1_dy = -Y2*c2_l + Z2*b2_l;
      const double du1_dxr = Y1*c1_r - Z1*b1_r;
      const double du1_dyr = Y1*c2_r - Z1*b2_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*c1_l - Z2*a1_l;
      const double du2_dy = X2*c2_l - Z2*a2_l;
      const double du2_dxr = -X1*c1_r + Z1*a1_r;
      const double du2_dyr = -X1*c2_r + Z1*a2_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*b1_l + Y2*a1_l;
      const double du3_dy = -X2*b2_l + Y2*a2_l;
      const double du3_dxr = X1*b1_r - Y1*a1_r;
      const double du3_dyr = X1*b2_r - Y1*a2_r;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t0 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t1 = (1.0/root0_j);
      const double t2 = root1_j;
      const double N = t1*t2;
      const double t3 = N/t0;
      const double t4 = t3*u1;
      const double t5 = t3*u2;
      const double t6 = t3*u3;
      const double dN_dx = -du1_dx*t4 - du2_dx*t5 - du3_dx*t6;
      const double dN_dy = -du1_dy*t4 - du2_dy*t5 - du3_dy*t6;
      const double t7 = (1.0/t2);
      const double dN_dxr = -du1_dxr*t4 - du2_dxr*t5 - du3_dxr*t6 + dv1_dxr*t1*t7*v1 + dv2_dxr*t1*t7*v2 + dv3_dxr*t1*t7*v3;
      const double dN_dyr = -du1_dyr*t4 - du2_dyr*t5 - du3_dyr*t6 + dv1_dyr*t1*t7*v1 + dv2_dyr*t1*t7*v2 + dv3_dyr*t1*t7*v3;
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
#else
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t0 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t1 = (1.0/sqrt(t0));
    const double t2 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t1*t2;
    const double t3 = N/t0;
    const double t4 = t3*u1;
    const double t5 = t3*u2;
    const double t6 = t3*u3;
    const double dN_dx = -du1_dx*t4 - du2_dx*t5 - du3_dx*t6;
    const double dN_dy = -du1_dy*t4 - du2_dy*t5 - du3_dy*t6;
    const double t7 = (1.0/t2);
    const double dN_dxr = -du1_dxr*t4 - du2_dxr*t5 - du3_dxr*t6 + dv1_dxr*t1*t7*v1 + dv2_dxr*t1*t7*v2 + dv3_dxr*t1*t7*v3;
    const double dN_dyr = -du1_dyr*t4 - du2_dyr*t5 - du3_dyr*t6 + dv1_dyr*t1*t7*v1 + dv2_dyr*t1*t7*v2 + dv3_dyr*t1*t7*v3;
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
#endif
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv1_df = b3_r*bz - by*c3_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv2_df = -a3_r*bz + bx*c3_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double dv3_df = a3_r*by - b3_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double du1_df = -Y1*c3_r + Y2*c3_l + Z1*b3_r - Z2*b3_l;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double du2_df = X1*c3_r - X2*c3_l - Z1*a3_r + Z2*a3_l;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double du3_df = -X1*b3_r + X2*b3_l + Y1*a3_r - Y2*a3_l;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t28 = (1.0/sqrt(t27));
  const double t29 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t28*t29;
  const double t30 = N/t27;
  const double t31 = t30*u1;
  const double t32 = t30*u2;
  const double t33 = t30*u3;
  const double dN_dx = -du1_dx*t31 - du2_dx*t32 - du3_dx*t33;
  const double dN_dy = -du1_dy*t31 - du2_dy*t32 - du3_dy*t33;
  const double t34 = (1.0/t29);
  const double dN_dxr = -du1_dxr*t31 - du2_dxr*t32 - du3_dxr*t33 + dv1_dxr*t28*t34*v1 + dv2_dxr*t28*t34*v2 + dv3_dxr*t28*t34*v3;
  const double dN_dyr = -du1_dyr*t31 - du2_dyr*t32 - du3_dyr*t33 + dv1_dyr*t28*t34*v1 + dv2_dyr*t28*t34*v2 + dv3_dyr*t28*t34*v3;
  const double dN_df = -du1_df*t31 - du2_df*t32 - du3_df*t33 + dv1_df*t28*t34*v1 + dv2_df*t28*t34*v2 + dv3_df*t28*t34*v3;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = t0*t32 - t3*t33;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = t1*t32 - t33*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = -t2*t32 + t33*t5;
  const double t12 = X2*x;
  const double dN_db1_l = -t0*t31 + t12*t33;
  const double t13 = X2*y;
  const double dN_db2_l = -t1*t31 + t13*t33;
  const double t14 = X2*f_;
  const double dN_db3_l = -t14*t33 + t2*t31;
  const double dN_dc1_l = -t12*t32 + t3*t31;
  const double dN_dc2_l = -t13*t32 + t31*t4;
  const double dN_dc3_l = t14*t32 - t31*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t28*t34*v2 - t21*t28*t34*v3 - t32*t6 + t33*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = t10*t33 + t19*t28*t34*v2 - t22*t28*t34*v3 - t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = -t11*t33 - t20*t28*t34*v2 + t23*t28*t34*v3 + t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = -t15*t33 - t18*t28*t34*v1 + t24*t28*t34*v3 + t31*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = -t16*t33 - t19*t28*t34*v1 + t25*t28*t34*v3 + t31*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = t17*t33 + t20*t28*t34*v1 - t26*t28*t34*v3 - t31*t8;
  const double dN_dc1_r = t15*t32 + t21*t28*t34*v1 - t24*t28*t34*v2 - t31*t9;
  const double dN_dc2_r = -t10*t31 + t16*t32 + t22*t28*t34*v1 - t25*t28*t34*v2;
  const double dN_dc3_r = t11*t31 - t17*t32 - t23*t28*t34*v1 + t26*t28*t34*v2;
  const double t35 = t28*t34;
  const double t36 = t35*v3;
  const double t37 = t35*v2;
  const double dN_dbx = Y2*t36 - Z2*t37;
  const double dN_dby = -X2*t36 + Z2*t28*t34*v1;
  const double dN_dbz = X2*t37 - Y2*t35*v1;
  const double t38 = N*x;
  const double t39 = N*y;
  const double t40 = N*f_;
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
    res[2][0] = X1*dN_da1_l + t38;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t39;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t40;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t38;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t39;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t40;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t38;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t39;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t40;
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
 * Operations: 108 add/sub, 322 mul, 3 div, 2 sqrt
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t28 = (1.0/sqrt(t27));
  const double t29 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t28*t29;
  const double t30 = N/t27;
  const double t31 = t30*u1;
  const double t32 = t30*u2;
  const double t33 = t30*u3;
  const double dN_dx = -du1_dx*t31 - du2_dx*t32 - du3_dx*t33;
  const double dN_dy = -du1_dy*t31 - du2_dy*t32 - du3_dy*t33;
  const double t34 = (1.0/t29);
  const double dN_dxr = -du1_dxr*t31 - du2_dxr*t32 - du3_dxr*t33 + dv1_dxr*t28*t34*v1 + dv2_dxr*t28*t34*v2 + dv3_dxr*t28*t34*v3;
  const double dN_dyr = -du1_dyr*t31 - du2_dyr*t32 - du3_dyr*t33 + dv1_dyr*t28*t34*v1 + dv2_dyr*t28*t34*v2 + dv3_dyr*t28*t34*v3;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = t0*t32 - t3*t33;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = t1*t32 - t33*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = -t2*t32 + t33*t5;
  const double t12 = X2*x;
  const double dN_db1_l = -t0*t31 + t12*t33;
  const double t13 = X2*y;
  const double dN_db2_l = -t1*t31 + t13*t33;
  const double t14 = X2*f_;
  const double dN_db3_l = -t14*t33 + t2*t31;
  const double dN_dc1_l = -t12*t32 + t3*t31;
  const double dN_dc2_l = -t13*t32 + t31*t4;
  const double dN_dc3_l = t14*t32 - t31*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t28*t34*v2 - t21*t28*t34*v3 - t32*t6 + t33*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = t10*t33 + t19*t28*t34*v2 - t22*t28*t34*v3 - t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = -t11*t33 - t20*t28*t34*v2 + t23*t28*t34*v3 + t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = -t15*t33 - t18*t28*t34*v1 + t24*t28*t34*v3 + t31*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = -t16*t33 - t19*t28*t34*v1 + t25*t28*t34*v3 + t31*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = t17*t33 + t20*t28*t34*v1 - t26*t28*t34*v3 - t31*t8;
  const double dN_dc1_r = t15*t32 + t21*t28*t34*v1 - t24*t28*t34*v2 - t31*t9;
  const double dN_dc2_r = -t10*t31 + t16*t32 + t22*t28*t34*v1 - t25*t28*t34*v2;
  const double dN_dc3_r = t11*t31 - t17*t32 - t23*t28*t34*v1 + t26*t28*t34*v2;
  const double t35 = t28*t34;
  const double t36 = t35*v3;
  const double t37 = t35*v2;
  const double dN_dbx = Y2*t36 - Z2*t37;
  const double dN_dby = -X2*t36 + Z2*t28*t34*v1;
  const double dN_dbz = X2*t37 - Y2*t35*v1;
  const double t38 = N*x;
  const double t39 = N*y;
  const double t40 = N*f_;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_da1_l + t38;
  T_D_all[5] = X1*dN_da2_l + t39;
  T_D_all[6] = X1*dN_da3_l - t40;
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
  T_D_all[32] = Y1*dN_db1_l + t38;
  T_D_all[33] = Y1*dN_db2_l + t39;
  T_D_all[34] = Y1*dN_db3_l - t40;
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
  T_D_all[60] = Z1*dN_dc1_l + t38;
  T_D_all[61] = Z1*dN_dc2_l + t39;
  T_D_all[62] = Z1*dN_dc3_l - t40;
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
}

void phototri_model_point_rot_full_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
#if defined(__AVX__)
  /* Where the target has wide vectors: in chunks, the square roots in a pass of their own,
   * so that the compiler can vectorise the other two passes (sqrt's errno path is a
   * library call, and a loop with a call is not vectorised). The same expressions as the
   * plain loop below: bit-identical results. */
  size_t i0, j, m;
  double root0[PHOTOTRI_CHUNK];
  double root1[PHOTOTRI_CHUNK];
  for (i0 = 0; i0 < n; i0 += m) {
    m = n - i0 < PHOTOTRI_CHUNK ? n - i0 : PHOTOTRI_CHUNK;
    for (j = 0; j < m; ++j) {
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
      const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
      root0[j] = t27;
      root1[j] = (v1*v1) + (v2*v2) + (v3*v3);
    }
    for (j = 0; j < m; ++j) {
      root0[j] = sqrt(root0[j]);
      root1[j] = sqrt(root1[j]);
    }
    for (j = 0; j < m; ++j) {
      i = i0 + j;
      const double x = obs[4*i + 0];
      const double y = obs[4*i + 1];
      const double xr = obs[4*i + 2];
      const double yr = obs[4*i + 3];
      const double root0_j = root0[j];
      const double root1_j = root1[j];
      const double X1 = a1_l*x + a2_l*y + h0;
      const double Y1 = b1_l*x + b2_l*y + h1;
      const double Z1 = c1_l*x + c2_l*y + h2;
      const double X2 = a1_r*xr + a2_r*yr + h3;
      const double Y2 = b1_r*xr + b2_r*yr + h4;
      const double Z2 = c1_r*xr + c2_r*yr + h5;
      const double u1 = Y1*Z2 - Y2*Z1;
      const double du1_dx = -Y2*c1_l + Z2*b1_l;
      const double du1_dy = -Y2*c2_l + Z2*b2_l;
      const double du1_dxr = Y1*c1_r - Z1*b1_r;
      const double du1_dyr = Y1*c2_r - Z1*b2_r;
      const double u2 = -X1*Z2 + X2*Z1;
      const double du2_dx = X2*c1_l - Z2*a1_l;
      const double du2_dy = X2*c2_l - Z2*a2_l;
      const double du2_dxr = -X1*c1_r + Z1*a1_r;
      const double du2_dyr = -X1*c2_r + Z1*a2_r;
      const double u3 = X1*Y2 - X2*Y1;
      const double du3_dx = -X2*b1_l + Y2*a1_l;
      const double du3_dy = -X2*b2_l + Y2*a2_l;
      const double du3_dxr = X1*b1_r - Y1*a1_r;
      const double du3_dyr = X1*b2_r - Y1*a2_r;
      const double v1 = -Y2*bz + Z2*by;
      const double v2 = X2*bz - Z2*bx;
      const double v3 = -X2*by + Y2*bx;
      const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
      const double t28 = (1.0/root0_j);
      const double t29 = root1_j;
      const double N = t28*t29;
      const double t30 = N/t27;
      const double t31 = t30*u1;
      const double t32 = t30*u2;
      const double t33 = t30*u3;
      const double dN_dx = -du1_dx*t31 - du2_dx*t32 - du3_dx*t33;
      const double dN_dy = -du1_dy*t31 - du2_dy*t32 - du3_dy*t33;
      const double t34 = (1.0/t29);
      const double dN_dxr = -du1_dxr*t31 - du2_dxr*t32 - du3_dxr*t33 + dv1_dxr*t28*t34*v1 + dv2_dxr*t28*t34*v2 + dv3_dxr*t28*t34*v3;
      const double dN_dyr = -du1_dyr*t31 - du2_dyr*t32 - du3_dyr*t33 + dv1_dyr*t28*t34*v1 + dv2_dyr*t28*t34*v2 + dv3_dyr*t28*t34*v3;
      const double t0 = Z2*x;
      const double t3 = Y2*x;
      const double dN_da1_l = t0*t32 - t3*t33;
      const double t1 = Z2*y;
      const double t4 = Y2*y;
      const double dN_da2_l = t1*t32 - t33*t4;
      const double t2 = Z2*f_;
      const double t5 = Y2*f_;
      const double dN_da3_l = -t2*t32 + t33*t5;
      const double t12 = X2*x;
      const double dN_db1_l = -t0*t31 + t12*t33;
      const double t13 = X2*y;
      const double dN_db2_l = -t1*t31 + t13*t33;
      const double t14 = X2*f_;
      const double dN_db3_l = -t14*t33 + t2*t31;
      const double dN_dc1_l = -t12*t32 + t3*t31;
      const double dN_dc2_l = -t13*t32 + t31*t4;
      const double dN_dc3_l = t14*t32 - t31*t5;
      const double t18 = bz*xr;
      const double t21 = by*xr;
      const double t6 = Z1*xr;
      const double t9 = Y1*xr;
      const double dN_da1_r = t18*t28*t34*v2 - t21*t28*t34*v3 - t32*t6 + t33*t9;
      const double t10 = Y1*yr;
      const double t19 = bz*yr;
      const double t22 = by*yr;
      const double t7 = Z1*yr;
      const double dN_da2_r = t10*t33 + t19*t28*t34*v2 - t22*t28*t34*v3 - t32*t7;
      const double t11 = Y1*f_;
      const double t8 = Z1*f_;
      const double dN_da3_r = -t11*t33 - t20*t28*t34*v2 + t23*t28*t34*v3 + t32*t8;
      const double t15 = X1*xr;
      const double t24 = bx*xr;
      const double dN_db1_r = -t15*t33 - t18*t28*t34*v1 + t24*t28*t34*v3 + t31*t6;
      const double t16 = X1*yr;
      const double t25 = bx*yr;
      const double dN_db2_r = -t16*t33 - t19*t28*t34*v1 + t25*t28*t34*v3 + t31*t7;
      const double t17 = X1*f_;
      const double dN_db3_r = t17*t33 + t20*t28*t34*v1 - t26*t28*t34*v3 - t31*t8;
      const double dN_dc1_r = t15*t32 + t21*t28*t34*v1 - t24*t28*t34*v2 - t31*t9;
      const double dN_dc2_r = -t10*t31 + t16*t32 + t22*t28*t34*v1 - t25*t28*t34*v2;
      const double dN_dc3_r = t11*t31 - t17*t32 - t23*t28*t34*v1 + t26*t28*t34*v2;
      const double t35 = t28*t34;
      const double t36 = t35*v3;
      const double t37 = t35*v2;
      const double dN_dbx = Y2*t36 - Z2*t37;
      const double dN_dby = -X2*t36 + Z2*t28*t34*v1;
      const double dN_dbz = X2*t37 - Y2*t35*v1;
      const double t38 = N*x;
      const double t39 = N*y;
      const double t40 = N*f_;
      T[3*i + 0] = N*X1;
      T[3*i + 1] = N*Y1;
      T[3*i + 2] = N*Z1;
      T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
      T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
      T_D_all[75*i + 2] = X1*dN_dxr;
      T_D_all[75*i + 3] = X1*dN_dyr;
      T_D_all[75*i + 4] = X1*dN_da1_l + t38;
      T_D_all[75*i + 5] = X1*dN_da2_l + t39;
      T_D_all[75*i + 6] = X1*dN_da3_l - t40;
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
      T_D_all[75*i + 32] = Y1*dN_db1_l + t38;
      T_D_all[75*i + 33] = Y1*dN_db2_l + t39;
      T_D_all[75*i + 34] = Y1*dN_db3_l - t40;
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
      T_D_all[75*i + 60] = Z1*dN_dc1_l + t38;
      T_D_all[75*i + 61] = Z1*dN_dc2_l + t39;
      T_D_all[75*i + 62] = Z1*dN_dc3_l - t40;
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
#else
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
    const double t28 = (1.0/sqrt(t27));
    const double t29 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
    const double N = t28*t29;
    const double t30 = N/t27;
    const double t31 = t30*u1;
    const double t32 = t30*u2;
    const double t33 = t30*u3;
    const double dN_dx = -du1_dx*t31 - du2_dx*t32 - du3_dx*t33;
    const double dN_dy = -du1_dy*t31 - du2_dy*t32 - du3_dy*t33;
    const double t34 = (1.0/t29);
    const double dN_dxr = -du1_dxr*t31 - du2_dxr*t32 - du3_dxr*t33 + dv1_dxr*t28*t34*v1 + dv2_dxr*t28*t34*v2 + dv3_dxr*t28*t34*v3;
    const double dN_dyr = -du1_dyr*t31 - du2_dyr*t32 - du3_dyr*t33 + dv1_dyr*t28*t34*v1 + dv2_dyr*t28*t34*v2 + dv3_dyr*t28*t34*v3;
    const double t0 = Z2*x;
    const double t3 = Y2*x;
    const double dN_da1_l = t0*t32 - t3*t33;
    const double t1 = Z2*y;
    const double t4 = Y2*y;
    const double dN_da2_l = t1*t32 - t33*t4;
    const double t2 = Z2*f_;
    const double t5 = Y2*f_;
    const double dN_da3_l = -t2*t32 + t33*t5;
    const double t12 = X2*x;
    const double dN_db1_l = -t0*t31 + t12*t33;
    const double t13 = X2*y;
    const double dN_db2_l = -t1*t31 + t13*t33;
    const double t14 = X2*f_;
    const double dN_db3_l = -t14*t33 + t2*t31;
    const double dN_dc1_l = -t12*t32 + t3*t31;
    const double dN_dc2_l = -t13*t32 + t31*t4;
    const double dN_dc3_l = t14*t32 - t31*t5;
    const double t18 = bz*xr;
    const double t21 = by*xr;
    const double t6 = Z1*xr;
    const double t9 = Y1*xr;
    const double dN_da1_r = t18*t28*t34*v2 - t21*t28*t34*v3 - t32*t6 + t33*t9;
    const double t10 = Y1*yr;
    const double t19 = bz*yr;
    const double t22 = by*yr;
    const double t7 = Z1*yr;
    const double dN_da2_r = t10*t33 + t19*t28*t34*v2 - t22*t28*t34*v3 - t32*t7;
    const double t11 = Y1*f_;
    const double t8 = Z1*f_;
    const double dN_da3_r = -t11*t33 - t20*t28*t34*v2 + t23*t28*t34*v3 + t32*t8;
    const double t15 = X1*xr;
    const double t24 = bx*xr;
    const double dN_db1_r = -t15*t33 - t18*t28*t34*v1 + t24*t28*t34*v3 + t31*t6;
    const double t16 = X1*yr;
    const double t25 = bx*yr;
    const double dN_db2_r = -t16*t33 - t19*t28*t34*v1 + t25*t28*t34*v3 + t31*t7;
    const double t17 = X1*f_;
    const double dN_db3_r = t17*t33 + t20*t28*t34*v1 - t26*t28*t34*v3 - t31*t8;
    const double dN_dc1_r = t15*t32 + t21*t28*t34*v1 - t24*t28*t34*v2 - t31*t9;
    const double dN_dc2_r = -t10*t31 + t16*t32 + t22*t28*t34*v1 - t25*t28*t34*v2;
    const double dN_dc3_r = t11*t31 - t17*t32 - t23*t28*t34*v1 + t26*t28*t34*v2;
    const double t35 = t28*t34;
    const double t36 = t35*v3;
    const double t37 = t35*v2;
    const double dN_dbx = Y2*t36 - Z2*t37;
    const double dN_dby = -X2*t36 + Z2*t28*t34*v1;
    const double dN_dbz = X2*t37 - Y2*t35*v1;
    const double t38 = N*x;
    const double t39 = N*y;
    const double t40 = N*f_;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[75*i + 2] = X1*dN_dxr;
    T_D_all[75*i + 3] = X1*dN_dyr;
    T_D_all[75*i + 4] = X1*dN_da1_l + t38;
    T_D_all[75*i + 5] = X1*dN_da2_l + t39;
    T_D_all[75*i + 6] = X1*dN_da3_l - t40;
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
    T_D_all[75*i + 32] = Y1*dN_db1_l + t38;
    T_D_all[75*i + 33] = Y1*dN_db2_l + t39;
    T_D_all[75*i + 34] = Y1*dN_db3_l - t40;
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
    T_D_all[75*i + 60] = Z1*dN_dc1_l + t38;
    T_D_all[75*i + 61] = Z1*dN_dc2_l + t39;
    T_D_all[75*i + 62] = Z1*dN_dc3_l - t40;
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
#endif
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
  const double N = sqrt(((v1*v1) + (v2*v2) + (v3*v3)))/sqrt(((u1*u1) + (u2*u2) + (u3*u3)));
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv1_df = b3_r*bz - by*c3_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv2_df = -a3_r*bz + bx*c3_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double dv3_df = a3_r*by - b3_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double du1_df = -Y1*c3_r + Y2*c3_l + Z1*b3_r - Z2*b3_l;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double du2_df = X1*c3_r - X2*c3_l - Z1*a3_r + Z2*a3_l;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double du3_df = -X1*b3_r + X2*b3_l + Y1*a3_r - Y2*a3_l;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (u1*u1) + (u2*u2) + (u3*u3);
  const double t28 = (1.0/sqrt(t27));
  const double t29 = sqrt(((v1*v1) + (v2*v2) + (v3*v3)));
  const double N = t28*t29;
  const double t30 = N/t27;
  const double t31 = t30*u1;
  const double t32 = t30*u2;
  const double t33 = t30*u3;
  const double dN_dx = -du1_dx*t31 - du2_dx*t32 - du3_dx*t33;
  const double dN_dy = -du1_dy*t31 - du2_dy*t32 - du3_dy*t33;
  const double t34 = (1.0/t29);
  const double dN_dxr = -du1_dxr*t31 - du2_dxr*t32 - du3_dxr*t33 + dv1_dxr*t28*t34*v1 + dv2_dxr*t28*t34*v2 + dv3_dxr*t28*t34*v3;
  const double dN_dyr = -du1_dyr*t31 - du2_dyr*t32 - du3_dyr*t33 + dv1_dyr*t28*t34*v1 + dv2_dyr*t28*t34*v2 + dv3_dyr*t28*t34*v3;
  const double dN_df = -du1_df*t31 - du2_df*t32 - du3_df*t33 + dv1_df*t28*t34*v1 + dv2_df*t28*t34*v2 + dv3_df*t28*t34*v3;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = t0*t32 - t3*t33;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = t1*t32 - t33*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = -t2*t32 + t33*t5;
  const double t12 = X2*x;
  const double dN_db1_l = -t0*t31 + t12*t33;
  const double t13 = X2*y;
  const double dN_db2_l = -t1*t31 + t13*t33;
  const double t14 = X2*f_;
  const double dN_db3_l = -t14*t33 + t2*t31;
  const double dN_dc1_l = -t12*t32 + t3*t31;
  const double dN_dc2_l = -t13*t32 + t31*t4;
  const double dN_dc3_l = t14*t32 - t31*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t28*t34*v2 - t21*t28*t34*v3 - t32*t6 + t33*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = t10*t33 + t19*t28*t34*v2 - t22*t28*t34*v3 - t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = -t11*t33 - t20*t28*t34*v2 + t23*t28*t34*v3 + t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = -t15*t33 - t18*t28*t34*v1 + t24*t28*t34*v3 + t31*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = -t16*t33 - t19*t28*t34*v1 + t25*t28*t34*v3 + t31*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = t17*t33 + t20*t28*t34*v1 - t26*t28*t34*v3 - t31*t8;
  const double dN_dc1_r = t15*t32 + t21*t28*t34*v1 - t24*t28*t34*v2 - t31*t9;
  const double dN_dc2_r = -t10*t31 + t16*t32 + t22*t28*t34*v1 - t25*t28*t34*v2;
  const double dN_dc3_r = t11*t31 - t17*t32 - t23*t28*t34*v1 + t26*t28*t34*v2;
  const double t35 = t28*t34;
  const double t36 = t35*v3;
  const double t37 = t35*v2;
  const double dN_dbx = Y2*t36 - Z2*t37;
  const double dN_dby = -X2*t36 + Z2*t28*t34*v1;
  const double dN_dbz = X2*t37 - Y2*t35*v1;
  const double t38 = N*x;
  const double t39 = N*y;
  const double t40 = N*f_;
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
    res[2][0] = X1*dN_da1_l + t38;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t39;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t40;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t38;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t39;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t40;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t38;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t39;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t40;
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
 * Operations: 71 add/sub, 148 mul, 1 div, 12 sin/cos/atan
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y + f_*t2;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr + f_*t11;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t18 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t18*(u1*v1 + u2*v2 + u3*v3);
  const double t19 = t18*u1;
  const double t20 = 2.0*N;
  const double t21 = t18*v1 - t19*t20;
  const double t22 = t18*u2;
  const double t23 = t18*v2 - t20*t22;
  const double t24 = t18*u3;
  const double t25 = t18*v3 - t20*t24;
  const double dN_dx = du1_dx*t21 + du2_dx*t23 + du3_dx*t25;
  const double dN_dy = du1_dy*t21 + du2_dy*t23 + du3_dy*t25;
  const double dN_dxr = du1_dxr*t21 + du2_dxr*t23 + du3_dxr*t25 + dv1_dxr*t19 + dv2_dxr*t22 + dv3_dxr*t24;
  const double dN_dyr = du1_dyr*t21 + du2_dyr*t23 + du3_dyr*t25 + dv1_dyr*t19 + dv2_dyr*t22 + dv3_dyr*t24;
  /* outputs */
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
}

void phototri_model_point_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
  const double a3_r = -t12*t17;
  const double b1_r = t13*t17;
  const double b2_r = t10*t17;
  const double c1_r = t11*t15 + t16;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -a3_l*f_;
  const double h1 = f_*t2;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = f_*t11;
  const double h5 = -c3_r*f_;
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t18 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t18*(u1*v1 + u2*v2 + u3*v3);
    const double t19 = t18*u1;
    const double t20 = 2.0*N;
    const double t21 = t18*v1 - t19*t20;
    const double t22 = t18*u2;
    const double t23 = t18*v2 - t20*t22;
    const double t24 = t18*u3;
    const double t25 = t18*v3 - t20*t24;
    const double dN_dx = du1_dx*t21 + du2_dx*t23 + du3_dx*t25;
    const double dN_dy = du1_dy*t21 + du2_dy*t23 + du3_dy*t25;
    const double dN_dxr = du1_dxr*t21 + du2_dxr*t23 + du3_dxr*t25 + dv1_dxr*t19 + dv2_dxr*t22 + dv3_dxr*t24;
    const double dN_dyr = du1_dyr*t21 + du2_dyr*t23 + du3_dyr*t25 + dv1_dyr*t19 + dv2_dyr*t22 + dv3_dyr*t24;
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv1_df = -by*t38 - bz*t23;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv2_df = bx*t38 - bz*t37;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double dv3_df = bx*t23 + by*t37;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_df = -Y1*t38 + Y2*t17 - Z1*t23 + Z2*t2;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_df = X1*t38 - X2*t17 - Z1*t37 + Z2*t16;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_df = X1*t23 - X2*t2 + Y1*t37 - Y2*t16;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t42*(u1*v1 + u2*v2 + u3*v3);
  const double t43 = t42*u1;
  const double t44 = 2.0*N;
  const double t45 = t42*v1 - t43*t44;
  const double t46 = t42*u2;
  const double t47 = t42*v2 - t44*t46;
  const double t48 = t42*u3;
  const double t49 = t42*v3 - t44*t48;
  const double dN_dx = du1_dx*t45 + du2_dx*t47 + du3_dx*t49;
  const double dN_dy = du1_dy*t45 + du2_dy*t47 + du3_dy*t49;
  const double dN_dxr = du1_dxr*t45 + du2_dxr*t47 + du3_dxr*t49 + dv1_dxr*t43 + dv2_dxr*t46 + dv3_dxr*t48;
  const double dN_dyr = du1_dyr*t45 + du2_dyr*t47 + du3_dyr*t49 + dv1_dyr*t43 + dv2_dyr*t46 + dv3_dyr*t48;
  const double dN_df = du1_df*t45 + du2_df*t47 + du3_df*t49 + dv1_df*t43 + dv2_df*t46 + dv3_df*t48;
  const double dN_dalpha_l = du1_dalpha_l*t45 + du2_dalpha_l*t47 + du3_dalpha_l*t49;
  const double dN_domega_l = du1_domega_l*t45 + du2_domega_l*t47 + du3_domega_l*t49;
  const double dN_dkappa_l = du1_dkappa_l*t45 + du2_dkappa_l*t47 + du3_dkappa_l*t49;
  const double dN_dalpha_r = du1_dalpha_r*t45 + du2_dalpha_r*t47 + du3_dalpha_r*t49 + dv1_dalpha_r*t43 + dv2_dalpha_r*t46 + dv3_dalpha_r*t48;
  const double dN_domega_r = du1_domega_r*t45 + du2_domega_r*t47 + du3_domega_r*t49 + dv1_domega_r*t43 + dv2_domega_r*t46 + dv3_domega_r*t48;
  const double dN_dkappa_r = du1_dkappa_r*t45 + du2_dkappa_r*t47 + du3_dkappa_r*t49 + dv1_dkappa_r*t43 + dv2_dkappa_r*t46 + dv3_dkappa_r*t48;
  const double dN_dbx = Y2*t48 - Z2*t46;
  const double dN_dby = -X2*t48 + Z2*t42*u1;
  const double dN_dbz = X2*t46 - Y2*t43;
  if (res[0]) {
    res[0][0] = -N*t6 + X1*dN_dx;
    res[0][1] = N*t18 + Y1*dN_dx;
    res[0][2] = N*t10 + Z1*dN_dx;
    res[0][3] = N*t13 + X1*dN_dy;
    res[0][4] = N*t19 + Y1*dN_dy;
    res[0][5] = -N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t16 + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = N*dX1_dalpha_l + X1*dN_dalpha_l;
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
    res[3][0] = X1*dN_dalpha_r;
    res[3][1] = Y1*dN_dalpha_r;
    res[3][2] = Z1*dN_dalpha_r;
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
 * Operations: 146 add/sub, 317 mul, 1 div, 12 sin/cos/atan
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t42*(u1*v1 + u2*v2 + u3*v3);
  const double t43 = t42*u1;
  const double t44 = 2.0*N;
  const double t45 = t42*v1 - t43*t44;
  const double t46 = t42*u2;
  const double t47 = t42*v2 - t44*t46;
  const double t48 = t42*u3;
  const double t49 = t42*v3 - t44*t48;
  const double dN_dx = du1_dx*t45 + du2_dx*t47 + du3_dx*t49;
  const double dN_dy = du1_dy*t45 + du2_dy*t47 + du3_dy*t49;
  const double dN_dxr = du1_dxr*t45 + du2_dxr*t47 + du3_dxr*t49 + dv1_dxr*t43 + dv2_dxr*t46 + dv3_dxr*t48;
  const double dN_dyr = du1_dyr*t45 + du2_dyr*t47 + du3_dyr*t49 + dv1_dyr*t43 + dv2_dyr*t46 + dv3_dyr*t48;
  const double dN_dalpha_l = du1_dalpha_l*t45 + du2_dalpha_l*t47 + du3_dalpha_l*t49;
  const double dN_domega_l = du1_domega_l*t45 + du2_domega_l*t47 + du3_domega_l*t49;
  const double dN_dkappa_l = du1_dkappa_l*t45 + du2_dkappa_l*t47 + du3_dkappa_l*t49;
  const double dN_dalpha_r = du1_dalpha_r*t45 + du2_dalpha_r*t47 + du3_dalpha_r*t49 + dv1_dalpha_r*t43 + dv2_dalpha_r*t46 + dv3_dalpha_r*t48;
  const double dN_domega_r = du1_domega_r*t45 + du2_domega_r*t47 + du3_domega_r*t49 + dv1_domega_r*t43 + dv2_domega_r*t46 + dv3_domega_r*t48;
  const double dN_dkappa_r = du1_dkappa_r*t45 + du2_dkappa_r*t47 + du3_dkappa_r*t49 + dv1_dkappa_r*t43 + dv2_dkappa_r*t46 + dv3_dkappa_r*t48;
  const double dN_dbx = Y2*t48 - Z2*t46;
  const double dN_dby = -X2*t48 + Z2*t42*u1;
  const double dN_dbz = X2*t46 - Y2*t43;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = -N*t6 + X1*dN_dx;
  T_D_all[1] = N*t13 + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = N*dX1_dalpha_l + X1*dN_dalpha_l;
  T_D_all[5] = N*dX1_domega_l + X1*dN_domega_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*dN_dalpha_r;
  T_D_all[8] = X1*dN_domega_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*t18 + Y1*dN_dx;
  T_D_all[14] = N*t19 + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = Y1*dN_dalpha_l;
  T_D_all[18] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*dN_dalpha_r;
  T_D_all[21] = Y1*dN_domega_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*t10 + Z1*dN_dx;
  T_D_all[27] = -N*t15 + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = N*X1 + Z1*dN_dalpha_l;
  T_D_all[31] = N*dZ1_domega_l + Z1*dN_domega_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*dN_dalpha_r;
  T_D_all[34] = Z1*dN_domega_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
}

void phototri_model_point_full_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double h0 = -f_*t16;
  const double h1 = f_*t17;
  const double h2 = -da3_l_domega_l*f_;
  const double h3 = f_*t2;
  const double h4 = f_*t12;
  const double h5 = -f_*t17;
  const double h6 = -dc3_l_domega_l*f_;
  const double h7 = -f_*t37;
  const double h8 = f_*t38;
  const double h9 = -da3_r_domega_r*f_;
  const double h10 = f_*t23;
  const double h11 = f_*t33;
  const double h12 = -f_*t38;
  const double h13 = -dc3_r_domega_r*f_;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = h0 + t13*y - t6*x;
    const double dX1_dalpha_l = h1 - t10*x + t15*y;
    const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y + h2;
    const double dX1_dkappa_l = t13*x + t6*y;
    const double Y1 = h3 + t18*x + t19*y;
    const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + h4;
    const double dY1_dkappa_l = -t18*y + t19*x;
    const double Z1 = h5 + t10*x - t15*y;
    const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y + h6;
    const double dZ1_dkappa_l = -t10*y - t15*x;
    const double X2 = h7 - t27*xr + t34*yr;
    const double dX2_dalpha_r = h8 - t31*xr + t36*yr;
    const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr + h9;
    const double dX2_dkappa_r = t27*yr + t34*xr;
    const double Y2 = h10 + t39*xr + t40*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + h11;
    const double dY2_dkappa_r = -t39*yr + t40*xr;
    const double Z2 = h12 + t31*xr - t36*yr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr + h13;
    const double dZ2_dkappa_r = -t31*yr - t36*xr;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double du1_dx = -Y2*t10 + Z2*t18;
    const double du1_dy = Y2*t15 + Z2*t19;
    const double du1_dxr = Y1*t31 - Z1*t39;
    const double du1_dyr = -Y1*t36 - Z1*t40;
    const double du1_dalpha_l = -X1*Y2;
    const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
    const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
    const double du1_dalpha_r = X2*Y1;
    const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
    const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*t10 + Z2*t6;
    const double du2_dy = -X2*t15 - Z2*t13;
    const double du2_dxr = -X1*t31 - Z1*t27;
    const double du2_dyr = X1*t36 + Z1*t34;
    const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
    const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
    const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
    const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
    const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
    const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*t18 - Y2*t6;
    const double du3_dy = -X2*t19 + Y2*t13;
    const double du3_dxr = X1*t39 + Y1*t27;
    const double du3_dyr = X1*t40 - Y1*t34;
    const double du3_dalpha_l = Y2*dX1_dalpha_l;
    const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
    const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
    const double du3_dalpha_r = -Y1*dX2_dalpha_r;
    const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
    const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
    const double v1 = -Y2*bz + Z2*by;
    const double dv1_dalpha_r = X2*by;
    const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
    const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
    const double v2 = X2*bz - Z2*bx;
    const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
    const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
    const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
    const double v3 = -X2*by + Y2*bx;
    const double dv3_dalpha_r = -by*dX2_dalpha_r;
    const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
    const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
    const double t42 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t42*(u1*v1 + u2*v2 + u3*v3);
    const double t43 = t42*u1;
    const double t44 = 2.0*N;
    const double t45 = t42*v1 - t43*t44;
    const double t46 = t42*u2;
    const double t47 = t42*v2 - t44*t46;
    const double t48 = t42*u3;
    const double t49 = t42*v3 - t44*t48;
    const double dN_dx = du1_dx*t45 + du2_dx*t47 + du3_dx*t49;
    const double dN_dy = du1_dy*t45 + du2_dy*t47 + du3_dy*t49;
    const double dN_dxr = du1_dxr*t45 + du2_dxr*t47 + du3_dxr*t49 + dv1_dxr*t43 + dv2_dxr*t46 + dv3_dxr*t48;
    const double dN_dyr = du1_dyr*t45 + du2_dyr*t47 + du3_dyr*t49 + dv1_dyr*t43 + dv2_dyr*t46 + dv3_dyr*t48;
    const double dN_dalpha_l = du1_dalpha_l*t45 + du2_dalpha_l*t47 + du3_dalpha_l*t49;
    const double dN_domega_l = du1_domega_l*t45 + du2_domega_l*t47 + du3_domega_l*t49;
    const double dN_dkappa_l = du1_dkappa_l*t45 + du2_dkappa_l*t47 + du3_dkappa_l*t49;
    const double dN_dalpha_r = du1_dalpha_r*t45 + du2_dalpha_r*t47 + du3_dalpha_r*t49 + dv1_dalpha_r*t43 + dv2_dalpha_r*t46 + dv3_dalpha_r*t48;
    const double dN_domega_r = du1_domega_r*t45 + du2_domega_r*t47 + du3_domega_r*t49 + dv1_domega_r*t43 + dv2_domega_r*t46 + dv3_domega_r*t48;
    const double dN_dkappa_r = du1_dkappa_r*t45 + du2_dkappa_r*t47 + du3_dkappa_r*t49 + dv1_dkappa_r*t43 + dv2_dkappa_r*t46 + dv3_dkappa_r*t48;
    const double dN_dbx = Y2*t48 - Z2*t46;
    const double dN_dby = -X2*t48 + Z2*t42*u1;
    const double dN_dbz = X2*t46 - Y2*t43;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[39*i + 0] = -N*t6 + X1*dN_dx;
    T_D_all[39*i + 1] = N*t13 + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = N*dX1_dalpha_l + X1*dN_dalpha_l;
    T_D_all[39*i + 5] = N*dX1_domega_l + X1*dN_domega_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*dN_dalpha_r;
    T_D_all[39*i + 8] = X1*dN_domega_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*t18 + Y1*dN_dx;
    T_D_all[39*i + 14] = N*t19 + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = Y1*dN_dalpha_l;
    T_D_all[39*i + 18] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*dN_dalpha_r;
    T_D_all[39*i + 21] = Y1*dN_domega_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*t10 + Z1*dN_dx;
    T_D_all[39*i + 27] = -N*t15 + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = N*X1 + Z1*dN_dalpha_l;
    T_D_all[39*i + 31] = N*dZ1_domega_l + Z1*dN_domega_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*dN_dalpha_r;
    T_D_all[39*i + 34] = Z1*dN_domega_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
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
  const double t0 = cos(alpha_l);
  const double t1 = cos(kappa_l);
  const double t2 = sin(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double a1_l = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_l = -t2*t7 - t6;
  const double t8 = cos(omega_l);
  const double a3_l = -t3*t8;
  const double b1_l = t4*t8;
  const double b2_l = t1*t8;
  const double c1_l = t2*t6 + t7;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t10 = cos(kappa_r);
  const double t11 = sin(omega_r);
  const double t12 = sin(alpha_r);
  const double t13 = sin(kappa_r);
  const double t14 = t12*t13;
  const double t9 = cos(alpha_r);
  const double a1_r = t10*t9 - t11*t14;
  const double t15 = t13*t9;
  const double t16 = t10*t12;
  const double a2_r = -t11*t16 - t15;
  const double t17 = cos(omega_r);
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double t12 = cos(omega_l);
  const double t3 = sin(alpha_l);
  const double t4 = sin(kappa_l);
  const double t5 = t3*t4;
  const double da1_l_domega_l = -t12*t5;
  const double t1 = cos(kappa_l);
  const double t8 = t1*t3;
  const double da2_l_domega_l = -t12*t8;
  const double t2 = sin(omega_l);
  const double da3_l_domega_l = t2*t3;
  const double db1_l_domega_l = -t2*t4;
  const double db2_l_domega_l = -t1*t2;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t24 = sin(alpha_r);
  const double t25 = sin(kappa_r);
  const double t26 = t24*t25;
  const double t33 = cos(omega_r);
  const double da1_r_domega_r = -t26*t33;
  const double t22 = cos(kappa_r);
  const double t29 = t22*t24;
  const double da2_r_domega_r = -t29*t33;
  const double t23 = sin(omega_r);
  const double da3_r_domega_r = t23*t24;
  const double db1_r_domega_r = -t23*t25;
  const double db2_r_domega_r = -t22*t23;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t10 = t2*t9 + t8;
  const double t15 = -t14*t2 + t5;
  const double t17 = t0*t12;
  const double t18 = t12*t4;
  const double t19 = t1*t12;
  const double t27 = -t21*t22 + t23*t26;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t31 = t23*t30 + t29;
  const double t36 = -t23*t35 + t26;
  const double t38 = t21*t33;
  const double t39 = t25*t33;
  const double t40 = t22*t33;
  const double dv1_dxr = by*t31 - bz*t39;
  const double dv1_dyr = -by*t36 - bz*t40;
  const double dv1_df = -by*t38 - bz*t23;
  const double dv2_dxr = -bx*t31 - bz*t27;
  const double dv2_dyr = bx*t36 + bz*t34;
  const double dv2_df = bx*t38 - bz*t37;
  const double dv3_dxr = bx*t39 + by*t27;
  const double dv3_dyr = bx*t40 - by*t34;
  const double dv3_df = bx*t23 + by*t37;
  const double X1 = -f_*t16 + t13*y - t6*x;
  const double dX1_dalpha_l = f_*t17 - t10*x + t15*y;
  const double dX1_domega_l = da1_l_domega_l*x + da2_l_domega_l*y - da3_l_domega_l*f_;
  const double dX1_dkappa_l = t13*x + t6*y;
  const double Y1 = f_*t2 + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12;
  const double dY1_dkappa_l = -t18*y + t19*x;
  const double Z1 = -f_*t17 + t10*x - t15*y;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = -t10*y - t15*x;
  const double X2 = -f_*t37 - t27*xr + t34*yr;
  const double dX2_dalpha_r = f_*t38 - t31*xr + t36*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t27*yr + t34*xr;
  const double Y2 = f_*t23 + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33;
  const double dY2_dkappa_r = -t39*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr - t36*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = -t31*yr - t36*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t10 + Z2*t18;
  const double du1_dy = Y2*t15 + Z2*t19;
  const double du1_dxr = Y1*t31 - Z1*t39;
  const double du1_dyr = -Y1*t36 - Z1*t40;
  const double du1_df = -Y1*t38 + Y2*t17 - Z1*t23 + Z2*t2;
  const double du1_dalpha_l = -X1*Y2;
  const double du1_domega_l = -Y2*dZ1_domega_l + Z2*dY1_domega_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_dalpha_r = X2*Y1;
  const double du1_domega_r = Y1*dZ2_domega_r - Z1*dY2_domega_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t10 + Z2*t6;
  const double du2_dy = -X2*t15 - Z2*t13;
  const double du2_dxr = -X1*t31 - Z1*t27;
  const double du2_dyr = X1*t36 + Z1*t34;
  const double du2_df = X1*t38 - X2*t17 - Z1*t37 + Z2*t16;
  const double du2_dalpha_l = X1*X2 - Z2*dX1_dalpha_l;
  const double du2_domega_l = X2*dZ1_domega_l - Z2*dX1_domega_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_dalpha_r = -X1*X2 + Z1*dX2_dalpha_r;
  const double du2_domega_r = -X1*dZ2_domega_r + Z1*dX2_domega_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t18 - Y2*t6;
  const double du3_dy = -X2*t19 + Y2*t13;
  const double du3_dxr = X1*t39 + Y1*t27;
  const double du3_dyr = X1*t40 - Y1*t34;
  const double du3_df = X1*t23 - X2*t2 + Y1*t37 - Y2*t16;
  const double du3_dalpha_l = Y2*dX1_dalpha_l;
  const double du3_domega_l = -X2*dY1_domega_l + Y2*dX1_domega_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_dalpha_r = -Y1*dX2_dalpha_r;
  const double du3_domega_r = X1*dY2_domega_r - Y1*dX2_domega_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_dalpha_r = X2*by;
  const double dv1_domega_r = by*dZ2_domega_r - bz*dY2_domega_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_dalpha_r = -X2*bx + bz*dX2_dalpha_r;
  const double dv2_domega_r = -bx*dZ2_domega_r + bz*dX2_domega_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_dalpha_r = -by*dX2_dalpha_r;
  const double dv3_domega_r = bx*dY2_domega_r - by*dX2_domega_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t42 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t42*(u1*v1 + u2*v2 + u3*v3);
  const double t43 = t42*u1;
  const double t44 = 2.0*N;
  const double t45 = t42*v1 - t43*t44;
  const double t46 = t42*u2;
  const double t47 = t42*v2 - t44*t46;
  const double t48 = t42*u3;
  const double t49 = t42*v3 - t44*t48;
  const double dN_dx = du1_dx*t45 + du2_dx*t47 + du3_dx*t49;
  const double dN_dy = du1_dy*t45 + du2_dy*t47 + du3_dy*t49;
  const double dN_dxr = du1_dxr*t45 + du2_dxr*t47 + du3_dxr*t49 + dv1_dxr*t43 + dv2_dxr*t46 + dv3_dxr*t48;
  const double dN_dyr = du1_dyr*t45 + du2_dyr*t47 + du3_dyr*t49 + dv1_dyr*t43 + dv2_dyr*t46 + dv3_dyr*t48;
  const double dN_df = du1_df*t45 + du2_df*t47 + du3_df*t49 + dv1_df*t43 + dv2_df*t46 + dv3_df*t48;
  const double dN_dalpha_l = du1_dalpha_l*t45 + du2_dalpha_l*t47 + du3_dalpha_l*t49;
  const double dN_domega_l = du1_domega_l*t45 + du2_domega_l*t47 + du3_domega_l*t49;
  const double dN_dkappa_l = du1_dkappa_l*t45 + du2_dkappa_l*t47 + du3_dkappa_l*t49;
  const double dN_dalpha_r = du1_dalpha_r*t45 + du2_dalpha_r*t47 + du3_dalpha_r*t49 + dv1_dalpha_r*t43 + dv2_dalpha_r*t46 + dv3_dalpha_r*t48;
  const double dN_domega_r = du1_domega_r*t45 + du2_domega_r*t47 + du3_domega_r*t49 + dv1_domega_r*t43 + dv2_domega_r*t46 + dv3_domega_r*t48;
  const double dN_dkappa_r = du1_dkappa_r*t45 + du2_dkappa_r*t47 + du3_dkappa_r*t49 + dv1_dkappa_r*t43 + dv2_dkappa_r*t46 + dv3_dkappa_r*t48;
  const double dN_dbx = Y2*t48 - Z2*t46;
  const double dN_dby = -X2*t48 + Z2*t42*u1;
  const double dN_dbz = X2*t46 - Y2*t43;
  if (res[0]) {
    res[0][0] = -N*t6 + X1*dN_dx;
    res[0][1] = N*t18 + Y1*dN_dx;
    res[0][2] = N*t10 + Z1*dN_dx;
    res[0][3] = N*t13 + X1*dN_dy;
    res[0][4] = N*t19 + Y1*dN_dy;
    res[0][5] = -N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t16 + X1*dN_df;
    res[1][1] = N*t2 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = N*dX1_dalpha_l + X1*dN_dalpha_l;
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
    res[3][0] = X1*dN_dalpha_r;
    res[3][1] = Y1*dN_dalpha_r;
    res[3][2] = Z1*dN_dalpha_r;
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
 * Operations: 71 add/sub, 148 mul, 1 div, 12 sin/cos/atan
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - f_*t3;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t12;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t18 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t18*(u1*v1 + u2*v2 + u3*v3);
  const double t19 = t18*u1;
  const double t20 = 2.0*N;
  const double t21 = t18*v1 - t19*t20;
  const double t22 = t18*u2;
  const double t23 = t18*v2 - t20*t22;
  const double t24 = t18*u3;
  const double t25 = t18*v3 - t20*t24;
  const double dN_dx = du1_dx*t21 + du2_dx*t23 + du3_dx*t25;
  const double dN_dy = du1_dy*t21 + du2_dy*t23 + du3_dy*t25;
  const double dN_dxr = du1_dxr*t21 + du2_dxr*t23 + du3_dxr*t25 + dv1_dxr*t19 + dv2_dxr*t22 + dv3_dxr*t24;
  const double dN_dyr = du1_dyr*t21 + du2_dyr*t23 + du3_dyr*t25 + dv1_dyr*t19 + dv2_dyr*t22 + dv3_dyr*t24;
  /* outputs */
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
}

void phototri_model_point_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double b3_r = -t10*t15;
  const double c1_r = -t12*t13*t9 + t17;
  const double c2_r = t12*t14 + t16;
  const double c3_r = t10*t13;
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -f_*t3;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -f_*t12;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t18 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t18*(u1*v1 + u2*v2 + u3*v3);
    const double t19 = t18*u1;
    const double t20 = 2.0*N;
    const double t21 = t18*v1 - t19*t20;
    const double t22 = t18*u2;
    const double t23 = t18*v2 - t20*t22;
    const double t24 = t18*u3;
    const double t25 = t18*v3 - t20*t24;
    const double dN_dx = du1_dx*t21 + du2_dx*t23 + du3_dx*t25;
    const double dN_dy = du1_dy*t21 + du2_dy*t23 + du3_dy*t25;
    const double dN_dxr = du1_dxr*t21 + du2_dxr*t23 + du3_dxr*t25 + dv1_dxr*t19 + dv2_dxr*t22 + dv3_dxr*t24;
    const double dN_dyr = du1_dyr*t21 + du2_dyr*t23 + du3_dyr*t25 + dv1_dyr*t19 + dv2_dyr*t22 + dv3_dyr*t24;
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv1_df = -by*t35 + bz*t34;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv2_df = bx*t35 - bz*t21;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double dv3_df = -bx*t34 + by*t21;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_df = -Y1*t35 + Y2*t17 + Z1*t34 - Z2*t16;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_df = X1*t35 - X2*t17 - Z1*t21 + Z2*t3;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_df = -X1*t34 + X2*t16 + Y1*t21 - Y2*t3;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t36*(u1*v1 + u2*v2 + u3*v3);
  const double t37 = t36*u1;
  const double t38 = 2.0*N;
  const double t39 = t36*v1 - t37*t38;
  const double t40 = t36*u2;
  const double t41 = t36*v2 - t38*t40;
  const double t42 = t36*u3;
  const double t43 = t36*v3 - t38*t42;
  const double dN_dx = du1_dx*t39 + du2_dx*t41 + du3_dx*t43;
  const double dN_dy = du1_dy*t39 + du2_dy*t41 + du3_dy*t43;
  const double dN_dxr = du1_dxr*t39 + du2_dxr*t41 + du3_dxr*t43 + dv1_dxr*t37 + dv2_dxr*t40 + dv3_dxr*t42;
  const double dN_dyr = du1_dyr*t39 + du2_dyr*t41 + du3_dyr*t43 + dv1_dyr*t37 + dv2_dyr*t40 + dv3_dyr*t42;
  const double dN_df = du1_df*t39 + du2_df*t41 + du3_df*t43 + dv1_df*t37 + dv2_df*t40 + dv3_df*t42;
  const double dN_domega_l = du1_domega_l*t39 + du2_domega_l*t41 + du3_domega_l*t43;
  const double dN_dphi_l = du1_dphi_l*t39 + du2_dphi_l*t41 + du3_dphi_l*t43;
  const double dN_dkappa_l = du1_dkappa_l*t39 + du2_dkappa_l*t41 + du3_dkappa_l*t43;
  const double dN_domega_r = du1_domega_r*t39 + du2_domega_r*t41 + du3_domega_r*t43 + dv1_domega_r*t37 + dv2_domega_r*t40 + dv3_domega_r*t42;
  const double dN_dphi_r = du1_dphi_r*t39 + du2_dphi_r*t41 + du3_dphi_r*t43 + dv1_dphi_r*t37 + dv2_dphi_r*t40 + dv3_dphi_r*t42;
  const double dN_dkappa_r = du1_dkappa_r*t39 + du2_dkappa_r*t41 + du3_dkappa_r*t43 + dv1_dkappa_r*t37 + dv2_dkappa_r*t40 + dv3_dkappa_r*t42;
  const double dN_dbx = Y2*t42 - Z2*t40;
  const double dN_dby = -X2*t42 + Z2*t36*u1;
  const double dN_dbz = X2*t40 - Y2*t37;
  if (res[0]) {
    res[0][0] = N*t2 + X1*dN_dx;
    res[0][1] = N*t11 + Y1*dN_dx;
    res[0][2] = N*t12 + Z1*dN_dx;
    res[0][3] = -N*t6 + X1*dN_dy;
    res[0][4] = N*t14 + Y1*dN_dy;
    res[0][5] = N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*t16 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*dN_domega_r;
    res[3][1] = Y1*dN_domega_r;
    res[3][2] = Z1*dN_domega_r;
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
 * Operations: 146 add/sub, 317 mul, 1 div, 12 sin/cos/atan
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t36*(u1*v1 + u2*v2 + u3*v3);
  const double t37 = t36*u1;
  const double t38 = 2.0*N;
  const double t39 = t36*v1 - t37*t38;
  const double t40 = t36*u2;
  const double t41 = t36*v2 - t38*t40;
  const double t42 = t36*u3;
  const double t43 = t36*v3 - t38*t42;
  const double dN_dx = du1_dx*t39 + du2_dx*t41 + du3_dx*t43;
  const double dN_dy = du1_dy*t39 + du2_dy*t41 + du3_dy*t43;
  const double dN_dxr = du1_dxr*t39 + du2_dxr*t41 + du3_dxr*t43 + dv1_dxr*t37 + dv2_dxr*t40 + dv3_dxr*t42;
  const double dN_dyr = du1_dyr*t39 + du2_dyr*t41 + du3_dyr*t43 + dv1_dyr*t37 + dv2_dyr*t40 + dv3_dyr*t42;
  const double dN_domega_l = du1_domega_l*t39 + du2_domega_l*t41 + du3_domega_l*t43;
  const double dN_dphi_l = du1_dphi_l*t39 + du2_dphi_l*t41 + du3_dphi_l*t43;
  const double dN_dkappa_l = du1_dkappa_l*t39 + du2_dkappa_l*t41 + du3_dkappa_l*t43;
  const double dN_domega_r = du1_domega_r*t39 + du2_domega_r*t41 + du3_domega_r*t43 + dv1_domega_r*t37 + dv2_domega_r*t40 + dv3_domega_r*t42;
  const double dN_dphi_r = du1_dphi_r*t39 + du2_dphi_r*t41 + du3_dphi_r*t43 + dv1_dphi_r*t37 + dv2_dphi_r*t40 + dv3_dphi_r*t42;
  const double dN_dkappa_r = du1_dkappa_r*t39 + du2_dkappa_r*t41 + du3_dkappa_r*t43 + dv1_dkappa_r*t37 + dv2_dkappa_r*t40 + dv3_dkappa_r*t42;
  const double dN_dbx = Y2*t42 - Z2*t40;
  const double dN_dby = -X2*t42 + Z2*t36*u1;
  const double dN_dbz = X2*t40 - Y2*t37;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*t2 + X1*dN_dx;
  T_D_all[1] = -N*t6 + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_domega_l;
  T_D_all[5] = N*dX1_dphi_l + X1*dN_dphi_l;
  T_D_all[6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
  T_D_all[7] = X1*dN_domega_r;
  T_D_all[8] = X1*dN_dphi_r;
  T_D_all[9] = X1*dN_dkappa_r;
  T_D_all[10] = X1*dN_dbx;
  T_D_all[11] = X1*dN_dby;
  T_D_all[12] = X1*dN_dbz;
  T_D_all[13] = N*t11 + Y1*dN_dx;
  T_D_all[14] = N*t14 + Y1*dN_dy;
  T_D_all[15] = Y1*dN_dxr;
  T_D_all[16] = Y1*dN_dyr;
  T_D_all[17] = N*dY1_domega_l + Y1*dN_domega_l;
  T_D_all[18] = N*dY1_dphi_l + Y1*dN_dphi_l;
  T_D_all[19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
  T_D_all[20] = Y1*dN_domega_r;
  T_D_all[21] = Y1*dN_dphi_r;
  T_D_all[22] = Y1*dN_dkappa_r;
  T_D_all[23] = Y1*dN_dbx;
  T_D_all[24] = Y1*dN_dby;
  T_D_all[25] = Y1*dN_dbz;
  T_D_all[26] = N*t12 + Z1*dN_dx;
  T_D_all[27] = N*t15 + Z1*dN_dy;
  T_D_all[28] = Z1*dN_dxr;
  T_D_all[29] = Z1*dN_dyr;
  T_D_all[30] = N*Y1 + Z1*dN_domega_l;
  T_D_all[31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
  T_D_all[32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  T_D_all[33] = Z1*dN_domega_r;
  T_D_all[34] = Z1*dN_dphi_r;
  T_D_all[35] = Z1*dN_dkappa_r;
  T_D_all[36] = Z1*dN_dbx;
  T_D_all[37] = Z1*dN_dby;
  T_D_all[38] = Z1*dN_dbz;
}

void phototri_model_point_full_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double h0 = -f_*t3;
  const double h1 = -f_*t1;
  const double h2 = -f_*t16;
  const double h3 = f_*t17;
  const double h4 = -db3_l_dphi_l*f_;
  const double h5 = -f_*t17;
  const double h6 = -dc3_l_dphi_l*f_;
  const double h7 = -f_*t21;
  const double h8 = -f_*t19;
  const double h9 = -f_*t34;
  const double h10 = f_*t35;
  const double h11 = -db3_r_dphi_r*f_;
  const double h12 = -f_*t35;
  const double h13 = -dc3_r_dphi_r*f_;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X1 = h0 + t2*x - t6*y;
    const double dX1_dphi_l = h1 - t4*x + t8*y;
    const double dX1_dkappa_l = -t2*y - t6*x;
    const double Y1 = h2 + t11*x + t14*y;
    const double dY1_domega_l = h3 - t12*x - t15*y;
    const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y + h4;
    const double dY1_dkappa_l = -t11*y + t14*x;
    const double Z1 = h5 + t12*x + t15*y;
    const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y + h6;
    const double dZ1_dkappa_l = -t12*y + t15*x;
    const double X2 = h7 + t20*xr - t24*yr;
    const double dX2_dphi_r = h8 - t22*xr + t26*yr;
    const double dX2_dkappa_r = -t20*yr - t24*xr;
    const double Y2 = h9 + t29*xr + t32*yr;
    const double dY2_domega_r = h10 - t30*xr - t33*yr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr + h11;
    const double dY2_dkappa_r = -t29*yr + t32*xr;
    const double Z2 = h12 + t30*xr + t33*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr + h13;
    const double dZ2_dkappa_r = -t30*yr + t33*xr;
    const double u1 = Y1*Z2 - Y2*Z1;
    const double du1_dx = -Y2*t12 + Z2*t11;
    const double du1_dy = -Y2*t15 + Z2*t14;
    const double du1_dxr = Y1*t30 - Z1*t29;
    const double du1_dyr = Y1*t33 - Z1*t32;
    const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
    const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
    const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
    const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
    const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
    const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*t12 - Z2*t2;
    const double du2_dy = X2*t15 + Z2*t6;
    const double du2_dxr = -X1*t30 + Z1*t20;
    const double du2_dyr = -X1*t33 - Z1*t24;
    const double du2_domega_l = X2*Y1;
    const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
    const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
    const double du2_domega_r = -X1*Y2;
    const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
    const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*t11 + Y2*t2;
    const double du3_dy = -X2*t14 - Y2*t6;
    const double du3_dxr = X1*t29 - Y1*t20;
    const double du3_dyr = X1*t32 + Y1*t24;
    const double du3_domega_l = -X2*dY1_domega_l;
    const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
    const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
    const double du3_domega_r = X1*dY2_domega_r;
    const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
    const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
    const double v1 = -Y2*bz + Z2*by;
    const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
    const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
    const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
    const double v2 = X2*bz - Z2*bx;
    const double dv2_domega_r = -Y2*bx;
    const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
    const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
    const double v3 = -X2*by + Y2*bx;
    const double dv3_domega_r = bx*dY2_domega_r;
    const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
    const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
    const double t36 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t36*(u1*v1 + u2*v2 + u3*v3);
    const double t37 = t36*u1;
    const double t38 = 2.0*N;
    const double t39 = t36*v1 - t37*t38;
    const double t40 = t36*u2;
    const double t41 = t36*v2 - t38*t40;
    const double t42 = t36*u3;
    const double t43 = t36*v3 - t38*t42;
    const double dN_dx = du1_dx*t39 + du2_dx*t41 + du3_dx*t43;
    const double dN_dy = du1_dy*t39 + du2_dy*t41 + du3_dy*t43;
    const double dN_dxr = du1_dxr*t39 + du2_dxr*t41 + du3_dxr*t43 + dv1_dxr*t37 + dv2_dxr*t40 + dv3_dxr*t42;
    const double dN_dyr = du1_dyr*t39 + du2_dyr*t41 + du3_dyr*t43 + dv1_dyr*t37 + dv2_dyr*t40 + dv3_dyr*t42;
    const double dN_domega_l = du1_domega_l*t39 + du2_domega_l*t41 + du3_domega_l*t43;
    const double dN_dphi_l = du1_dphi_l*t39 + du2_dphi_l*t41 + du3_dphi_l*t43;
    const double dN_dkappa_l = du1_dkappa_l*t39 + du2_dkappa_l*t41 + du3_dkappa_l*t43;
    const double dN_domega_r = du1_domega_r*t39 + du2_domega_r*t41 + du3_domega_r*t43 + dv1_domega_r*t37 + dv2_domega_r*t40 + dv3_domega_r*t42;
    const double dN_dphi_r = du1_dphi_r*t39 + du2_dphi_r*t41 + du3_dphi_r*t43 + dv1_dphi_r*t37 + dv2_dphi_r*t40 + dv3_dphi_r*t42;
    const double dN_dkappa_r = du1_dkappa_r*t39 + du2_dkappa_r*t41 + du3_dkappa_r*t43 + dv1_dkappa_r*t37 + dv2_dkappa_r*t40 + dv3_dkappa_r*t42;
    const double dN_dbx = Y2*t42 - Z2*t40;
    const double dN_dby = -X2*t42 + Z2*t36*u1;
    const double dN_dbz = X2*t40 - Y2*t37;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[39*i + 0] = N*t2 + X1*dN_dx;
    T_D_all[39*i + 1] = -N*t6 + X1*dN_dy;
    T_D_all[39*i + 2] = X1*dN_dxr;
    T_D_all[39*i + 3] = X1*dN_dyr;
    T_D_all[39*i + 4] = X1*dN_domega_l;
    T_D_all[39*i + 5] = N*dX1_dphi_l + X1*dN_dphi_l;
    T_D_all[39*i + 6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    T_D_all[39*i + 7] = X1*dN_domega_r;
    T_D_all[39*i + 8] = X1*dN_dphi_r;
    T_D_all[39*i + 9] = X1*dN_dkappa_r;
    T_D_all[39*i + 10] = X1*dN_dbx;
    T_D_all[39*i + 11] = X1*dN_dby;
    T_D_all[39*i + 12] = X1*dN_dbz;
    T_D_all[39*i + 13] = N*t11 + Y1*dN_dx;
    T_D_all[39*i + 14] = N*t14 + Y1*dN_dy;
    T_D_all[39*i + 15] = Y1*dN_dxr;
    T_D_all[39*i + 16] = Y1*dN_dyr;
    T_D_all[39*i + 17] = N*dY1_domega_l + Y1*dN_domega_l;
    T_D_all[39*i + 18] = N*dY1_dphi_l + Y1*dN_dphi_l;
    T_D_all[39*i + 19] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    T_D_all[39*i + 20] = Y1*dN_domega_r;
    T_D_all[39*i + 21] = Y1*dN_dphi_r;
    T_D_all[39*i + 22] = Y1*dN_dkappa_r;
    T_D_all[39*i + 23] = Y1*dN_dbx;
    T_D_all[39*i + 24] = Y1*dN_dby;
    T_D_all[39*i + 25] = Y1*dN_dbz;
    T_D_all[39*i + 26] = N*t12 + Z1*dN_dx;
    T_D_all[39*i + 27] = N*t15 + Z1*dN_dy;
    T_D_all[39*i + 28] = Z1*dN_dxr;
    T_D_all[39*i + 29] = Z1*dN_dyr;
    T_D_all[39*i + 30] = N*Y1 + Z1*dN_domega_l;
    T_D_all[39*i + 31] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    T_D_all[39*i + 32] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
    T_D_all[39*i + 33] = Z1*dN_domega_r;
    T_D_all[39*i + 34] = Z1*dN_dphi_r;
    T_D_all[39*i + 35] = Z1*dN_dkappa_r;
    T_D_all[39*i + 36] = Z1*dN_dbx;
    T_D_all[39*i + 37] = Z1*dN_dby;
    T_D_all[39*i + 38] = Z1*dN_dbz;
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
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double a1_l = t0*t1;
  const double t2 = sin(kappa_l);
  const double a2_l = -t1*t2;
  const double t3 = sin(phi_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t10 = cos(phi_r);
  const double t9 = cos(kappa_r);
  const double a1_r = t10*t9;
  const double t11 = sin(kappa_r);
  const double a2_r = -t10*t11;
  const double t12 = sin(phi_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t5 = sin(kappa_l);
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t3 = sin(phi_l);
  const double db3_l_dphi_l = t10*t3;
  const double t9 = cos(omega_l);
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t23 = sin(kappa_r);
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t21 = sin(phi_r);
  const double db3_r_dphi_r = t21*t28;
  const double t27 = cos(omega_r);
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t4 = t0*t3;
  const double t8 = t3*t5;
  const double t11 = t10*t4 + t5*t9;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t15 = t0*t10 + t8*t9;
  const double t17 = t1*t9;
  const double t22 = t18*t21;
  const double t26 = t21*t23;
  const double t29 = t22*t28 + t23*t27;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t33 = t18*t28 + t26*t27;
  const double t35 = t19*t27;
  const double dv1_dxr = by*t30 - bz*t29;
  const double dv1_dyr = by*t33 - bz*t32;
  const double dv1_df = -by*t35 + bz*t34;
  const double dv2_dxr = -bx*t30 + bz*t20;
  const double dv2_dyr = -bx*t33 - bz*t24;
  const double dv2_df = bx*t35 - bz*t21;
  const double dv3_dxr = bx*t29 - by*t20;
  const double dv3_dyr = bx*t32 + by*t24;
  const double dv3_df = -bx*t34 + by*t21;
  const double X1 = -f_*t3 + t2*x - t6*y;
  const double dX1_dphi_l = -f_*t1 - t4*x + t8*y;
  const double dX1_dkappa_l = -t2*y - t6*x;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = f_*t17 - t12*x - t15*y;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = -t11*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = -t12*y + t15*x;
  const double X2 = -f_*t21 + t20*xr - t24*yr;
  const double dX2_dphi_r = -f_*t19 - t22*xr + t26*yr;
  const double dX2_dkappa_r = -t20*yr - t24*xr;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = f_*t35 - t30*xr - t33*yr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = -t29*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = -t30*yr + t33*xr;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*t12 + Z2*t11;
  const double du1_dy = -Y2*t15 + Z2*t14;
  const double du1_dxr = Y1*t30 - Z1*t29;
  const double du1_dyr = Y1*t33 - Z1*t32;
  const double du1_df = -Y1*t35 + Y2*t17 + Z1*t34 - Z2*t16;
  const double du1_domega_l = -Y1*Y2 + Z2*dY1_domega_l;
  const double du1_dphi_l = -Y2*dZ1_dphi_l + Z2*dY1_dphi_l;
  const double du1_dkappa_l = -Y2*dZ1_dkappa_l + Z2*dY1_dkappa_l;
  const double du1_domega_r = Y1*Y2 - Z1*dY2_domega_r;
  const double du1_dphi_r = Y1*dZ2_dphi_r - Z1*dY2_dphi_r;
  const double du1_dkappa_r = Y1*dZ2_dkappa_r - Z1*dY2_dkappa_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*t12 - Z2*t2;
  const double du2_dy = X2*t15 + Z2*t6;
  const double du2_dxr = -X1*t30 + Z1*t20;
  const double du2_dyr = -X1*t33 - Z1*t24;
  const double du2_df = X1*t35 - X2*t17 - Z1*t21 + Z2*t3;
  const double du2_domega_l = X2*Y1;
  const double du2_dphi_l = X2*dZ1_dphi_l - Z2*dX1_dphi_l;
  const double du2_dkappa_l = X2*dZ1_dkappa_l - Z2*dX1_dkappa_l;
  const double du2_domega_r = -X1*Y2;
  const double du2_dphi_r = -X1*dZ2_dphi_r + Z1*dX2_dphi_r;
  const double du2_dkappa_r = -X1*dZ2_dkappa_r + Z1*dX2_dkappa_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*t11 + Y2*t2;
  const double du3_dy = -X2*t14 - Y2*t6;
  const double du3_dxr = X1*t29 - Y1*t20;
  const double du3_dyr = X1*t32 + Y1*t24;
  const double du3_df = -X1*t34 + X2*t16 + Y1*t21 - Y2*t3;
  const double du3_domega_l = -X2*dY1_domega_l;
  const double du3_dphi_l = -X2*dY1_dphi_l + Y2*dX1_dphi_l;
  const double du3_dkappa_l = -X2*dY1_dkappa_l + Y2*dX1_dkappa_l;
  const double du3_domega_r = X1*dY2_domega_r;
  const double du3_dphi_r = X1*dY2_dphi_r - Y1*dX2_dphi_r;
  const double du3_dkappa_r = X1*dY2_dkappa_r - Y1*dX2_dkappa_r;
  const double v1 = -Y2*bz + Z2*by;
  const double dv1_domega_r = Y2*by - bz*dY2_domega_r;
  const double dv1_dphi_r = by*dZ2_dphi_r - bz*dY2_dphi_r;
  const double dv1_dkappa_r = by*dZ2_dkappa_r - bz*dY2_dkappa_r;
  const double v2 = X2*bz - Z2*bx;
  const double dv2_domega_r = -Y2*bx;
  const double dv2_dphi_r = -bx*dZ2_dphi_r + bz*dX2_dphi_r;
  const double dv2_dkappa_r = -bx*dZ2_dkappa_r + bz*dX2_dkappa_r;
  const double v3 = -X2*by + Y2*bx;
  const double dv3_domega_r = bx*dY2_domega_r;
  const double dv3_dphi_r = bx*dY2_dphi_r - by*dX2_dphi_r;
  const double dv3_dkappa_r = bx*dY2_dkappa_r - by*dX2_dkappa_r;
  const double t36 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t36*(u1*v1 + u2*v2 + u3*v3);
  const double t37 = t36*u1;
  const double t38 = 2.0*N;
  const double t39 = t36*v1 - t37*t38;
  const double t40 = t36*u2;
  const double t41 = t36*v2 - t38*t40;
  const double t42 = t36*u3;
  const double t43 = t36*v3 - t38*t42;
  const double dN_dx = du1_dx*t39 + du2_dx*t41 + du3_dx*t43;
  const double dN_dy = du1_dy*t39 + du2_dy*t41 + du3_dy*t43;
  const double dN_dxr = du1_dxr*t39 + du2_dxr*t41 + du3_dxr*t43 + dv1_dxr*t37 + dv2_dxr*t40 + dv3_dxr*t42;
  const double dN_dyr = du1_dyr*t39 + du2_dyr*t41 + du3_dyr*t43 + dv1_dyr*t37 + dv2_dyr*t40 + dv3_dyr*t42;
  const double dN_df = du1_df*t39 + du2_df*t41 + du3_df*t43 + dv1_df*t37 + dv2_df*t40 + dv3_df*t42;
  const double dN_domega_l = du1_domega_l*t39 + du2_domega_l*t41 + du3_domega_l*t43;
  const double dN_dphi_l = du1_dphi_l*t39 + du2_dphi_l*t41 + du3_dphi_l*t43;
  const double dN_dkappa_l = du1_dkappa_l*t39 + du2_dkappa_l*t41 + du3_dkappa_l*t43;
  const double dN_domega_r = du1_domega_r*t39 + du2_domega_r*t41 + du3_domega_r*t43 + dv1_domega_r*t37 + dv2_domega_r*t40 + dv3_domega_r*t42;
  const double dN_dphi_r = du1_dphi_r*t39 + du2_dphi_r*t41 + du3_dphi_r*t43 + dv1_dphi_r*t37 + dv2_dphi_r*t40 + dv3_dphi_r*t42;
  const double dN_dkappa_r = du1_dkappa_r*t39 + du2_dkappa_r*t41 + du3_dkappa_r*t43 + dv1_dkappa_r*t37 + dv2_dkappa_r*t40 + dv3_dkappa_r*t42;
  const double dN_dbx = Y2*t42 - Z2*t40;
  const double dN_dby = -X2*t42 + Z2*t36*u1;
  const double dN_dbz = X2*t40 - Y2*t37;
  if (res[0]) {
    res[0][0] = N*t2 + X1*dN_dx;
    res[0][1] = N*t11 + Y1*dN_dx;
    res[0][2] = N*t12 + Z1*dN_dx;
    res[0][3] = -N*t6 + X1*dN_dy;
    res[0][4] = N*t14 + Y1*dN_dy;
    res[0][5] = N*t15 + Z1*dN_dy;
    res[0][6] = X1*dN_dxr;
    res[0][7] = Y1*dN_dxr;
    res[0][8] = Z1*dN_dxr;
    res[0][9] = X1*dN_dyr;
    res[0][10] = Y1*dN_dyr;
    res[0][11] = Z1*dN_dyr;
  }
  if (res[1]) {
    res[1][0] = -N*t3 + X1*dN_df;
    res[1][1] = -N*t16 + Y1*dN_df;
    res[1][2] = -N*t17 + Z1*dN_df;
  }
  if (res[2]) {
    res[2][0] = X1*dN_domega_l;
    res[2][1] = N*dY1_domega_l + Y1*dN_domega_l;
    res[2][2] = N*Y1 + Z1*dN_domega_l;
    res[2][3] = N*dX1_dphi_l + X1*dN_dphi_l;
    res[2][4] = N*dY1_dphi_l + Y1*dN_dphi_l;
    res[2][5] = N*dZ1_dphi_l + Z1*dN_dphi_l;
    res[2][6] = N*dX1_dkappa_l + X1*dN_dkappa_l;
    res[2][7] = N*dY1_dkappa_l + Y1*dN_dkappa_l;
    res[2][8] = N*dZ1_dkappa_l + Z1*dN_dkappa_l;
  }
  if (res[3]) {
    res[3][0] = X1*dN_domega_r;
    res[3][1] = Y1*dN_domega_r;
    res[3][2] = Z1*dN_domega_r;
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
 * Operations: 63 add/sub, 122 mul, 1 div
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t0 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t0*(u1*v1 + u2*v2 + u3*v3);
  const double t1 = t0*u1;
  const double t2 = 2.0*N;
  const double t3 = t0*v1 - t1*t2;
  const double t4 = t0*u2;
  const double t5 = t0*v2 - t2*t4;
  const double t6 = t0*u3;
  const double t7 = t0*v3 - t2*t6;
  const double dN_dx = du1_dx*t3 + du2_dx*t5 + du3_dx*t7;
  const double dN_dy = du1_dy*t3 + du2_dy*t5 + du3_dy*t7;
  const double dN_dxr = du1_dxr*t3 + du2_dxr*t5 + du3_dxr*t7 + dv1_dxr*t1 + dv2_dxr*t4 + dv3_dxr*t6;
  const double dN_dyr = du1_dyr*t3 + du2_dyr*t5 + du3_dyr*t7 + dv1_dyr*t1 + dv2_dyr*t4 + dv3_dyr*t6;
  /* outputs */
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
}

void phototri_model_point_rot_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs) {
  size_t i;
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t0 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t0*(u1*v1 + u2*v2 + u3*v3);
    const double t1 = t0*u1;
    const double t2 = 2.0*N;
    const double t3 = t0*v1 - t1*t2;
    const double t4 = t0*u2;
    const double t5 = t0*v2 - t2*t4;
    const double t6 = t0*u3;
    const double t7 = t0*v3 - t2*t6;
    const double dN_dx = du1_dx*t3 + du2_dx*t5 + du3_dx*t7;
    const double dN_dy = du1_dy*t3 + du2_dy*t5 + du3_dy*t7;
    const double dN_dxr = du1_dxr*t3 + du2_dxr*t5 + du3_dxr*t7 + dv1_dxr*t1 + dv2_dxr*t4 + dv3_dxr*t6;
    const double dN_dyr = du1_dyr*t3 + du2_dyr*t5 + du3_dyr*t7 + dv1_dyr*t1 + dv2_dyr*t4 + dv3_dyr*t6;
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv1_df = b3_r*bz - by*c3_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv2_df = -a3_r*bz + bx*c3_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double dv3_df = a3_r*by - b3_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double du1_df = -Y1*c3_r + Y2*c3_l + Z1*b3_r - Z2*b3_l;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double du2_df = X1*c3_r - X2*c3_l - Z1*a3_r + Z2*a3_l;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double du3_df = -X1*b3_r + X2*b3_l + Y1*a3_r - Y2*a3_l;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t27*(u1*v1 + u2*v2 + u3*v3);
  const double t28 = t27*u1;
  const double t29 = 2.0*N;
  const double t30 = t27*v1 - t28*t29;
  const double t31 = t27*u2;
  const double t32 = t27*v2 - t29*t31;
  const double t33 = t27*u3;
  const double t34 = t27*v3 - t29*t33;
  const double dN_dx = du1_dx*t30 + du2_dx*t32 + du3_dx*t34;
  const double dN_dy = du1_dy*t30 + du2_dy*t32 + du3_dy*t34;
  const double dN_dxr = du1_dxr*t30 + du2_dxr*t32 + du3_dxr*t34 + dv1_dxr*t28 + dv2_dxr*t31 + dv3_dxr*t33;
  const double dN_dyr = du1_dyr*t30 + du2_dyr*t32 + du3_dyr*t34 + dv1_dyr*t28 + dv2_dyr*t31 + dv3_dyr*t33;
  const double dN_df = du1_df*t30 + du2_df*t32 + du3_df*t34 + dv1_df*t28 + dv2_df*t31 + dv3_df*t33;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = -t0*t32 + t3*t34;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = -t1*t32 + t34*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = t2*t32 - t34*t5;
  const double t12 = X2*x;
  const double dN_db1_l = t0*t30 - t12*t34;
  const double t13 = X2*y;
  const double dN_db2_l = t1*t30 - t13*t34;
  const double t14 = X2*f_;
  const double dN_db3_l = t14*t34 - t2*t30;
  const double dN_dc1_l = t12*t32 - t3*t30;
  const double dN_dc2_l = t13*t32 - t30*t4;
  const double dN_dc3_l = -t14*t32 + t30*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t31 - t21*t33 + t32*t6 - t34*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = -t10*t34 + t19*t31 - t22*t33 + t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = t11*t34 - t20*t31 + t23*t33 - t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = t15*t34 - t18*t28 + t24*t33 - t30*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = t16*t34 - t19*t28 + t25*t33 - t30*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = -t17*t34 + t20*t28 - t26*t33 + t30*t8;
  const double dN_dc1_r = -t15*t32 + t21*t28 - t24*t31 + t30*t9;
  const double dN_dc2_r = t10*t30 - t16*t32 + t22*t28 - t25*t31;
  const double dN_dc3_r = -t11*t30 + t17*t32 - t23*t28 + t26*t31;
  const double dN_dbx = Y2*t33 - Z2*t31;
  const double dN_dby = -X2*t33 + Z2*t27*u1;
  const double dN_dbz = X2*t31 - Y2*t28;
  const double t35 = N*x;
  const double t36 = N*y;
  const double t37 = N*f_;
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
    res[2][0] = X1*dN_da1_l + t35;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t36;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t37;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t35;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t36;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t37;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t35;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t36;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t37;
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
 * Operations: 111 add/sub, 276 mul, 1 div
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t27*(u1*v1 + u2*v2 + u3*v3);
  const double t28 = t27*u1;
  const double t29 = 2.0*N;
  const double t30 = t27*v1 - t28*t29;
  const double t31 = t27*u2;
  const double t32 = t27*v2 - t29*t31;
  const double t33 = t27*u3;
  const double t34 = t27*v3 - t29*t33;
  const double dN_dx = du1_dx*t30 + du2_dx*t32 + du3_dx*t34;
  const double dN_dy = du1_dy*t30 + du2_dy*t32 + du3_dy*t34;
  const double dN_dxr = du1_dxr*t30 + du2_dxr*t32 + du3_dxr*t34 + dv1_dxr*t28 + dv2_dxr*t31 + dv3_dxr*t33;
  const double dN_dyr = du1_dyr*t30 + du2_dyr*t32 + du3_dyr*t34 + dv1_dyr*t28 + dv2_dyr*t31 + dv3_dyr*t33;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = -t0*t32 + t3*t34;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = -t1*t32 + t34*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = t2*t32 - t34*t5;
  const double t12 = X2*x;
  const double dN_db1_l = t0*t30 - t12*t34;
  const double t13 = X2*y;
  const double dN_db2_l = t1*t30 - t13*t34;
  const double t14 = X2*f_;
  const double dN_db3_l = t14*t34 - t2*t30;
  const double dN_dc1_l = t12*t32 - t3*t30;
  const double dN_dc2_l = t13*t32 - t30*t4;
  const double dN_dc3_l = -t14*t32 + t30*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t31 - t21*t33 + t32*t6 - t34*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = -t10*t34 + t19*t31 - t22*t33 + t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = t11*t34 - t20*t31 + t23*t33 - t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = t15*t34 - t18*t28 + t24*t33 - t30*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = t16*t34 - t19*t28 + t25*t33 - t30*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = -t17*t34 + t20*t28 - t26*t33 + t30*t8;
  const double dN_dc1_r = -t15*t32 + t21*t28 - t24*t31 + t30*t9;
  const double dN_dc2_r = t10*t30 - t16*t32 + t22*t28 - t25*t31;
  const double dN_dc3_r = -t11*t30 + t17*t32 - t23*t28 + t26*t31;
  const double dN_dbx = Y2*t33 - Z2*t31;
  const double dN_dby = -X2*t33 + Z2*t27*u1;
  const double dN_dbz = X2*t31 - Y2*t28;
  const double t35 = N*x;
  const double t36 = N*y;
  const double t37 = N*f_;
  /* outputs */
  T[0] = N*X1;
  T[1] = N*Y1;
  T[2] = N*Z1;
  T_D_all[0] = N*a1_l + X1*dN_dx;
  T_D_all[1] = N*a2_l + X1*dN_dy;
  T_D_all[2] = X1*dN_dxr;
  T_D_all[3] = X1*dN_dyr;
  T_D_all[4] = X1*dN_da1_l + t35;
  T_D_all[5] = X1*dN_da2_l + t36;
  T_D_all[6] = X1*dN_da3_l - t37;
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
  T_D_all[32] = Y1*dN_db1_l + t35;
  T_D_all[33] = Y1*dN_db2_l + t36;
  T_D_all[34] = Y1*dN_db3_l - t37;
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
  T_D_all[60] = Z1*dN_dc1_l + t35;
  T_D_all[61] = Z1*dN_dc2_l + t36;
  T_D_all[62] = Z1*dN_dc3_l - t37;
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
}

void phototri_model_point_rot_full_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all) {
  size_t i;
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double h0 = -a3_l*f_;
  const double h1 = -b3_l*f_;
  const double h2 = -c3_l*f_;
  const double h3 = -a3_r*f_;
  const double h4 = -b3_r*f_;
  const double h5 = -c3_r*f_;
  for (i = 0; i < n; ++i) {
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
    const double du1_dx = -Y2*c1_l + Z2*b1_l;
    const double du1_dy = -Y2*c2_l + Z2*b2_l;
    const double du1_dxr = Y1*c1_r - Z1*b1_r;
    const double du1_dyr = Y1*c2_r - Z1*b2_r;
    const double u2 = -X1*Z2 + X2*Z1;
    const double du2_dx = X2*c1_l - Z2*a1_l;
    const double du2_dy = X2*c2_l - Z2*a2_l;
    const double du2_dxr = -X1*c1_r + Z1*a1_r;
    const double du2_dyr = -X1*c2_r + Z1*a2_r;
    const double u3 = X1*Y2 - X2*Y1;
    const double du3_dx = -X2*b1_l + Y2*a1_l;
    const double du3_dy = -X2*b2_l + Y2*a2_l;
    const double du3_dxr = X1*b1_r - Y1*a1_r;
    const double du3_dyr = X1*b2_r - Y1*a2_r;
    const double v1 = -Y2*bz + Z2*by;
    const double v2 = X2*bz - Z2*bx;
    const double v3 = -X2*by + Y2*bx;
    const double t27 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
    const double N = t27*(u1*v1 + u2*v2 + u3*v3);
    const double t28 = t27*u1;
    const double t29 = 2.0*N;
    const double t30 = t27*v1 - t28*t29;
    const double t31 = t27*u2;
    const double t32 = t27*v2 - t29*t31;
    const double t33 = t27*u3;
    const double t34 = t27*v3 - t29*t33;
    const double dN_dx = du1_dx*t30 + du2_dx*t32 + du3_dx*t34;
    const double dN_dy = du1_dy*t30 + du2_dy*t32 + du3_dy*t34;
    const double dN_dxr = du1_dxr*t30 + du2_dxr*t32 + du3_dxr*t34 + dv1_dxr*t28 + dv2_dxr*t31 + dv3_dxr*t33;
    const double dN_dyr = du1_dyr*t30 + du2_dyr*t32 + du3_dyr*t34 + dv1_dyr*t28 + dv2_dyr*t31 + dv3_dyr*t33;
    const double t0 = Z2*x;
    const double t3 = Y2*x;
    const double dN_da1_l = -t0*t32 + t3*t34;
    const double t1 = Z2*y;
    const double t4 = Y2*y;
    const double dN_da2_l = -t1*t32 + t34*t4;
    const double t2 = Z2*f_;
    const double t5 = Y2*f_;
    const double dN_da3_l = t2*t32 - t34*t5;
    const double t12 = X2*x;
    const double dN_db1_l = t0*t30 - t12*t34;
    const double t13 = X2*y;
    const double dN_db2_l = t1*t30 - t13*t34;
    const double t14 = X2*f_;
    const double dN_db3_l = t14*t34 - t2*t30;
    const double dN_dc1_l = t12*t32 - t3*t30;
    const double dN_dc2_l = t13*t32 - t30*t4;
    const double dN_dc3_l = -t14*t32 + t30*t5;
    const double t18 = bz*xr;
    const double t21 = by*xr;
    const double t6 = Z1*xr;
    const double t9 = Y1*xr;
    const double dN_da1_r = t18*t31 - t21*t33 + t32*t6 - t34*t9;
    const double t10 = Y1*yr;
    const double t19 = bz*yr;
    const double t22 = by*yr;
    const double t7 = Z1*yr;
    const double dN_da2_r = -t10*t34 + t19*t31 - t22*t33 + t32*t7;
    const double t11 = Y1*f_;
    const double t8 = Z1*f_;
    const double dN_da3_r = t11*t34 - t20*t31 + t23*t33 - t32*t8;
    const double t15 = X1*xr;
    const double t24 = bx*xr;
    const double dN_db1_r = t15*t34 - t18*t28 + t24*t33 - t30*t6;
    const double t16 = X1*yr;
    const double t25 = bx*yr;
    const double dN_db2_r = t16*t34 - t19*t28 + t25*t33 - t30*t7;
    const double t17 = X1*f_;
    const double dN_db3_r = -t17*t34 + t20*t28 - t26*t33 + t30*t8;
    const double dN_dc1_r = -t15*t32 + t21*t28 - t24*t31 + t30*t9;
    const double dN_dc2_r = t10*t30 - t16*t32 + t22*t28 - t25*t31;
    const double dN_dc3_r = -t11*t30 + t17*t32 - t23*t28 + t26*t31;
    const double dN_dbx = Y2*t33 - Z2*t31;
    const double dN_dby = -X2*t33 + Z2*t27*u1;
    const double dN_dbz = X2*t31 - Y2*t28;
    const double t35 = N*x;
    const double t36 = N*y;
    const double t37 = N*f_;
    T[3*i + 0] = N*X1;
    T[3*i + 1] = N*Y1;
    T[3*i + 2] = N*Z1;
    T_D_all[75*i + 0] = N*a1_l + X1*dN_dx;
    T_D_all[75*i + 1] = N*a2_l + X1*dN_dy;
    T_D_all[75*i + 2] = X1*dN_dxr;
    T_D_all[75*i + 3] = X1*dN_dyr;
    T_D_all[75*i + 4] = X1*dN_da1_l + t35;
    T_D_all[75*i + 5] = X1*dN_da2_l + t36;
    T_D_all[75*i + 6] = X1*dN_da3_l - t37;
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
    T_D_all[75*i + 32] = Y1*dN_db1_l + t35;
    T_D_all[75*i + 33] = Y1*dN_db2_l + t36;
    T_D_all[75*i + 34] = Y1*dN_db3_l - t37;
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
    T_D_all[75*i + 60] = Z1*dN_dc1_l + t35;
    T_D_all[75*i + 61] = Z1*dN_dc2_l + t36;
    T_D_all[75*i + 62] = Z1*dN_dc3_l - t37;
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
  const double N = (u1*v1 + u2*v2 + u3*v3)/((u1*u1) + (u2*u2) + (u3*u3));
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
  const double dv1_dxr = -b1_r*bz + by*c1_r;
  const double dv1_dyr = -b2_r*bz + by*c2_r;
  const double dv1_df = b3_r*bz - by*c3_r;
  const double dv2_dxr = a1_r*bz - bx*c1_r;
  const double dv2_dyr = a2_r*bz - bx*c2_r;
  const double dv2_df = -a3_r*bz + bx*c3_r;
  const double dv3_dxr = -a1_r*by + b1_r*bx;
  const double dv3_dyr = -a2_r*by + b2_r*bx;
  const double dv3_df = a3_r*by - b3_r*bx;
  const double t20 = bz*f_;
  const double t23 = by*f_;
  const double t26 = bx*f_;
  const double X1 = a1_l*x + a2_l*y - a3_l*f_;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  const double u1 = Y1*Z2 - Y2*Z1;
  const double du1_dx = -Y2*c1_l + Z2*b1_l;
  const double du1_dy = -Y2*c2_l + Z2*b2_l;
  const double du1_dxr = Y1*c1_r - Z1*b1_r;
  const double du1_dyr = Y1*c2_r - Z1*b2_r;
  const double du1_df = -Y1*c3_r + Y2*c3_l + Z1*b3_r - Z2*b3_l;
  const double u2 = -X1*Z2 + X2*Z1;
  const double du2_dx = X2*c1_l - Z2*a1_l;
  const double du2_dy = X2*c2_l - Z2*a2_l;
  const double du2_dxr = -X1*c1_r + Z1*a1_r;
  const double du2_dyr = -X1*c2_r + Z1*a2_r;
  const double du2_df = X1*c3_r - X2*c3_l - Z1*a3_r + Z2*a3_l;
  const double u3 = X1*Y2 - X2*Y1;
  const double du3_dx = -X2*b1_l + Y2*a1_l;
  const double du3_dy = -X2*b2_l + Y2*a2_l;
  const double du3_dxr = X1*b1_r - Y1*a1_r;
  const double du3_dyr = X1*b2_r - Y1*a2_r;
  const double du3_df = -X1*b3_r + X2*b3_l + Y1*a3_r - Y2*a3_l;
  const double v1 = -Y2*bz + Z2*by;
  const double v2 = X2*bz - Z2*bx;
  const double v3 = -X2*by + Y2*bx;
  const double t27 = (1.0/((u1*u1) + (u2*u2) + (u3*u3)));
  const double N = t27*(u1*v1 + u2*v2 + u3*v3);
  const double t28 = t27*u1;
  const double t29 = 2.0*N;
  const double t30 = t27*v1 - t28*t29;
  const double t31 = t27*u2;
  const double t32 = t27*v2 - t29*t31;
  const double t33 = t27*u3;
  const double t34 = t27*v3 - t29*t33;
  const double dN_dx = du1_dx*t30 + du2_dx*t32 + du3_dx*t34;
  const double dN_dy = du1_dy*t30 + du2_dy*t32 + du3_dy*t34;
  const double dN_dxr = du1_dxr*t30 + du2_dxr*t32 + du3_dxr*t34 + dv1_dxr*t28 + dv2_dxr*t31 + dv3_dxr*t33;
  const double dN_dyr = du1_dyr*t30 + du2_dyr*t32 + du3_dyr*t34 + dv1_dyr*t28 + dv2_dyr*t31 + dv3_dyr*t33;
  const double dN_df = du1_df*t30 + du2_df*t32 + du3_df*t34 + dv1_df*t28 + dv2_df*t31 + dv3_df*t33;
  const double t0 = Z2*x;
  const double t3 = Y2*x;
  const double dN_da1_l = -t0*t32 + t3*t34;
  const double t1 = Z2*y;
  const double t4 = Y2*y;
  const double dN_da2_l = -t1*t32 + t34*t4;
  const double t2 = Z2*f_;
  const double t5 = Y2*f_;
  const double dN_da3_l = t2*t32 - t34*t5;
  const double t12 = X2*x;
  const double dN_db1_l = t0*t30 - t12*t34;
  const double t13 = X2*y;
  const double dN_db2_l = t1*t30 - t13*t34;
  const double t14 = X2*f_;
  const double dN_db3_l = t14*t34 - t2*t30;
  const double dN_dc1_l = t12*t32 - t3*t30;
  const double dN_dc2_l = t13*t32 - t30*t4;
  const double dN_dc3_l = -t14*t32 + t30*t5;
  const double t18 = bz*xr;
  const double t21 = by*xr;
  const double t6 = Z1*xr;
  const double t9 = Y1*xr;
  const double dN_da1_r = t18*t31 - t21*t33 + t32*t6 - t34*t9;
  const double t10 = Y1*yr;
  const double t19 = bz*yr;
  const double t22 = by*yr;
  const double t7 = Z1*yr;
  const double dN_da2_r = -t10*t34 + t19*t31 - t22*t33 + t32*t7;
  const double t11 = Y1*f_;
  const double t8 = Z1*f_;
  const double dN_da3_r = t11*t34 - t20*t31 + t23*t33 - t32*t8;
  const double t15 = X1*xr;
  const double t24 = bx*xr;
  const double dN_db1_r = t15*t34 - t18*t28 + t24*t33 - t30*t6;
  const double t16 = X1*yr;
  const double t25 = bx*yr;
  const double dN_db2_r = t16*t34 - t19*t28 + t25*t33 - t30*t7;
  const double t17 = X1*f_;
  const double dN_db3_r = -t17*t34 + t20*t28 - t26*t33 + t30*t8;
  const double dN_dc1_r = -t15*t32 + t21*t28 - t24*t31 + t30*t9;
  const double dN_dc2_r = t10*t30 - t16*t32 + t22*t28 - t25*t31;
  const double dN_dc3_r = -t11*t30 + t17*t32 - t23*t28 + t26*t31;
  const double dN_dbx = Y2*t33 - Z2*t31;
  const double dN_dby = -X2*t33 + Z2*t27*u1;
  const double dN_dbz = X2*t31 - Y2*t28;
  const double t35 = N*x;
  const double t36 = N*y;
  const double t37 = N*f_;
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
    res[2][0] = X1*dN_da1_l + t35;
    res[2][1] = Y1*dN_da1_l;
    res[2][2] = Z1*dN_da1_l;
    res[2][3] = X1*dN_da2_l + t36;
    res[2][4] = Y1*dN_da2_l;
    res[2][5] = Z1*dN_da2_l;
    res[2][6] = X1*dN_da3_l - t37;
    res[2][7] = Y1*dN_da3_l;
    res[2][8] = Z1*dN_da3_l;
    res[2][9] = X1*dN_db1_l;
    res[2][10] = Y1*dN_db1_l + t35;
    res[2][11] = Z1*dN_db1_l;
    res[2][12] = X1*dN_db2_l;
    res[2][13] = Y1*dN_db2_l + t36;
    res[2][14] = Z1*dN_db2_l;
    res[2][15] = X1*dN_db3_l;
    res[2][16] = Y1*dN_db3_l - t37;
    res[2][17] = Z1*dN_db3_l;
    res[2][18] = X1*dN_dc1_l;
    res[2][19] = Y1*dN_dc1_l;
    res[2][20] = Z1*dN_dc1_l + t35;
    res[2][21] = X1*dN_dc2_l;
    res[2][22] = Y1*dN_dc2_l;
    res[2][23] = Z1*dN_dc2_l + t36;
    res[2][24] = X1*dN_dc3_l;
    res[2][25] = Y1*dN_dc3_l;
    res[2][26] = Z1*dN_dc3_l - t37;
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

