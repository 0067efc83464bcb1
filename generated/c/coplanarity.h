/* generated from derive/coplanarity.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_COPLANARITY_H
#define PHOTOTRI_COPLANARITY_H

#include <stddef.h>

#ifndef PHOTOTRI_RESTRICT
#if defined(__cplusplus) && defined(_MSC_VER)
#define PHOTOTRI_RESTRICT __restrict
#elif defined(__cplusplus)
#define PHOTOTRI_RESTRICT __restrict__
#else
#define PHOTOTRI_RESTRICT restrict
#endif
#endif

/* The CasADi entry points follow CasADi's external-function ABI with casadi_real = double
 * and casadi_int = long long int (64-bit; casadi issue 2616), written out here so that
 * this header defines no casadi_* names of its own. */

#ifdef __cplusplus
extern "C" {
#endif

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
void phototri_coplanarity_independent_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_independent_aok over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 33 add/sub, 54 mul. */
void phototri_coplanarity_independent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_independent_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_independent_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_independent_aok_casadi", path)):
 * phototri_coplanarity_independent_aok_casadi: inputs obs, f, angles_left, angles_right,
 * bx, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs F, the values as column vectors (likewise).
 * jac_phototri_coplanarity_independent_aok_casadi: inputs the same arguments, then the
 * nominal outputs out_F (ignored); outputs jac_F_obs (1x4, 4 nonzeros), jac_F_f (1x1, 1
 * nonzeros), jac_F_angles_left (1x3, 3 nonzeros), jac_F_angles_right (1x3, 3 nonzeros),
 * jac_F_bx (1x1, 1 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_independent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_independent_aok_casadi_n_in(void);
long long int phototri_coplanarity_independent_aok_casadi_n_out(void);
const char *phototri_coplanarity_independent_aok_casadi_name_in(long long int i);
const char *phototri_coplanarity_independent_aok_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_independent_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_independent_aok_casadi_sparsity_out(long long int i);
int phototri_coplanarity_independent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_independent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_independent_aok_casadi_n_in(void);
long long int jac_phototri_coplanarity_independent_aok_casadi_n_out(void);
const char *jac_phototri_coplanarity_independent_aok_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_independent_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_independent_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_independent_aok_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_independent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_coplanarity_dependent_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_dependent_aok over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 36 add/sub, 51 mul. */
void phototri_coplanarity_dependent_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_dependent_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_dependent_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_dependent_aok_casadi", path)):
 * phototri_coplanarity_dependent_aok_casadi: inputs obs, f, angles_right, bx, byz, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs F, the values as column vectors (likewise).
 * jac_phototri_coplanarity_dependent_aok_casadi: inputs the same arguments, then the
 * nominal outputs out_F (ignored); outputs jac_F_obs (1x4, 4 nonzeros), jac_F_f (1x1, 1
 * nonzeros), jac_F_angles_right (1x3, 3 nonzeros), jac_F_bx (1x1, 1 nonzeros), jac_F_byz
 * (1x2, 2 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_dependent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_dependent_aok_casadi_n_in(void);
long long int phototri_coplanarity_dependent_aok_casadi_n_out(void);
const char *phototri_coplanarity_dependent_aok_casadi_name_in(long long int i);
const char *phototri_coplanarity_dependent_aok_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_dependent_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_dependent_aok_casadi_sparsity_out(long long int i);
int phototri_coplanarity_dependent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_dependent_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_dependent_aok_casadi_n_in(void);
long long int jac_phototri_coplanarity_dependent_aok_casadi_n_out(void);
const char *jac_phototri_coplanarity_dependent_aok_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_dependent_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_dependent_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_dependent_aok_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_dependent_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_coplanarity_dependent_gradient_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* phototri_coplanarity_dependent_gradient_aok over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 81 add/sub, 126 mul. */
void phototri_coplanarity_dependent_gradient_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* phototri_coplanarity_dependent_gradient_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_dependent_gradient_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_dependent_gradient_aok_casadi", path)):
 * phototri_coplanarity_dependent_gradient_aok_casadi: inputs obs, f, angles_right, bx,
 * byz, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs G, the values as column vectors (likewise).
 * jac_phototri_coplanarity_dependent_gradient_aok_casadi: inputs the same arguments, then
 * the nominal outputs out_G (ignored); outputs jac_G_obs (5x4, 19 nonzeros), jac_G_f (5x1,
 * 5 nonzeros), jac_G_angles_right (5x3, 15 nonzeros), jac_G_bx (5x1, 3 nonzeros),
 * jac_G_byz (5x2, 6 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_dependent_gradient_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_dependent_gradient_aok_casadi_n_in(void);
long long int phototri_coplanarity_dependent_gradient_aok_casadi_n_out(void);
const char *phototri_coplanarity_dependent_gradient_aok_casadi_name_in(long long int i);
const char *phototri_coplanarity_dependent_gradient_aok_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_out(long long int i);
int phototri_coplanarity_dependent_gradient_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_dependent_gradient_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_n_in(void);
long long int jac_phototri_coplanarity_dependent_gradient_aok_casadi_n_out(void);
const char *jac_phototri_coplanarity_dependent_gradient_aok_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_dependent_gradient_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_dependent_gradient_aok_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_dependent_gradient_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_coplanarity_independent_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_independent_opk over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 35 add/sub, 57 mul. */
void phototri_coplanarity_independent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_independent_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_independent_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_angles, double *PHOTOTRI_RESTRICT F_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_independent_opk_casadi", path)):
 * phototri_coplanarity_independent_opk_casadi: inputs obs, f, angles_left, angles_right,
 * bx, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs F, the values as column vectors (likewise).
 * jac_phototri_coplanarity_independent_opk_casadi: inputs the same arguments, then the
 * nominal outputs out_F (ignored); outputs jac_F_obs (1x4, 4 nonzeros), jac_F_f (1x1, 1
 * nonzeros), jac_F_angles_left (1x3, 3 nonzeros), jac_F_angles_right (1x3, 3 nonzeros),
 * jac_F_bx (1x1, 1 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_independent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_independent_opk_casadi_n_in(void);
long long int phototri_coplanarity_independent_opk_casadi_n_out(void);
const char *phototri_coplanarity_independent_opk_casadi_name_in(long long int i);
const char *phototri_coplanarity_independent_opk_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_independent_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_independent_opk_casadi_sparsity_out(long long int i);
int phototri_coplanarity_independent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_independent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_independent_opk_casadi_n_in(void);
long long int jac_phototri_coplanarity_independent_opk_casadi_n_out(void);
const char *jac_phototri_coplanarity_independent_opk_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_independent_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_independent_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_independent_opk_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_independent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_coplanarity_dependent_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_dependent_opk over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 36 add/sub, 51 mul. */
void phototri_coplanarity_dependent_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* phototri_coplanarity_dependent_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_dependent_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT F, double *PHOTOTRI_RESTRICT F_D_orientation, double *PHOTOTRI_RESTRICT F_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_dependent_opk_casadi", path)):
 * phototri_coplanarity_dependent_opk_casadi: inputs obs, f, angles_right, bx, byz, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs F, the values as column vectors (likewise).
 * jac_phototri_coplanarity_dependent_opk_casadi: inputs the same arguments, then the
 * nominal outputs out_F (ignored); outputs jac_F_obs (1x4, 4 nonzeros), jac_F_f (1x1, 1
 * nonzeros), jac_F_angles_right (1x3, 3 nonzeros), jac_F_bx (1x1, 1 nonzeros), jac_F_byz
 * (1x2, 2 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_dependent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_dependent_opk_casadi_n_in(void);
long long int phototri_coplanarity_dependent_opk_casadi_n_out(void);
const char *phototri_coplanarity_dependent_opk_casadi_name_in(long long int i);
const char *phototri_coplanarity_dependent_opk_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_dependent_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_dependent_opk_casadi_sparsity_out(long long int i);
int phototri_coplanarity_dependent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_dependent_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_dependent_opk_casadi_n_in(void);
long long int jac_phototri_coplanarity_dependent_opk_casadi_n_out(void);
const char *jac_phototri_coplanarity_dependent_opk_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_dependent_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_dependent_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_dependent_opk_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_dependent_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_coplanarity_dependent_gradient_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* phototri_coplanarity_dependent_gradient_opk over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 80 add/sub, 125 mul. */
void phototri_coplanarity_dependent_gradient_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* phototri_coplanarity_dependent_gradient_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_coplanarity_dependent_gradient_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT bx, const double *PHOTOTRI_RESTRICT byz, double *PHOTOTRI_RESTRICT G, double *PHOTOTRI_RESTRICT G_D_orientation, double *PHOTOTRI_RESTRICT G_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_coplanarity_dependent_gradient_opk_casadi", path)):
 * phototri_coplanarity_dependent_gradient_opk_casadi: inputs obs, f, angles_right, bx,
 * byz, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs G, the values as column vectors (likewise).
 * jac_phototri_coplanarity_dependent_gradient_opk_casadi: inputs the same arguments, then
 * the nominal outputs out_G (ignored); outputs jac_G_obs (5x4, 19 nonzeros), jac_G_f (5x1,
 * 5 nonzeros), jac_G_angles_right (5x3, 15 nonzeros), jac_G_bx (5x1, 3 nonzeros),
 * jac_G_byz (5x2, 6 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_coplanarity_dependent_gradient_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_coplanarity_dependent_gradient_opk_casadi_n_in(void);
long long int phototri_coplanarity_dependent_gradient_opk_casadi_n_out(void);
const char *phototri_coplanarity_dependent_gradient_opk_casadi_name_in(long long int i);
const char *phototri_coplanarity_dependent_gradient_opk_casadi_name_out(long long int i);
const long long int *phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_out(long long int i);
int phototri_coplanarity_dependent_gradient_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_coplanarity_dependent_gradient_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_n_in(void);
long long int jac_phototri_coplanarity_dependent_gradient_opk_casadi_n_out(void);
const char *jac_phototri_coplanarity_dependent_gradient_opk_casadi_name_in(long long int i);
const char *jac_phototri_coplanarity_dependent_gradient_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_coplanarity_dependent_gradient_opk_casadi_sparsity_out(long long int i);
int jac_phototri_coplanarity_dependent_gradient_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_COPLANARITY_H */
