/* generated from derive/model_point.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_MODEL_POINT_H
#define PHOTOTRI_MODEL_POINT_H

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
void phototri_model_point_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_aok over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 48 add/sub, 92 mul, 1 div, 1 sqrt. */
void phototri_model_point_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_aok_casadi", path)):
 * phototri_model_point_aok_casadi: inputs obs, f, angles_left, angles_right, base, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_aok_casadi: inputs the same arguments, then the nominal outputs
 * out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3 nonzeros),
 * jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros), jac_T_base
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_aok_casadi_n_in(void);
long long int phototri_model_point_aok_casadi_n_out(void);
const char *phototri_model_point_aok_casadi_name_in(long long int i);
const char *phototri_model_point_aok_casadi_name_out(long long int i);
const long long int *phototri_model_point_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_aok_casadi_sparsity_out(long long int i);
int phototri_model_point_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_aok_casadi_n_in(void);
long long int jac_phototri_model_point_aok_casadi_n_out(void);
const char *jac_phototri_model_point_aok_casadi_name_in(long long int i);
const char *jac_phototri_model_point_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_aok_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_full_aok(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_aok over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 74 add/sub, 160 mul, 1 div, 1 sqrt. */
void phototri_model_point_full_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_full_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_full_aok_casadi", path)):
 * phototri_model_point_full_aok_casadi: inputs obs, f, angles_left, angles_right, base,
 * each argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_full_aok_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_full_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_full_aok_casadi_n_in(void);
long long int phototri_model_point_full_aok_casadi_n_out(void);
const char *phototri_model_point_full_aok_casadi_name_in(long long int i);
const char *phototri_model_point_full_aok_casadi_name_out(long long int i);
const long long int *phototri_model_point_full_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_full_aok_casadi_sparsity_out(long long int i);
int phototri_model_point_full_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_full_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_full_aok_casadi_n_in(void);
long long int jac_phototri_model_point_full_aok_casadi_n_out(void);
const char *jac_phototri_model_point_full_aok_casadi_name_in(long long int i);
const char *jac_phototri_model_point_full_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_full_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_full_aok_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_full_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_opk over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 48 add/sub, 92 mul, 1 div, 1 sqrt. */
void phototri_model_point_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_opk_casadi", path)):
 * phototri_model_point_opk_casadi: inputs obs, f, angles_left, angles_right, base, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_opk_casadi: inputs the same arguments, then the nominal outputs
 * out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3 nonzeros),
 * jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros), jac_T_base
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_opk_casadi_n_in(void);
long long int phototri_model_point_opk_casadi_n_out(void);
const char *phototri_model_point_opk_casadi_name_in(long long int i);
const char *phototri_model_point_opk_casadi_name_out(long long int i);
const long long int *phototri_model_point_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_opk_casadi_sparsity_out(long long int i);
int phototri_model_point_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_opk_casadi_n_in(void);
long long int jac_phototri_model_point_opk_casadi_n_out(void);
const char *jac_phototri_model_point_opk_casadi_name_in(long long int i);
const char *jac_phototri_model_point_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_opk_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_full_opk(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_opk over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 74 add/sub, 160 mul, 1 div, 1 sqrt. */
void phototri_model_point_full_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_full_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_full_opk_casadi", path)):
 * phototri_model_point_full_opk_casadi: inputs obs, f, angles_left, angles_right, base,
 * each argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_full_opk_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_full_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_full_opk_casadi_n_in(void);
long long int phototri_model_point_full_opk_casadi_n_out(void);
const char *phototri_model_point_full_opk_casadi_name_in(long long int i);
const char *phototri_model_point_full_opk_casadi_name_out(long long int i);
const long long int *phototri_model_point_full_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_full_opk_casadi_sparsity_out(long long int i);
int phototri_model_point_full_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_full_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_full_opk_casadi_n_in(void);
long long int jac_phototri_model_point_full_opk_casadi_n_out(void);
const char *jac_phototri_model_point_full_opk_casadi_name_in(long long int i);
const char *jac_phototri_model_point_full_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_full_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_full_opk_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_full_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_rot(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_rot over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 48 add/sub, 92 mul, 1 div, 1 sqrt. */
void phototri_model_point_rot_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_rot_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_rot_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_rot_casadi", path)):
 * phototri_model_point_rot_casadi: inputs obs, f, M_left, M_right, base, each argument as
 * a column vector of its values (a matrix in row-major order, as under Inputs); outputs T,
 * the values as column vectors (likewise). jac_phototri_model_point_rot_casadi: inputs the
 * same arguments, then the nominal outputs out_T (ignored); outputs jac_T_obs (3x4, 12
 * nonzeros), jac_T_f (3x1, 3 nonzeros), jac_T_M_left (3x9, 27 nonzeros), jac_T_M_right
 * (3x9, 27 nonzeros), jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every
 * value output o and every argument, each stored as its structural nonzeros in CasADi's
 * compressed-column order (column by column, rows ascending; the pattern is given by
 * _sparsity_out). A NULL arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays
 * (iw, w unused).
 */
int phototri_model_point_rot_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_rot_casadi_n_in(void);
long long int phototri_model_point_rot_casadi_n_out(void);
const char *phototri_model_point_rot_casadi_name_in(long long int i);
const char *phototri_model_point_rot_casadi_name_out(long long int i);
const long long int *phototri_model_point_rot_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_rot_casadi_sparsity_out(long long int i);
int phototri_model_point_rot_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_rot_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_rot_casadi_n_in(void);
long long int jac_phototri_model_point_rot_casadi_n_out(void);
const char *jac_phototri_model_point_rot_casadi_name_in(long long int i);
const char *jac_phototri_model_point_rot_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_rot_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_rot_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_rot_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_rot_full(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_rot_full over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 60 add/sub, 182 mul, 1 div, 1 sqrt. */
void phototri_model_point_rot_full_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_rot_full_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_rot_full_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_rot_full_casadi", path)):
 * phototri_model_point_rot_full_casadi: inputs obs, f, M_left, M_right, base, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_rot_full_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_M_left (3x9, 27 nonzeros), jac_T_M_right (3x9, 27 nonzeros), jac_T_base
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_rot_full_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_rot_full_casadi_n_in(void);
long long int phototri_model_point_rot_full_casadi_n_out(void);
const char *phototri_model_point_rot_full_casadi_name_in(long long int i);
const char *phototri_model_point_rot_full_casadi_name_out(long long int i);
const long long int *phototri_model_point_rot_full_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_rot_full_casadi_sparsity_out(long long int i);
int phototri_model_point_rot_full_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_rot_full_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_rot_full_casadi_n_in(void);
long long int jac_phototri_model_point_rot_full_casadi_n_out(void);
const char *jac_phototri_model_point_rot_full_casadi_name_in(long long int i);
const char *jac_phototri_model_point_rot_full_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_rot_full_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_rot_full_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_rot_full_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_aok_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_aok_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 51 add/sub, 92 mul, 1 div. */
void phototri_model_point_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_aok_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_aok_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_aok_closest_casadi", path)):
 * phototri_model_point_aok_closest_casadi: inputs obs, f, angles_left, angles_right, base,
 * each argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_aok_closest_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_aok_closest_casadi_n_in(void);
long long int phototri_model_point_aok_closest_casadi_n_out(void);
const char *phototri_model_point_aok_closest_casadi_name_in(long long int i);
const char *phototri_model_point_aok_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_aok_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_aok_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_aok_closest_casadi_n_in(void);
long long int jac_phototri_model_point_aok_closest_casadi_n_out(void);
const char *jac_phototri_model_point_aok_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_aok_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_aok_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_aok_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_full_aok_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_aok_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 77 add/sub, 160 mul, 1 div. */
void phototri_model_point_full_aok_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_aok_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_full_aok_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_full_aok_closest_casadi", path)):
 * phototri_model_point_full_aok_closest_casadi: inputs obs, f, angles_left, angles_right,
 * base, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_full_aok_closest_casadi: inputs the same arguments, then the
 * nominal outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_full_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_full_aok_closest_casadi_n_in(void);
long long int phototri_model_point_full_aok_closest_casadi_n_out(void);
const char *phototri_model_point_full_aok_closest_casadi_name_in(long long int i);
const char *phototri_model_point_full_aok_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_full_aok_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_full_aok_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_full_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_full_aok_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_full_aok_closest_casadi_n_in(void);
long long int jac_phototri_model_point_full_aok_closest_casadi_n_out(void);
const char *jac_phototri_model_point_full_aok_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_full_aok_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_full_aok_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_full_aok_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_full_aok_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_opk_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_opk_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 51 add/sub, 92 mul, 1 div. */
void phototri_model_point_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_opk_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_opk_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_opk_closest_casadi", path)):
 * phototri_model_point_opk_closest_casadi: inputs obs, f, angles_left, angles_right, base,
 * each argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_opk_closest_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_opk_closest_casadi_n_in(void);
long long int phototri_model_point_opk_closest_casadi_n_out(void);
const char *phototri_model_point_opk_closest_casadi_name_in(long long int i);
const char *phototri_model_point_opk_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_opk_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_opk_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_opk_closest_casadi_n_in(void);
long long int jac_phototri_model_point_opk_closest_casadi_n_out(void);
const char *jac_phototri_model_point_opk_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_opk_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_opk_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_opk_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_full_opk_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_opk_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 77 add/sub, 160 mul, 1 div. */
void phototri_model_point_full_opk_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_full_opk_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_full_opk_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT angles_left, const double *PHOTOTRI_RESTRICT angles_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_full_opk_closest_casadi", path)):
 * phototri_model_point_full_opk_closest_casadi: inputs obs, f, angles_left, angles_right,
 * base, each argument as a column vector of its values (a matrix in row-major order, as
 * under Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_full_opk_closest_casadi: inputs the same arguments, then the
 * nominal outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_angles_left (3x3, 9 nonzeros), jac_T_angles_right (3x3, 9 nonzeros),
 * jac_T_base (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_full_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_full_opk_closest_casadi_n_in(void);
long long int phototri_model_point_full_opk_closest_casadi_n_out(void);
const char *phototri_model_point_full_opk_closest_casadi_name_in(long long int i);
const char *phototri_model_point_full_opk_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_full_opk_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_full_opk_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_full_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_full_opk_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_full_opk_closest_casadi_n_in(void);
long long int jac_phototri_model_point_full_opk_closest_casadi_n_out(void);
const char *jac_phototri_model_point_full_opk_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_full_opk_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_full_opk_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_full_opk_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_full_opk_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_rot_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_rot_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 51 add/sub, 92 mul, 1 div. */
void phototri_model_point_rot_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* phototri_model_point_rot_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_rot_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_obs);

/* CasADi external entry points (load with casadi.external("phototri_model_point_rot_closest_casadi", path)):
 * phototri_model_point_rot_closest_casadi: inputs obs, f, M_left, M_right, base, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_rot_closest_casadi: inputs the same arguments, then the nominal
 * outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_M_left (3x9, 27 nonzeros), jac_T_M_right (3x9, 27 nonzeros), jac_T_base
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_rot_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_rot_closest_casadi_n_in(void);
long long int phototri_model_point_rot_closest_casadi_n_out(void);
const char *phototri_model_point_rot_closest_casadi_name_in(long long int i);
const char *phototri_model_point_rot_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_rot_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_rot_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_rot_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_rot_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_rot_closest_casadi_n_in(void);
long long int jac_phototri_model_point_rot_closest_casadi_n_out(void);
const char *jac_phototri_model_point_rot_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_rot_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_rot_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_rot_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_rot_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_model_point_rot_full_closest(const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_rot_full_closest over n points: per-point inputs (obs) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 63 add/sub, 182 mul, 1 div. */
void phototri_model_point_rot_full_closest_batch(size_t n, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* phototri_model_point_rot_full_closest_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_model_point_rot_full_closest_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT obs, const double *PHOTOTRI_RESTRICT f, const double *PHOTOTRI_RESTRICT M_left, const double *PHOTOTRI_RESTRICT M_right, const double *PHOTOTRI_RESTRICT base, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT T_D_all);

/* CasADi external entry points (load with casadi.external("phototri_model_point_rot_full_closest_casadi", path)):
 * phototri_model_point_rot_full_closest_casadi: inputs obs, f, M_left, M_right, base, each
 * argument as a column vector of its values (a matrix in row-major order, as under
 * Inputs); outputs T, the values as column vectors (likewise).
 * jac_phototri_model_point_rot_full_closest_casadi: inputs the same arguments, then the
 * nominal outputs out_T (ignored); outputs jac_T_obs (3x4, 12 nonzeros), jac_T_f (3x1, 3
 * nonzeros), jac_T_M_left (3x9, 27 nonzeros), jac_T_M_right (3x9, 27 nonzeros), jac_T_base
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_model_point_rot_full_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_model_point_rot_full_closest_casadi_n_in(void);
long long int phototri_model_point_rot_full_closest_casadi_n_out(void);
const char *phototri_model_point_rot_full_closest_casadi_name_in(long long int i);
const char *phototri_model_point_rot_full_closest_casadi_name_out(long long int i);
const long long int *phototri_model_point_rot_full_closest_casadi_sparsity_in(long long int i);
const long long int *phototri_model_point_rot_full_closest_casadi_sparsity_out(long long int i);
int phototri_model_point_rot_full_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_model_point_rot_full_closest_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_model_point_rot_full_closest_casadi_n_in(void);
long long int jac_phototri_model_point_rot_full_closest_casadi_n_out(void);
const char *jac_phototri_model_point_rot_full_closest_casadi_name_in(long long int i);
const char *jac_phototri_model_point_rot_full_closest_casadi_name_out(long long int i);
const long long int *jac_phototri_model_point_rot_full_closest_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_model_point_rot_full_closest_casadi_sparsity_out(long long int i);
int jac_phototri_model_point_rot_full_closest_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_MODEL_POINT_H */
