// -DSPHDEM_SANITIZE=ON self-test (robustness.cmake): each mode commits one error that the
// sanitizers must report, so that a build whose instrumentation or runtime options are broken
// fails ctest instead of passing silently.
//   sanitize_selftest heap     heap-buffer-overflow (AddressSanitizer)
//   sanitize_selftest ubsan    signed integer overflow (UndefinedBehaviorSanitizer)
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char **argv)
{
  if (argc < 2) return 2;
  if (std::strcmp(argv[1], "heap") == 0) {
    volatile int n = 8;
    auto *a = static_cast<double *>(std::malloc(n * sizeof(double)));
    for (int i = 0; i <= n; i++) a[i] = i;    // one past the end
    std::printf("%g\n", a[n / 2]);
    std::free(a);
  } else if (std::strcmp(argv[1], "ubsan") == 0) {
    volatile int big = 2147483647;
    const int sum = big + argc;    // overflows
    std::printf("%d\n", sum);
  }
  return 0;
}
