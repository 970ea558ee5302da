// Outputs appear whole or not at all (written to a temporary name, then renamed).
#include "sailcone/internal/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "sailcone/output/io_error.hpp"

// umask(2) and fsync(2) as the library sees them in this test program: the calls go through
// to the kernel and are counted, so a test can tell whether the library ever set the umask to
// 0 (the race of issue 29 item 6) and whether it synced the directory of a rename.
namespace {
std::atomic<int> umask_set_to_zero{0};
std::atomic<int> directory_syncs{0};
}  // namespace

extern "C" mode_t umask(mode_t mask) noexcept {
  if (mask == 0) ++umask_set_to_zero;
  return static_cast<mode_t>(::syscall(SYS_umask, mask));
}

extern "C" int fsync(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) ++directory_syncs;
  return static_cast<int>(::syscall(SYS_fsync, fd));
}

namespace sailcone::output {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sailcone_atomic_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
  fs::path dir;
};

TEST_F(AtomicFileTest, CommitReplacesTheTarget) {
  const auto target = dir / "a.json";
  write_file_atomically(target, "old");
  write_file_atomically(target, "new");
  EXPECT_EQ(slurp(target), "new");
  EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

TEST_F(AtomicFileTest, AbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const auto target = dir / "a.json";
  write_file_atomically(target, "old");
  {
    AtomicFile f(target);
    f.stream() << "half of a new fi";
    // destroyed without commit, as when an exception unwinds mid-way
  }
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, TemporaryIsHiddenBesideTheTarget) {
  AtomicFile f(dir / "b.png");
  EXPECT_EQ(f.temp_path().parent_path(), dir);
  EXPECT_EQ(f.temp_path().filename().string().rfind(".b.png.tmp-", 0), 0u);
  EXPECT_FALSE(fs::exists(dir / "b.png"));
}

TEST_F(AtomicFileTest, MissingDirectoryIsAnIoError) {
  EXPECT_THROW(AtomicFile(dir / "no" / "such" / "x.json"), io_error);
}

TEST_F(AtomicFileTest, OutputDirectoryThatIsAFileIsBadInput) {
  write_file_atomically(dir / "file", "x");
  EXPECT_THROW((void)prepare_output_directory(dir / "file", "--out"), std::invalid_argument);
  EXPECT_NO_THROW((void)prepare_output_directory(dir / "new" / "sub", "--out"));
  // A newline in the name would break the plots after the JSON was written: refused first.
  try {
    (void)prepare_output_directory(dir / "a\nb", "out");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "out: the directory name contains a control character (0x0a); choose a name without one");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a\nb"));
  EXPECT_TRUE(fs::is_directory(dir / "new" / "sub"));
}

TEST_F(AtomicFileTest, TheUmaskIsReadWithoutSettingItToZero) {
  // Issue 29 item 6: the mode of a temporary was found by umask(0) then umask(mask); the trade
  // maps create files on several threads, so a file created by another thread in between got
  // mode 0666, and two such pairs could leave the process umask at 0. The mask is now read
  // from /proc/self/status, once.
  const int before = umask_set_to_zero.load();
  std::vector<std::thread> writers;
  for (int t = 0; t < 4; ++t) {
    writers.emplace_back([this, t] {
      for (int i = 0; i < 25; ++i) write_file_atomically(dir / fmt::format("f{}_{}", t, i), "x");
    });
  }
  for (std::thread& w : writers) w.join();
  EXPECT_EQ(umask_set_to_zero.load(), before);
  const mode_t mask = process_umask();
  const mode_t now = ::umask(mask);  // read it back (and leave it as it was)
  EXPECT_EQ(now, mask);
  const auto perms = static_cast<mode_t>(fs::status(dir / "f0_0").permissions());
  EXPECT_EQ(perms & 0777, 0666 & ~mask);
}

TEST_F(AtomicFileTest, CommitSyncsTheDirectoryOfTheRename) {
  // Issue 29 item 6: the file was synced before the rename, but not its directory, so after a
  // power cut the new name could be lost (POSIX makes a rename durable with the directory).
  const int before = directory_syncs.load();
  write_file_atomically(dir / "a.json", "{}");
  EXPECT_GE(directory_syncs.load(), before + 1);
}

TEST(FreeSpace, NotEnoughIsRefusedBeforeWriting) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_NO_THROW(require_free_space(dir, 1, "a byte"));
  try {
    require_free_space(dir, std::uintmax_t{1} << 62, "a huge file");
    FAIL() << "no throw";
  } catch (const io_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("a huge file needs about 4611686018427.4 MB in", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace sailcone::output
