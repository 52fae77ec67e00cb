// Compiled into every executable of a TELETWIN_SANITIZE build (the CLI, the test suites, the fuzz
// targets): the sanitizers' defaults, so any run of them, by ctest, by a test that starts the CLI
// or by hand, reports the same way and suppresses Mesa's own leaks (tests/sanitizers/lsan.supp).
// LSAN_OPTIONS and UBSAN_OPTIONS in the environment still add to or override these.

extern "C" const char* __lsan_default_options() {
  return "suppressions=" TELETWIN_LSAN_SUPPRESSIONS ":print_suppressions=0";
}

extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
