// view_axes.h: coordinates along unit direction vectors (seam_info.view's rows, seam_image_fit.axes) and
// back. Only an axis' nonzero entries take part, summed from the first one, so that along a unit mesh axis
// the result is that coordinate itself, its sign and a -0 kept: a file without VIEW, whose axes are unit
// mesh axes, gets the numbers of indexing p[axis] bit for bit.
#ifndef SEAMLESS_VIEW_AXES_H
#define SEAMLESS_VIEW_AXES_H

namespace seam_runtime {

// axis . p (p: 3 floats or doubles).
template <typename T>
inline double axis_dot(const double axis[3], const T* p) {
    double sum = 0;
    bool first = true;
    for (int j = 0; j < 3; ++j) {
        if (axis[j] == 0) continue;
        const double term = axis[j] * static_cast<double>(p[j]);
        sum = first ? term : sum + term;
        first = false;
    }
    return sum;
}

// out = sum over k < count of c[k] * axes[k]: the mesh-space vector with coordinates c along the axes.
inline void axes_combine(const double (*axes)[3], const double* c, int count, double out[3]) {
    for (int j = 0; j < 3; ++j) {
        double sum = 0;
        bool first = true;
        for (int k = 0; k < count; ++k) {
            if (axes[k][j] == 0) continue;
            const double term = c[k] * axes[k][j];
            sum = first ? term : sum + term;
            first = false;
        }
        out[j] = sum;
    }
}

}  // namespace seam_runtime

#endif
