// The one place errors become exit statuses (cli/exit_status, issue 29 item 4): the library's
// three kinds map to 2, 1 and 3; an untyped standard exception is an internal error (1), never
// bad input, as a stray std::invalid_argument from the standard library once was.
#include "sailcone/cli/exit_status.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sailcone/exceptions.hpp"

namespace sailcone::cli {
namespace {

struct Mapped {
  int status;
  std::string message;
};

template <class E>
Mapped map(const E& e, const FieldFlags& flags = {}) {
  std::ostringstream err;
  const int status = exit_status_for(std::make_exception_ptr(e), flags, err);
  return {status, err.str()};
}

TEST(ExitStatus, EachKindOfErrorHasItsStatus) {
  const Mapped input = map(input_error("beta: must be in [0, pi] rad, got 4"), {{"beta", "--beta"}});
  EXPECT_EQ(input.status, exit_bad_input);
  EXPECT_EQ(input.message, "sailcone: error: --beta: must be in [0, pi] rad, got 4\n");
  const Mapped analysis = map(analysis_error("continue: Newton failed at the start of the branch"));
  EXPECT_EQ(analysis.status, exit_analysis_failure);
  EXPECT_EQ(analysis.message, "sailcone: analysis failure: continue: Newton failed at the start of the branch\n");
  const Mapped io = map(io_error("error writing 'o/p.json': No space left on device"));
  EXPECT_EQ(io.status, exit_io_failure);
  EXPECT_EQ(io.message, "sailcone: I/O error: error writing 'o/p.json': No space left on device\n");
  const Mapped fs_error = map(std::filesystem::filesystem_error("rename", std::make_error_code(std::errc::io_error)));
  EXPECT_EQ(fs_error.status, exit_io_failure);
}

TEST(ExitStatus, AnUntypedStandardExceptionIsAnInternalErrorNotBadInput) {
  for (const Mapped& m : {map(std::invalid_argument("stoul")), map(std::out_of_range("vector::at")),
                          map(std::runtime_error("something"))}) {
    EXPECT_EQ(m.status, exit_analysis_failure) << m.message;
    EXPECT_EQ(m.message.rfind("sailcone: internal error (please report it with the command and config): ", 0), 0u)
        << m.message;
  }
}

}  // namespace
}  // namespace sailcone::cli
