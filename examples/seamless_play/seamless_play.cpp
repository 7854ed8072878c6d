// seamless-play: renders frames of a .seam transition headless (EGL) to PNG files.
//
//   seamless-play FILE.seam [--t T]... [--frames N] [--size WxH] [-o OUTDIR] [--sheet SHEET.png]
//                 [--ease NAME] [--stagger height|distance|file] [--stagger-amount S] [--tilt RADIANS]
//                 [--smooth] [--no-texture] [--perspective] [--crossfade] [--crossfade-span S]
//
// Prints the view ("view: legacy z", or a 1.1 file's R) and each file it writes.
// Exit codes: 0 success, 1 the file cannot be loaded, 2 bad usage, 3 rendering or writing failed.
// Depends on the runtime and platform/ only. The argument parser is hand-written on purpose: CLI11 is an
// offline_tool dependency and this program must build with the runtime and platform alone.
#include "seamless/seamless.h"
#include "seamless_platform/easing_name.h"
#include "seamless_platform/headless_gl.h"
#include "seamless_platform/preview.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage: seamless-play FILE.seam [--t T]... [--frames N] [--size WxH] [-o OUTDIR] [--sheet SHEET.png]\n"
    "                     [--ease " SEAMLESS_EASING_NAMES "]\n"
    "                     [--stagger height|distance|file] [--stagger-amount S] [--tilt RADIANS] [--smooth] [--no-texture] [--perspective]\n"
    "                     [--crossfade] [--crossfade-span S]\n"
    "  --crossfade: t = 0 is the embedded image itself, fading into the mesh until t = S (default 0.2)\n"
    "  writes OUTDIR/frame_NNN_tT.png for each --t (and N evenly spaced frames for --frames N),\n"
    "  and a contact sheet of those frames with --sheet. Default: --t 0 --t 0.5 --t 1, 256x256, OUTDIR '.'\n";

int usage(const char* message) {
    fprintf(stderr, "seamless-play: %s\n%s", message, kUsage);
    return 2;
}

bool parse_float(const char* text, float* out) {
    char* end = nullptr;
    errno = 0;
    const float v = strtof(text, &end);
    // No nan or inf anywhere, nor a value beyond float; one below the smallest float (1e-320) is its
    // nearest float, as any other number. -0 is 0 (frame names read "t0.000", not "t-0.000").
    if ((errno == ERANGE && std::fabs(v) > 1.0f) || end == text || *end != '\0' || !std::isfinite(v)) return false;
    *out = v + 0.0f;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::string input, out_dir = ".", sheet;
    std::vector<float> times;
    int frames = 0, width = 256, height = 256;
    seamless::platform::PreviewOptions preview;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        auto value = [&]() { return argv[++i]; };
        if (arg == "-h" || arg == "--help") {
            fputs(kUsage, stdout);
            return 0;
        } else if (arg == "--t") {
            float t;
            if (!has_value || !parse_float(value(), &t) || !(t >= 0 && t <= 1)) return usage("--t needs a number in [0, 1]");
            times.push_back(t);
        } else if (arg == "--frames") {
            if (!has_value) return usage("--frames needs a count");
            frames = atoi(value());
            if (frames < 1 || frames > 1000) return usage("--frames needs a count in [1, 1000]");
        } else if (arg == "--size") {
            if (!has_value || sscanf(value(), "%dx%d", &width, &height) != 2 || width < 1 || height < 1 || width > 8192 ||
                height > 8192)
                return usage("--size needs WxH, each in [1, 8192]");
        } else if (arg == "-o" || arg == "--output") {
            if (!has_value) return usage("-o needs a directory");
            out_dir = value();
        } else if (arg == "--sheet") {
            if (!has_value) return usage("--sheet needs a PNG path");
            sheet = value();
            if (seamless::platform::names_another_image_format(sheet))
                return usage("--sheet: the contact sheet is written as PNG; give it a .png name");
        } else if (arg == "--ease") {
            if (!has_value || !seamless::platform::parse_easing_name(value(), &preview.easing)) return usage("--ease: unknown easing");
        } else if (arg == "--stagger") {
            if (!has_value) return usage("--stagger needs height, distance or file");
            const std::string s = value();
            preview.stagger_source = s == "height" ? SEAM_STAGGER_HEIGHT
                                     : s == "distance" ? SEAM_STAGGER_DISTANCE
                                     : s == "file" ? SEAM_STAGGER_FILE : -1;
            if (preview.stagger_source < 0) return usage("--stagger needs height, distance or file");
            if (preview.stagger == 0) preview.stagger = 0.5f;
        } else if (arg == "--stagger-amount") {
            if (!has_value || !parse_float(value(), &preview.stagger) || !(preview.stagger >= 0 && preview.stagger <= 0.95f))
                return usage("--stagger-amount needs a number in [0, 0.95]");
        } else if (arg == "--tilt") {
            if (!has_value || !parse_float(value(), &preview.tilt)) return usage("--tilt needs radians");
        } else if (arg == "--perspective") {
            preview.perspective = true;
        } else if (arg == "--smooth") {
            preview.render_flags |= SEAM_RENDER_SMOOTH_NORMALS;
        } else if (arg == "--crossfade") {
            preview.render_flags |= SEAM_RENDER_CROSSFADE;
        } else if (arg == "--crossfade-span") {
            if (!has_value || !parse_float(value(), &preview.crossfade_span) ||
                !(preview.crossfade_span > 0 && preview.crossfade_span <= 1))
                return usage("--crossfade-span needs a number in (0, 1]");
            preview.render_flags |= SEAM_RENDER_CROSSFADE;
        } else if (arg == "--no-texture") {
            preview.render_flags |= SEAM_RENDER_NO_TEXTURE;
        } else if (!arg.empty() && arg[0] == '-') {
            return usage(("unknown option " + arg).c_str());
        } else if (input.empty()) {
            input = arg;
        } else {
            return usage("more than one input file");
        }
    }
    if (input.empty()) return usage("no input .seam file");
    for (int i = 0; i < frames; ++i) times.push_back(frames == 1 ? 0.0f : static_cast<float>(i) / static_cast<float>(frames - 1));
    if (times.empty()) times = {0.0f, 0.5f, 1.0f};
    preview.width = width;
    preview.height = height;

    seam_asset* asset = nullptr;
    seam_diagnostic d;
    const seam_result loaded = seam_asset_load_file(input.c_str(), nullptr, &asset, &d);
    if (loaded != SEAM_OK) {
        fprintf(stderr, "seamless-play: cannot load %s: %s (%s)\n", input.c_str(), seam_result_string(loaded), d.message);
        return 1;
    }
    seam_info info;
    seam_asset_get_info(asset, &info);
    if (preview.stagger_source == SEAM_STAGGER_FILE && !info.has_stagger) {  // the file's fault, not the renderer's
        fprintf(stderr, "seamless-play: %s has no STAG section (per-vertex stagger keys): --stagger file needs a file "
                        "baked with them; --stagger height or distance computes keys\n", input.c_str());
        seam_asset_free(asset);
        return 1;
    }
    // The view the frames show the mesh along (docs/format.md, VIEW).
    const char axis_name = "xyz"[info.up_axis];
    if (!info.has_view) {
        printf("view: legacy %c\n", axis_name);
    } else {
        const double(*r)[3] = info.view;
        printf("view: R = [[%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g], [%.6g, %.6g, %.6g]] (nearest axis %c)\n", r[0][0], r[0][1],
               r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2], axis_name);
    }
    std::string error;
    int status = 0;
    {
        auto context = seamless::platform::HeadlessContext::create(&error);
        seamless::platform::PreviewRenderer renderer;
        std::error_code ec;
        std::filesystem::create_directories(out_dir, ec);
        if (!context || !renderer.init(asset, preview, &error)) {
            status = 3;
        } else {
            std::vector<uint8_t> rgba, sheet_pixels;
            const int gap = 4;
            const int columns = static_cast<int>(times.size()) < 8 ? static_cast<int>(times.size()) : 8;
            const int rows = (static_cast<int>(times.size()) + columns - 1) / columns;
            const int sheet_w = columns * width + (columns + 1) * gap, sheet_h = rows * height + (rows + 1) * gap;
            if (!sheet.empty()) {  // the gaps in the frames' background (PreviewOptions::contrast_background)
                sheet_pixels.resize(static_cast<size_t>(sheet_w) * sheet_h * 4);
                for (size_t i = 0; i < sheet_pixels.size(); i += 4) memcpy(&sheet_pixels[i], renderer.options().background, 4);
            }
            for (size_t k = 0; k < times.size() && status == 0; ++k) {
                char name[64];
                snprintf(name, sizeof name, "frame_%03zu_t%.3f.png", k, static_cast<double>(times[k]));
                const std::string path = (std::filesystem::path(out_dir) / name).string();
                if (!renderer.render(times[k], &rgba, &error) ||
                    !seamless::platform::write_png(path, width, height, rgba.data(), &error)) {
                    status = 3;
                    break;
                }
                printf("wrote %s\n", path.c_str());
                if (!sheet.empty()) {
                    const int x0 = gap + static_cast<int>(k % columns) * (width + gap);
                    const int y0 = gap + static_cast<int>(k / columns) * (height + gap);
                    for (int y = 0; y < height; ++y)
                        memcpy(&sheet_pixels[(static_cast<size_t>(y0 + y) * sheet_w + x0) * 4],
                               &rgba[static_cast<size_t>(y) * width * 4], static_cast<size_t>(width) * 4);
                }
            }
            if (status == 0 && !sheet.empty()) {
                if (seamless::platform::write_png(sheet, sheet_w, sheet_h, sheet_pixels.data(), &error))
                    printf("wrote %s\n", sheet.c_str());
                else status = 3;
            }
        }
    }
    seam_asset_free(asset);
    if (status) fprintf(stderr, "seamless-play: %s\n", error.c_str());
    return status;
}
