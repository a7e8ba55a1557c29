/* The FMI 2.0 logger callback is C-variadic (printf-style); stable Rust cannot define such a
 * function. This shim formats the message and hands the finished string to the Rust function
 * whose pointer heads the componentEnvironment (struct fmi2_host_env below), together with that
 * environment pointer, so no Rust symbol has to be exported by name. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*fmi2_host_sink)(void *env, const char *instance, int status, const char *category,
                               const char *message);

struct fmi2_host_env {
    fmi2_host_sink sink;
};

void fmi2_host_logger(void *env, const char *instance, int status, const char *category,
                      const char *format, ...) {
    struct fmi2_host_env *e = env;
    if (!e || !e->sink) {
        return;
    }
    char stack_buf[1024];
    va_list ap;
    va_start(ap, format);
    int n = vsnprintf(stack_buf, sizeof stack_buf, format ? format : "", ap);
    va_end(ap);
    if (n < 0) {
        e->sink(env, instance, status, category, "<unformattable log message>");
        return;
    }
    if ((size_t)n < sizeof stack_buf) {
        e->sink(env, instance, status, category, stack_buf);
        return;
    }
    char *heap = malloc((size_t)n + 1);
    if (!heap) {
        e->sink(env, instance, status, category, stack_buf);
        return;
    }
    va_start(ap, format);
    vsnprintf(heap, (size_t)n + 1, format, ap);
    va_end(ap);
    e->sink(env, instance, status, category, heap);
    free(heap);
}
