// sailcone — the library's three kinds of error, as pagmo's exceptions.hpp and Orekit's
// exception hierarchy have theirs. Each derives from the standard exception a caller would
// catch anyway, so `catch (const std::invalid_argument&)` keeps working; the command line maps
// them to exit statuses in one place (cli/app.cpp: input_error 2, analysis_error 1, io_error
// 3) and the Python module to ValueError, RuntimeError (sailcone.AnalysisError) and OSError.
#pragma once

#include <stdexcept>
#include <string>

namespace sailcone {

/// Bad input: a value out of range, an unknown key, a file that cannot be read. The message
/// names the field, the allowed range and the value received ("sail_mass: must be > 0 [kg],
/// got -1"); nothing has been written.
class input_error : public std::invalid_argument {
 public:
  explicit input_error(const std::string& what) : std::invalid_argument(what) {}
};

/// The inputs were valid but the analysis could not give an answer (a solver that does not
/// converge, no periodic response, the work bound reached).
class analysis_error : public std::runtime_error {
 public:
  explicit analysis_error(const std::string& what) : std::runtime_error(what) {}
};

/// Results were computed but could not be stored (a full disk, a failed rename, gnuplot not
/// producing its file); the message ends with the cause.
class io_error : public std::runtime_error {
 public:
  explicit io_error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace sailcone
