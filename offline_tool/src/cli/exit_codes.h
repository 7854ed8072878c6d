// exit_codes.h: seamless-bake's exit codes and the mapping from what a bake throws to a code and a message
// (docs/errors.md, "Exit codes", the one table of them, and every message).
#pragma once

#include <exception>
#include <string>

namespace seamless::bake {

enum ExitCode {
    kExitSuccess = 0,
    kExitBadInput = 1,       // InputError: the message names the file and the problem
    kExitBadUsage = 2,       // a command-line problem (CLI11)
    kExitOutputFailed = 3,   // OutputError: nothing at the output path was changed
    kExitInternalError = 4,  // any other exception: a bug in seamless-bake
    kExitOutOfMemory = 5,    // std::bad_alloc: the machine lacks what the bake needs (memory_budget.h)
    kExitInterrupted = 130   // Ctrl-C: the best assignment found so far was written
};

// The exit code for the exception `error` thrown by bake(), and the text to print after "seamless-bake: ".
int exit_code_for_exception(std::exception_ptr error, std::string* message);

}  // namespace seamless::bake
