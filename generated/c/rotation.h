/* generated from derive/rotation.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_ROTATION_H
#define PHOTOTRI_ROTATION_H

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
void phototri_rotation_aok(const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles);

/* phototri_rotation_aok over n rows in one call: every input and every output an array of n
 * consecutive records of the sizes above. The same results, bit for bit, as a call per row. */
void phototri_rotation_aok_rows(size_t n, const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles);

/* CasADi external entry points (load with casadi.external("phototri_rotation_aok_casadi", path)):
 * phototri_rotation_aok_casadi: inputs angles, each argument as a column vector of its
 * values (a matrix in row-major order, as under Inputs); outputs M, the values as column
 * vectors (likewise). jac_phototri_rotation_aok_casadi: inputs the same arguments, then
 * the nominal outputs out_M (ignored); outputs jac_M_angles (9x3, 21 nonzeros):
 * jac_<o>_<arg> = d o / d arg for every value output o and every argument, each stored as
 * its structural nonzeros in CasADi's compressed-column order (column by column, rows
 * ascending; the pattern is given by _sparsity_out). A NULL arg[k] reads as zeros, a NULL
 * res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_rotation_aok_casadi_n_in(void);
long long int phototri_rotation_aok_casadi_n_out(void);
const char *phototri_rotation_aok_casadi_name_in(long long int i);
const char *phototri_rotation_aok_casadi_name_out(long long int i);
const long long int *phototri_rotation_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_rotation_aok_casadi_sparsity_out(long long int i);
int phototri_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_rotation_aok_casadi_n_in(void);
long long int jac_phototri_rotation_aok_casadi_n_out(void);
const char *jac_phototri_rotation_aok_casadi_name_in(long long int i);
const char *jac_phototri_rotation_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_rotation_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_rotation_aok_casadi_sparsity_out(long long int i);
int jac_phototri_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_angles_from_rotation_aok(const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles);

/* phototri_angles_from_rotation_aok over n rows in one call: every input and every output an array of n
 * consecutive records of the sizes above. The same results, bit for bit, as a call per row. */
void phototri_angles_from_rotation_aok_rows(size_t n, const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles);

/* CasADi external entry points (load with casadi.external("phototri_angles_from_rotation_aok_casadi", path)):
 * phototri_angles_from_rotation_aok_casadi: inputs M, each argument as a column vector of
 * its values (a matrix in row-major order, as under Inputs); outputs angles, the values as
 * column vectors (likewise). jac_phototri_angles_from_rotation_aok_casadi: inputs the same
 * arguments, then the nominal outputs out_angles (ignored); outputs jac_angles_M (3x9, 5
 * nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every argument, each
 * stored as its structural nonzeros in CasADi's compressed-column order (column by column,
 * rows ascending; the pattern is given by _sparsity_out). A NULL arg[k] reads as zeros, a
 * NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_angles_from_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_angles_from_rotation_aok_casadi_n_in(void);
long long int phototri_angles_from_rotation_aok_casadi_n_out(void);
const char *phototri_angles_from_rotation_aok_casadi_name_in(long long int i);
const char *phototri_angles_from_rotation_aok_casadi_name_out(long long int i);
const long long int *phototri_angles_from_rotation_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_angles_from_rotation_aok_casadi_sparsity_out(long long int i);
int phototri_angles_from_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_angles_from_rotation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_angles_from_rotation_aok_casadi_n_in(void);
long long int jac_phototri_angles_from_rotation_aok_casadi_n_out(void);
const char *jac_phototri_angles_from_rotation_aok_casadi_name_in(long long int i);
const char *jac_phototri_angles_from_rotation_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_angles_from_rotation_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_angles_from_rotation_aok_casadi_sparsity_out(long long int i);
int jac_phototri_angles_from_rotation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_rotation_opk(const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles);

/* phototri_rotation_opk over n rows in one call: every input and every output an array of n
 * consecutive records of the sizes above. The same results, bit for bit, as a call per row. */
void phototri_rotation_opk_rows(size_t n, const double *PHOTOTRI_RESTRICT angles, double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT M_D_angles);

/* CasADi external entry points (load with casadi.external("phototri_rotation_opk_casadi", path)):
 * phototri_rotation_opk_casadi: inputs angles, each argument as a column vector of its
 * values (a matrix in row-major order, as under Inputs); outputs M, the values as column
 * vectors (likewise). jac_phototri_rotation_opk_casadi: inputs the same arguments, then
 * the nominal outputs out_M (ignored); outputs jac_M_angles (9x3, 21 nonzeros):
 * jac_<o>_<arg> = d o / d arg for every value output o and every argument, each stored as
 * its structural nonzeros in CasADi's compressed-column order (column by column, rows
 * ascending; the pattern is given by _sparsity_out). A NULL arg[k] reads as zeros, a NULL
 * res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_rotation_opk_casadi_n_in(void);
long long int phototri_rotation_opk_casadi_n_out(void);
const char *phototri_rotation_opk_casadi_name_in(long long int i);
const char *phototri_rotation_opk_casadi_name_out(long long int i);
const long long int *phototri_rotation_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_rotation_opk_casadi_sparsity_out(long long int i);
int phototri_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_rotation_opk_casadi_n_in(void);
long long int jac_phototri_rotation_opk_casadi_n_out(void);
const char *jac_phototri_rotation_opk_casadi_name_in(long long int i);
const char *jac_phototri_rotation_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_rotation_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_rotation_opk_casadi_sparsity_out(long long int i);
int jac_phototri_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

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
void phototri_angles_from_rotation_opk(const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles);

/* phototri_angles_from_rotation_opk over n rows in one call: every input and every output an array of n
 * consecutive records of the sizes above. The same results, bit for bit, as a call per row. */
void phototri_angles_from_rotation_opk_rows(size_t n, const double *PHOTOTRI_RESTRICT M, double *PHOTOTRI_RESTRICT angles);

/* CasADi external entry points (load with casadi.external("phototri_angles_from_rotation_opk_casadi", path)):
 * phototri_angles_from_rotation_opk_casadi: inputs M, each argument as a column vector of
 * its values (a matrix in row-major order, as under Inputs); outputs angles, the values as
 * column vectors (likewise). jac_phototri_angles_from_rotation_opk_casadi: inputs the same
 * arguments, then the nominal outputs out_angles (ignored); outputs jac_angles_M (3x9, 5
 * nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every argument, each
 * stored as its structural nonzeros in CasADi's compressed-column order (column by column,
 * rows ascending; the pattern is given by _sparsity_out). A NULL arg[k] reads as zeros, a
 * NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_angles_from_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_angles_from_rotation_opk_casadi_n_in(void);
long long int phototri_angles_from_rotation_opk_casadi_n_out(void);
const char *phototri_angles_from_rotation_opk_casadi_name_in(long long int i);
const char *phototri_angles_from_rotation_opk_casadi_name_out(long long int i);
const long long int *phototri_angles_from_rotation_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_angles_from_rotation_opk_casadi_sparsity_out(long long int i);
int phototri_angles_from_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_angles_from_rotation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_angles_from_rotation_opk_casadi_n_in(void);
long long int jac_phototri_angles_from_rotation_opk_casadi_n_out(void);
const char *jac_phototri_angles_from_rotation_opk_casadi_name_in(long long int i);
const char *jac_phototri_angles_from_rotation_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_angles_from_rotation_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_angles_from_rotation_opk_casadi_sparsity_out(long long int i);
int jac_phototri_angles_from_rotation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_ROTATION_H */
