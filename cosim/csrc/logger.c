/* The FMI 2.0 logger is a C variadic function, which stable Rust cannot define. This shim
 * formats the message with vsnprintf and hands the finished text to Rust
 * (cosim_log_sink), together with the componentEnvironment pointer that identifies the
 * instance's message buffer. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void cosim_log_sink(void *env, const char *instance, int status, const char *category,
                             const char *message);

void cosim_logger(void *env, const char *instance, int status, const char *category,
                    const char *format, ...) {
    char small[1024];
    va_list args;
    va_start(args, format);
    int n = vsnprintf(small, sizeof small, format ? format : "", args);
    va_end(args);
    if (n < 0) {
        cosim_log_sink(env, instance, status, category, format ? format : "");
        return;
    }
    if ((size_t)n < sizeof small) {
        cosim_log_sink(env, instance, status, category, small);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        cosim_log_sink(env, instance, status, category, small);
        return;
    }
    va_start(args, format);
    vsnprintf(big, (size_t)n + 1, format, args);
    va_end(args);
    cosim_log_sink(env, instance, status, category, big);
    free(big);
}
