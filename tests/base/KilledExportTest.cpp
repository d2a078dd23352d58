// Exports killed with SIGKILL at many points (issue 15): a child process re-exports over a
// previous export and is killed after a spread of delays covering the whole export. After every
// kill the target must read back as entirely the old export or entirely the new one, never a
// mixture or a partial file; and the next export removes whatever the killed writers left.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <thread>

#include "ScratchDir.h"
#include "parley/base/SequenceIO.h"

namespace fs = std::filesystem;
using namespace parley;
using parley::test::ScratchDir;

namespace {

// Every coordinate of frame t of version v is v * 1000 + t, so a frame says whose it is.
VertexSequence version(int v, std::size_t frames, std::size_t vertices) {
    VertexSequence s(frames, vertices, 30.0);
    for (std::size_t t = 0; t < frames; ++t)
        std::fill(s.frame(t), s.frame(t) + 3 * vertices, float(v * 1000 + long(t)));
    return s;
}

Mesh strip(std::size_t vertices) {
    Mesh m;
    m.positions.assign(3 * vertices, 0.f);
    for (std::uint32_t v = 0; v + 2 < vertices; ++v) m.addFace({v, v + 1, v + 2});
    return m;
}

// The version the target holds (every frame of one version, all frames present), or -1.
int versionIn(const std::string& path, std::size_t frames, std::size_t vertices) {
    const VertexSequence s = readSequence(path, 30.0, vertices);
    if (s.frames != frames) return -1;
    const int v = int(s.frame(0)[0] / 1000.f);
    for (std::size_t t = 0; t < frames; ++t)
        for (std::size_t k = 0; k < 3 * vertices; ++k)
            if (s.frame(t)[k] != float(v * 1000 + long(t))) return -1;
    return v;
}

// Runs `fn` in a child process; returns its exit status after `killAfter` seconds (negative:
// waits for it to end).
int inChild(const std::function<void()>& fn, double killAfter) {
    const pid_t child = ::fork();
    if (child < 0) return -1;
    if (child == 0) {
        try {
            fn();
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    if (killAfter >= 0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(killAfter));
        ::kill(child, SIGKILL);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
}

std::size_t leftovers(const ScratchDir& dir, const std::string& target) {
    const std::string name = fs::path(target).filename().string();
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir.path())) {
        const std::string f = e.path().filename().string();
        if (f.find(name + ".tmp-") == 0 || f.find("." + name + ".parley-staging-") == 0) ++n;
    }
    return n;
}

void killedExports(const std::string& target, std::size_t frames, std::size_t vertices) {
    ScratchDir dir("killed-export");
    const std::string path = dir.file(target);
    const Mesh topology = strip(vertices);
    const VertexSequence before = version(1, frames, vertices), after = version(2, frames, vertices);
    writeSequence(path, before, &topology);
    // How long an export takes in a child, as the killed ones run (fork, write, flush).
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(inChild([&] { writeSequence(path, after, &topology); }, -1), 0);
    const double duration = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    int olds = 0, news = 0;
    std::size_t leftBehind = 0;
    constexpr int kKills = 24;
    for (int i = 0; i < kKills; ++i) {
        if (versionIn(path, frames, vertices) != 1) writeSequence(path, before, &topology);
        // From before the child's first write to well past its last: up to twice the export.
        inChild([&] { writeSequence(path, after, &topology); }, duration * 2.0 * i / (kKills - 1));
        const int held = versionIn(path, frames, vertices);
        ASSERT_TRUE(held == 1 || held == 2) << target << ": after a kill at " << i << "/" << kKills
                                            << " the target is neither the old nor the new export";
        (held == 1 ? olds : news) += 1;
        leftBehind = std::max(leftBehind, leftovers(dir, path));
    }
    std::cout << "  " << target << ": " << kKills << " kills over " << duration * 1e3 << " ms: " << olds << " old, "
              << news << " new; up to " << leftBehind << " leftovers of killed writers\n";
    EXPECT_GT(olds, 0);
    EXPECT_GT(news, 0);
    // The next export of the same target removes the killed writers' temporaries and staging.
    writeSequence(path, before, &topology);
    EXPECT_EQ(leftovers(dir, path), 0u);
    EXPECT_EQ(versionIn(path, frames, vertices), 1);
}

}  // namespace

TEST(KilledExport, ObjFolderIsAlwaysAllOldOrAllNew) { killedExports("frames", 60, 3000); }
TEST(KilledExport, Pc2IsAlwaysTheOldOrTheNewFile) { killedExports("face.pc2", 200, 3000); }
TEST(KilledExport, NpyIsAlwaysTheOldOrTheNewFile) { killedExports("face.npy", 200, 3000); }
TEST(KilledExport, MddIsAlwaysTheOldOrTheNewFile) { killedExports("face.mdd", 200, 3000); }

// A killed writer's staging folder beside an OBJ folder is removed by the next export; one
// whose process is still running is left alone.
TEST(KilledExport, StagingOfDeadWritersIsRemovedOfLiveOnesKept) {
    ScratchDir dir("stale-staging");
    const Mesh topology = strip(4);
    const std::string path = dir.file("frames");
    writeSequence(path, version(1, 3, 4), &topology);
    const fs::path dead = dir.path() / ".frames.parley-staging-999999999-1";
    const fs::path live = dir.path() / (".frames.parley-staging-" + std::to_string(::getpid()) + "-1");
    const fs::path legacy = fs::path(path) / ".parley-staging-12345";
    for (const auto& p : {dead, live, legacy}) fs::create_directories(p / "inner");
    writeSequence(path, version(2, 3, 4), &topology);
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_EQ(versionIn(path, 3, 4), 2);
    EXPECT_FALSE(fs::exists(legacy));
}

// A folder holding more than the frames (here the user's notes) is never swapped away: the
// frames are replaced, the other file stays.
TEST(KilledExport, FolderWithOtherFilesKeepsThem) {
    ScratchDir dir("mixed-folder");
    const Mesh topology = strip(4);
    const std::string path = dir.file("frames");
    writeSequence(path, version(1, 5, 4), &topology);
    { std::ofstream(fs::path(path) / "notes.txt") << "mine"; }
    writeSequence(path, version(2, 3, 4), &topology);
    EXPECT_TRUE(fs::exists(fs::path(path) / "notes.txt"));
    EXPECT_EQ(versionIn(path, 3, 4), 2);  // the two frames beyond the new range went too
}
