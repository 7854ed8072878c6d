// seamless-play end to end (examples/seamless_play): real files in, PNGs out, exit codes and messages.
// Nothing here draws in this process (contact_sheet_test.cpp does).
#include "prism_case.h"
#include "bake_process.h"
#include "baked_seam.h"
#include "seam_samples.h"
#include "seam_test_assets.h"
#include "test_dir.h"
#include "seamless/seamless.h"
#include "seamless_platform/headless_gl.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace seamless::rt_testing;
using seamless::render_testing::baked_seam;

struct PlayResult {
    int code;
    std::string output;
};

PlayResult run(const std::string& arguments) {
    const std::string command = std::string(SEAMLESS_PLAY_EXE) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    PlayResult r{-1, ""};
    if (!pipe) return r;
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

class SeamlessPlay : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = seamless::testing::fresh_test_dir("play_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()),
                                                 /*remove_at_exit=*/true);
        seam_ = (dir_ / "cross.seam").string();
        baked_seam(cross_png(), cross_obj(), seam_);  // the real pipeline, image embedded
    }
    fs::path dir_;
    std::string seam_;
};

TEST_F(SeamlessPlay, WritesOnePngPerT) {
    const fs::path out = dir_ / "frames";
    const PlayResult r = run(seam_ + " --t 0 --t 0.5 --t 1 --size 256x256 -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::vector<std::vector<uint8_t>> frames;
    for (const char* name : {"frame_000_t0.000.png", "frame_001_t0.500.png", "frame_002_t1.000.png"}) {
        int w = 0, h = 0;
        std::vector<uint8_t> rgba;
        std::string error;
        ASSERT_TRUE(seamless::platform::read_image_rgba((out / name).string(), &w, &h, &rgba, &error)) << error;
        EXPECT_EQ(w, 256);
        EXPECT_EQ(h, 256);
        frames.push_back(rgba);
    }
    // t = 0 is the image (PSNR over the image's foreground, where the shape is), t = 0.5 and t = 1 are not.
    int w = 0, h = 0;
    std::vector<uint8_t> image;
    std::string error;
    ASSERT_TRUE(seamless::platform::read_image_rgba(cross_png(), &w, &h, &image, &error));
    auto psnr = [&](const std::vector<uint8_t>& a) {
        double s = 0;
        size_t n = 0;
        for (size_t i = 0; i < a.size(); i += 4) {
            if (0.299 * image[i] + 0.587 * image[i + 1] + 0.114 * image[i + 2] >= 181) continue;
            ++n;
            for (int c = 0; c < 3; ++c) s += std::pow(a[i + c] - image[i + c], 2.0);
        }
        const double mse = s / (3.0 * static_cast<double>(n));
        return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0;
    };
    EXPECT_GT(psnr(frames[0]), 35.0);
    EXPECT_LT(psnr(frames[1]), 25.0);
    EXPECT_LT(psnr(frames[2]), 25.0);
}

// Foreground PSNR of `frame` against `image` (pixels darker than the light background), in dB.
double foreground_psnr(const std::vector<uint8_t>& frame, const std::vector<uint8_t>& image) {
    double s = 0;
    size_t n = 0;
    for (size_t i = 0; i < frame.size(); i += 4) {
        if (0.299 * image[i] + 0.587 * image[i + 1] + 0.114 * image[i + 2] >= 181) continue;
        ++n;
        for (int c = 0; c < 3; ++c) s += std::pow(frame[i + c] - image[i + c], 2.0);
    }
    const double mse = s / (3.0 * static_cast<double>(n));
    return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

// --crossfade: the first frame of an unseen star, baked by the pipeline (detected corners, a silhouette
// IoU of about 0.95 at t = 0 without it), is the image itself.
TEST_F(SeamlessPlay, CrossfadeMakesTheFirstFrameTheImage) {
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(160, 7, 0.55, 0.2), 160, 0.3,
                                                          dir_.string(), "star7");
    const std::string seam = (dir_ / "star7.seam").string();
    baked_seam(star.image_path, star.mesh_path, seam);
    int w = 0, h = 0;
    std::vector<uint8_t> image, plain, faded, later_plain, later_faded;
    std::string error;
    ASSERT_TRUE(seamless::platform::read_image_rgba(star.image_path, &w, &h, &image, &error)) << error;
    for (const char* flag : {"", " --crossfade"}) {
        const fs::path out = dir_ / (*flag ? "faded" : "plain");
        const PlayResult r = run(seam + " --t 0 --t 0.5 --size 160x160 -o " + out.string() + flag);
        ASSERT_EQ(r.code, 0) << r.output;
        ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_000_t0.000.png").string(), &w, &h,
                                                        *flag ? &faded : &plain, &error));
        ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_001_t0.500.png").string(), &w, &h,
                                                        *flag ? &later_faded : &later_plain, &error));
    }
    auto largest_difference = [&](const std::vector<uint8_t>& frame) {
        int worst = 0;
        for (size_t i = 0; i < frame.size(); i += 4)
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(frame[i + c] - image[i + c]));
        return worst;
    };
    EXPECT_GT(largest_difference(plain), 40) << "without --crossfade the star's tips differ";
    EXPECT_LE(largest_difference(faded), 1) << "with it, t = 0 is the image pixel for pixel";
    EXPECT_EQ(later_faded, later_plain) << "past the fade (0.2) the frames are the mesh's";
    EXPECT_EQ(run(seam + " --crossfade-span 0").code, 2);
}

TEST_F(SeamlessPlay, AnUnseenCaseBakedByThePipelineShowsImageMorphAndMesh) {
    // A 7-point star the project has never seen: image + prism made on the fly, baked by seamless::bake.
    const auto star = seamless::testing::write_prism_case(seamless::testing::star_outline(160, 7, 0.55, 0.2), 160, 0.3,
                                                          dir_.string(), "star7");
    const std::string seam = (dir_ / "star7.seam").string();
    baked_seam(star.image_path, star.mesh_path, seam);
    const fs::path out = dir_ / "frames";
    const PlayResult r = run(seam + " --t 0 --t 0.5 --t 1 --size 160x160 -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    int w = 0, h = 0;
    std::vector<uint8_t> image, f0, f5, f1;
    std::string error;
    ASSERT_TRUE(seamless::platform::read_image_rgba(star.image_path, &w, &h, &image, &error)) << error;
    ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_000_t0.000.png").string(), &w, &h, &f0, &error));
    ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_001_t0.500.png").string(), &w, &h, &f5, &error));
    ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_002_t1.000.png").string(), &w, &h, &f1, &error));
    // Silhouette IoU against the image's foreground (the lit mesh is tinted from the image, so colour alone
    // does not tell the states apart; the shape does). t = 0 is bounded by the baker's corner accuracy at the
    // star's acute tips, not by the renderer (render_tests check that on exact corners).
    auto iou = [&](const std::vector<uint8_t>& frame) {
        size_t both = 0, either = 0;
        for (size_t i = 0; i < frame.size(); i += 4) {
            const bool a = 0.299 * image[i] + 0.587 * image[i + 1] + 0.114 * image[i + 2] < 181;
            const bool b = 0.299 * frame[i] + 0.587 * frame[i + 1] + 0.114 * frame[i + 2] < 181;
            both += a && b;
            either += a || b;
        }
        return static_cast<double>(both) / static_cast<double>(either);
    };
    const double i0 = iou(f0), i5 = iou(f5), i1 = iou(f1);
    printf("star7 silhouette IoU: t=0 %.3f, t=0.5 %.3f, t=1 %.3f; foreground PSNR t=0 %.1f dB\n", i0, i5, i1,
           foreground_psnr(f0, image));
    EXPECT_GT(i0, 0.93) << "t = 0 is the image";
    EXPECT_LT(i5, i0 - 0.05) << "t = 0.5 has moved";
    EXPECT_LT(i1, i5) << "t = 1 is further still (tilted, lit mesh)";
    // The mesh at t = 1 is lit: its pixels are not all one colour as the flat star's are.
    std::vector<int> shades;
    for (size_t i = 0; i < f1.size(); i += 4)
        if (f1[i] != 255 || f1[i + 1] != 255 || f1[i + 2] != 255) shades.push_back(f1[i] + f1[i + 1] + f1[i + 2]);
    ASSERT_FALSE(shades.empty());
    const auto [lo, hi] = std::minmax_element(shades.begin(), shades.end());
    EXPECT_GT(*hi - *lo, 60) << "faces at different angles get different light";
}

// A white logo on a transparent background (the flat state white, the mesh tinted white) is drawn on a dark
// background, not on white where it vanished; the cross (orange) keeps white.
TEST_F(SeamlessPlay, ALightLogoIsDrawnOnADarkBackground) {
    std::vector<uint8_t> logo(160 * 160 * 4, 0);
    for (int y = 40; y < 120; ++y)
        for (int x = 40; x < 120; ++x) std::fill_n(&logo[(static_cast<size_t>(y) * 160 + x) * 4], 4, uint8_t{255});
    const std::string png = (dir_ / "white_logo.png").string(), seam = (dir_ / "white_logo.seam").string();
    std::string error;
    ASSERT_TRUE(seamless::platform::write_png(png, 160, 160, logo.data(), &error)) << error;
    baked_seam(png, cross_obj(), seam);
    const auto light = [](const std::vector<uint8_t>& frame, int x, int y) {
        const uint8_t* p = &frame[(static_cast<size_t>(y) * 160 + x) * 4];
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    for (const std::string& file : {seam, seam_}) {
        const fs::path out = dir_ / fs::path(file).stem();
        const PlayResult r = run(file + " --t 0 --size 160x160 -o " + out.string());
        ASSERT_EQ(r.code, 0) << r.output;
        int w = 0, h = 0;
        std::vector<uint8_t> frame;
        ASSERT_TRUE(seamless::platform::read_image_rgba((out / "frame_000_t0.000.png").string(), &w, &h, &frame, &error)) << error;
        if (file == seam) {
            EXPECT_LT(light(frame, 4, 4), 80) << "the background contrasts with the white logo";
            EXPECT_GT(light(frame, 80, 80), 240) << "the logo itself";
        } else {
            EXPECT_GT(light(frame, 4, 4), 254) << "the orange cross keeps the white background";
        }
    }
}

TEST_F(SeamlessPlay, FramesAndSheet) {
    const fs::path out = dir_ / "frames", sheet = dir_ / "sheet.png";
    const PlayResult r = run(seam_ + " --frames 5 --size 64x48 --ease ease-in-out --stagger height -o " + out.string() +
                      " --sheet " + sheet.string());
    ASSERT_EQ(r.code, 0) << r.output;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(out)) count += entry.path().extension() == ".png";
    EXPECT_EQ(count, 5);
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
    std::string error;
    ASSERT_TRUE(seamless::platform::read_image_rgba(sheet.string(), &w, &h, &rgba, &error)) << error;
    EXPECT_EQ(w, 5 * 64 + 6 * 4);
    EXPECT_EQ(h, 48 + 2 * 4);
}

TEST_F(SeamlessPlay, AFileItCannotLoadIsExit1NamingTheFile) {
    const std::string missing = (dir_ / "nope.seam").string();
    PlayResult r = run(missing + " -o " + (dir_ / "o").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
    const std::string truncated = (dir_ / "truncated.seam").string();
    fs::copy_file(seam_, truncated);
    fs::resize_file(truncated, fs::file_size(truncated) / 2);
    r = run(truncated + " -o " + (dir_ / "o").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find(truncated), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
    // --stagger file on a file without STAG keys is the file's shortfall (1), not a render failure (3).
    r = run(seam_ + " --stagger file --stagger-amount 0.5 -o " + (dir_ / "o").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find(seam_ + " has no STAG section"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "o")) << "nothing written";
}

// Files that are not the .seam they seem to be, given to seamless-play (no bake needed): each ends at once
// with exit 1 and the reader's message naming the file, having read almost nothing of it.
class SeamlessPlayFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = seamless::testing::fresh_test_dir("play_files_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()),
                                                 /*remove_at_exit=*/true);
    }
    // Runs seamless-play with `args`; a run still going after `seconds` is killed (and reported as signal 9).
    seamless::testing::ChildRun play(const std::vector<std::string>& args, int seconds = 30) {
        const std::string err = (dir_ / "stderr.txt").string();
        const pid_t pid = seamless::testing::start_child(SEAMLESS_PLAY_EXE, args, err);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
        while (std::chrono::steady_clock::now() < deadline) {
            siginfo_t info{};
            if (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        kill(pid, SIGKILL);  // no effect on a child that has ended (it is not reaped yet)
        return seamless::testing::finish_child(pid, err);
    }
    std::string write_seam(const std::string& name, const std::vector<uint8_t>& bytes) {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        return path;
    }
    fs::path dir_;
};

// A FIFO nobody writes to: it blocked forever in fopen; now refused at once as not a regular file.
TEST_F(SeamlessPlayFiles, AFifoIsExit1AtOnce) {
    const std::string fifo = (dir_ / "pipe.seam").string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const auto start = std::chrono::steady_clock::now();
    const seamless::testing::ChildRun r = play({fifo, "-o", (dir_ / "o").string()});
    EXPECT_EQ(r.signal, 0) << "still blocked after 30 s";
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("seamless-play: cannot load " + fifo + ": i/o error (" + fifo + ": not a regular file (a FIFO)"),
              std::string::npos)
        << r.err;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_FALSE(fs::exists(dir_ / "o"));
}

// 3 GB (sparse: no disk): a valid file with bytes appended, and zeros. Both were read whole (3.1 GB, 12 s)
// before the header was looked at; now the header is read first.
TEST_F(SeamlessPlayFiles, AThreeGigabyteFileIsRefusedFromItsHeader) {
    const std::vector<uint8_t> bytes = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    const std::string appended = write_seam("appended.seam", bytes), zeros = write_seam("zeros.seam", {});
    fs::resize_file(appended, 3000000000ull);
    fs::resize_file(zeros, 3000000000ull);
    for (const std::string& path : {appended, zeros}) {
        const auto start = std::chrono::steady_clock::now();
        const seamless::testing::ChildRun r = play({path, "-o", (dir_ / "o").string()});
        EXPECT_EQ(r.exit_code, 1) << r.err;
        EXPECT_NE(r.err.find("seamless-play: cannot load " + path + ": "), std::string::npos) << r.err;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << path;
        if (!seamless::testing::kUnderAddressSanitizer) {
            EXPECT_LT(r.peak_rss_kib, 100 * 1024) << path;
        }
    }
    const seamless::testing::ChildRun r = play({appended});
    EXPECT_NE(r.err.find(appended + ": header: file_size is " + std::to_string(bytes.size()) +
                         " bytes but 3000000000 are present (trailing bytes)"),
              std::string::npos)
        << r.err;
    EXPECT_NE(play({zeros}).err.find(zeros + ": header: magic is not \"SEAM\""), std::string::npos);
}

// An embedded JPEG that is only a 16384 x 16384 frame header, META agreeing: it played at 2.1 GB (llvmpipe's
// texture limit is 16384); now the renderer refuses it from the header (SEAM_MAX_IMAGE_PIXELS): exit 3.
TEST_F(SeamlessPlayFiles, AHugeEmbeddedImageHeaderIsRefusedBeforeDecoding) {
    seamless::bake::SeamContents c = seamless::testing::quad_contents();
    c.image = {0xFF, 0xD8, 0xFF, 0xC0, 0x00, 0x11, 0x08, 0x40, 0x00, 0x40, 0x00, 0x03, 0x01, 0x11, 0x00,
               0x02, 0x11, 0x01, 0x03, 0x11, 0x01, 0xFF, 0xD9};
    c.image_width = c.image_height = 16384;
    const std::string path = write_seam("huge_jpeg.seam", seamless::bake::encode_seam(c));
    const seamless::testing::ChildRun r = play({path, "--t", "0", "--size", "32x32", "-o", (dir_ / "o").string()});
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("seamless-play: IMAG section: 16384x16384 is 268435456 pixels, above the renderer's limit of "
                         "16777216 (SEAM_MAX_IMAGE_PIXELS)"),
              std::string::npos)
        << r.err;
    if (!seamless::testing::kUnderAddressSanitizer) {
        EXPECT_LT(r.peak_rss_kib, 400 * 1024);
    }
    EXPECT_FALSE(fs::exists(dir_ / "o" / "frame_000_t0.000.png"));
}

// The view it plays the file along: a 1.0 file's legacy axis, a 1.1 file's R.
TEST_F(SeamlessPlay, PrintsTheViewOfTheFile) {
    const std::vector<uint8_t> zup = ideal_prism_seam(cross_png(), cross_mesh(), 256, IdealSeamOptions());
    const std::string legacy = (dir_ / "legacy.seam").string(), oblique = (dir_ / "oblique.seam").string();
    std::ofstream(legacy, std::ios::binary).write(reinterpret_cast<const char*>(zup.data()), static_cast<std::streamsize>(zup.size()));
    const std::vector<uint8_t> turned = viewed_seam(zup, seamless::testing::rotation_view(0.9, -0.5, 0.35));
    std::ofstream(oblique, std::ios::binary).write(reinterpret_cast<const char*>(turned.data()), static_cast<std::streamsize>(turned.size()));
    PlayResult r = run(legacy + " --t 1 --size 32x32 -o " + (dir_ / "a").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("view: legacy z\n"), std::string::npos) << r.output;
    r = run(oblique + " --t 1 --size 32x32 -o " + (dir_ / "b").string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("view: R = [[0.824377, -0.565927, -0.0113467], [0.300921, 0.455149, -0.838025], "
                            "[0.479426, 0.687434, 0.545514]] (nearest axis y)\n"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "b" / "frame_000_t1.000.png")) << r.output;
}

// --t -0 is t = 0 (its frame is named t0.000, not t-0.000), and a number below the smallest float is its
// nearest float, 0, as any other number is; beyond float it is refused.
TEST_F(SeamlessPlay, SignedZeroAndTinyTimesAreZero) {
    const fs::path out = dir_ / "zero";
    const PlayResult r = run(seam_ + " --t -0 --t 1e-320 --size 32x32 -o " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out / "frame_000_t0.000.png")) << r.output;
    EXPECT_TRUE(fs::exists(out / "frame_001_t0.000.png")) << r.output;
    EXPECT_EQ(run(seam_ + " --t 1e40 -o " + out.string()).code, 2);
}

TEST_F(SeamlessPlay, HelpListsEveryOptionWithItsDefaultAndVersionPrintsIt) {
    const PlayResult help = run("--help");
    EXPECT_EQ(help.code, 0);
    for (const char* option : {"--t T", "--frames N", "--size WxH", "-o, --output DIR", "--sheet SHEET.png", "--ease ", "--stagger ",
                               "--stagger-amount S", "--tilt RADIANS", "--smooth", "--no-texture", "--perspective", "--crossfade",
                               "--crossfade-span S", "--version", "-h, --help"})
        EXPECT_NE(help.output.find(std::string("  ") + option), std::string::npos) << option << "\n" << help.output;
    EXPECT_NE(help.output.find("(default 0.6)"), std::string::npos) << "the tilt's default, from PreviewOptions";
    EXPECT_NE(help.output.find("(default 256x256)"), std::string::npos);
    const PlayResult version = run("--version");
    EXPECT_EQ(version.code, 0);
    EXPECT_EQ(version.output.rfind("seamless-play " + std::to_string(SEAM_VERSION_MAJOR) + "." + std::to_string(SEAM_VERSION_MINOR) + ".", 0), 0u)
        << version.output;
    // A bad option points at --help rather than repeating it.
    const PlayResult bad = run(seam_ + " --bogus");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.output.find("unknown option --bogus"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("--help"), std::string::npos) << bad.output;
}

TEST_F(SeamlessPlay, CrossfadeWithoutAnImageWarns) {
    const std::string plain = (dir_ / "plain.seam").string();
    baked_seam(cross_png(), cross_obj(), plain, /*embed_image=*/false);
    const fs::path out = dir_ / "frames";
    const PlayResult r = run(plain + " --crossfade --t 0 -o " + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("warning: " + plain + " has no embedded image"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(out / "frame_000_t0.000.png"));
    // With an image there is nothing to warn about.
    EXPECT_EQ(run(seam_ + " --crossfade --t 0 -o " + out.string()).output.find("warning"), std::string::npos);
}

TEST_F(SeamlessPlay, BadUsageIsExit2) {
    EXPECT_EQ(run("").code, 2);
    EXPECT_EQ(run(seam_ + " --t 2").code, 2);
    EXPECT_EQ(run(seam_ + " --size 0x5").code, 2);
    EXPECT_EQ(run(seam_ + " --bogus").code, 2);
    EXPECT_EQ(run(seam_ + " --ease wobble").code, 2);
    EXPECT_EQ(run(seam_ + " --ease bezier:nan,0,0,1").code, 2);
    EXPECT_EQ(run(seam_ + " --ease bezier:inf,0,0,1").code, 2);
    EXPECT_EQ(run(seam_ + " --ease bezier:1.5,0,0,1").code, 2);
    EXPECT_EQ(run(seam_ + " --tilt nan").code, 2);
    EXPECT_EQ(run(seam_ + " --tilt inf").code, 2);
    EXPECT_EQ(run(seam_ + " " + seam_).code, 2);
    EXPECT_EQ(run(seam_ + " --sheet " + (dir_ / "sheet.JPG").string()).code, 2);  // PNG bytes only
    EXPECT_FALSE(std::filesystem::exists(dir_ / "sheet.JPG"));
    EXPECT_EQ(run("--help").code, 0);
}

}  // namespace
