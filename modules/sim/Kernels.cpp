#include "modules/sim/Kernels.h"

namespace splkit {

namespace {

// Plain loops on purpose: the compiler vectorizes them for each target without reordering a sum.
inline void addScaledLoop(int n, double a, const double* __restrict x, double* __restrict y) {
  for (int i = 0; i < n; ++i)
    y[i] += x[i] * a;
}

inline void combineSixLoop(int n, const double* __restrict b, const double* __restrict w,
                           double* __restrict out) {
  for (int i = 0; i < n; ++i)
    out[i] = b[i] * w[0] + b[n + i] * w[1] + b[2 * n + i] * w[2] + b[3 * n + i] * w[3] + b[4 * n + i] * w[4] +
             b[5 * n + i] * w[5];
}

}  // namespace

// Not in sanitizer builds: the loader runs the copy picker before the sanitizer runtime is up, and
// ThreadSanitizer crashes there.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__) && \
    !defined(__SANITIZE_ADDRESS__)
#define SPLKIT_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SPLKIT_CLONES
#endif

SPLKIT_CLONES void addScaled(int n, double a, const double* x, double* y) {
  addScaledLoop(n, a, x, y);
}

SPLKIT_CLONES void combineSix(int n, const double* b, const double* w, double* out) {
  combineSixLoop(n, b, w, out);
}

void addScaledBaseline(int n, double a, const double* x, double* y) {
  addScaledLoop(n, a, x, y);
}

void combineSixBaseline(int n, const double* b, const double* w, double* out) {
  combineSixLoop(n, b, w, out);
}

}  // namespace splkit
