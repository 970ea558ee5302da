// sailcone Python module — conversions between the library's types and Python's: JSON
// documents to dicts (the same documents the CLI prints), dicts to JSON configs (NaN kept, so
// that the config readers refuse it with their own message), vectors to numpy arrays without
// a copy, and the one place where C++ exceptions become Python ones.
#pragma once

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "sailcone/config/simulation_config.hpp"

namespace sailcone::python {

namespace py = pybind11;

[[nodiscard]] py::object to_python(const nlohmann::ordered_json& j);
[[nodiscard]] py::object to_python(const nlohmann::json& j);

/// A dict/list/str/number/bool/None tree as JSON; `path` names the place in messages.
[[nodiscard]] nlohmann::json from_python(py::handle h, const std::string& path = "config");

/// A config given as a dict or as a path (str or os.PathLike): the parsed JSON and its origin.
struct ConfigSource {
  nlohmann::json json;
  std::string origin;
};
[[nodiscard]] ConfigSource config_source(py::handle config);
/// A simulate config (dict or path), read and validated as the command line reads it.
[[nodiscard]] config::SimulationSpec simulation_spec(py::handle config);

[[nodiscard]] py::array_t<double> vector3(const Eigen::Vector3d& v);

/// A numpy array that owns `v` (moved; no copy). `shape` multiplies to v.size().
template <class T>
[[nodiscard]] py::array_t<T> owned_array(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, heap->data(), owner);
}

/// Registers sailcone.AnalysisError and the translation of the library's exceptions:
/// std::invalid_argument -> ValueError, I/O failures -> OSError, other failures -> AnalysisError.
void register_errors(py::module_& m);

/// For long calls with the GIL released: asks Python (taking the GIL briefly) whether a signal
/// such as Ctrl-C is pending; true leaves the KeyboardInterrupt set to be raised.
[[nodiscard]] bool interrupted();

/// Thrown after interrupted() said true: the pending Python exception is raised.
struct Interrupted {};

/// A job's three faces for the Python Result classes: the command's JSON document (as a
/// dict), the summary the command prints, and the text of the CSV file it writes.
[[nodiscard]] py::dict job_parts(py::object document, const std::string& text, const std::string& csv);

/// `job()`'s result, computed with the GIL released (a long call; Ctrl-C and progress= take it
/// back briefly through progress_hook).
template <class Job>
[[nodiscard]] auto released(Job&& job) {
  const py::gil_scoped_release release;
  return job();
}

/// What `write(stream)` writes, as a string (a CSV writer's output).
template <class Write>
[[nodiscard]] std::string written(Write&& write) {
  std::ostringstream s;
  write(s);
  return s.str();
}

/// The `progress=` hook of a long call made with the GIL released: it takes the GIL, stops the
/// call on a pending signal such as Ctrl-C, and calls `callback(done, total)` unless it is
/// None. An exception the callback raises stops the call and is raised as it is (both through
/// Interrupted, which the library's own handlers do not catch). Safe to copy and to destroy
/// without the GIL.
[[nodiscard]] std::function<void(std::size_t, std::size_t)> progress_hook(py::object callback);

}  // namespace sailcone::python
