// Outputs appear whole or not at all (written to a temporary name, then renamed).
#include "sailcone/output/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sailcone/output/io_error.hpp"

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
    EXPECT_EQ(std::string(e.what()), "out: the directory name contains a control character (0x0a); choose a name without one");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "a\nb"));
  EXPECT_TRUE(fs::is_directory(dir / "new" / "sub"));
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
