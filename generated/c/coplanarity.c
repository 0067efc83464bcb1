/* generated from derive/coplanarity.py by templates/c/family.c.jinja; do not edit; run `make generate`. */
#include "coplanarity.h"

#include <math.h>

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
  const double t2 = sin(omega_l);
  const double t4 = sin(kappa_l);
  const double db1_l_domega_l = -t2*t4;
  const double t1 = cos(kappa_l);
  const double db2_l_domega_l = -t1*t2;
  const double t12 = cos(omega_l);
  const double t18 = t12*t4;
  const double db2_l_dkappa_l = -t18;
  const double b3_l = -t2;
  const double db3_l_domega_l = -t12;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = sin(omega_r);
  const double t25 = sin(kappa_r);
  const double db1_r_domega_r = -t23*t25;
  const double t22 = cos(kappa_r);
  const double db2_r_domega_r = -t22*t23;
  const double t33 = cos(omega_r);
  const double t39 = t25*t33;
  const double db2_r_dkappa_r = -t39;
  const double b3_r = -t23;
  const double db3_r_domega_r = -t33;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t19 = t1*t12;
  const double t3 = sin(alpha_l);
  const double t8 = t1*t3;
  const double t10 = t2*t9 + t8;
  const double t17 = t0*t12;
  const double t5 = t3*t4;
  const double t15 = -t14*t2 + t5;
  const double t20 = -t15;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t11 = -t10;
  const double t40 = t22*t33;
  const double t24 = sin(alpha_r);
  const double t29 = t22*t24;
  const double t31 = t23*t30 + t29;
  const double t38 = t21*t33;
  const double t26 = t24*t25;
  const double t36 = -t23*t35 + t26;
  const double t41 = -t36;
  const double t27 = -t21*t22 + t23*t26;
  const double t28 = -t27;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t32 = -t31;
  const double Y1 = -b3_l*f_ + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y - db3_l_domega_l*f_;
  const double dY1_dkappa_l = db2_l_dkappa_l*y + t19*x;
  const double Z1 = -f_*t17 + t10*x + t20*y;
  const double dZ1_dalpha_l = -f_*t16 + t13*y + t7*x;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = t11*y + t20*x;
  const double Y2 = -b3_r*f_ + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr + t41*yr;
  const double dZ2_dalpha_r = -f_*t37 + t28*xr + t34*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = t32*yr + t41*xr;
  const double t42 = Y2*bx_;
  const double t43 = Y1*bx_;
  const double t44 = Z1*bx_;
  /* outputs */
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  F_D_angles[0] = -dZ1_dalpha_l*t42;
  F_D_angles[1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
  F_D_angles[2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
  F_D_angles[3] = dZ2_dalpha_r*t43;
  F_D_angles[4] = -dY2_domega_r*t44 + dZ2_domega_r*t43;
  F_D_angles[5] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
  F_D_obs[0] = Z2*bx_*t18 - t10*t42;
  F_D_obs[1] = Z2*bx_*t19 - t20*t42;
  F_D_obs[2] = t31*t43 - t39*t44;
  F_D_obs[3] = -t40*t44 + t41*t43;
}

void phototri_coplanarity_independent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_l = angles_left[0];
  const double omega_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double t2 = sin(omega_l);
  const double t4 = sin(kappa_l);
  const double db1_l_domega_l = -t2*t4;
  const double t1 = cos(kappa_l);
  const double db2_l_domega_l = -t1*t2;
  const double t12 = cos(omega_l);
  const double t18 = t12*t4;
  const double db2_l_dkappa_l = -t18;
  const double b3_l = -t2;
  const double db3_l_domega_l = -t12;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = sin(omega_r);
  const double t25 = sin(kappa_r);
  const double db1_r_domega_r = -t23*t25;
  const double t22 = cos(kappa_r);
  const double db2_r_domega_r = -t22*t23;
  const double t33 = cos(omega_r);
  const double t39 = t25*t33;
  const double db2_r_dkappa_r = -t39;
  const double b3_r = -t23;
  const double db3_r_domega_r = -t33;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t19 = t1*t12;
  const double t3 = sin(alpha_l);
  const double t8 = t1*t3;
  const double t10 = t2*t9 + t8;
  const double t17 = t0*t12;
  const double t5 = t3*t4;
  const double t15 = -t14*t2 + t5;
  const double t20 = -t15;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t11 = -t10;
  const double t40 = t22*t33;
  const double t24 = sin(alpha_r);
  const double t29 = t22*t24;
  const double t31 = t23*t30 + t29;
  const double t38 = t21*t33;
  const double t26 = t24*t25;
  const double t36 = -t23*t35 + t26;
  const double t41 = -t36;
  const double t27 = -t21*t22 + t23*t26;
  const double t28 = -t27;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t32 = -t31;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double Y1 = -b3_l*f_ + t18*x + t19*y;
    const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y - db3_l_domega_l*f_;
    const double dY1_dkappa_l = db2_l_dkappa_l*y + t19*x;
    const double Z1 = -f_*t17 + t10*x + t20*y;
    const double dZ1_dalpha_l = -f_*t16 + t13*y + t7*x;
    const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
    const double dZ1_dkappa_l = t11*y + t20*x;
    const double Y2 = -b3_r*f_ + t39*xr + t40*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
    const double dY2_dkappa_r = db2_r_dkappa_r*yr + t40*xr;
    const double Z2 = -f_*t38 + t31*xr + t41*yr;
    const double dZ2_dalpha_r = -f_*t37 + t28*xr + t34*yr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
    const double dZ2_dkappa_r = t32*yr + t41*xr;
    const double t42 = Y2*bx_;
    const double t43 = Y1*bx_;
    const double t44 = Z1*bx_;
    F[1*i + 0] = bx_*(Y1*Z2 - Y2*Z1);
    F_D_angles[6*i + 0] = -dZ1_dalpha_l*t42;
    F_D_angles[6*i + 1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
    F_D_angles[6*i + 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
    F_D_angles[6*i + 3] = dZ2_dalpha_r*t43;
    F_D_angles[6*i + 4] = -dY2_domega_r*t44 + dZ2_domega_r*t43;
    F_D_angles[6*i + 5] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43;
    F_D_obs[4*i + 0] = Z2*bx_*t18 - t10*t42;
    F_D_obs[4*i + 1] = Z2*bx_*t19 - t20*t42;
    F_D_obs[4*i + 2] = t31*t43 - t39*t44;
    F_D_obs[4*i + 3] = -t40*t44 + t41*t43;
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
  const double t4 = sin(kappa_l);
  const double t8 = cos(omega_l);
  const double b1_l = t4*t8;
  const double t1 = cos(kappa_l);
  const double b2_l = t1*t8;
  const double t2 = sin(omega_l);
  const double b3_l = -t2;
  const double t0 = cos(alpha_l);
  const double t6 = t0*t4;
  const double t3 = sin(alpha_l);
  const double t7 = t1*t3;
  const double c1_l = t2*t6 + t7;
  const double t5 = t3*t4;
  const double c2_l = t0*t1*t2 - t5;
  const double c3_l = t0*t8;
  const double t13 = sin(kappa_r);
  const double t17 = cos(omega_r);
  const double b1_r = t13*t17;
  const double t10 = cos(kappa_r);
  const double b2_r = t10*t17;
  const double t11 = sin(omega_r);
  const double b3_r = -t11;
  const double t9 = cos(alpha_r);
  const double t15 = t13*t9;
  const double t12 = sin(alpha_r);
  const double t16 = t10*t12;
  const double c1_r = t11*t15 + t16;
  const double t14 = t12*t13;
  const double c2_r = t10*t11*t9 - t14;
  const double c3_r = t17*t9;
  const double Y1 = b1_l*x + b2_l*y - b3_l*f_;
  const double Z1 = c1_l*x + c2_l*y - c3_l*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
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
  const double t2 = sin(omega_l);
  const double t4 = sin(kappa_l);
  const double db1_l_domega_l = -t2*t4;
  const double t1 = cos(kappa_l);
  const double db2_l_domega_l = -t1*t2;
  const double t12 = cos(omega_l);
  const double t18 = t12*t4;
  const double db2_l_dkappa_l = -t18;
  const double b3_l = -t2;
  const double db3_l_domega_l = -t12;
  const double t0 = cos(alpha_l);
  const double t9 = t0*t4;
  const double dc1_l_domega_l = t12*t9;
  const double t14 = t0*t1;
  const double dc2_l_domega_l = t12*t14;
  const double dc3_l_domega_l = -t0*t2;
  const double t23 = sin(omega_r);
  const double t25 = sin(kappa_r);
  const double db1_r_domega_r = -t23*t25;
  const double t22 = cos(kappa_r);
  const double db2_r_domega_r = -t22*t23;
  const double t33 = cos(omega_r);
  const double t39 = t25*t33;
  const double db2_r_dkappa_r = -t39;
  const double b3_r = -t23;
  const double db3_r_domega_r = -t33;
  const double t21 = cos(alpha_r);
  const double t30 = t21*t25;
  const double dc1_r_domega_r = t30*t33;
  const double t35 = t21*t22;
  const double dc2_r_domega_r = t33*t35;
  const double dc3_r_domega_r = -t21*t23;
  const double t19 = t1*t12;
  const double t3 = sin(alpha_l);
  const double t8 = t1*t3;
  const double t10 = t2*t9 + t8;
  const double t17 = t0*t12;
  const double t5 = t3*t4;
  const double t15 = -t14*t2 + t5;
  const double t20 = -t15;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t11 = -t10;
  const double t40 = t22*t33;
  const double t24 = sin(alpha_r);
  const double t29 = t22*t24;
  const double t31 = t23*t30 + t29;
  const double t38 = t21*t33;
  const double t26 = t24*t25;
  const double t36 = -t23*t35 + t26;
  const double t41 = -t36;
  const double t27 = -t21*t22 + t23*t26;
  const double t28 = -t27;
  const double t34 = -t23*t29 - t30;
  const double t37 = -t24*t33;
  const double t32 = -t31;
  const double Y1 = -b3_l*f_ + t18*x + t19*y;
  const double dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y - db3_l_domega_l*f_;
  const double dY1_dkappa_l = db2_l_dkappa_l*y + t19*x;
  const double Z1 = -f_*t17 + t10*x + t20*y;
  const double dZ1_dalpha_l = -f_*t16 + t13*y + t7*x;
  const double dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_;
  const double dZ1_dkappa_l = t11*y + t20*x;
  const double Y2 = -b3_r*f_ + t39*xr + t40*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t40*xr;
  const double Z2 = -f_*t38 + t31*xr + t41*yr;
  const double dZ2_dalpha_r = -f_*t37 + t28*xr + t34*yr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = t32*yr + t41*xr;
  const double t42 = Y2*bx_;
  const double t43 = Y1*bx_;
  const double t44 = Z1*bx_;
  if (res[0]) {
    res[0][0] = Z2*bx_*t18 - t10*t42;
    res[0][1] = Z2*bx_*t19 - t20*t42;
    res[0][2] = t31*t43 - t39*t44;
    res[0][3] = -t40*t44 + t41*t43;
  }
  if (res[1]) {
    res[1][0] = Y2*bx_*t17 + Z1*b3_r*bx_ - Z2*b3_l*bx_ - t38*t43;
  }
  if (res[2]) {
    res[2][0] = -dZ1_dalpha_l*t42;
    res[2][1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42;
    res[2][2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42;
  }
  if (res[3]) {
    res[3][0] = dZ2_dalpha_r*t43;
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
 * Operations: 42 add/sub, 84 mul, 6 sin/cos/atan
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
  const double t12 = cos(omega_r);
  const double t3 = sin(alpha_r);
  const double t4 = sin(kappa_r);
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = cos(kappa_r);
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t0 = cos(alpha_r);
  const double t17 = t0*t12;
  const double da3_r_dalpha_r = -t17;
  const double t2 = sin(omega_r);
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t18 = t12*t4;
  const double db2_r_dkappa_r = -t18;
  const double b3_r = -t2;
  const double db3_r_domega_r = -t12;
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double Z1 = -f_;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t10 = t2*t9 + t8;
  const double t11 = -t10;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t20 = -t15;
  const double X2 = -f_*t16 + t13*yr + t7*xr;
  const double dX2_dalpha_r = -da3_r_dalpha_r*f_ + t11*xr + t15*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t13*xr + t6*yr;
  const double Y2 = -b3_r*f_ + t18*xr + t19*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t19*xr;
  const double Z2 = -f_*t17 + t10*xr + t20*yr;
  const double dZ2_dalpha_r = -f_*t16 + t13*yr + t7*xr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = t11*yr + t20*xr;
  const double t21 = X2*Z1 - Z2*x;
  const double t22 = -X2*y + Y2*x;
  const double t23 = Z1*by - bz*y;
  const double t24 = bx_*y - by*x;
  const double t25 = -Z1*bx_ + bz*x;
  /* outputs */
  F[0] = bx_*(-Y2*Z1 + Z2*y) + by*t21 + bz*t22;
  F_D_orientation[0] = t21;
  F_D_orientation[1] = t22;
  F_D_orientation[2] = dX2_dalpha_r*t23 + dZ2_dalpha_r*t24;
  F_D_orientation[3] = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24;
  F_D_orientation[4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
  F_D_obs[0] = Y2*bz - Z2*by;
  F_D_obs[1] = -X2*bz + Z2*bx_;
  F_D_obs[2] = t10*t24 + t18*t25 + t23*t7;
  F_D_obs[3] = t13*t23 + t19*t25 + t20*t24;
}

void phototri_coplanarity_dependent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double alpha_r = angles_right[0];
  const double omega_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  const double t12 = cos(omega_r);
  const double t3 = sin(alpha_r);
  const double t4 = sin(kappa_r);
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = cos(kappa_r);
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t0 = cos(alpha_r);
  const double t17 = t0*t12;
  const double da3_r_dalpha_r = -t17;
  const double t2 = sin(omega_r);
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t18 = t12*t4;
  const double db2_r_dkappa_r = -t18;
  const double b3_r = -t2;
  const double db3_r_domega_r = -t12;
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double Z1 = -f_;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t10 = t2*t9 + t8;
  const double t11 = -t10;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t20 = -t15;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = -f_*t16 + t13*yr + t7*xr;
    const double dX2_dalpha_r = -da3_r_dalpha_r*f_ + t11*xr + t15*yr;
    const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
    const double dX2_dkappa_r = t13*xr + t6*yr;
    const double Y2 = -b3_r*f_ + t18*xr + t19*yr;
    const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
    const double dY2_dkappa_r = db2_r_dkappa_r*yr + t19*xr;
    const double Z2 = -f_*t17 + t10*xr + t20*yr;
    const double dZ2_dalpha_r = -f_*t16 + t13*yr + t7*xr;
    const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
    const double dZ2_dkappa_r = t11*yr + t20*xr;
    const double t21 = X2*Z1 - Z2*x;
    const double t22 = -X2*y + Y2*x;
    const double t23 = Z1*by - bz*y;
    const double t24 = bx_*y - by*x;
    const double t25 = -Z1*bx_ + bz*x;
    F[1*i + 0] = bx_*(-Y2*Z1 + Z2*y) + by*t21 + bz*t22;
    F_D_orientation[5*i + 0] = t21;
    F_D_orientation[5*i + 1] = t22;
    F_D_orientation[5*i + 2] = dX2_dalpha_r*t23 + dZ2_dalpha_r*t24;
    F_D_orientation[5*i + 3] = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24;
    F_D_orientation[5*i + 4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24;
    F_D_obs[4*i + 0] = Y2*bz - Z2*by;
    F_D_obs[4*i + 1] = -X2*bz + Z2*bx_;
    F_D_obs[4*i + 2] = t10*t24 + t18*t25 + t23*t7;
    F_D_obs[4*i + 3] = t13*t23 + t19*t25 + t20*t24;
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
  const double t0 = cos(alpha_r);
  const double t1 = cos(kappa_r);
  const double t2 = sin(omega_r);
  const double t3 = sin(alpha_r);
  const double t4 = sin(kappa_r);
  const double t5 = t3*t4;
  const double a1_r = t0*t1 - t2*t5;
  const double t6 = t0*t4;
  const double t7 = t1*t3;
  const double a2_r = -t2*t7 - t6;
  const double t8 = cos(omega_r);
  const double a3_r = -t3*t8;
  const double b1_r = t4*t8;
  const double b2_r = t1*t8;
  const double b3_r = -t2;
  const double c1_r = t2*t6 + t7;
  const double c2_r = t0*t1*t2 - t5;
  const double c3_r = t0*t8;
  const double Z1 = -f_;
  const double X2 = a1_r*xr + a2_r*yr - a3_r*f_;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(-Y2*Z1 + Z2*y) + by*(X2*Z1 - Z2*x) + bz*(-X2*y + Y2*x);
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
  const double t12 = cos(omega_r);
  const double t3 = sin(alpha_r);
  const double t4 = sin(kappa_r);
  const double t5 = t3*t4;
  const double da1_r_domega_r = -t12*t5;
  const double t1 = cos(kappa_r);
  const double t8 = t1*t3;
  const double da2_r_domega_r = -t12*t8;
  const double t0 = cos(alpha_r);
  const double t17 = t0*t12;
  const double da3_r_dalpha_r = -t17;
  const double t2 = sin(omega_r);
  const double da3_r_domega_r = t2*t3;
  const double db1_r_domega_r = -t2*t4;
  const double db2_r_domega_r = -t1*t2;
  const double t18 = t12*t4;
  const double db2_r_dkappa_r = -t18;
  const double b3_r = -t2;
  const double db3_r_domega_r = -t12;
  const double t9 = t0*t4;
  const double dc1_r_domega_r = t12*t9;
  const double t14 = t0*t1;
  const double dc2_r_domega_r = t12*t14;
  const double dc3_r_domega_r = -t0*t2;
  const double Z1 = -f_;
  const double t13 = -t2*t8 - t9;
  const double t16 = -t12*t3;
  const double t6 = -t0*t1 + t2*t5;
  const double t7 = -t6;
  const double t10 = t2*t9 + t8;
  const double t11 = -t10;
  const double t15 = -t14*t2 + t5;
  const double t19 = t1*t12;
  const double t20 = -t15;
  const double X2 = -f_*t16 + t13*yr + t7*xr;
  const double dX2_dalpha_r = -da3_r_dalpha_r*f_ + t11*xr + t15*yr;
  const double dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_;
  const double dX2_dkappa_r = t13*xr + t6*yr;
  const double Y2 = -b3_r*f_ + t18*xr + t19*yr;
  const double dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr - db3_r_domega_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t19*xr;
  const double Z2 = -f_*t17 + t10*xr + t20*yr;
  const double dZ2_dalpha_r = -f_*t16 + t13*yr + t7*xr;
  const double dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_;
  const double dZ2_dkappa_r = t11*yr + t20*xr;
  const double t21 = Z1*by - bz*y;
  const double t22 = -Z1*bx_ + bz*x;
  const double t23 = bx_*y - by*x;
  if (res[0]) {
    res[0][0] = Y2*bz - Z2*by;
    res[0][1] = -X2*bz + Z2*bx_;
    res[0][2] = t10*t23 + t18*t22 + t21*t7;
    res[0][3] = t13*t21 + t19*t22 + t20*t23;
  }
  if (res[1]) {
    res[1][0] = -X2*by + Y2*bx_ - b3_r*t22 - t16*t21 - t17*t23;
  }
  if (res[2]) {
    res[2][0] = dX2_dalpha_r*t21 + dZ2_dalpha_r*t23;
    res[2][1] = dX2_domega_r*t21 + dY2_domega_r*t22 + dZ2_domega_r*t23;
    res[2][2] = dX2_dkappa_r*t21 + dY2_dkappa_r*t22 + dZ2_dkappa_r*t23;
  }
  if (res[3]) {
    res[3][0] = -Y2*Z1 + Z2*y;
  }
  if (res[4]) {
    res[4][0] = X2*Z1 - Z2*x;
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
 * Operations: 47 add/sub, 117 mul, 12 sin/cos/atan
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t3 = sin(phi_l);
  const double t5 = sin(kappa_l);
  const double t8 = t3*t5;
  const double t9 = cos(omega_l);
  const double t15 = t0*t10 + t8*t9;
  const double db2_l_domega_l = -t15;
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double db2_l_dkappa_l = -t11;
  const double t17 = t1*t9;
  const double db3_l_domega_l = -t17;
  const double db3_l_dphi_l = t10*t3;
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t21 = sin(phi_r);
  const double t23 = sin(kappa_r);
  const double t26 = t21*t23;
  const double t27 = cos(omega_r);
  const double t33 = t18*t28 + t26*t27;
  const double db2_r_domega_r = -t33;
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double db2_r_dkappa_r = -t29;
  const double t35 = t19*t27;
  const double db3_r_domega_r = -t35;
  const double db3_r_dphi_r = t21*t28;
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t31 = -t30;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = db2_l_domega_l*y - db3_l_domega_l*f_ + t13*x;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = db2_l_dkappa_l*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_domega_l = -f_*t16 + t11*x + t14*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = t13*y + t15*x;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t31*xr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_domega_r = -f_*t34 + t29*xr + t32*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = t31*yr + t33*xr;
  const double t36 = Y2*bx_;
  const double t37 = Y1*bx_;
  const double t38 = Z1*bx_;
  /* outputs */
  F[0] = bx_*(Y1*Z2 - Y2*Z1);
  F_D_angles[0] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t36;
  F_D_angles[1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
  F_D_angles[2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
  F_D_angles[3] = -dY2_domega_r*t38 + dZ2_domega_r*t37;
  F_D_angles[4] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
  F_D_angles[5] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
  F_D_obs[0] = Z2*bx_*t11 - t12*t36;
  F_D_obs[1] = Z2*bx_*t14 - t15*t36;
  F_D_obs[2] = -t29*t38 + t30*t37;
  F_D_obs[3] = -t32*t38 + t33*t37;
}

void phototri_coplanarity_independent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_l = angles_left[0];
  const double phi_l = angles_left[1];
  const double kappa_l = angles_left[2];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t3 = sin(phi_l);
  const double t5 = sin(kappa_l);
  const double t8 = t3*t5;
  const double t9 = cos(omega_l);
  const double t15 = t0*t10 + t8*t9;
  const double db2_l_domega_l = -t15;
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double db2_l_dkappa_l = -t11;
  const double t17 = t1*t9;
  const double db3_l_domega_l = -t17;
  const double db3_l_dphi_l = t10*t3;
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t21 = sin(phi_r);
  const double t23 = sin(kappa_r);
  const double t26 = t21*t23;
  const double t27 = cos(omega_r);
  const double t33 = t18*t28 + t26*t27;
  const double db2_r_domega_r = -t33;
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double db2_r_dkappa_r = -t29;
  const double t35 = t19*t27;
  const double db3_r_domega_r = -t35;
  const double db3_r_dphi_r = t21*t28;
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t31 = -t30;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double Y1 = -f_*t16 + t11*x + t14*y;
    const double dY1_domega_l = db2_l_domega_l*y - db3_l_domega_l*f_ + t13*x;
    const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
    const double dY1_dkappa_l = db2_l_dkappa_l*y + t14*x;
    const double Z1 = -f_*t17 + t12*x + t15*y;
    const double dZ1_domega_l = -f_*t16 + t11*x + t14*y;
    const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
    const double dZ1_dkappa_l = t13*y + t15*x;
    const double Y2 = -f_*t34 + t29*xr + t32*yr;
    const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t31*xr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
    const double dY2_dkappa_r = db2_r_dkappa_r*yr + t32*xr;
    const double Z2 = -f_*t35 + t30*xr + t33*yr;
    const double dZ2_domega_r = -f_*t34 + t29*xr + t32*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
    const double dZ2_dkappa_r = t31*yr + t33*xr;
    const double t36 = Y2*bx_;
    const double t37 = Y1*bx_;
    const double t38 = Z1*bx_;
    F[1*i + 0] = bx_*(Y1*Z2 - Y2*Z1);
    F_D_angles[6*i + 0] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t36;
    F_D_angles[6*i + 1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
    F_D_angles[6*i + 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
    F_D_angles[6*i + 3] = -dY2_domega_r*t38 + dZ2_domega_r*t37;
    F_D_angles[6*i + 4] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37;
    F_D_angles[6*i + 5] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37;
    F_D_obs[4*i + 0] = Z2*bx_*t11 - t12*t36;
    F_D_obs[4*i + 1] = Z2*bx_*t14 - t15*t36;
    F_D_obs[4*i + 2] = -t29*t38 + t30*t37;
    F_D_obs[4*i + 3] = -t32*t38 + t33*t37;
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
  const double t3 = sin(phi_l);
  const double t2 = sin(kappa_l);
  const double t4 = cos(omega_l);
  const double t5 = t2*t4;
  const double t0 = cos(kappa_l);
  const double t6 = sin(omega_l);
  const double t7 = t0*t6;
  const double b1_l = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_l = t0*t4 - t3*t8;
  const double t1 = cos(phi_l);
  const double b3_l = -t1*t6;
  const double c1_l = -t0*t3*t4 + t8;
  const double c2_l = t3*t5 + t7;
  const double c3_l = t1*t4;
  const double t12 = sin(phi_r);
  const double t11 = sin(kappa_r);
  const double t13 = cos(omega_r);
  const double t14 = t11*t13;
  const double t15 = sin(omega_r);
  const double t9 = cos(kappa_r);
  const double t16 = t15*t9;
  const double b1_r = t12*t16 + t14;
  const double t17 = t11*t15;
  const double b2_r = -t12*t17 + t13*t9;
  const double t10 = cos(phi_r);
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
  const double t10 = sin(omega_l);
  const double t0 = cos(kappa_l);
  const double t1 = cos(phi_l);
  const double t2 = t0*t1;
  const double db1_l_dphi_l = t10*t2;
  const double t3 = sin(phi_l);
  const double t5 = sin(kappa_l);
  const double t8 = t3*t5;
  const double t9 = cos(omega_l);
  const double t15 = t0*t10 + t8*t9;
  const double db2_l_domega_l = -t15;
  const double t6 = t1*t5;
  const double db2_l_dphi_l = -t10*t6;
  const double t4 = t0*t3;
  const double t11 = t10*t4 + t5*t9;
  const double db2_l_dkappa_l = -t11;
  const double t17 = t1*t9;
  const double db3_l_domega_l = -t17;
  const double db3_l_dphi_l = t10*t3;
  const double dc1_l_dphi_l = -t2*t9;
  const double dc2_l_dphi_l = t6*t9;
  const double dc3_l_dphi_l = -t3*t9;
  const double t18 = cos(kappa_r);
  const double t19 = cos(phi_r);
  const double t20 = t18*t19;
  const double t28 = sin(omega_r);
  const double db1_r_dphi_r = t20*t28;
  const double t21 = sin(phi_r);
  const double t23 = sin(kappa_r);
  const double t26 = t21*t23;
  const double t27 = cos(omega_r);
  const double t33 = t18*t28 + t26*t27;
  const double db2_r_domega_r = -t33;
  const double t24 = t19*t23;
  const double db2_r_dphi_r = -t24*t28;
  const double t22 = t18*t21;
  const double t29 = t22*t28 + t23*t27;
  const double db2_r_dkappa_r = -t29;
  const double t35 = t19*t27;
  const double db3_r_domega_r = -t35;
  const double db3_r_dphi_r = t21*t28;
  const double dc1_r_dphi_r = -t20*t27;
  const double dc2_r_dphi_r = t24*t27;
  const double dc3_r_dphi_r = -t21*t27;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  const double t32 = t18*t27 - t26*t28;
  const double t34 = -t19*t28;
  const double t30 = -t18*t21*t27 + t23*t28;
  const double t31 = -t30;
  const double Y1 = -f_*t16 + t11*x + t14*y;
  const double dY1_domega_l = db2_l_domega_l*y - db3_l_domega_l*f_ + t13*x;
  const double dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_;
  const double dY1_dkappa_l = db2_l_dkappa_l*y + t14*x;
  const double Z1 = -f_*t17 + t12*x + t15*y;
  const double dZ1_domega_l = -f_*t16 + t11*x + t14*y;
  const double dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_;
  const double dZ1_dkappa_l = t13*y + t15*x;
  const double Y2 = -f_*t34 + t29*xr + t32*yr;
  const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t31*xr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t32*xr;
  const double Z2 = -f_*t35 + t30*xr + t33*yr;
  const double dZ2_domega_r = -f_*t34 + t29*xr + t32*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = t31*yr + t33*xr;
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
    res[2][0] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t36;
    res[2][1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36;
    res[2][2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36;
  }
  if (res[3]) {
    res[3][0] = -dY2_domega_r*t38 + dZ2_domega_r*t37;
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
 * Operations: 42 add/sub, 84 mul, 6 sin/cos/atan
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
  const double t0 = cos(kappa_r);
  const double t3 = sin(phi_r);
  const double t4 = t0*t3;
  const double da1_r_dphi_r = -t4;
  const double t1 = cos(phi_r);
  const double t2 = t0*t1;
  const double da2_r_dkappa_r = -t2;
  const double t10 = sin(omega_r);
  const double db1_r_dphi_r = t10*t2;
  const double t5 = sin(kappa_r);
  const double t8 = t3*t5;
  const double t9 = cos(omega_r);
  const double t15 = t0*t10 + t8*t9;
  const double db2_r_domega_r = -t15;
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t11 = t10*t4 + t5*t9;
  const double db2_r_dkappa_r = -t11;
  const double t17 = t1*t9;
  const double db3_r_domega_r = -t17;
  const double db3_r_dphi_r = t10*t3;
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double Z1 = -f_;
  const double t7 = -t6;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  const double X2 = -f_*t3 + t2*xr + t7*yr;
  const double dX2_dphi_r = da1_r_dphi_r*xr - f_*t1 + t8*yr;
  const double dX2_dkappa_r = da2_r_dkappa_r*yr + t7*xr;
  const double Y2 = -f_*t16 + t11*xr + t14*yr;
  const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t13*xr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t14*xr;
  const double Z2 = -f_*t17 + t12*xr + t15*yr;
  const double dZ2_domega_r = -f_*t16 + t11*xr + t14*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = t13*yr + t15*xr;
  const double t18 = X2*Z1 - Z2*x;
  const double t19 = -X2*y + Y2*x;
  const double t20 = -Z1*bx_ + bz*x;
  const double t21 = bx_*y - by*x;
  const double t22 = Z1*by - bz*y;
  /* outputs */
  F[0] = bx_*(-Y2*Z1 + Z2*y) + by*t18 + bz*t19;
  F_D_orientation[0] = t18;
  F_D_orientation[1] = t19;
  F_D_orientation[2] = dY2_domega_r*t20 + dZ2_domega_r*t21;
  F_D_orientation[3] = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21;
  F_D_orientation[4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
  F_D_obs[0] = Y2*bz - Z2*by;
  F_D_obs[1] = -X2*bz + Z2*bx_;
  F_D_obs[2] = t11*t20 + t12*t21 + t2*t22;
  F_D_obs[3] = t14*t20 + t15*t21 + t22*t7;
}

void phototri_coplanarity_dependent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs) {
  size_t i;
  /* shared inputs, and the work that depends on them alone */
  const double f_ = f[0];
  const double omega_r = angles_right[0];
  const double phi_r = angles_right[1];
  const double kappa_r = angles_right[2];
  const double bx_ = bx[0];
  const double by = byz[0];
  const double bz = byz[1];
  const double t0 = cos(kappa_r);
  const double t3 = sin(phi_r);
  const double t4 = t0*t3;
  const double da1_r_dphi_r = -t4;
  const double t1 = cos(phi_r);
  const double t2 = t0*t1;
  const double da2_r_dkappa_r = -t2;
  const double t10 = sin(omega_r);
  const double db1_r_dphi_r = t10*t2;
  const double t5 = sin(kappa_r);
  const double t8 = t3*t5;
  const double t9 = cos(omega_r);
  const double t15 = t0*t10 + t8*t9;
  const double db2_r_domega_r = -t15;
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t11 = t10*t4 + t5*t9;
  const double db2_r_dkappa_r = -t11;
  const double t17 = t1*t9;
  const double db3_r_domega_r = -t17;
  const double db3_r_dphi_r = t10*t3;
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double Z1 = -f_;
  const double t7 = -t6;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  for (i = 0; i < n; ++i) {
    const double x = obs[4*i + 0];
    const double y = obs[4*i + 1];
    const double xr = obs[4*i + 2];
    const double yr = obs[4*i + 3];
    const double X2 = -f_*t3 + t2*xr + t7*yr;
    const double dX2_dphi_r = da1_r_dphi_r*xr - f_*t1 + t8*yr;
    const double dX2_dkappa_r = da2_r_dkappa_r*yr + t7*xr;
    const double Y2 = -f_*t16 + t11*xr + t14*yr;
    const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t13*xr;
    const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
    const double dY2_dkappa_r = db2_r_dkappa_r*yr + t14*xr;
    const double Z2 = -f_*t17 + t12*xr + t15*yr;
    const double dZ2_domega_r = -f_*t16 + t11*xr + t14*yr;
    const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
    const double dZ2_dkappa_r = t13*yr + t15*xr;
    const double t18 = X2*Z1 - Z2*x;
    const double t19 = -X2*y + Y2*x;
    const double t20 = -Z1*bx_ + bz*x;
    const double t21 = bx_*y - by*x;
    const double t22 = Z1*by - bz*y;
    F[1*i + 0] = bx_*(-Y2*Z1 + Z2*y) + by*t18 + bz*t19;
    F_D_orientation[5*i + 0] = t18;
    F_D_orientation[5*i + 1] = t19;
    F_D_orientation[5*i + 2] = dY2_domega_r*t20 + dZ2_domega_r*t21;
    F_D_orientation[5*i + 3] = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21;
    F_D_orientation[5*i + 4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21;
    F_D_obs[4*i + 0] = Y2*bz - Z2*by;
    F_D_obs[4*i + 1] = -X2*bz + Z2*bx_;
    F_D_obs[4*i + 2] = t11*t20 + t12*t21 + t2*t22;
    F_D_obs[4*i + 3] = t14*t20 + t15*t21 + t22*t7;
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
  const double t0 = cos(kappa_r);
  const double t1 = cos(phi_r);
  const double a1_r = t0*t1;
  const double t2 = sin(kappa_r);
  const double a2_r = -t1*t2;
  const double t3 = sin(phi_r);
  const double t4 = cos(omega_r);
  const double t5 = t2*t4;
  const double t6 = sin(omega_r);
  const double t7 = t0*t6;
  const double b1_r = t3*t7 + t5;
  const double t8 = t2*t6;
  const double b2_r = t0*t4 - t3*t8;
  const double b3_r = -t1*t6;
  const double c1_r = -t0*t3*t4 + t8;
  const double c2_r = t3*t5 + t7;
  const double c3_r = t1*t4;
  const double Z1 = -f_;
  const double X2 = a1_r*xr + a2_r*yr - f_*t3;
  const double Y2 = b1_r*xr + b2_r*yr - b3_r*f_;
  const double Z2 = c1_r*xr + c2_r*yr - c3_r*f_;
  if (res[0]) {
    res[0][0] = bx_*(-Y2*Z1 + Z2*y) + by*(X2*Z1 - Z2*x) + bz*(-X2*y + Y2*x);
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
  const double t0 = cos(kappa_r);
  const double t3 = sin(phi_r);
  const double t4 = t0*t3;
  const double da1_r_dphi_r = -t4;
  const double t1 = cos(phi_r);
  const double t2 = t0*t1;
  const double da2_r_dkappa_r = -t2;
  const double t10 = sin(omega_r);
  const double db1_r_dphi_r = t10*t2;
  const double t5 = sin(kappa_r);
  const double t8 = t3*t5;
  const double t9 = cos(omega_r);
  const double t15 = t0*t10 + t8*t9;
  const double db2_r_domega_r = -t15;
  const double t6 = t1*t5;
  const double db2_r_dphi_r = -t10*t6;
  const double t11 = t10*t4 + t5*t9;
  const double db2_r_dkappa_r = -t11;
  const double t17 = t1*t9;
  const double db3_r_domega_r = -t17;
  const double db3_r_dphi_r = t10*t3;
  const double dc1_r_dphi_r = -t2*t9;
  const double dc2_r_dphi_r = t6*t9;
  const double dc3_r_dphi_r = -t3*t9;
  const double Z1 = -f_;
  const double t7 = -t6;
  const double t14 = t0*t9 - t10*t8;
  const double t16 = -t1*t10;
  const double t12 = -t0*t3*t9 + t10*t5;
  const double t13 = -t12;
  const double X2 = -f_*t3 + t2*xr + t7*yr;
  const double dX2_dphi_r = da1_r_dphi_r*xr - f_*t1 + t8*yr;
  const double dX2_dkappa_r = da2_r_dkappa_r*yr + t7*xr;
  const double Y2 = -f_*t16 + t11*xr + t14*yr;
  const double dY2_domega_r = db2_r_domega_r*yr - db3_r_domega_r*f_ + t13*xr;
  const double dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_;
  const double dY2_dkappa_r = db2_r_dkappa_r*yr + t14*xr;
  const double Z2 = -f_*t17 + t12*xr + t15*yr;
  const double dZ2_domega_r = -f_*t16 + t11*xr + t14*yr;
  const double dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_;
  const double dZ2_dkappa_r = t13*yr + t15*xr;
  const double t18 = Z1*by - bz*y;
  const double t19 = -Z1*bx_ + bz*x;
  const double t20 = bx_*y - by*x;
  if (res[0]) {
    res[0][0] = Y2*bz - Z2*by;
    res[0][1] = -X2*bz + Z2*bx_;
    res[0][2] = t11*t19 + t12*t20 + t18*t2;
    res[0][3] = t14*t19 + t15*t20 + t18*t7;
  }
  if (res[1]) {
    res[1][0] = -X2*by + Y2*bx_ - t16*t19 - t17*t20 - t18*t3;
  }
  if (res[2]) {
    res[2][0] = dY2_domega_r*t19 + dZ2_domega_r*t20;
    res[2][1] = dX2_dphi_r*t18 + dY2_dphi_r*t19 + dZ2_dphi_r*t20;
    res[2][2] = dX2_dkappa_r*t18 + dY2_dkappa_r*t19 + dZ2_dkappa_r*t20;
  }
  if (res[3]) {
    res[3][0] = -Y2*Z1 + Z2*y;
  }
  if (res[4]) {
    res[4][0] = X2*Z1 - Z2*x;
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

