// The PNG writer thread (io/png_queue.h): files in push order, whole; a failure stops it.
#include "io/png_queue.h"
#include "support/scratch.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// snprintf, not "f" + std::to_string(i): GCC 12 warns -Wrestrict on that (a false positive).
std::string frameFile(const fs::path& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "f%d.png", i);
  return (dir / name).string();
}

TEST(PngQueue, WritesEveryPushedImageFromItsOwnCopy) {
  const fs::path dir = scratchDir("write");
  std::vector<uint8_t> rgba(4 * 3 * 2);
  {
    io::PngQueue queue(2);
    for (uint8_t i = 0; i < 5; ++i) {
      std::fill(rgba.begin(), rgba.end(), uint8_t(10 * i));
      ASSERT_TRUE(queue.push(frameFile(dir, i), rgba, 3, 2));
      // Overwriting the caller's buffer at once must not change what is written.
      std::fill(rgba.begin(), rgba.end(), uint8_t(255));
    }
    queue.finish();
    EXPECT_EQ(queue.writeMs().size(), 5u);
  }
  for (int i = 0; i < 5; ++i) {
    const io::PngImage png = io::readPng(frameFile(dir, i));
    EXPECT_EQ(png.width, 3u);
    EXPECT_EQ(png.rgba[0], 10 * i) << i;
  }
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().extension(), ".png") << "stray file " << entry.path();
}

TEST(PngQueue, AFailedWriteStopsTheQueueAndFinishThrowsIt) {
  const fs::path dir = scratchDir("fail");
  const std::vector<uint8_t> rgba(4 * 2 * 2, 7);
  io::PngQueue queue(1);
  ASSERT_TRUE(queue.push("/nonexistent-dir/a.png", rgba, 2, 2));
  // The thread takes the failing job; later pushes are refused (or skipped if already queued).
  bool refused = false;
  for (int i = 0; i < 100 && !refused; ++i)
    refused = !queue.push((dir / "b.png").string(), rgba, 2, 2);
  EXPECT_TRUE(refused);
  try {
    queue.finish();
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/a.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "b.png")) << "wrote after a failure";
}

}  // namespace
}  // namespace lookout::test
