// Issue 20's hostile inputs, each run in a child process (some under setrlimit): lookout must
// end with a message and an exit code, never a signal or a hang; an output must never replace
// another output or an input; a file-size limit, a long name or a full disk must leave nothing;
// and no run may exit 0 having drawn less than it was given without saying so.
#include "io/png_write.h"
#include "support/files.h"
#include "support/scratch.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using lookout::test::readText;
using lookout::test::scratchDir;
using lookout::test::writeBytes;

namespace {

struct Outcome {
  int exitCode = -1;  // 128 + N for a signal N
  std::string out, err;
};

struct Limits {
  std::optional<rlim_t> addressSpace, fileSize, stack;
  int timeoutSeconds = 60;
};

// `lookout args...` in `dir` (no shell), stdin /dev/null, under the limits; killed (SIGKILL,
// reported as 137) if it outlives the timeout.
Outcome runLookout(const fs::path& dir, const std::vector<std::string>& args,
                   const Limits& limits = {},
                   const std::vector<std::pair<std::string, std::string>>& env = {}) {
  const fs::path outPath = dir / ".out.txt", errPath = dir / ".err.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(120);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(in, 0), dup2(out, 1), dup2(err, 2);
    const auto limit = [](int resource, std::optional<rlim_t> v) {
      if (!v) return;
      const rlimit r{*v, *v};
      setrlimit(resource, &r);
    };
    limit(RLIMIT_AS, limits.addressSpace);
    limit(RLIMIT_FSIZE, limits.fileSize);
    limit(RLIMIT_STACK, limits.stack);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<std::string> argv = {LOOKOUT_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execv(LOOKOUT_BINARY, c.data());
    _exit(121);
  }
  int status = 0;
  for (int waited = 0;; waited += 10) {
    if (waitpid(pid, &status, WNOHANG) == pid) break;
    if (waited >= limits.timeoutSeconds * 1000) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    usleep(10000);
  }
  Outcome r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readText(outPath);
  r.err = readText(errPath);
  fs::remove(outPath);
  fs::remove(errPath);
  return r;
}

// Every file under `dir` with its bytes (the run's own stdout/stderr files excluded).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (name.starts_with(".out.txt") || name.starts_with(".err.txt")) continue;
    files[name] = e.is_regular_file() ? readText(e.path()) : std::string("<not a file>");
  }
  return files;
}

bool anyDrawn(const fs::path& png) {
  const lookout::io::PngImage image = lookout::io::readPng(png.string());
  for (size_t i = 4; i < image.rgba.size(); i += 4)
    if (std::memcmp(&image.rgba[i], &image.rgba[0], 4) != 0) return true;
  return false;
}

// A LAS 1.2 point format 0 file: the header's scale, offset and bounds as given, the records'
// integers as given (LAS 1.4 R15, table 3: the public header block).
std::string lasFile(
    const std::array<double, 3>& scale, const std::array<double, 3>& offset,
    const std::array<double, 6>& bounds,  // max x, min x, max y, min y, max z, min z
    const std::vector<std::array<int32_t, 3>>& records) {
  std::string h(227, '\0');
  const auto put = [&](size_t at, auto v) { std::memcpy(&h[at], &v, sizeof v); };
  h.replace(0, 4, "LASF");
  h[24] = 1, h[25] = 2;
  put(94, uint16_t(227));
  put(96, uint32_t(227));
  h[104] = 0;
  put(105, uint16_t(20));
  put(107, uint32_t(records.size()));
  for (int a = 0; a < 3; ++a) put(131 + 8 * a, scale[a]), put(155 + 8 * a, offset[a]);
  for (int i = 0; i < 6; ++i) put(179 + 8 * i, bounds[i]);
  for (const auto& r : records) {
    std::string rec(20, '\0');
    std::memcpy(rec.data(), r.data(), 12);
    h += rec;
  }
  return h;
}

const std::vector<std::array<int32_t, 3>> kSmallRecords = {
    {100, 200, 300}, {400, 500, 600}, {-100, 0, 50}};
constexpr std::array<double, 3> kScale = {0.01, 0.01, 0.01}, kZero = {0, 0, 0};

const std::vector<std::string> kSmall = {"--size", "32x24"};

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// --- crashes and hangs ---------------------------------------------------------------------------

TEST(Hostile, DeepCameraJsonIsRefusedNotAStackOverflow) {
  const fs::path d = scratchDir("deep_json");
  writeBytes(d / "deep.json", std::string(80000, '[') + std::string(80000, ']'));
  writeBytes(d / "deep_field.json",
             "{\"format\": " + std::string(80000, '[') + std::string(80000, ']') + "}");
  writeBytes(d / "in_string.json", "{\"format\": \"" + std::string(100, '[') + "\"}");
  for (const char* file : {"deep.json", "deep_field.json"}) {
    const Outcome r = runLookout(d, std::vector<std::string>{"render", "--camera", file} + kSmall,
                                 {.stack = 8u << 20});
    EXPECT_EQ(r.exitCode, 64) << file << ": " << r.err;
    EXPECT_NE(r.err.find("nested deeper than"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u);
  }
  // Brackets inside a string are not nesting: the format is what is wrong there.
  const Outcome s = runLookout(d, {"render", "--camera", "in_string.json"});
  EXPECT_EQ(s.exitCode, 64);
  EXPECT_NE(s.err.find("field 'format'"), std::string::npos) << s.err;
}

TEST(Hostile, AddressSpaceLimitEndsInAMessageNotACrash) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow memory: under an address-space "
                  "limit the sanitized binary cannot start (the plain pass runs this)";
#endif
  const fs::path d = scratchDir("address_space");
  // 10M points: 152 MiB of positions on the host, then more device memory than the limit leaves
  // (lavapipe's memory is the process's): a message naming the option that sized it.
  const Outcome big =
      runLookout(d, {"render", "--size", "32x24", "--scene", "cloud:10000000", "--out", "c.png"},
                 {.addressSpace = rlim_t(600) << 20});
  EXPECT_EQ(big.exitCode, 2) << big.err;
  EXPECT_NE(big.err.find("--scene cloud:10000000"), std::string::npos) << big.err;
  // Too little left for the device itself, where lavapipe's vkCreateDevice would crash.
  const Outcome tight =
      runLookout(d, {"render", "--size", "32x24", "--scene", "cloud:1000", "--out", "c.png"},
                 {.addressSpace = rlim_t(290) << 20});
  EXPECT_EQ(tight.exitCode, 2) << tight.err;
  EXPECT_NE(tight.err.find("address space"), std::string::npos) << tight.err;
  EXPECT_FALSE(fs::exists(d / "c.png"));
}

TEST(Hostile, PipelineCacheReplacedByAFifoDoesNotHang) {
  const fs::path d = scratchDir("cache_fifo");
  const std::vector<std::pair<std::string, std::string>> env = {
      {"XDG_CACHE_HOME", (d / "cache").string()}};
  ASSERT_EQ(runLookout(d, std::vector<std::string>{"render", "--out", "a.png"} + kSmall, {}, env)
                .exitCode,
            0);
  int fifos = 0;
  for (const auto& e : fs::directory_iterator(d / "cache" / "lookout")) {
    fs::remove(e.path());
    ASSERT_EQ(mkfifo(e.path().c_str(), 0600), 0);
    ++fifos;
  }
  ASSERT_GT(fifos, 0);
  const Outcome r = runLookout(d, std::vector<std::string>{"render", "--out", "b.png"} + kSmall,
                               {.timeoutSeconds = 30}, env);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / "b.png"));
  for (const auto& e : fs::directory_iterator(d / "cache" / "lookout"))
    EXPECT_TRUE(fs::is_fifo(e.path())) << e.path();  // left as it was, not written through
}

// --- outputs that destroy or leave ---------------------------------------------------------------

TEST(Hostile, OutputsNamingOneFileAreAUsageErrorBeforeAnyWork) {
  const fs::path d = scratchDir("collisions");
  fs::create_directories(d / "sub");
  writeBytes(d / "o.png", "old");
  writeBytes(d / "k.csv", "old");
  fs::create_symlink("o.png", d / "link.png");
  ASSERT_EQ(runLookout(d, {"gen-points", "--count", "50", "--out", "in.ply"}).exitCode, 0);
  ASSERT_EQ(runLookout(d, {"gen-points", "--count", "50", "--out", "p.f32"}).exitCode, 0);
  const std::vector<std::vector<std::string>> cases = {
      {"render", "--out", "o.png", "--stats", "o.png"},
      {"render", "--out", "sub/../o.png", "--stats", "o.png"},
      {"render", "--out", "link.png", "--camera-out", "o.png"},
      {"render", "--out", "a.png", "--index-out", "x", "--depth-out", "x"},
      {"render", "--path", "walk.path", "--out", "w.png", "--depth-out", "w.png"},
      {"render", "--scene", "in.ply", "--out", "in.ply"},
      {"render", "--scene", "in.ply", "--stats", "./in.ply"},
      {"render", "--trace", "t", "--out", "t/a.png"},
      {"cull", "--points", "p.f32", "--out", "k.csv", "--stats", "k.csv"},
      {"cull", "--points", "p.f32", "--out", "p.f32"},
  };
  writeBytes(d / "walk.path", "forward 1\n");
  const auto before = snapshot(d);
  for (const auto& c : cases) {
    const Outcome r = runLookout(d, c[0] == "render" ? c + kSmall : c);
    std::string line;
    for (const auto& w : c) line += w + " ";
    EXPECT_EQ(r.exitCode, 64) << line << r.err;
    EXPECT_TRUE(r.err.find("name one file") != std::string::npos ||
                r.err.find("would replace the input") != std::string::npos)
        << line << r.err;
    EXPECT_EQ(snapshot(d), before) << line;
  }
}

TEST(Hostile, FileSizeLimitIsAWriteErrorThatLeavesNothing) {
  const fs::path d = scratchDir("file_size");
  writeBytes(d / "o.png", "old");
  const Outcome r =
      runLookout(d, {"render", "--size", "320x240", "--out", "o.png", "--stats", "s.json"},
                 {.fileSize = 4096});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_EQ(readText(d / "o.png"), "old");
  EXPECT_FALSE(fs::exists(d / "s.json"));
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Hostile, TraceOnAFullDiskLeavesNothing) {
  const fs::path d = scratchDir("trace_full");
  const Outcome r = runLookout(d,
                               std::vector<std::string>{"render", "--scene", "objects:300",
                                                        "--trace", "t", "--out", "a.png"} +
                                   kSmall,
                               {.fileSize = 3000});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(snapshot(d), (std::map<std::string, std::string>{})) << r.err;
  // And whole when it fits, over an earlier trace's files.
  const Outcome ok =
      runLookout(d, std::vector<std::string>{"render", "--trace", "t", "--out", "a.png"} + kSmall);
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
  EXPECT_TRUE(fs::exists(d / "t" / "camera.json"));
  const Outcome again =
      runLookout(d, std::vector<std::string>{"render", "--trace", "t", "--out", "a.png"} + kSmall);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Hostile, TheLongestLegalOutputNameIsWritten) {
  const fs::path d = scratchDir("long_name");
  const long max = pathconf(d.c_str(), _PC_NAME_MAX);
  const std::string name = std::string(size_t(max) - 4, 'a') + ".png";
  const Outcome r = runLookout(d, std::vector<std::string>{"render", "--out", name, "--stats",
                                                           std::string(size_t(max), 's')} +
                                      kSmall);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(d / name));
  // One byte longer: refused before the render, not after it.
  const Outcome tooLong =
      runLookout(d, std::vector<std::string>{"render", "--out", "b" + name} + kSmall);
  EXPECT_EQ(tooLong.exitCode, 2);
  EXPECT_NE(tooLong.err.find("File name too long"), std::string::npos) << tooLong.err;
  EXPECT_EQ(tooLong.out.find("device"), std::string::npos) << tooLong.out;
}

// --- silent partial or wrong results -------------------------------------------------------------

TEST(Hostile, StreamedFileCutWhileItIsReadIsAnError) {
  const fs::path d = scratchDir("cut_stream");
  ASSERT_EQ(runLookout(d, {"gen-points", "--count", "200000", "--out", "s.f32"}).exitCode, 0);
  int pipeFds[2];
  ASSERT_EQ(pipe(pipeFds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    chdir(d.c_str());
    dup2(pipeFds[1], 1);
    close(pipeFds[0]);
    setenv("LOOKOUT_STREAM_CHUNK_POINTS", "1000", 1);
    execl(LOOKOUT_BINARY, LOOKOUT_BINARY, "render", "--size", "32x24", "--scene", "s.f32",
          "--stream", "always", "--out", "s.png", (char*)nullptr);
    _exit(121);
  }
  close(pipeFds[1]);
  // After the first chunk is drawn (of 200), the file loses its second half.
  std::string seen;
  char buf[4096];
  bool cut = false;
  for (ssize_t n; (n = read(pipeFds[0], buf, sizeof buf)) > 0;) {
    seen.append(buf, size_t(n));
    if (!cut && seen.find("chunk   1/200") != std::string::npos) {
      fs::resize_file(d / "s.f32", 100000 * 12);
      cut = true;
    }
  }
  close(pipeFds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(cut) << seen;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(d / "s.png"));
}

TEST(Hostile, LasHeaderBoundsThatLieGiveWayToThePoints) {
  const fs::path d = scratchDir("las_bounds");
  const std::array<double, 6> huge = {1e308, 1e308, 1e308, 1e308, 1e308, 1e308};
  writeBytes(d / "liar.las", lasFile(kScale, kZero, huge, kSmallRecords));
  // Bounds the records can reach but do not hold: used, with a warning.
  writeBytes(d / "narrow.las", lasFile(kScale, kZero, {1, 0, 1, 0, 1, 0}, kSmallRecords));
  for (const char* stream : {"never", "always"}) {
    const Outcome r = runLookout(d, std::vector<std::string>{"render", "--scene", "liar.las",
                                                             "--stream", stream, "--out", "l.png"} +
                                        kSmall);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("3 in, 3 kept"), std::string::npos) << stream << r.out;
    EXPECT_TRUE(anyDrawn(d / "l.png")) << stream;
  }
  const Outcome liar = runLookout(d, {"cull", "--backend", "cpu", "--points", "liar.las"});
  EXPECT_NE(liar.err.find("warning: liar.las: the header's bounds"), std::string::npos) << liar.err;
  const Outcome narrow = runLookout(d, {"cull", "--backend", "cpu", "--points", "narrow.las"});
  EXPECT_EQ(narrow.exitCode, 0) << narrow.err;
  EXPECT_NE(narrow.err.find("lies outside the header's bounds"), std::string::npos) << narrow.err;
  // The class: every header double that sizes a position.
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const std::map<std::string, std::string> bad = {
      {"scale0.las", lasFile({0, 0.01, 0.01}, kZero, {}, kSmallRecords)},
      {"scalenan.las", lasFile({0.01, nan, 0.01}, kZero, {}, kSmallRecords)},
      {"scalehuge.las", lasFile({0.01, 0.01, 1e306}, kZero, {}, kSmallRecords)},
      {"offsetinf.las", lasFile(kScale, {inf, 0, 0}, {}, kSmallRecords)},
      {"offsetmax.las", lasFile(kScale, {0, -1.7976931348623157e308, 0}, {}, kSmallRecords)},
  };
  for (const auto& [name, bytes] : bad) {
    writeBytes(d / name, bytes);
    const Outcome r = runLookout(d, {"cull", "--backend", "cpu", "--points", name});
    EXPECT_EQ(r.exitCode, 2) << name << r.err;
    EXPECT_TRUE(r.err.find("scale") != std::string::npos ||
                r.err.find("offset") != std::string::npos)
        << name << r.err;
  }
  // NaN bounds are no bounds: the origin from the points, as for liar.las.
  writeBytes(d / "nanbounds.las",
             lasFile(kScale, kZero, {nan, nan, nan, nan, nan, nan}, kSmallRecords));
  const Outcome nb = runLookout(
      d, std::vector<std::string>{"render", "--scene", "nanbounds.las", "--out", "n.png"} + kSmall);
  EXPECT_EQ(nb.exitCode, 0) << nb.err;
  EXPECT_NE(nb.out.find("3 in, 3 kept"), std::string::npos) << nb.out;
}

TEST(Hostile, LookoutReadsBackItsOwnLasAtTheEndOfDouble) {
  const fs::path d = scratchDir("las_offset");
  const Outcome g =
      runLookout(d, {"gen-points", "--count", "100", "--offset", "1e308,0,0", "--out", "big.las"});
  ASSERT_EQ(g.exitCode, 0) << g.err;
  const Outcome r = runLookout(
      d, std::vector<std::string>{"render", "--scene", "big.las", "--out", "b.png"} + kSmall);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("100 in, 100 kept"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
  EXPECT_TRUE(anyDrawn(d / "b.png"));
}

TEST(Hostile, FarBeyondFloatIsRefusedAndNoUnreadableCameraFileIsWritten) {
  const fs::path d = scratchDir("far");
  for (const char* far : {"inf", "1e308", "3.5e38", "nan"}) {
    const Outcome r = runLookout(d, std::vector<std::string>{"render", "--far", far} + kSmall);
    EXPECT_EQ(r.exitCode, 64) << far << r.err;
    EXPECT_FALSE(fs::exists(d / "lookout.png"));
  }
  writeBytes(d / "huge.xyz", "3.3e38 3.3e38 3.3e38\n-3.3e38 -3.3e38 -3.3e38\n0 0 0\n");
  const Outcome huge = runLookout(
      d, std::vector<std::string>{"render", "--scene", "huge.xyz", "--camera-out", "cam.json"} +
             kSmall);
  EXPECT_EQ(huge.exitCode, 2) << huge.err;
  EXPECT_NE(huge.err.find("too large"), std::string::npos) << huge.err;
  EXPECT_FALSE(fs::exists(d / "cam.json"));
  EXPECT_FALSE(fs::exists(d / "lookout.png"));
  // Whatever --camera-out writes, --camera reads.
  const Outcome ok = runLookout(
      d, std::vector<std::string>{"render", "--far", "3e38", "--camera-out", "c.json"} + kSmall);
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  const Outcome back =
      runLookout(d, std::vector<std::string>{"render", "--camera", "c.json"} + kSmall);
  EXPECT_EQ(back.exitCode, 0) << back.err;
}

TEST(Hostile, StreamAlwaysLetsTheReadersErrorThrough) {
  const fs::path d = scratchDir("stream_errors");
  ASSERT_EQ(runLookout(d, {"gen-points", "--count", "100", "--out", "ok.las"}).exitCode, 0);
  writeBytes(d / "trunc.las", readText(d / "ok.las").substr(0, 500));
  writeBytes(d / "nox.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nproperty float z\n"
             "end_header\n1 2\n");
  for (const char* file : {"trunc.las", "nox.ply", "missing.f32"}) {
    const Outcome r = runLookout(
        d, std::vector<std::string>{"render", "--scene", file, "--stream", "always"} + kSmall);
    EXPECT_EQ(r.err.find("can be streamed"), std::string::npos) << file << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    if (std::string(file) != "missing.f32") {
      EXPECT_EQ(r.exitCode, 2) << file << r.err;
    }
  }
  const Outcome embedded = runLookout(
      d, std::vector<std::string>{"render", "--scene", "cloud", "--stream", "always"} + kSmall);
  EXPECT_EQ(embedded.exitCode, 64);
  EXPECT_NE(embedded.err.find("can be streamed"), std::string::npos) << embedded.err;
}

// --- messages ------------------------------------------------------------------------------------

TEST(Hostile, MessagesQuoteALineAtMostWithControlBytesEscaped) {
  const fs::path d = scratchDir("messages");
  writeBytes(d / "long.path", "lookat 1" + std::string(2000000, '1') + ",0,0 0,0,1\n");
  writeBytes(d / "ctl.path", "forward 1\x1b[31m\n");
  writeBytes(d / "ctlcmd.path", "jump\x07\x1b[2J 1\n");
  for (const char* file : {"long.path", "ctl.path", "ctlcmd.path"}) {
    const Outcome r = runLookout(d, std::vector<std::string>{"render", "--path", file} + kSmall);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_LT(r.err.size(), 240u) << file;
    for (const char c : r.err)
      EXPECT_TRUE(c == '\n' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f))
          << file << ": raw control byte " << int(c) << " in " << r.err;
  }
}

// --- the sweep -----------------------------------------------------------------------------------

// Every command that reads a file, over a corpus of hostile files (made here, byte by byte):
// no signal, no hang, nothing changed but the run's declared outputs, and no exit 0 with an
// empty image and no warning. Declared outputs: o.png, k.csv.
TEST(Hostile, SweepEveryCommandOverHostileFiles) {
  const fs::path d = scratchDir("sweep");
  const double inf = std::numeric_limits<double>::infinity();
  std::map<std::string, std::string> corpus = {
      {"deep.json", std::string(20000, '[') + std::string(20000, ']')},
      {"empty.xyz", ""},
      {"nul.csv", std::string("x,y,z\n1,2,\0", 11)},
      {"liar.las",
       lasFile(kScale, kZero, {1e308, 1e308, 1e308, 1e308, 1e308, 1e308}, kSmallRecords)},
      {"inf_offset.las", lasFile(kScale, {inf, 0, 0}, {}, kSmallRecords)},
      {"count_lies.las", lasFile(kScale, kZero, {}, kSmallRecords).substr(0, 227 + 30)},
      {"huge.xyz", "3.3e38 3.3e38 3.3e38\n-3.3e38 -3.3e38 -3.3e38\n"},
      {"nan.xyz", "nan nan nan\ninf 0 0\n"},
      {"nox.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nend_header\n1\n"},
      {"ply_count.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n"},
      {"odd.f32", std::string(13, '\x7f')},
      {"long_number.path", "forward 1" + std::string(100000, '0') + "\n"},
      {"ctl.json", "{\"format\": \"\x1b[31m\"}"},
  };
  for (const auto& [name, bytes] : corpus) writeBytes(d / name, bytes);
  const std::vector<std::vector<std::string>> commands = {
      {"render", "--size", "32x24", "--out", "o.png", "--scene"},
      {"render", "--size", "32x24", "--out", "o.png", "--stream", "always", "--scene"},
      {"render", "--size", "32x24", "--out", "o.png", "--camera"},
      {"render", "--size", "32x24", "--out", "o.png", "--path"},
      {"cull", "--out", "k.csv", "--points"},
  };
  for (const auto& [name, bytes] : corpus) {
    for (const auto& command : commands) {
      fs::remove(d / "o.png");
      fs::remove(d / "k.csv");
      const auto before = snapshot(d);
      const Outcome r =
          runLookout(d, command + std::vector<std::string>{name}, {.timeoutSeconds = 20});
      std::string line = command[0] + " " + command.back() + " " + name + ": ";
      EXPECT_LT(r.exitCode, 128) << line << "signal or timeout; " << r.err;
      if (r.exitCode == 0 && fs::exists(d / "o.png") &&
          r.err.find("warning") == std::string::npos) {
        EXPECT_TRUE(anyDrawn(d / "o.png")) << line << "exit 0, an empty image and no warning";
      }
      auto after = snapshot(d);
      after.erase("o.png");
      after.erase("k.csv");
      EXPECT_EQ(after, before) << line << "a file changed outside the declared outputs";
    }
  }
}
