// io/read_input: a regular file by its size, streams to their end with a limit and a bounded
// wait, and the inputs that cannot be read named for what they are.
#include "io/read_input.h"
#include "support/errors.h"
#include "support/scratch.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

constexpr auto& errorOf = test::errorOf<io::InputError>;

TEST(ReadInput, ARegularFileIsReadWhole) {
  const fs::path dir = scratchDir("regular");
  std::string bytes(100000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 7 + 3);
  std::ofstream(dir / "f.bin", std::ios::binary) << bytes;
  EXPECT_EQ(io::readInput((dir / "f.bin").string()).text(), bytes);
  std::ofstream(dir / "empty");
  EXPECT_EQ(io::readInput((dir / "empty").string()).size, 0u);
}

TEST(ReadInput, AFifoIsReadToItsWritersEnd) {
  const fs::path dir = scratchDir("fifo");
  const std::string fifo = (dir / "points").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // More than one pipe buffer (64 KiB), written in pieces after a pause.
  std::string sent;
  for (int i = 0; i < 20000; ++i) sent += std::to_string(i) + " 0 1\n";
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::ofstream out(fifo, std::ios::binary);
    out << sent.substr(0, 1000) << std::flush;
    out << sent.substr(1000);
  });
  const io::InputBytes in = io::readInput(fifo);
  writer.join();
  EXPECT_EQ(in.text(), sent);
}

TEST(ReadInput, AFifoWithNoWriterIsRefusedAfterTheWait) {
  const fs::path dir = scratchDir("nowriter");
  const std::string fifo = (dir / "points").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  io::InputLimits limits;
  limits.waitSeconds = 1;
  EXPECT_EQ(errorOf([&] { io::readInput(fifo, limits); }),
            fifo + ": no data and no end for 1 s (a FIFO with no writer?)");
}

TEST(ReadInput, AStreamWithNoEndIsRefusedAtTheLimit) {
  io::InputLimits limits;
  limits.streamBytes = 1 << 20;
  EXPECT_EQ(errorOf([&] { io::readInput("/dev/zero", limits); }),
            "/dev/zero: a stream of more than 1048576 bytes with no end in sight (lookout reads "
            "at most that from a pipe or device; save it to a file)");
  EXPECT_EQ(io::readInput("/dev/null").size, 0u);
}

TEST(ReadInput, WhatIsNotAFileIsNamed) {
  const fs::path dir = scratchDir("kinds");
  EXPECT_EQ(errorOf([&] { io::readInput(dir.string()); }),
            dir.string() + ": is a directory, not a file");
  EXPECT_EQ(errorOf([&] { io::readInput((dir / "missing").string()); }),
            (dir / "missing").string() + ": cannot open: No such file or directory");
  fs::create_directory_symlink(dir, dir / "link");
  EXPECT_EQ(errorOf([&] { io::readInput((dir / "link").string()); }),
            (dir / "link").string() + ": is a directory, not a file");
}

}  // namespace
}  // namespace lookout::test
