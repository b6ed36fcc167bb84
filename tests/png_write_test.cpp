// The PNG encoders (io/png_write.h): exact round trips through libpng's reader, and files checked
// against the PNG spec by hand (chunk list, every CRC, the zlib stream), not by the writer's code.
#include "io/png_write.h"
#include "app/bench/bench_png.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <tuple>

namespace lookout::test {
namespace {

namespace fs = std::filesystem;

// Pixels that change in every byte, so a lost row, column or channel shows.
std::vector<uint8_t> pattern(uint32_t width, uint32_t height) {
  std::vector<uint8_t> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 7 + i / 13);
  return rgba;
}

io::PngOptions withEncoder(io::PngEncoder encoder, unsigned threads = 0) {
  io::PngOptions o;
  o.encoder = encoder;
  o.threads = threads;
  return o;
}

void expectRoundTrip(uint32_t width, uint32_t height, const io::PngOptions& options) {
  const std::vector<uint8_t> rgba = pattern(width, height);
  const io::PngImage back = io::decodePng(io::encodePng(rgba, width, height, options));
  EXPECT_EQ(back.width, width);
  EXPECT_EQ(back.height, height);
  EXPECT_TRUE(back.rgba == rgba) << width << "x" << height;
}

const io::PngEncoder kEncoders[] = {io::PngEncoder::Libdeflate, io::PngEncoder::ZlibStrips,
                                    io::PngEncoder::Libpng};

TEST(PngWrite, EveryEncoderRoundTripsExactlyAtSmallAndOddSizes) {
  for (io::PngEncoder e : kEncoders)
    for (auto [w, h] : {std::pair{1u, 1u}, {3u, 1u}, {1u, 5u}, {7u, 3u}, {333u, 17u}})
      expectRoundTrip(w, h, withEncoder(e));
}

TEST(PngWrite, StripsRoundTripWhenRowsDoNotDivideOrAreFewerThanThreads) {
  expectRoundTrip(33, 17, withEncoder(io::PngEncoder::ZlibStrips, 4));  // 17 rows on 4 strips
  expectRoundTrip(5, 2, withEncoder(io::PngEncoder::ZlibStrips, 8));    // 2 rows, 8 threads
  expectRoundTrip(1, 1, withEncoder(io::PngEncoder::ZlibStrips, 3));
  expectRoundTrip(1001, 1000, withEncoder(io::PngEncoder::ZlibStrips, 3));
}

TEST(PngWrite, A1080pFrameOfAMillionPointsRoundTripsThroughAFile) {
  const fs::path file = fs::path(LOOKOUT_TEST_OUT) / "png_write_1080p.png";
  for (app::PngBenchFrame f : {app::PngBenchFrame::Ball, app::PngBenchFrame::Dense}) {
    const std::vector<uint8_t> rgba = app::makePngBenchFrame(f, 1920, 1080);
    for (io::PngEncoder e : kEncoders) {
      io::writePng(file.string(), rgba, 1920, 1080, withEncoder(e));
      const io::PngImage back = io::readPng(file.string());
      ASSERT_EQ(back.width, 1920u);
      ASSERT_EQ(back.height, 1080u);
      EXPECT_TRUE(back.rgba == rgba) << app::pngBenchFrameName(f) << " encoder " << int(e);
    }
  }
}

// --- an independent reading of the file, from the PNG spec and RFC 1950 ---------------------

// CRC-32 as in the PNG spec's Annex D sample code.
uint32_t specCrc(const uint8_t* p, size_t n) {
  uint32_t table[256];
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

uint32_t be32(const uint8_t* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}

struct Chunk {
  std::string type;
  std::vector<uint8_t> data;
};

// Fails the test on a bad signature, a truncated chunk or a wrong CRC.
std::vector<Chunk> readChunks(const std::vector<uint8_t>& file) {
  const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  std::vector<Chunk> chunks;
  if (file.size() < 8 || !std::equal(signature, signature + 8, file.begin())) {
    ADD_FAILURE() << "no PNG signature";
    return chunks;
  }
  for (size_t at = 8; at < file.size();) {
    if (file.size() - at < 12) {
      ADD_FAILURE() << "truncated chunk header at byte " << at;
      break;
    }
    const uint32_t length = be32(&file[at]);
    if (file.size() - at - 12 < length) {
      ADD_FAILURE() << "chunk at byte " << at << " runs past the end";
      break;
    }
    Chunk c{std::string(file.begin() + at + 4, file.begin() + at + 8),
            std::vector<uint8_t>(file.begin() + at + 8, file.begin() + at + 8 + length)};
    EXPECT_EQ(be32(&file[at + 8 + length]), specCrc(&file[at + 4], 4 + length))
        << c.type << " chunk at byte " << at;
    chunks.push_back(std::move(c));
    at += 12 + length;
  }
  return chunks;
}

uint32_t specAdler(const std::vector<uint8_t>& data) {
  uint32_t a = 1, b = 0;
  for (uint8_t v : data) a = (a + v) % 65521, b = (b + a) % 65521;
  return b << 16 | a;
}

void expectSpecValidFile(const std::vector<uint8_t>& file, uint32_t width, uint32_t height,
                         const std::vector<uint8_t>& rgba) {
  const std::vector<Chunk> chunks = readChunks(file);
  ASSERT_GE(chunks.size(), 6u);
  std::vector<std::string> types;
  for (const Chunk& c : chunks)
    if (types.empty() || types.back() != c.type || c.type != "IDAT") types.push_back(c.type);
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "gAMA", "sRGB", "cHRM", "IDAT", "IEND"}));
  const std::vector<uint8_t> ihdr = chunks[0].data;
  ASSERT_EQ(ihdr.size(), 13u);
  EXPECT_EQ(be32(&ihdr[0]), width);
  EXPECT_EQ(be32(&ihdr[4]), height);
  // 8 bits, colour type 6 (RGBA), deflate, filter method 0, no interlace.
  EXPECT_EQ(std::vector<uint8_t>(ihdr.begin() + 8, ihdr.end()),
            (std::vector<uint8_t>{8, 6, 0, 0, 0}));
  EXPECT_EQ(chunks[1].data, (std::vector<uint8_t>{0, 0, 0xb1, 0x8f}));  // gAMA 45455
  EXPECT_EQ(chunks[2].data, std::vector<uint8_t>{0});                   // sRGB perceptual
  EXPECT_EQ(chunks[3].data.size(), 32u);
  EXPECT_TRUE(chunks.back().data.empty());

  std::vector<uint8_t> zlib;
  for (const Chunk& c : chunks)
    if (c.type == "IDAT") zlib.insert(zlib.end(), c.data.begin(), c.data.end());
  ASSERT_GE(zlib.size(), 6u);
  EXPECT_EQ(zlib[0] & 0x0f, 8) << "CM: deflate";
  EXPECT_LE(zlib[0] >> 4, 7) << "CINFO: window at most 32K";
  EXPECT_EQ((zlib[0] * 256 + zlib[1]) % 31, 0) << "FCHECK";
  EXPECT_EQ(zlib[1] & 0x20, 0) << "no preset dictionary";
  // The filtered rows: each one filter byte 0 (none), then the row as given.
  std::vector<uint8_t> rows;
  for (uint32_t y = 0; y < height; ++y) {
    rows.push_back(0);
    rows.insert(rows.end(), rgba.begin() + size_t(y) * width * 4,
                rgba.begin() + size_t(y + 1) * width * 4);
  }
  EXPECT_EQ(be32(&zlib[zlib.size() - 4]), specAdler(rows)) << "Adler-32 of the filtered rows";
  std::vector<uint8_t> inflated(rows.size() + 1);
  uLongf size = uLongf(inflated.size());
  ASSERT_EQ(uncompress(inflated.data(), &size, zlib.data(), uLong(zlib.size())), Z_OK);
  inflated.resize(size);
  EXPECT_TRUE(inflated == rows) << "the zlib stream holds exactly the filtered rows";
}

std::vector<uint8_t> readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(PngWrite, TheFileIsAValidPngWithTheSrgbChunkAndCorrectCrcs) {
  const fs::path file = fs::path(LOOKOUT_TEST_OUT) / "png_write_spec.png";
  for (auto [w, h] : {std::pair{1u, 1u}, {7u, 3u}, {1920u, 1080u}}) {
    const std::vector<uint8_t> rgba = app::makePngBenchFrame(app::PngBenchFrame::Ball, w, h);
    io::writePng(file.string(), rgba, w, h);  // the default encoder, through the file
    expectSpecValidFile(readFile(file), w, h, rgba);
    // libpng writes the same chunks in the same order.
    expectSpecValidFile(io::encodePng(rgba, w, h, withEncoder(io::PngEncoder::Libpng)), w, h, rgba);
  }
}

TEST(PngWrite, JoinedStripsAreOneValidZlibStream) {
  for (auto [w, h, threads] : {std::tuple{9u, 10u, 3u}, {4u, 2u, 8u}, {1920u, 1080u, 2u}}) {
    const std::vector<uint8_t> rgba = app::makePngBenchFrame(app::PngBenchFrame::Sparse, w, h);
    expectSpecValidFile(io::encodePng(rgba, w, h, withEncoder(io::PngEncoder::ZlibStrips, threads)),
                        w, h, rgba);
  }
}

TEST(PngWrite, EveryLibdeflateLevelWritesAValidFile) {
  const std::vector<uint8_t> rgba = pattern(40, 30);
  for (int level : {0, 1, 6, 9, 12}) {
    io::PngOptions o;
    o.zlibLevel = level;
    expectSpecValidFile(io::encodePng(rgba, 40, 30, o), 40, 30, rgba);
  }
}

TEST(PngWrite, AnUnwritablePathThrowsNamingIt) {
  const std::string path = "/nonexistent-dir-lookout/frame.png";
  const std::vector<uint8_t> rgba = pattern(4, 4);
  for (io::PngEncoder e : kEncoders) {
    try {
      io::writePng(path, rgba, 4, 4, withEncoder(e));
      FAIL() << "no exception";
    } catch (const std::runtime_error& err) {
      EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
    }
  }
}

TEST(PngWrite, AFailedWriteLeavesTheOldFileAndNoTempFile) {
  const fs::path dir = fs::path(LOOKOUT_TEST_OUT) / "png_write_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "a.png";
  const std::vector<uint8_t> rgba = pattern(4, 4);
  io::writePng(file.string(), rgba, 4, 4);
  const std::vector<uint8_t> before = readFile(file);
  // Too few bytes for the size: refused before anything is written, naming the path.
  EXPECT_THROW(io::writePng(file.string(), rgba, 5, 4), std::invalid_argument);
  EXPECT_THROW(io::writePng(file.string(), rgba, 0, 4), std::invalid_argument);
  EXPECT_EQ(readFile(file), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(PngBench, ReportsEveryEncoderAgainstTheLibpngBaseline) {
  const std::vector<app::PngBenchRow> rows = app::benchPng(64, 36, 1);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().name, std::string("ball/") + app::kPngBenchBaseline);
  std::ostringstream out;
  app::printPngBench(out, rows);
  for (const app::PngBenchRow& r : rows) {
    EXPECT_GT(r.bytes, 0) << r.name;
    EXPECT_NE(out.str().find(r.name), std::string::npos) << r.name;
  }
}

TEST(PngBench, TheBackgroundIsTheDefaultClearColourInSrgb) {
  // Linear (0.004, 0.004, 0.012) through the sRGB curve: (13, 13, 29).
  const std::vector<uint8_t> rgba = app::makePngBenchFrame(app::PngBenchFrame::Ball, 64, 36);
  EXPECT_EQ(std::vector<uint8_t>(rgba.begin(), rgba.begin() + 4),
            (std::vector<uint8_t>{13, 13, 29, 255}));
}

}  // namespace
}  // namespace lookout::test
