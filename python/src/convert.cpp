#include "convert.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "sailcone/config/json_reader.hpp"
#include "sailcone/exceptions.hpp"
#include "sailcone/output/io_error.hpp"
#include "sailcone/sim/monte_carlo.hpp"

namespace sailcone::python {

namespace {

template <class Json>
py::object json_to_python(const Json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.template get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.template get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(json_to_python(x));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = json_to_python(it.value());
      return d;
    }
    default:
      return py::none();
  }
}

}  // namespace

py::object to_python(const nlohmann::ordered_json& j) {
  return json_to_python(j);
}
py::object to_python(const nlohmann::json& j) {
  return json_to_python(j);
}

nlohmann::json from_python(py::handle h, const std::string& path) {
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) {
    // Beyond 64 bits the config readers' ranges refuse it anyway; as a double it keeps its size.
    try {
      return h.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return h.cast<double>();
    }
  }
  if (py::isinstance<py::float_>(h)) return h.cast<double>();  // NaN and inf kept: refused by the readers
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    nlohmann::json o = nlohmann::json::object();
    for (auto [k, v] : h.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw sailcone::input_error(fmt::format("{}: keys must be strings, got {}", path, std::string(py::repr(k))));
      }
      const std::string key = k.cast<std::string>();
      o[key] = from_python(v, config::key_path(path, key));
    }
    return o;
  }
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    nlohmann::json a = nlohmann::json::array();
    std::size_t i = 0;
    for (auto v : h) a.push_back(from_python(v, fmt::format("{}[{}]", path, i++)));
    return a;
  }
  // numpy scalars and arrays, by their Python value.
  if (py::hasattr(h, "tolist")) return from_python(h.attr("tolist")(), path);
  throw sailcone::input_error(fmt::format("{}: must be a JSON value (dict, list, str, number, bool, None), got {}",
                                          path, std::string(py::str(py::type::of(h).attr("__name__")))));
}

config::SimulationSpec simulation_spec(py::handle config) {
  const ConfigSource src = config_source(config);
  return config::parse_simulation(src.json, src.origin);
}

ConfigSource config_source(py::handle config) {
  if (py::isinstance<py::dict>(config)) return {from_python(config), "<dict>"};
  const py::module_ os = py::module_::import("os");
  if (py::isinstance<py::str>(config) || py::isinstance(config, os.attr("PathLike"))) {
    const std::string path = py::str(os.attr("fspath")(config));
    return {config::read_json_file(path, "config"), path};
  }
  throw sailcone::input_error(fmt::format("config: must be a dict or a path, got {}",
                                          std::string(py::str(py::type::of(config).attr("__name__")))));
}

py::array_t<double> vector3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  auto r = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < 3; ++i) r(i) = v[i];
  return a;
}

bool interrupted() {
  const py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

py::dict job_parts(py::object document, const std::string& text, const std::string& csv) {
  py::dict d;
  d["document"] = std::move(document);
  d["text"] = text;
  d["csv"] = csv;
  return d;
}

std::function<void(std::size_t, std::size_t)> progress_hook(py::object callback) {
  // Shared by the hook's copies; the last one may be destroyed on a worker without the GIL.
  const std::shared_ptr<py::object> cb(new py::object(std::move(callback)), [](py::object* o) {
    const py::gil_scoped_acquire gil;
    delete o;
  });
  return [cb](std::size_t done, std::size_t total) {
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Interrupted{};
    if (cb->is_none()) return;
    try {
      (*cb)(done, total);
    } catch (py::error_already_set& e) {
      e.restore();  // pending again: raised as it is when the call unwinds
      throw Interrupted{};
    }
  };
}

void register_errors(py::module_& m) {
  static py::exception<std::runtime_error> analysis_error(m, "AnalysisError", PyExc_RuntimeError);
  analysis_error.doc() = "An analysis that could not give an answer (a solver failed, the methods disagree).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted&) {
      // The KeyboardInterrupt that interrupted() left pending is raised as it is.
      if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const sim::monte_carlo_cancelled&) {
      if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const output::io_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::ios_base::failure& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::runtime_error& e) {
      PyErr_SetString(analysis_error.ptr(), e.what());
    } catch (const std::logic_error& e) {
      PyErr_SetString(analysis_error.ptr(), e.what());
    }
  });
}

}  // namespace sailcone::python
