// One writer per output directory: a second lock on the same directory is refused with a
// message naming the field and the directory, and is granted again once the first is gone.
#include "sailcone/internal/directory_lock.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace sailcone::output {
namespace {

TEST(DirectoryLock, SecondWriterIsRefusedUntilTheFirstEnds) {
  const auto dir = test::fresh_dir("lock");
  {
    const DirectoryLock first(dir, "out");
    try {
      const DirectoryLock second(dir, "out");
      FAIL() << "a second lock was granted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("out: '" + dir.string() + "' is being written by another sailcone run", 0),
                0u)
          << e.what();
    }
    DirectoryLock moved(DirectoryLock(test::fresh_dir("lock_other"), "out"));  // other directories are free
  }
  EXPECT_NO_THROW(DirectoryLock(dir, "out"));
  EXPECT_TRUE(std::filesystem::exists(dir / DirectoryLock::file_name));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sailcone::output
