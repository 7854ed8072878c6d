// seamless-play: renders frames of a .seam transition headless (EGL) to PNG files. `seamless-play --help`
// lists the options (kOptions below) with their defaults.
//
// Prints the view ("view: legacy z", or the file's VIEW) and each file it writes.
// Exit codes: 0 success, 1 the file cannot be loaded (or lacks what an option needs), 2 bad usage,
// 3 rendering or writing failed.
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

// Every option, as --help prints it: the flag, its value's name (empty for a switch) and what it does, its
// default included. The parser below takes exactly these.
struct OptionHelp {
    const char* flag;
    const char* value;
    const char* help;
};
const OptionHelp kOptions[] = {
    {"--t", "T", "a frame at progress T in [0, 1]; repeat for more (default: 0, 0.5 and 1)"},
    {"--frames", "N", "N frames evenly spaced over [0, 1], N in [1, 1000]"},
    {"--size", "WxH", "pixels a frame, each side in [1, 8192] (default 256x256)"},
    {"-o, --output", "DIR", "writes DIR/frame_NNN_tT.png for each frame (default: the current folder)"},
    {"--sheet", "SHEET.png", "also a contact sheet of the frames, up to 8 a row"},
    {"--ease", SEAMLESS_EASING_NAMES, "the easing of progress (default linear)"},
    {"--stagger", "height|distance|file",
     "vertices start one after another, by height, by distance from the centre, or by the file's STAG keys"},
    {"--stagger-amount", "S", "the share of the transition the start times spread over, in [0, 0.95] (default 0.5 with --stagger, else 0)"},
    {"--tilt", "RADIANS", "the camera's tilt reached at t = 1; t = 0 is straight on (default %TILT%)"},
    {"--smooth", "", "smooth normals (default: flat, one normal a triangle)"},
    {"--no-texture", "", "the mesh lit and untextured (default: textured by the file's embedded image, if it has one)"},
    {"--perspective", "", "a perspective camera (default: orthographic)"},
    {"--crossfade", "", "t = 0 is the embedded image itself, fading into the mesh until the crossfade span; needs a file baked with --embed-image"},
    {"--crossfade-span", "S", "the progress in (0, 1] at which the crossfade ends (default 0.2); implies --crossfade"},
    {"--version", "", "prints the version and exits"},
    {"-h, --help", "", "prints this help and exits"},
};

void print_help(FILE* out) {
    fputs("usage: seamless-play FILE.seam [OPTIONS]\n"
          "Renders frames of a .seam transition headless (EGL) to PNG files; prints the view and each file written.\n"
          "Exit codes: 0 success, 1 the file cannot be loaded (or lacks what an option needs), 2 bad usage,\n"
          "3 rendering or writing failed.\n\nOptions:\n", out);
    char tilt[32];
    snprintf(tilt, sizeof tilt, "%g", static_cast<double>(seamless::platform::PreviewOptions{}.tilt));
    for (const OptionHelp& o : kOptions) {
        std::string help = o.help;
        if (const size_t at = help.find("%TILT%"); at != std::string::npos) help.replace(at, 6, tilt);
        const std::string flag = std::string(o.flag) + (o.value[0] ? std::string(" ") + o.value : "");
        if (flag.size() <= 26) fprintf(out, "  %-26s %s\n", flag.c_str(), help.c_str());
        else fprintf(out, "  %s\n  %-26s %s\n", flag.c_str(), "", help.c_str());
    }
}

int usage(const char* message) {
    fprintf(stderr, "seamless-play: %s (seamless-play --help lists the options)\n", message);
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

struct Command {
    std::string input, out_dir = ".", sheet;
    std::vector<float> times;
    seamless::platform::PreviewOptions preview;
};

// Parses the command line into *command. -1: go on; else the exit code (0 after --help or --version).
int parse_command(int argc, char** argv, Command* command) {
    Command& c = *command;
    seamless::platform::PreviewOptions& preview = c.preview;
    int frames = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        auto value = [&]() { return argv[++i]; };
        if (arg == "-h" || arg == "--help") {
            print_help(stdout);
            return 0;
        } else if (arg == "--version") {
            const uint32_t v = seam_version();
            printf("seamless-play %u.%u.%u (.seam format %d.%d)\n", v / 10000, v / 100 % 100, v % 100, SEAM_FORMAT_VERSION_MAJOR,
                   SEAM_FORMAT_VERSION_MINOR);
            return 0;
        } else if (arg == "--t") {
            float t;
            if (!has_value || !parse_float(value(), &t) || !(t >= 0 && t <= 1)) return usage("--t needs a number in [0, 1]");
            c.times.push_back(t);
        } else if (arg == "--frames") {
            if (!has_value) return usage("--frames needs a count");
            frames = atoi(value());
            if (frames < 1 || frames > 1000) return usage("--frames needs a count in [1, 1000]");
        } else if (arg == "--size") {
            if (!has_value || sscanf(value(), "%dx%d", &preview.width, &preview.height) != 2 || preview.width < 1 ||
                preview.height < 1 || preview.width > 8192 || preview.height > 8192)
                return usage("--size needs WxH, each in [1, 8192]");
        } else if (arg == "-o" || arg == "--output") {
            if (!has_value) return usage("-o needs a directory");
            c.out_dir = value();
        } else if (arg == "--sheet") {
            if (!has_value) return usage("--sheet needs a PNG path");
            c.sheet = value();
            if (seamless::platform::names_another_image_format(c.sheet))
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
        } else if (c.input.empty()) {
            c.input = arg;
        } else {
            return usage("more than one input file");
        }
    }
    if (c.input.empty()) return usage("no input .seam file");
    for (int i = 0; i < frames; ++i) c.times.push_back(frames == 1 ? 0.0f : static_cast<float>(i) / static_cast<float>(frames - 1));
    if (c.times.empty()) c.times = {0.0f, 0.5f, 1.0f};
    return -1;
}

// Renders every frame of `command` (and its contact sheet) from the loaded asset. 0, or 3 with *error set.
int render_frames(const Command& command, const seam_asset* asset, std::string* error) {
    const seamless::platform::PreviewOptions& preview = command.preview;
    const int width = preview.width, height = preview.height;
    auto context = seamless::platform::HeadlessContext::create(error);
    seamless::platform::PreviewRenderer renderer;
    std::error_code ec;
    std::filesystem::create_directories(command.out_dir, ec);
    if (!context || !renderer.init(asset, preview, error)) return 3;
    std::vector<uint8_t> rgba, sheet_pixels;
    const int gap = 4, count = static_cast<int>(command.times.size());
    const int columns = count < 8 ? count : 8;
    const int rows = (count + columns - 1) / columns;
    const int sheet_w = columns * width + (columns + 1) * gap, sheet_h = rows * height + (rows + 1) * gap;
    if (!command.sheet.empty()) {  // the gaps in the frames' background (PreviewOptions::contrast_background)
        sheet_pixels.resize(static_cast<size_t>(sheet_w) * sheet_h * 4);
        for (size_t i = 0; i < sheet_pixels.size(); i += 4) memcpy(&sheet_pixels[i], renderer.options().background, 4);
    }
    for (int k = 0; k < count; ++k) {
        char name[64];
        snprintf(name, sizeof name, "frame_%03d_t%.3f.png", k, static_cast<double>(command.times[k]));
        const std::string path = (std::filesystem::path(command.out_dir) / name).string();
        if (!renderer.render(command.times[k], &rgba, error) || !seamless::platform::write_png(path, width, height, rgba.data(), error))
            return 3;
        printf("wrote %s\n", path.c_str());
        if (command.sheet.empty()) continue;
        const int x0 = gap + (k % columns) * (width + gap), y0 = gap + (k / columns) * (height + gap);
        for (int y = 0; y < height; ++y)
            memcpy(&sheet_pixels[(static_cast<size_t>(y0 + y) * sheet_w + x0) * 4], &rgba[static_cast<size_t>(y) * width * 4],
                   static_cast<size_t>(width) * 4);
    }
    if (command.sheet.empty()) return 0;
    if (!seamless::platform::write_png(command.sheet, sheet_w, sheet_h, sheet_pixels.data(), error)) return 3;
    printf("wrote %s\n", command.sheet.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Command command;
    if (const int code = parse_command(argc, argv, &command); code >= 0) return code;
    const char* input = command.input.c_str();
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    const seam_result loaded = seam_asset_load_file(input, nullptr, &asset, &d);
    if (loaded != SEAM_OK) {
        fprintf(stderr, "seamless-play: cannot load %s: %s (%s)\n", input, seam_result_string(loaded), d.message);
        return 1;
    }
    seam_info info;
    seam_asset_get_info(asset, &info);
    if (command.preview.stagger_source == SEAM_STAGGER_FILE && !info.has_stagger) {  // the file's fault, not the renderer's
        fprintf(stderr, "seamless-play: %s has no STAG section (per-vertex stagger keys): --stagger file needs a file "
                        "baked with them; --stagger height or distance computes keys\n", input);
        seam_asset_free(asset);
        return 1;
    }
    if ((command.preview.render_flags & SEAM_RENDER_CROSSFADE) && !info.has_image)
        fprintf(stderr, "seamless-play: warning: %s has no embedded image (bake it with --embed-image): --crossfade has "
                        "nothing to fade from, and the frames show the untextured mesh\n", input);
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
    const int status = render_frames(command, asset, &error);
    seam_asset_free(asset);
    if (status) fprintf(stderr, "seamless-play: %s\n", error.c_str());
    return status;
}
