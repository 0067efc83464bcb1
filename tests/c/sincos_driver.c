/* Test access to phototri_sincos4, the generated C's vectorised sine and cosine
 * (derive/trig.py), which is static in each generated file: this file includes one of
 * them. Compiled with -mavx, where the kernels use it. */
#include "model_point.c"

int phototri_test_vector_trig(void) {
#if defined(PHOTOTRI_VECTOR_TRIG)
  return 1;
#else
  return 0;
#endif
}

void phototri_test_sincos(size_t n, const double *x, double *s, double *c) {
  size_t i;
  int j;
  double xx[4], ss[4], cc[4];
  for (i = 0; i < n; i += 4) {
    for (j = 0; j < 4; ++j) {
      xx[j] = i + j < n ? x[i + j] : 0.0;
    }
#if defined(PHOTOTRI_VECTOR_TRIG)
    phototri_sincos4(xx[0], xx[1], xx[2], xx[3], ss, cc);
#else
    for (j = 0; j < 4; ++j) {
      ss[j] = sin(xx[j]);
      cc[j] = cos(xx[j]);
    }
#endif
    for (j = 0; j < 4 && i + j < n; ++j) {
      s[i + j] = ss[j];
      c[i + j] = cc[j];
    }
  }
}
