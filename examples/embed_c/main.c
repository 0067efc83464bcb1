/* How to embed phototri's generated C kernels: compute one model point and its
 * Jacobian alpha_i (eq 16), then the same for a batch of points of one model with the
 * rotations computed once.
 *
 * Build and run:  make -C examples/embed_c run
 * It needs only the generated header and source and libm. */
#include <stdio.h>

#include "model_point.h"
#include "rotation.h"

int main(void) {
    /* One point: image coordinates [mm] reduced to the principal point, left then right. */
    const double obs[4] = {12.5, -33.0, -58.25, -31.75};
    const double f = 153.84;                          /* focal length [mm] */
    const double angles_left[3] = {0.010, -0.005, 0.020};   /* alpha, omega, kappa [rad] */
    const double angles_right[3] = {-0.015, 0.008, 0.012};
    const double base[3] = {1.0, 0.02, -0.01};        /* (X0, Y0, Z0), model units */
    double T[3], alpha[12];
    int i, j;

    phototri_model_point_aok(obs, &f, angles_left, angles_right, base, T, alpha);
    printf("T = %.12f %.12f %.12f\n", T[0], T[1], T[2]);
    for (i = 0; i < 3; ++i) {
        printf("alpha[%d] =", i);
        for (j = 0; j < 4; ++j) printf(" %.12f", alpha[4 * i + j]); /* row-major 3x4 */
        printf("\n");
    }

    /* A model's points: the rotations once per model, then the per-point kernel batched. */
    {
        double M_left[9], M_right[9], dM[27];
        const double pts[2 * 4] = {12.5, -33.0, -58.25, -31.75, 40.0, 60.0, -30.0, 61.5};
        double Tb[2 * 3], Jb[2 * 12];
        phototri_rotation_aok(angles_left, M_left, dM);
        phototri_rotation_aok(angles_right, M_right, dM);
        phototri_model_point_rot_batch(2, pts, &f, M_left, M_right, base, Tb, Jb);
        for (i = 0; i < 2; ++i) printf("batch T[%d] = %.12f %.12f %.12f\n", i, Tb[3 * i], Tb[3 * i + 1], Tb[3 * i + 2]);
    }
    return 0;
}
