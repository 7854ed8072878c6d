// easing_internal.h: what the GLES renderer needs from easing.cpp to hand the shader the same spring.
#ifndef SEAMLESS_EASING_INTERNAL_H
#define SEAMLESS_EASING_INTERNAL_H

namespace seam_runtime {

// The spring's linear end correction c: seam_ease(x) = raw(x) + c x for the spring, c = 1 - raw(1).
float spring_end_correction(float zeta, float omega);

}  // namespace seam_runtime

#endif
