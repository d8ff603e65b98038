// Linked into every executable of a sanitizer build (ONTOGENY_SANITIZE=ON): the sanitizers read
// these hooks at start-up, so tests, the program and its child processes all get them.

// Mesa's OSMesa keeps a few hundred bytes per GL context that it never frees; not ours to fix.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

// Fail on the first undefined-behaviour report instead of printing and going on.
extern "C" const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
