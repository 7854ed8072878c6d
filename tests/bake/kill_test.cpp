// Nothing left behind: a bake killed (SIGKILL, SIGTERM) or interrupted (SIGINT) at each moment of its
// writing leaves the old output or the new one, whole, and no litter once the next bake has run; both the
// unnamed-temporary route (O_TMPFILE) and the named fallback (SEAMLESS_TEMPORARY=named). The bake stops
// itself at the chosen point (SEAMLESS_TEST_STOP_AT, io/atomic_file.h), is signalled, then continued.
#include "bake_process.h"
#include "test_dir.h"
#include "io/atomic_file.h"
#include "io/input_error.h"
#include "seamless/seamless.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using seamless::testing::ChildOptions;

namespace {

const std::string kCrossPng = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.png";
const std::string kCrossObj = std::string(SEAMLESS_EXAMPLES_DIR) + "/cross/cross.obj";

class KillTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = seamless::testing::fresh_test_dir(std::string("kill_") +
                                                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::vector<std::string> bake_args() const {
        // --embed-image makes the .seam about 3 KB, so "half-way through the write" is a real point.
        return {kCrossPng, kCrossObj, "-o", path("out.seam"), "--report", path("out.json"), "--embed-image", "-q"};
    }
    std::vector<std::string> temporaries() const {
        std::vector<std::string> found;
        for (const auto& entry : fs::directory_iterator(dir_))
            if (entry.path().filename().string().find(".tmp-") != std::string::npos) found.push_back(entry.path().string());
        return found;
    }
    std::string read(const std::string& name) const {
        std::ifstream in(path(name), std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
    void put(const std::string& name, const std::string& bytes) const { std::ofstream(path(name), std::ios::binary) << bytes; }
    // The output holds a whole .seam file that loads.
    void expect_new_output() const {
        seam_asset* asset = nullptr;
        seam_diagnostic d;
        EXPECT_EQ(seam_asset_load_file(path("out.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
        seam_asset_free(asset);
        EXPECT_NE(read("out.json").find("\"results\""), std::string::npos);
    }
    fs::path dir_;
};

struct Scenario {
    const char* point;  // SEAMLESS_TEST_STOP_AT
    bool named;         // SEAMLESS_TEMPORARY=named
    bool existing;      // an old output is there to be replaced
    int signal;
};

std::string scenario_name(const Scenario& s) {
    const char* sig = s.signal == SIGKILL ? "sigkill" : s.signal == SIGTERM ? "sigterm" : "sigint";
    return std::string(sig) + "_at_" + s.point + (s.named ? "_named" : "_unnamed") + (s.existing ? "_replacing" : "_new");
}

// SIGKILL at every point of both routes, new or replacing; SIGTERM and SIGINT half-way through the write and
// (SIGTERM) between link and rename.
std::vector<Scenario> scenarios() {
    std::vector<Scenario> all;
    for (const char* point : {"created", "writing", "written"})
        for (bool named : {false, true})
            for (bool existing : {false, true}) all.push_back({point, named, existing, SIGKILL});
    all.push_back({"linked", false, true, SIGKILL});
    for (bool named : {false, true}) {
        all.push_back({"writing", named, true, SIGTERM});
        all.push_back({"writing", named, true, SIGINT});
    }
    all.push_back({"linked", false, true, SIGTERM});
    return all;
}

// gtest prints a scenario by its name.
void PrintTo(const Scenario& s, std::ostream* out) { *out << scenario_name(s); }

class KillAt : public KillTest, public ::testing::WithParamInterface<Scenario> {};

TEST_P(KillAt, LeavesTheOldOrTheNewFileAndNoLitter) {
    const Scenario& s = GetParam();
    if (s.existing) {
        put("out.seam", "old seam");
        put("out.json", "old report");
    }
    ChildOptions options;
    options.env = {{"SEAMLESS_TEST_STOP_AT", s.point}};
    if (s.named) options.env.push_back({"SEAMLESS_TEMPORARY", "named"});
    const pid_t pid = seamless::testing::start_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt"), options);
    ASSERT_TRUE(seamless::testing::wait_until_stopped(pid));
    // While stopped: the old outputs are untouched; a temporary has a name only on the named routes.
    EXPECT_EQ(read("out.seam"), s.existing ? "old seam" : "");
    const bool named_now = s.named || std::string(s.point) == "linked";
    EXPECT_EQ(temporaries().size(), named_now ? 1u : 0u);
    kill(pid, s.signal);
    kill(pid, SIGCONT);
    const auto run = seamless::testing::finish_child(pid, path("stderr.txt"));
    if (s.signal == SIGINT) {
        // Ctrl-C after the searches changes nothing: the bake finishes its outputs.
        EXPECT_EQ(run.exit_code, 0) << run.err;
        expect_new_output();
        EXPECT_TRUE(temporaries().empty());
        return;
    }
    EXPECT_EQ(run.signal, s.signal);
    EXPECT_EQ(fs::exists(path("out.seam")), s.existing);
    EXPECT_EQ(read("out.seam"), s.existing ? "old seam" : "");
    EXPECT_EQ(read("out.json"), s.existing ? "old report" : "");
    // Litter only where a named temporary existed; the next bake of the same output removes it.
    EXPECT_EQ(temporaries().size(), named_now ? 1u : 0u);
    if (!named_now) return;
    const auto next = seamless::testing::run_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt"));
    ASSERT_EQ(next.exit_code, 0) << next.err;
    expect_new_output();
    EXPECT_TRUE(temporaries().empty());
}

INSTANTIATE_TEST_SUITE_P(Bake, KillAt, ::testing::ValuesIn(scenarios()),
                         [](const ::testing::TestParamInfo<Scenario>& info) { return scenario_name(info.param); });

TEST_F(KillTest, KilledDuringTheSearchLeavesTheOldFiles) {
    // A search that runs for minutes: full re-evaluation of a 900-vertex grid.
    std::ofstream obj(path("grid.obj"));
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 30; ++i) obj << "v " << i << " " << j << " " << (i * j) % 7 << "\n";
    obj << "f 1 2 31\n";
    obj.close();
    for (int sig : {SIGKILL, SIGTERM}) {
        put("out.seam", "old seam");
        const pid_t pid = seamless::testing::start_child(
            SEAMLESS_BAKE_EXE, {kCrossPng, path("grid.obj"), "-o", path("out.seam"), "--algo", "ls-first", "--eval", "full", "-q"},
            path("stderr.txt"));
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        kill(pid, sig);
        const auto run = seamless::testing::finish_child(pid, path("stderr.txt"));
        EXPECT_EQ(run.signal, sig);
        EXPECT_EQ(read("out.seam"), "old seam");
        EXPECT_TRUE(temporaries().empty());
    }
}

// A temporary whose writer is alive (it holds the lock) is not litter: a concurrent bake of the same output
// leaves it, and both bakes finish.
TEST_F(KillTest, ALiveWritersTemporaryIsNotRemoved) {
    ChildOptions options;
    options.env = {{"SEAMLESS_TEST_STOP_AT", "written"}, {"SEAMLESS_TEMPORARY", "named"}};
    const pid_t first = seamless::testing::start_child(SEAMLESS_BAKE_EXE, bake_args(), path("first.txt"), options);
    ASSERT_TRUE(seamless::testing::wait_until_stopped(first));
    ASSERT_EQ(temporaries().size(), 1u);
    const std::string live = temporaries()[0];
    const auto second = seamless::testing::run_child(SEAMLESS_BAKE_EXE, bake_args(), path("second.txt"));
    EXPECT_EQ(second.exit_code, 0) << second.err;
    EXPECT_TRUE(fs::exists(live));
    kill(first, SIGCONT);
    const auto run = seamless::testing::finish_child(first, path("first.txt"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    expect_new_output();
    EXPECT_TRUE(temporaries().empty());
}

// In-process: the unnamed route is taken on this file system, an uncommitted file leaves nothing, and a
// commit replaces an existing file atomically.
TEST_F(KillTest, AtomicFileRoutes) {
    const std::string out = path("a.bin");
    {
        seamless::bake::AtomicFile file(out, {1, 2, 3});
        EXPECT_TRUE(file.unnamed());
        EXPECT_TRUE(temporaries().empty());
        EXPECT_FALSE(fs::exists(out));
    }
    EXPECT_FALSE(fs::exists(out));
    {
        seamless::bake::AtomicFile file(out, {1, 2, 3});
        file.commit();
    }
    EXPECT_EQ(read("a.bin"), std::string("\1\2\3"));
    {
        seamless::bake::AtomicFile file(out, {4, 5});
        file.commit();
    }
    EXPECT_EQ(read("a.bin"), std::string("\4\5"));
    // Stale named temporaries of this output, and only of this output, are removed.
    put("a.bin.tmp-abc123", "stale");
    put("b.bin.tmp-abc123", "another output's");
    EXPECT_EQ(seamless::bake::remove_stale_temporaries(out), 1);
    EXPECT_FALSE(fs::exists(path("a.bin.tmp-abc123")));
    EXPECT_TRUE(fs::exists(path("b.bin.tmp-abc123")));
    EXPECT_THROW(seamless::bake::AtomicFile(path("missing/x.bin"), {1}), seamless::bake::OutputError);
}

}  // namespace

namespace {

// All outputs or none (docs/errors.md, "Nothing left behind"): a bake that fails on one output leaves every
// old output as it was, byte for byte, and no temporary. Each failure here is real: a directory where a
// file should go, a rename that fails (the directory made while the bake is stopped between two renames),
// a device that is full, a write past the file size limit.
class AllOrNone : public KillTest {
protected:
    // Old outputs of every kind, each with its own bytes.
    void put_old_outputs() const {
        put("out.seam", "old seam");
        put("out.json", "old report");
        put("x.gltf", "old gltf");
    }
    void expect_old_outputs() const {
        EXPECT_EQ(read("out.seam"), "old seam");
        EXPECT_EQ(read("out.json"), "old report");
        EXPECT_EQ(read("x.gltf"), "old gltf");
        EXPECT_TRUE(temporaries().empty());
    }
    std::vector<std::string> gltf_args() const {
        std::vector<std::string> args = bake_args();
        args.insert(args.end(), {"--gltf", path("x.gltf")});
        return args;
    }
};

TEST_F(AllOrNone, AnOutputThatIsADirectoryChangesNoOther) {
    for (const char* route : {"unnamed", "named"}) {
        put_old_outputs();
        fs::create_directory(path("x.bin"));  // the .gltf's buffer, the last output but one
        ChildOptions options;
        if (std::string(route) == "named") options.env = {{"SEAMLESS_TEMPORARY", "named"}};
        auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, gltf_args(), path("stderr.txt"), options);
        EXPECT_EQ(run.exit_code, 3) << route << ": " << run.err;
        EXPECT_NE(run.err.find(path("x.bin") + ": is a directory, not a file name for the output"), std::string::npos) << run.err;
        expect_old_outputs();
        fs::remove(path("x.bin"));

        // The report's path a directory: the .seam stays.
        fs::remove(path("out.json"));
        fs::create_directory(path("out.json"));
        run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt"), options);
        EXPECT_EQ(run.exit_code, 3) << route << ": " << run.err;
        EXPECT_NE(run.err.find(path("out.json") + ": is a directory"), std::string::npos) << run.err;
        EXPECT_EQ(read("out.seam"), "old seam");
        EXPECT_TRUE(temporaries().empty());
        fs::remove(path("out.json"));
    }
}

// The .seam and the report are in place when the glTF's buffer cannot be renamed over the directory that
// appeared at its path: both get their old files back.
TEST_F(AllOrNone, ARenameThatFailsPutsBackWhatWasReplaced) {
    for (const char* route : {"unnamed", "named"}) {
        put_old_outputs();
        fs::remove(path("x.gltf"));
        ChildOptions options;
        options.env = {{"SEAMLESS_TEST_STOP_AT", "renamed"}};
        if (std::string(route) == "named") options.env.push_back({"SEAMLESS_TEMPORARY", "named"});
        const pid_t pid = seamless::testing::start_child(SEAMLESS_BAKE_EXE, gltf_args(), path("stderr.txt"), options);
        ASSERT_TRUE(seamless::testing::wait_until_stopped(pid));
        EXPECT_NE(read("out.seam"), "old seam") << "the first output is in place";
        fs::create_directory(path("x.bin"));
        kill(pid, SIGCONT);
        const auto run = seamless::testing::finish_child(pid, path("stderr.txt"));
        EXPECT_EQ(run.exit_code, 3) << route << ": " << run.err;
        EXPECT_NE(run.err.find(path("x.bin") + ": cannot replace: Is a directory"), std::string::npos) << run.err;
        EXPECT_EQ(read("out.seam"), "old seam") << route;
        EXPECT_EQ(read("out.json"), "old report") << route;
        EXPECT_FALSE(fs::exists(path("x.gltf"))) << route;
        EXPECT_TRUE(temporaries().empty()) << route;
        fs::remove(path("x.bin"));
    }
}

// A device is written after every file is in place; when the write fails (a link to /dev/full as the
// glTF: ENOSPC), the files get their old bytes back (the .seam and the report were replaced before).
TEST_F(AllOrNone, AFullDeviceOutputPutsBackTheFiles) {
    put_old_outputs();
    fs::create_symlink("/dev/full", path("full.glb"));
    std::vector<std::string> args = bake_args();
    args.insert(args.end(), {"--gltf", path("full.glb")});
    const auto run = seamless::testing::run_child(SEAMLESS_BAKE_EXE, args, path("stderr.txt"));
    EXPECT_EQ(run.exit_code, 3) << run.err;
    EXPECT_NE(run.err.find("/dev/full: cannot write: No space left on device"), std::string::npos) << run.err;
    expect_old_outputs();
    EXPECT_TRUE(fs::is_symlink(path("full.glb")));
}

// The file size limit (RLIMIT_FSIZE, with SIGXFSZ ignored) makes a write fail as a full disk does (EFBIG
// instead of ENOSPC): set between the .seam's size and the report's, the report's temporary cannot be
// written. Nothing is replaced, and no temporary stays, on either route (a named temporary used to: the
// constructor threw after creating it, so no destructor removed it).
TEST_F(AllOrNone, AWriteThatFailsLeavesNoTemporary) {
    ASSERT_EQ(seamless::testing::run_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt")).exit_code, 0);
    const uintmax_t seam = fs::file_size(path("out.seam")), report = fs::file_size(path("out.json"));
    ASSERT_LT(seam + 1024, report);
    for (const char* route : {"unnamed", "named"}) {
        put_old_outputs();
        ChildOptions options;
        if (std::string(route) == "named") options.env = {{"SEAMLESS_TEMPORARY", "named"}};
        rlimit saved{};
        ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
        const rlimit limited{static_cast<rlim_t>((seam + report) / 2), saved.rlim_max};
        std::signal(SIGXFSZ, SIG_IGN);  // inherited by the child (an ignored signal stays ignored across exec)
        ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
        const pid_t pid = seamless::testing::start_child(SEAMLESS_BAKE_EXE, gltf_args(), path("stderr.txt"), options);
        setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, SIG_DFL);
        const auto run = seamless::testing::finish_child(pid, path("stderr.txt"));
        EXPECT_EQ(run.exit_code, 3) << route << ": " << run.err;
        EXPECT_NE(run.err.find(path("out.json") + ": cannot write: File too large"), std::string::npos) << run.err;
        expect_old_outputs();
        EXPECT_FALSE(fs::exists(path("x.bin")));
    }
}

// Killed between two renames, a bake leaves each output whole, the first new and the others old, and the
// first one's old bytes under a temporary name that the next bake removes.
TEST_F(KillTest, KilledBetweenTheRenamesLeavesEachFileWhole) {
    put("out.seam", "old seam");
    put("out.json", "old report");
    ChildOptions options;
    options.env = {{"SEAMLESS_TEST_STOP_AT", "renamed"}};
    const pid_t pid = seamless::testing::start_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt"), options);
    ASSERT_TRUE(seamless::testing::wait_until_stopped(pid));
    kill(pid, SIGKILL);
    kill(pid, SIGCONT);
    const auto run = seamless::testing::finish_child(pid, path("stderr.txt"));
    EXPECT_EQ(run.signal, SIGKILL);
    seam_asset* asset = nullptr;
    seam_diagnostic d;
    EXPECT_EQ(seam_asset_load_file(path("out.seam").c_str(), nullptr, &asset, &d), SEAM_OK) << d.message;
    seam_asset_free(asset);
    EXPECT_EQ(read("out.json"), "old report");
    ASSERT_EQ(temporaries().size(), 1u);
    std::ifstream kept(temporaries()[0], std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "old seam");
    const auto next = seamless::testing::run_child(SEAMLESS_BAKE_EXE, bake_args(), path("stderr.txt"));
    ASSERT_EQ(next.exit_code, 0) << next.err;
    expect_new_output();
    EXPECT_TRUE(temporaries().empty());
}

}  // namespace
