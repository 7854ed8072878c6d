// seamless-make-case: writes a drawn map case with known corners: DIR/map.png (flat-coloured building
// footprints), DIR/map.obj (the footprints extruded, seen from +Z as drawn) and DIR/vertices.json (the
// true footprint vertices; its "corners" list is also a --corners file for seamless-bake).
// Exit codes: 0 written, 1 the buildings do not fit or a file could not be written, 2 bad usage.
#include "map_case.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

int main(int argc, char** argv) {
    seamless::testing::MapOptions options;
    std::string directory;
    CLI::App app{"seamless-make-case: a map of building footprints (image), its extruded mesh (OBJ) and its true "
                 "corners (JSON)"};
    app.add_option("--buildings", options.buildings, "number of footprints")->check(CLI::Range(1, 1000000))->capture_default_str();
    app.add_option("--size", options.size, "image width and height, pixels")->check(CLI::Range(16, 16384))->capture_default_str();
    app.add_option("--seed", options.seed, "random seed")->capture_default_str();
    app.add_flag("--aa", options.antialias, "anti-aliased edges (otherwise hard edges, axis-aligned ones on pixel borders)");
    app.add_option("--gap", options.min_gap, "least distance between footprints, pixels")->check(CLI::Range(1.0, 1000.0))->capture_default_str();
    app.add_option("--rotated", options.rotated_fraction, "fraction of footprints turned by a random angle")
        ->check(CLI::Range(0.0, 1.0))->capture_default_str();
    app.add_option("--l-shapes", options.l_fraction, "fraction of L-shaped footprints")->check(CLI::Range(0.0, 1.0))->capture_default_str();
    app.add_option("--px-per-unit", options.px_per_unit, "pixels per mesh unit")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--min-height", options.min_height, "lowest extrusion, mesh units")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("--max-height", options.max_height, "highest extrusion, mesh units")->check(CLI::PositiveNumber)->capture_default_str();
    app.add_option("-o,--output", directory, "output directory (created if missing)")->required();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (options.max_height < options.min_height) {
        std::fprintf(stderr, "seamless-make-case: --max-height is below --min-height\n");
        return 2;
    }
    try {
        const seamless::testing::MapCase map = seamless::testing::make_map_case(options);
        std::error_code error;
        std::filesystem::create_directories(directory, error);
        if (error) throw std::runtime_error(directory + ": cannot create the directory: " + error.message());
        seamless::testing::write_map_case(map, directory);
        size_t corners = 0;
        for (const auto& fp : map.footprints) corners += fp.outline.size();
        std::fprintf(stderr, "%s: %zu footprints, %zu corners, %zu mesh vertices\n", directory.c_str(), map.footprints.size(),
                     corners, 2 * corners);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "seamless-make-case: %s\n", e.what());
        return 1;
    }
    return 0;
}
