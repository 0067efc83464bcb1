/* generated from derive/absolute_orientation.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_ABSOLUTE_ORIENTATION_H
#define PHOTOTRI_ABSOLUTE_ORIENTATION_H

#include <stddef.h>

#ifndef PHOTOTRI_RESTRICT
#ifdef __cplusplus
#define PHOTOTRI_RESTRICT __restrict__
#else
#define PHOTOTRI_RESTRICT restrict
#endif
#endif

/* CasADi's external-function ABI: casadi_int must be long long int (casadi issue 2616). */
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

#ifdef __cplusplus
extern "C" {
#endif

/**
 * phototri_absolute_orientation_aok: Model coordinates of a ground point and B_i (eqs 19-20), alpha-omega-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20. Angles: alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega)
 * R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]. Ground frame right-
 * handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d B[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 26 add/sub, 71 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_aok over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 22 add/sub, 41 mul. */
void phototri_absolute_orientation_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* CasADi external phototri_absolute_orientation_aok_casadi: inputs P_H, angles, t, P_G (column vectors), outputs
 * T (the values); jac_phototri_absolute_orientation_aok_casadi returns the generated Jacobian
 * blocks with their sparsity. Load with casadi.external("phototri_absolute_orientation_aok_casadi", path). */
int phototri_absolute_orientation_aok_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int phototri_absolute_orientation_aok_casadi_n_in(void);
casadi_int phototri_absolute_orientation_aok_casadi_n_out(void);
const char *phototri_absolute_orientation_aok_casadi_name_in(casadi_int i);
const char *phototri_absolute_orientation_aok_casadi_name_out(casadi_int i);
const casadi_int *phototri_absolute_orientation_aok_casadi_sparsity_in(casadi_int i);
const casadi_int *phototri_absolute_orientation_aok_casadi_sparsity_out(casadi_int i);
int phototri_absolute_orientation_aok_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int jac_phototri_absolute_orientation_aok_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int jac_phototri_absolute_orientation_aok_casadi_n_in(void);
casadi_int jac_phototri_absolute_orientation_aok_casadi_n_out(void);
const char *jac_phototri_absolute_orientation_aok_casadi_name_in(casadi_int i);
const char *jac_phototri_absolute_orientation_aok_casadi_name_out(casadi_int i);
const casadi_int *jac_phototri_absolute_orientation_aok_casadi_sparsity_in(casadi_int i);
const casadi_int *jac_phototri_absolute_orientation_aok_casadi_sparsity_out(casadi_int i);
int jac_phototri_absolute_orientation_aok_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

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
void phototri_ground_from_model_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_aok over n points: per-point inputs (T) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 9 add/sub, 21 mul. */
void phototri_ground_from_model_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* CasADi external phototri_ground_from_model_aok_casadi: inputs P_H, angles, t, T (column vectors), outputs
 * P_G (the values); jac_phototri_ground_from_model_aok_casadi returns the generated Jacobian
 * blocks with their sparsity. Load with casadi.external("phototri_ground_from_model_aok_casadi", path). */
int phototri_ground_from_model_aok_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int phototri_ground_from_model_aok_casadi_n_in(void);
casadi_int phototri_ground_from_model_aok_casadi_n_out(void);
const char *phototri_ground_from_model_aok_casadi_name_in(casadi_int i);
const char *phototri_ground_from_model_aok_casadi_name_out(casadi_int i);
const casadi_int *phototri_ground_from_model_aok_casadi_sparsity_in(casadi_int i);
const casadi_int *phototri_ground_from_model_aok_casadi_sparsity_out(casadi_int i);
int phototri_ground_from_model_aok_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int jac_phototri_ground_from_model_aok_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int jac_phototri_ground_from_model_aok_casadi_n_in(void);
casadi_int jac_phototri_ground_from_model_aok_casadi_n_out(void);
const char *jac_phototri_ground_from_model_aok_casadi_name_in(casadi_int i);
const char *jac_phototri_ground_from_model_aok_casadi_name_out(casadi_int i);
const casadi_int *jac_phototri_ground_from_model_aok_casadi_sparsity_in(casadi_int i);
const casadi_int *jac_phototri_ground_from_model_aok_casadi_sparsity_out(casadi_int i);
int jac_phototri_ground_from_model_aok_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

/**
 * phototri_absolute_orientation_opk: Model coordinates of a ground point and B_i (eqs 19-20), omega-phi-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20. Angles: omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all
 * right-handed. Ground frame right-handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (omega, phi, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d B[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 26 add/sub, 71 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_opk over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 22 add/sub, 41 mul. */
void phototri_absolute_orientation_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* CasADi external phototri_absolute_orientation_opk_casadi: inputs P_H, angles, t, P_G (column vectors), outputs
 * T (the values); jac_phototri_absolute_orientation_opk_casadi returns the generated Jacobian
 * blocks with their sparsity. Load with casadi.external("phototri_absolute_orientation_opk_casadi", path). */
int phototri_absolute_orientation_opk_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int phototri_absolute_orientation_opk_casadi_n_in(void);
casadi_int phototri_absolute_orientation_opk_casadi_n_out(void);
const char *phototri_absolute_orientation_opk_casadi_name_in(casadi_int i);
const char *phototri_absolute_orientation_opk_casadi_name_out(casadi_int i);
const casadi_int *phototri_absolute_orientation_opk_casadi_sparsity_in(casadi_int i);
const casadi_int *phototri_absolute_orientation_opk_casadi_sparsity_out(casadi_int i);
int phototri_absolute_orientation_opk_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int jac_phototri_absolute_orientation_opk_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int jac_phototri_absolute_orientation_opk_casadi_n_in(void);
casadi_int jac_phototri_absolute_orientation_opk_casadi_n_out(void);
const char *jac_phototri_absolute_orientation_opk_casadi_name_in(casadi_int i);
const char *jac_phototri_absolute_orientation_opk_casadi_name_out(casadi_int i);
const casadi_int *jac_phototri_absolute_orientation_opk_casadi_sparsity_in(casadi_int i);
const casadi_int *jac_phototri_absolute_orientation_opk_casadi_sparsity_out(casadi_int i);
int jac_phototri_absolute_orientation_opk_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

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
void phototri_ground_from_model_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_opk over n points: per-point inputs (T) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 9 add/sub, 21 mul. */
void phototri_ground_from_model_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* CasADi external phototri_ground_from_model_opk_casadi: inputs P_H, angles, t, T (column vectors), outputs
 * P_G (the values); jac_phototri_ground_from_model_opk_casadi returns the generated Jacobian
 * blocks with their sparsity. Load with casadi.external("phototri_ground_from_model_opk_casadi", path). */
int phototri_ground_from_model_opk_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int phototri_ground_from_model_opk_casadi_n_in(void);
casadi_int phototri_ground_from_model_opk_casadi_n_out(void);
const char *phototri_ground_from_model_opk_casadi_name_in(casadi_int i);
const char *phototri_ground_from_model_opk_casadi_name_out(casadi_int i);
const casadi_int *phototri_ground_from_model_opk_casadi_sparsity_in(casadi_int i);
const casadi_int *phototri_ground_from_model_opk_casadi_sparsity_out(casadi_int i);
int phototri_ground_from_model_opk_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int jac_phototri_ground_from_model_opk_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int jac_phototri_ground_from_model_opk_casadi_n_in(void);
casadi_int jac_phototri_ground_from_model_opk_casadi_n_out(void);
const char *jac_phototri_ground_from_model_opk_casadi_name_in(casadi_int i);
const char *jac_phototri_ground_from_model_opk_casadi_name_out(casadi_int i);
const casadi_int *jac_phototri_ground_from_model_opk_casadi_sparsity_in(casadi_int i);
const casadi_int *jac_phototri_ground_from_model_opk_casadi_sparsity_out(casadi_int i);
int jac_phototri_ground_from_model_opk_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_ABSOLUTE_ORIENTATION_H */
