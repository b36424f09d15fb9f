// Sanitizer defaults of the test programs of a -DSPHDEM_SANITIZE=ON build (cmake/
// SPHDEMSanitize.cmake), also when ctest lists their tests without the test environment:
// stop at the first report. No leak check: MPI (Open MPI unloads its components before the
// process exits, so their allocations show as "<unknown module>" and cannot be suppressed) and
// LAMMPS keep memory to the end. The environment (ASAN_OPTIONS, UBSAN_OPTIONS) overrides these.
extern "C" const char *__asan_default_options()
{
  return "detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1:"
         "check_initialization_order=1";
}
extern "C" const char *__ubsan_default_options()
{
  return "print_stacktrace=1:halt_on_error=1";
}
