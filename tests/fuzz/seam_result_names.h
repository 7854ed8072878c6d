// seam_result_names.h: the enum names of seam_result ("SEAM_ERROR_TRUNCATED"), as the fixture manifest
// (tests/fuzz/bad/MANIFEST.txt) spells them.
#pragma once

#include "seamless/seamless.h"

#include <cstring>

namespace seamless::fuzz {

struct ResultName {
    seam_result result;
    const char* name;
};

inline constexpr ResultName kResultNames[] = {
    {SEAM_OK, "SEAM_OK"},
    {SEAM_ERROR_INVALID_ARGUMENT, "SEAM_ERROR_INVALID_ARGUMENT"},
    {SEAM_ERROR_IO, "SEAM_ERROR_IO"},
    {SEAM_ERROR_OUT_OF_MEMORY, "SEAM_ERROR_OUT_OF_MEMORY"},
    {SEAM_ERROR_TRUNCATED, "SEAM_ERROR_TRUNCATED"},
    {SEAM_ERROR_BAD_MAGIC, "SEAM_ERROR_BAD_MAGIC"},
    {SEAM_ERROR_UNSUPPORTED_VERSION, "SEAM_ERROR_UNSUPPORTED_VERSION"},
    {SEAM_ERROR_MALFORMED, "SEAM_ERROR_MALFORMED"},
    {SEAM_ERROR_CHECKSUM, "SEAM_ERROR_CHECKSUM"},
    {SEAM_ERROR_LIMIT, "SEAM_ERROR_LIMIT"},
    {SEAM_ERROR_MISSING_SECTION, "SEAM_ERROR_MISSING_SECTION"},
    {SEAM_ERROR_INDEX_OUT_OF_RANGE, "SEAM_ERROR_INDEX_OUT_OF_RANGE"},
    {SEAM_ERROR_IMAGE, "SEAM_ERROR_IMAGE"},
    {SEAM_ERROR_GL, "SEAM_ERROR_GL"},
};

// The enum name of `result`, or NULL for a value outside the enum.
inline const char* result_name(seam_result result) {
    for (const ResultName& r : kResultNames)
        if (r.result == result) return r.name;
    return nullptr;
}

// Parses an enum name; false when it names no seam_result.
inline bool result_from_name(const char* name, seam_result* out) {
    for (const ResultName& r : kResultNames)
        if (std::strcmp(r.name, name) == 0) {
            *out = r.result;
            return true;
        }
    return false;
}

}  // namespace seamless::fuzz
