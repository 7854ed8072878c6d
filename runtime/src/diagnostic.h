// diagnostic.h: the runtime's one way to report bad data: a result code plus a one-line message.
#ifndef SEAMLESS_RUNTIME_DIAGNOSTIC_H
#define SEAMLESS_RUNTIME_DIAGNOSTIC_H

#include "seamless/seamless.h"

#include <cstdarg>
#include <cstdio>

namespace seam_runtime {

// Writes the message into `diagnostic` (when given) and returns `result`, for `return fail(...)`.
inline seam_result fail(seam_diagnostic* diagnostic, seam_result result, const char* format, ...)
    __attribute__((format(printf, 3, 4)));
inline seam_result fail(seam_diagnostic* diagnostic, seam_result result, const char* format, ...) {
    if (diagnostic) {
        va_list args;
        va_start(args, format);
        vsnprintf(diagnostic->message, sizeof(diagnostic->message), format, args);
        va_end(args);
    }
    return result;
}

// The runtime's rule for a caller's bug at its boundary (seamless.h, "Contracts"): a NULL required pointer is
// SEAM_ERROR_INVALID_ARGUMENT with "FUNCTION: ARGUMENT is NULL", in every build.
inline seam_result null_argument(seam_diagnostic* diagnostic, const char* function, const char* argument) {
    return fail(diagnostic, SEAM_ERROR_INVALID_ARGUMENT, "%s: %s is NULL", function, argument);
}

}  // namespace seam_runtime

#endif
