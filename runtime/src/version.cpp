// version.cpp: seam_version (seamless.h).
#include "seamless/seamless.h"

extern "C" uint32_t seam_version(void) { return SEAM_VERSION; }
