// io/atomic_file: each kind of output target is written as its kind asks, and nothing else is
// replaced (regular files and links atomically, FIFOs and devices in place, the rest refused).
#include "io/atomic_file.h"
#include "support/errors.h"
#include "support/files.h"
#include "support/scratch.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <set>
#include <sstream>
#include <stdexcept>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  io::writeAtomically(path.string(), [&](std::FILE* f) { std::fputs(text.c_str(), f); });
}

// Only the named entries are in dir: no temp file was left.
void expectOnly(const fs::path& dir, std::set<std::string> names) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(names.erase(e.path().filename().string()), 1u) << "stray " << e.path();
  EXPECT_TRUE(names.empty());
}

// A pid that no process has: a child that has exited and been reaped.
long deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return long(child);
}

TEST(AtomicFile, NewAndExistingRegularFilesAreReplacedWholeKeepingTheirMode) {
  const fs::path dir = scratchDir("regular");
  writeText(dir / "a.txt", "first\n");
  EXPECT_EQ(readText(dir / "a.txt"), "first\n");
  chmod((dir / "a.txt").c_str(), 0640);
  writeText(dir / "a.txt", "second\n");
  EXPECT_EQ(readText(dir / "a.txt"), "second\n");
  struct stat st;
  ASSERT_EQ(stat((dir / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  expectOnly(dir, {"a.txt"});
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemp) {
  const fs::path dir = scratchDir("failed");
  writeText(dir / "a.txt", "old\n");
  EXPECT_THROW(io::writeAtomically((dir / "a.txt").string(),
                                   [](std::FILE* f) {
                                     std::fputs("half", f);
                                     throw std::runtime_error("stop");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readText(dir / "a.txt"), "old\n");
  expectOnly(dir, {"a.txt"});
}

TEST(AtomicFile, OutputFilesNotCommittedLeaveNothing) {
  const fs::path dir = scratchDir("uncommitted");
  {
    io::OutputFile a((dir / "a.csv").string());
    std::fputs("rows\n", a.file());
    a.close();
  }
  expectOnly(dir, {});
}

TEST(AtomicFile, ASymlinkIsFollowedAndStaysALink) {
  const fs::path dir = scratchDir("symlink");
  fs::create_directories(dir / "real");
  writeText(dir / "real" / "t.png", "old");
  fs::create_symlink("real/t.png", dir / "link.png");       // relative, to another directory
  fs::create_symlink(dir / "link.png", dir / "chain.png");  // a link to a link
  writeText(dir / "chain.png", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "chain.png"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
  EXPECT_EQ(readText(dir / "real" / "t.png"), "new");
  expectOnly(dir / "real", {"t.png"});
  expectOnly(dir, {"real", "link.png", "chain.png"});
}

TEST(AtomicFile, ADanglingSymlinkCreatesItsTarget) {
  const fs::path dir = scratchDir("dangling");
  fs::create_symlink("made.txt", dir / "link.txt");
  writeText(dir / "link.txt", "made");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(readText(dir / "made.txt"), "made");
}

TEST(AtomicFile, AFifoIsWrittenInPlaceAndStaysAFifo) {
  const fs::path dir = scratchDir("fifo");
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  auto reader = std::async(std::launch::async, [&] { return readText(fifo); });
  writeText(fifo, "streamed through\n");
  EXPECT_EQ(reader.get(), "streamed through\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  expectOnly(dir, {"pipe"});
}

TEST(AtomicFile, ACharacterDeviceIsWrittenInPlace) {
  writeText("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const io::OutputTarget t = io::resolveOutput("/dev/null");
  EXPECT_EQ(t.kind, io::OutputKind::Stream);
  // A device that refuses the bytes is an error naming it, not a silent success.
  EXPECT_NE(errorOf([] {
              writeText("/dev/full", std::string(1 << 16, 'x'));
            }).find("cannot write '/dev/full': No space left on device"),
            std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFile, DescriptorsOfThisProcessAreWrittenToTheDescriptor) {
  const fs::path dir = scratchDir("descriptor");
  const int fd = open((dir / "opened").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 3);
  const std::string name = "/dev/fd/" + std::to_string(fd);
  EXPECT_EQ(io::resolveOutput(name).kind, io::OutputKind::Descriptor);
  writeText(name, "via the descriptor");
  close(fd);
  EXPECT_EQ(readText(dir / "opened"), "via the descriptor");
  expectOnly(dir, {"opened"});
  EXPECT_NE(errorOf([] { io::checkWritable("/dev/fd/987"); }).find("not open for writing"),
            std::string::npos);
}

TEST(AtomicFile, DirectoriesBlockDevicesAndSocketsAreRefused) {
  const fs::path dir = scratchDir("refused");
  fs::create_directories(dir / "d");
  EXPECT_NE(errorOf([&] { writeText(dir / "d", "x"); }).find("it is a directory"),
            std::string::npos);
  // A block device node of our own (lookout's tests run as root, as scripts/setup does).
  ASSERT_EQ(mknod((dir / "blk").c_str(), S_IFBLK | 0600, makedev(7, 250)), 0) << strerror(errno);
  EXPECT_NE(errorOf([&] { writeText(dir / "blk", "x"); }).find("it is a block device"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { io::checkWritable((dir / "blk").string()); }).find("block device"),
            std::string::npos);
  const int s = socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string sock = (dir / "sock").string();
  ASSERT_LT(sock.size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, sock.c_str());
  ASSERT_EQ(bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_NE(errorOf([&] { writeText(sock, "x"); }).find("it is a socket"), std::string::npos);
  close(s);
  EXPECT_TRUE(fs::is_block_file(dir / "blk"));
  EXPECT_TRUE(fs::is_socket(sock));
  expectOnly(dir, {"d", "blk", "sock"});
}

TEST(AtomicFile, StaleTempsOfDeadProcessesAreRemovedOthersKept) {
  const fs::path dir = scratchDir("stale");
  const long dead = deadPid();
  const std::string mine = io::tempPathFor((dir / "out.png").string(), long(getpid()));
  const std::string stale = io::tempPathFor((dir / "out.png").string(), dead);
  const std::string otherName = io::tempPathFor((dir / "other.png").string(), dead);
  for (const std::string& p : {mine, stale, otherName}) std::ofstream(p) << "partial";
  std::ofstream(dir / "out.png.tmp.notapid") << "someone's file";
  EXPECT_EQ(io::removeStaleTemps((dir / "out.png").string()), 1u);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(mine));       // a live process's (this one's)
  EXPECT_TRUE(fs::exists(otherName));  // another output's
  EXPECT_TRUE(fs::exists(dir / "out.png.tmp.notapid"));
}

}  // namespace
}  // namespace lookout::test
