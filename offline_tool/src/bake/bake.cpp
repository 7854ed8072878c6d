// bake.cpp: the bake pipeline. Reads and checks every input before any search, and writes every output
// only at the end, each through a temporary file, so a failed or interrupted bake changes nothing on disk
// except the complete outputs.
#include "bake/bake.h"

#include "io/atomic_file.h"
#include "io/input_error.h"
#include "io/obj_mesh.h"
#include "io/report.h"
#include "io/seam_writer.h"
#include "seamless/seam_format.h"
#include "seamless/seamless.h"
#include "seamless_platform/preview.h"
#include "vap/thread_pool.h"

#include <algorithm>
#include <filesystem>
#include <memory>

namespace seamless::bake {

const std::vector<std::string>& algorithm_names() {
    static const std::vector<std::string> names{"greedy", "ls-first", "ls-best", "sa", "ils"};
    return names;
}

namespace {

uint64_t mesh_file_bytes(const std::string& path) {
    std::error_code error;
    const uintmax_t bytes = std::filesystem::file_size(path, error);
    return error ? 0 : static_cast<uint64_t>(bytes);
}

vap::SearchResult run_algorithm(const std::string& name, const vap::Instance& instance, const vap::Assignment& start,
                                const vap::SearchContext& context, const BakeOptions& options) {
    if (name == "greedy") return vap::run_greedy(instance);
    if (name == "ls-first") return vap::local_search_first(instance, start, context);
    if (name == "ls-best") return vap::local_search_best(instance, start, context);
    if (name == "sa") return vap::simulated_annealing(instance, start, context, options.annealing);
    if (name == "ils") return vap::iterated_local_search(instance, start, context, options.ils);
    throw std::invalid_argument("unknown algorithm '" + name + "'");
}

SeamContents transition_contents(const BakeOptions& options, const vap::Instance& instance, const Mesh& mesh,
                                 const LoadedImage& image, const vap::SearchResult& best) {
    SeamContents c;
    const int m = instance.vertex_count();
    c.flat.reserve(static_cast<size_t>(m) * 3);
    c.uvs.reserve(static_cast<size_t>(m) * 2);
    for (int i = 0; i < m; ++i) {
        const int corner = best.assignment[i];
        const vap::Vec3 flat = instance.mapped_corner_mesh(corner);
        c.flat.insert(c.flat.end(), {static_cast<float>(flat.x), static_cast<float>(flat.y), static_cast<float>(flat.z)});
        // Pixel centres sit at integer coordinates (OpenCV's convention), texel centres at (k + 0.5) / size.
        c.uvs.push_back(std::clamp(static_cast<float>((instance.corner_x(corner) + 0.5) / image.width), 0.0f, 1.0f));
        c.uvs.push_back(std::clamp(static_cast<float>((instance.corner_y(corner) + 0.5) / image.height), 0.0f, 1.0f));
        c.assignment.push_back(static_cast<uint32_t>(corner));
    }
    c.target.assign(mesh.positions.begin(), mesh.positions.end());
    c.indices = mesh.indices;
    c.corners.assign(instance.corners().begin(), instance.corners().end());
    if (options.embed_image) c.image = image.file_bytes;
    c.objective = best.value.f;
    c.f1 = best.value.f1;
    c.f2 = best.value.f2;
    c.w1 = instance.w1();
    c.w2 = instance.w2();
    c.seed = options.seed;
    c.image_width = static_cast<uint32_t>(image.width);
    c.image_height = static_cast<uint32_t>(image.height);
    c.flip_y = options.instance.flip_y;
    c.up_y = options.instance.up == vap::UpAxis::Y;
    c.algorithm = best.algorithm;
    c.tool_version = SEAMLESS_VERSION;
    c.quantize = options.quantize;
    return c;
}

// Renders the contact sheet of the encoded transition through the runtime and the headless platform,
// exactly as a device would play it, into PNG bytes.
std::vector<uint8_t> render_preview(const BakeOptions& options, const std::vector<uint8_t>& seam) {
    seam_asset* asset = nullptr;
    seam_diagnostic diagnostic;
    if (seam_asset_load_memory(seam.data(), seam.size(), nullptr, &asset, &diagnostic) != SEAM_OK)
        throw std::logic_error(std::string("the encoded transition does not load: ") + diagnostic.message);
    platform::SheetOptions sheet;
    sheet.frames = options.preview_frames;
    sheet.frame.width = sheet.frame.height = options.preview_size;
    std::string error;
    std::vector<uint8_t> png;
    const bool ok = platform::render_contact_sheet_png(asset, sheet, &png, &error);
    seam_asset_free(asset);
    if (!ok) throw OutputError(options.preview_path, "cannot render the preview: " + error);
    return png;
}

}  // namespace

BakeOutcome bake(const BakeOptions& given) {
    BakeOptions options = given;
    const Mesh mesh = load_obj_mesh(options.mesh_path);
    const LoadedImage image = load_image(options.image_path, options.limits);
    if (options.embed_image && image.format != ImageFormat::Png && image.format != ImageFormat::Jpeg)
        throw InputError(options.image_path, std::string("--embed-image stores PNG or JPEG images only (the runtime "
                                                         "decodes those); this one is ") +
                                                 image_format_name(image.format));
    const bool from_file = !options.corners_path.empty();
    const std::string& corner_source = from_file ? options.corners_path : options.image_path;
    const std::vector<double> corners = from_file ? load_corners_json(options.corners_path, image.width, image.height)
                                                  : detect_corners(image, options.corners);
    if (corners.size() / 2 < 2)
        throw InputError(corner_source, "found " + std::to_string(corners.size() / 2) +
                                            " corner(s); at least 2 distinct corners are needed" +
                                            (from_file ? "" : " (try a lower --quality or give --corners FILE.json)"));
    if (corners.size() / 2 > SEAM_MAX_CORNERS)
        throw InputError(corner_source, "more than " + std::to_string(SEAM_MAX_CORNERS) + " corners");

    // The solver's tables are the bake's largest allocations: refuse what exceeds the limit before any.
    BakeSize size;
    size.vertices = mesh.vertex_count();
    size.corners = corners.size() / 2;
    size.image_pixels = static_cast<uint64_t>(image.width) * static_cast<uint64_t>(image.height);
    size.image_file_bytes = image.file_bytes.size();
    size.mesh_file_bytes = mesh_file_bytes(options.mesh_path);
    size.gain_table = options.evaluator == vap::EvaluatorKind::GainTable &&
                      std::any_of(options.algorithms.begin(), options.algorithms.end(),
                                  [](const std::string& name) { return name != "greedy"; });
    if (!options.preview_path.empty()) {
        size.preview_frames = static_cast<uint64_t>(options.preview_frames);
        size.preview_size = static_cast<uint64_t>(options.preview_size);
    }
    check_solver_tables(predict_bake_memory(size), size, options.limits, corner_source);

    std::unique_ptr<vap::Instance> instance;
    try {
        instance = std::make_unique<vap::Instance>(corners, mesh.positions, options.instance);
    } catch (const vap::DegenerateInstance& e) {
        throw InputError(e.part == vap::DegenerateInstance::Part::Corners ? corner_source : options.mesh_path,
                         std::string("degenerate problem: ") + e.what());
    }

    vap::ThreadPool pool(options.threads);
    const vap::Assignment start = vap::greedy_assignment(*instance);
    if (std::find(options.algorithms.begin(), options.algorithms.end(), "sa") != options.algorithms.end())
        options.annealing = vap::derive_annealing_options(*instance, start, options.annealing, options.seed);

    BakeOutcome outcome;
    outcome.vertex_count = instance->vertex_count();
    outcome.triangle_count = static_cast<int>(mesh.triangle_count());
    outcome.corner_count = instance->corner_count();
    outcome.image_width = image.width;
    outcome.image_height = image.height;
    for (const std::string& name : options.algorithms) {
        vap::SearchContext context;
        context.evaluator = options.evaluator;
        context.pool = &pool;
        context.seed = options.seed;
        context.limits.time_limit_seconds = options.time_limit_seconds;
        context.limits.iteration_limit = options.iteration_limit;
        context.limits.interrupt = options.interrupt;
        if (options.progress)
            context.limits.progress = [&](double elapsed, double best_f) {
                options.progress(name, elapsed, options.time_limit_seconds, best_f);
            };
        outcome.results.push_back(run_algorithm(name, *instance, start, context, options));
        if (outcome.results.back().stop_reason == vap::StopReason::Interrupted) {
            outcome.interrupted = true;
            break;  // the remaining algorithms are skipped: the user asked to stop
        }
    }
    for (size_t k = 1; k < outcome.results.size(); ++k)
        if (outcome.results[k].value.f < outcome.results[outcome.best].value.f) outcome.best = k;

    const vap::SearchResult& best = outcome.results[outcome.best];
    const std::vector<uint8_t> seam = encode_seam(transition_contents(options, *instance, mesh, image, best));
    AtomicFile seam_file(options.output_path, seam);
    std::unique_ptr<AtomicFile> report_file;
    if (!options.report_path.empty()) {
        const std::string text = report_json(options, *instance, outcome);
        report_file = std::make_unique<AtomicFile>(options.report_path, std::vector<uint8_t>(text.begin(), text.end()));
    }
    std::unique_ptr<AtomicFile> preview_file;
    if (!options.preview_path.empty())
        preview_file = std::make_unique<AtomicFile>(options.preview_path, render_preview(options, seam));
    seam_file.commit();
    if (report_file) report_file->commit();
    if (preview_file) preview_file->commit();
    return outcome;
}

}  // namespace seamless::bake
