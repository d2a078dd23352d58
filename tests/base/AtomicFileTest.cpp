// AtomicFile: the new content appears whole or not at all, the previous file survives every
// failure, and no temporary is left behind.
#include "parley/base/AtomicFile.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "ScratchDir.h"
#include "parley/base/Error.h"

namespace fs = std::filesystem;
using parley::AtomicFile;

using parley::test::ScratchDir;

namespace {

std::string slurp(const fs::path& p) { return parley::test::readBytes(p); }
void put(const fs::path& p, const std::string& s) { parley::test::writeBytes(p, s); }

}  // namespace

TEST(AtomicFile, CommitReplacesTheOldContent) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "out.bin";
    put(target, "old content that is longer than the new one");
    {
        AtomicFile f(target.string());
        EXPECT_EQ(fs::path(f.temporaryPath()).parent_path(), dir.path());  // same folder: rename is atomic
        f.write("new");
        f.write(std::string("\0x", 2));
        EXPECT_EQ(slurp(target), "old content that is longer than the new one");  // untouched until commit
        f.commit();
    }
    EXPECT_EQ(slurp(target), std::string("new\0x", 5));
    EXPECT_EQ(dir.names(), std::vector<std::string>{"out.bin"});
}

TEST(AtomicFile, AbandonedWriteKeepsOldFileAndRemovesTemporary) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "keep.txt";
    put(target, "previous");
    std::string tmp;
    {
        AtomicFile f(target.string());
        tmp = f.temporaryPath();
        f.write(std::string(100000, 'x'));
        EXPECT_TRUE(fs::exists(tmp));
        // destroyed without commit, as when an exception (e.g. Cancelled) unwinds an export
    }
    EXPECT_FALSE(fs::exists(tmp));
    EXPECT_EQ(slurp(target), "previous");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"keep.txt"});
}

TEST(AtomicFile, NewFileAppearsOnlyOnCommit) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "fresh.txt";
    {
        AtomicFile f(target.string());
        f.write("abc");
        EXPECT_FALSE(fs::exists(target));
    }
    EXPECT_FALSE(fs::exists(target));
    EXPECT_TRUE(dir.names().empty());
}

TEST(AtomicFile, MissingFolderIsAnErrorNamingTheTarget) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "no" / "such" / "folder.npy";
    try {
        AtomicFile f(target.string());
        FAIL() << "expected an error";
    } catch (const parley::Error& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
}

TEST(AtomicFile, RefusesToReplaceAFolder) {
    ScratchDir dir("atomic");
    fs::create_directory(dir.path() / "sub");
    EXPECT_THROW(AtomicFile((dir.path() / "sub").string()), parley::Error);
    EXPECT_TRUE(fs::is_directory(dir.path() / "sub"));
}

// A write that fails part way (here: the file-size limit, which fails exactly like a full disk,
// and works even as root) reports the target and leaves the previous file and no temporary.
TEST(AtomicFile, FailingWriteLeavesOldFileIntact) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "big.bin";
    put(target, "the old file");
    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
    auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 64 * 1024;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    try {
        AtomicFile f(target.string());
        const std::string chunk(16 * 1024, 'z');
        for (int i = 0; i < 64; ++i) f.write(chunk);
        f.commit();
    } catch (const parley::Error& e) {
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_NE(message.find(target.string()), std::string::npos) << message;
    EXPECT_NE(message.find("write failed"), std::string::npos) << message;
    EXPECT_EQ(slurp(target), "the old file");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"big.bin"});
}

TEST(AtomicFile, KeepsThePermissionsOfTheReplacedFile) {
    ScratchDir dir("atomic");
    const auto target = dir.path() / "mode.txt";
    put(target, "x");
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    parley::writeFileAtomically(target.string(), "y");
    EXPECT_EQ(slurp(target), "y");
    EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST(AtomicFile, ConcurrentWritersUseDistinctTemporaries) {
    ScratchDir dir("atomic");
    const auto target = (dir.path() / "same.txt").string();
    AtomicFile a(target), b(target);
    EXPECT_NE(a.temporaryPath(), b.temporaryPath());
    a.write("from a");
    b.write("from b");
    a.commit();
    b.commit();  // the last commit wins, whole
    EXPECT_EQ(slurp(target), "from b");
    EXPECT_EQ(dir.names(), std::vector<std::string>{"same.txt"});
}

TEST(AtomicFile, WriteAfterCommitIsAnError) {
    ScratchDir dir("atomic");
    AtomicFile f((dir.path() / "c.txt").string());
    f.write("1");
    f.commit();
    EXPECT_THROW(f.write("2"), parley::Error);
    EXPECT_THROW(f.commit(), parley::Error);
    EXPECT_EQ(slurp(dir.path() / "c.txt"), "1");
}

// kill -9 mid-export leaves NAME.tmp-PID-XXXX (issue 15: up to 70 MB, never removed). The next
// write of NAME removes those whose process is gone and keeps those of a live writer.
TEST(AtomicFile, NextWriteRemovesTemporariesOfDeadWriters) {
    ScratchDir dir("atomic-stale");
    const std::string target = dir.file("face.pc2");
    const std::string dead = target + ".tmp-999999999-0123456789ab";  // above any pid_max
    const std::string live = target + ".tmp-" + std::to_string(::getpid()) + "-0123456789ab";
    const std::string other = dir.file("other.pc2.tmp-999999999-0123456789ab");
    for (const auto& p : {dead, live, other}) put(p, "partial");
    AtomicFile f(target);
    f.write(std::string("new"));
    f.commit();
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(other));  // another target's temporaries are not ours to judge
}
