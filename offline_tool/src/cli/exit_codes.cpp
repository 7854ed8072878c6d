// exit_codes.cpp: see exit_codes.h.
#include "cli/exit_codes.h"

#include "corners/image_tools.h"
#include "io/input_error.h"

#include <new>

namespace seamless::bake {

int exit_code_for_exception(std::exception_ptr error, std::string* message) {
    const char* kOutOfMemory = "out of memory: this machine cannot give the bake the memory it needs (docs/errors.md, "
                               "\"Memory\", predicts it; fewer corners or a smaller image need less)";
    const char* kPleaseReport =
        "\nThis is a bug in seamless-bake, not a problem with the inputs: please report it with the command line "
        "and the input files.";
    try {
        std::rethrow_exception(error);
    } catch (const InputError& e) {
        *message = e.what();
        return kExitBadInput;
    } catch (const OutputError& e) {
        *message = e.what();
        return kExitOutputFailed;
    } catch (const std::bad_alloc&) {
        *message = kOutOfMemory;
        return kExitOutOfMemory;
    } catch (const std::exception& e) {
        if (is_image_code_out_of_memory(e)) {  // OpenCV reports a failed allocation as its own error code
            *message = kOutOfMemory;
            return kExitOutOfMemory;
        }
        *message = std::string("internal error: ") + e.what() + kPleaseReport;
        return kExitInternalError;
    } catch (...) {
        *message = std::string("internal error: an exception of unknown type") + kPleaseReport;
        return kExitInternalError;
    }
}

}  // namespace seamless::bake
