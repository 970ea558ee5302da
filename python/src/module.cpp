// sailcone Python module `sailcone._sailcone`: the façade of include/sailcone/sailcone.hpp
// (Lawrence & Whorton's equilibria, stability and control of spinning solar sails), bound for
// Python. The package `sailcone` (python/sailcone/__init__.py) re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "sailcone/version.hpp"

PYBIND11_MODULE(_sailcone, m) {
  m.doc() = "sailcone: equilibria, stability and bifurcations of spinning solar sails in circular orbits";
  m.attr("__version__") = std::string(sailcone::version());
  sailcone::python::register_errors(m);
  sailcone::python::bind_case(m);
  sailcone::python::bind_equilibria(m);
  sailcone::python::bind_bifurcation(m);
  sailcone::python::bind_verify(m);
  sailcone::python::bind_control(m);
  sailcone::python::bind_simulation(m);
  sailcone::python::bind_trade(m);
  sailcone::python::bind_linear(m);
  sailcone::python::bind_periodic(m);
  sailcone::python::bind_report(m);
}
