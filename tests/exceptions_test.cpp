// The library's error kinds (sailcone/exceptions.hpp, issue 29 item 4): each derives from the
// standard exception callers already catch, and the library's entry points throw the typed
// kind: bad input an input_error, a stopped analysis an analysis_error, a failed write an
// io_error.
#include "sailcone/exceptions.hpp"

#include <filesystem>
#include <type_traits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/case_config.hpp"
#include "sailcone/internal/atomic_file.hpp"
#include "sailcone/periodic/rhs_budget.hpp"

namespace sailcone {
namespace {

static_assert(std::is_base_of_v<std::invalid_argument, input_error>);
static_assert(std::is_base_of_v<std::runtime_error, analysis_error>);
static_assert(std::is_base_of_v<std::runtime_error, io_error>);
static_assert(std::is_base_of_v<analysis_error, periodic::budget_exceeded>);

TEST(Exceptions, TheLibraryThrowsTheTypedKinds) {
  EXPECT_THROW((void)config::parse_case(nlohmann::json::parse(R"({"sailcraft": {"sail_mas": 1}})"), "t"), input_error);
  EXPECT_THROW((void)config::parse_case(nlohmann::json::parse(R"({"orbit": {"altitude": -5}})"), "t"), input_error);
  EXPECT_THROW(output::write_file_atomically(std::filesystem::path("/nonexistent-sailcone-dir/x.json"), "{}"),
               io_error);
  EXPECT_THROW(periodic::RhsBudget(0.0, "simulation.max_rhs_evaluations", "x"), input_error);
}

}  // namespace
}  // namespace sailcone
