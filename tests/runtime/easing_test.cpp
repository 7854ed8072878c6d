// Easing (seamless.h, seam_ease): CSS cubic-bezier presets against an independent double-precision
// solver and published values, smoothstep, the spring.
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// Independent reference: solve x(s) = x by 200 bisection steps in double, return y(s).
double reference_bezier(double x1, double y1, double x2, double y2, double x) {
    auto b = [](double a, double c, double s) { return 3 * (1 - s) * (1 - s) * s * a + 3 * (1 - s) * s * s * c + s * s * s; };
    double lo = 0, hi = 1;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (b(x1, x2, mid) < x ? lo : hi) = mid;
    }
    return b(y1, y2, 0.5 * (lo + hi));
}

struct Preset {
    seam_easing_preset preset;
    double x1, y1, x2, y2;
};
const Preset kPresets[] = {{SEAM_EASE, 0.25, 0.1, 0.25, 1.0},
                           {SEAM_EASE_IN, 0.42, 0.0, 1.0, 1.0},
                           {SEAM_EASE_OUT, 0.0, 0.0, 0.58, 1.0},
                           {SEAM_EASE_IN_OUT, 0.42, 0.0, 0.58, 1.0}};

TEST(Easing, PresetsMatchAnIndependentSolverEverywhere) {
    for (const Preset& p : kPresets) {
        const seam_easing e = seam_easing_from_preset(p.preset);
        ASSERT_EQ(e.kind, SEAM_EASING_CUBIC_BEZIER);
        double worst = 0;
        for (int i = 0; i <= 1000; ++i) {
            const double x = i / 1000.0;
            worst = std::fmax(worst, std::fabs(seam_ease(&e, static_cast<float>(x)) - reference_bezier(p.x1, p.y1, p.x2, p.y2, x)));
        }
        EXPECT_LT(worst, 2e-5) << "preset " << p.preset;
    }
}

TEST(Easing, PublishedPresetValues) {
    // CSS 'ease' at 50 % of the time is at 80.24 % of the way (WebKit UnitBezier; the figure every CSS
    // reference quotes); ease-in-out is symmetric, so 0.5 -> 0.5; ease-in(0.5) = 1 - ease-out(0.5) = 0.3154.
    const seam_easing ease = seam_easing_from_preset(SEAM_EASE);
    const seam_easing in = seam_easing_from_preset(SEAM_EASE_IN);
    const seam_easing out = seam_easing_from_preset(SEAM_EASE_OUT);
    const seam_easing in_out = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    EXPECT_NEAR(seam_ease(&ease, 0.5f), 0.8024, 1e-4);
    EXPECT_NEAR(seam_ease(&in_out, 0.5f), 0.5, 1e-5);
    EXPECT_NEAR(seam_ease(&in, 0.5f), 0.3154, 1e-4);
    EXPECT_NEAR(seam_ease(&out, 0.5f), 0.6846, 1e-4);
}

TEST(Easing, SymmetriesAndEnds) {
    const seam_easing in = seam_easing_from_preset(SEAM_EASE_IN);
    const seam_easing out = seam_easing_from_preset(SEAM_EASE_OUT);
    const seam_easing in_out = seam_easing_from_preset(SEAM_EASE_IN_OUT);
    for (int i = 0; i <= 100; ++i) {
        const float x = i / 100.0f;
        EXPECT_NEAR(seam_ease(&in, x) + seam_ease(&out, 1 - x), 1.0, 2e-5) << x;
        EXPECT_NEAR(seam_ease(&in_out, x) + seam_ease(&in_out, 1 - x), 1.0, 2e-5) << x;
    }
    for (const Preset& p : kPresets) {
        const seam_easing e = seam_easing_from_preset(p.preset);
        EXPECT_EQ(seam_ease(&e, 0.0f), 0.0f);
        EXPECT_EQ(seam_ease(&e, 1.0f), 1.0f);
        EXPECT_EQ(seam_ease(&e, -3.0f), 0.0f) << "progress is clamped";
        EXPECT_EQ(seam_ease(&e, 7.0f), 1.0f);
        float previous = 0;
        for (int i = 1; i <= 500; ++i) {  // y1, y2 in [0, 1]: monotone
            const float y = seam_ease(&e, i / 500.0f);
            EXPECT_GE(y, previous - 1e-6f);
            previous = y;
        }
    }
}

TEST(Easing, SteepAndFlatCurvesStillSolve) {
    // x1 = x2 = 1 and x1 = x2 = 0 make x'(s) vanish at one end: Newton stalls there, bisection finishes.
    const double cases[][4] = {{1, 0, 1, 1}, {0, 1, 0, 1}, {0.9, -0.5, 0.1, 1.5}, {0, 0, 1, 1}};
    for (const auto& c : cases) {
        const seam_easing e = seam_easing_cubic_bezier(c[0], c[1], c[2], c[3]);
        for (int i = 0; i <= 200; ++i) {
            const double x = i / 200.0;
            EXPECT_NEAR(seam_ease(&e, static_cast<float>(x)), reference_bezier(c[0], c[1], c[2], c[3], x), 1e-4)
                << c[0] << "," << c[1] << "," << c[2] << "," << c[3] << " at " << x;
        }
    }
    const seam_easing clamped = seam_easing_cubic_bezier(-1, 0, 2, 1);
    EXPECT_EQ(clamped.params[0], 0.0f) << "x1 clamped to [0, 1] as CSS requires";
    EXPECT_EQ(clamped.params[2], 1.0f);
}

TEST(Easing, LinearAndSmoothstep) {
    const seam_easing linear = seam_easing_linear();
    const seam_easing smooth = seam_easing_smoothstep();
    seam_easing zero{};
    for (int i = 0; i <= 20; ++i) {
        const float x = i / 20.0f;
        EXPECT_FLOAT_EQ(seam_ease(&linear, x), x);
        EXPECT_FLOAT_EQ(seam_ease(&zero, x), x) << "zero-initialised = linear";
        EXPECT_NEAR(seam_ease(&smooth, x), x * x * (3 - 2 * x), 1e-6);
    }
}

TEST(Easing, SpringOvershootsSettlesAndEndsAtOne) {
    const seam_easing bouncy = seam_easing_spring(0.3f, 20.0f);
    const seam_easing critical = seam_easing_spring(1.0f, 12.0f);
    float peak = 0, previous = 0;
    bool monotone = true;
    for (int i = 0; i <= 1000; ++i) {
        const float x = i / 1000.0f;
        peak = std::fmax(peak, seam_ease(&bouncy, x));
        const float c = seam_ease(&critical, x);
        if (c < previous - 1e-6f) monotone = false;
        previous = c;
        EXPECT_LE(c, 1.0f + 1e-6f) << "critical damping never overshoots";
    }
    EXPECT_GT(peak, 1.2f) << "zeta 0.3 overshoots by e^(-pi 0.3 / sqrt(1 - 0.09)) = 37 %";
    EXPECT_LT(peak, 1.45f);
    EXPECT_TRUE(monotone);
    EXPECT_EQ(seam_ease(&bouncy, 1.0f), 1.0f);
    EXPECT_EQ(seam_ease(&bouncy, 0.0f), 0.0f);
    EXPECT_NEAR(seam_ease(&bouncy, 0.999f), 1.0f, 0.01f) << "continuous into the end";
    // the analytic step response at an interior point
    const double zeta = 0.3, omega = 20, x = 0.2, wd = omega * std::sqrt(1 - zeta * zeta);
    const double raw = 1 - std::exp(-zeta * omega * x) * (std::cos(wd * x) + zeta * omega / wd * std::sin(wd * x));
    EXPECT_NEAR(seam_ease(&bouncy, 0.2f), raw, 1e-3);
}

}  // namespace
