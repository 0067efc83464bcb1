/* Test access to phototri_sincos, the generated C's sine and cosine (derive/trig.py),
 * which is static in each generated file: this file includes one of them. */
#include "model_point.c"

int phototri_test_own_trig(void) {
#if defined(PHOTOTRI_OWN_TRIG)
  return 1;
#else
  return 0;
#endif
}

void phototri_test_sincos(size_t n, const double *x, double *s, double *c) {
  size_t i;
  for (i = 0; i < n; ++i) {
#if defined(PHOTOTRI_OWN_TRIG)
    phototri_sincos(x[i], &s[i], &c[i]);
#else
    s[i] = sin(x[i]);
    c[i] = cos(x[i]);
#endif
  }
}
