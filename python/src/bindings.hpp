// sailcone Python module — one registration function per part of the façade.
#pragma once

#include <pybind11/pybind11.h>

namespace sailcone::python {

void bind_case(pybind11::module_& m);
void bind_equilibria(pybind11::module_& m);
void bind_bifurcation(pybind11::module_& m);
void bind_verify(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
void bind_trade(pybind11::module_& m);
void bind_linear(pybind11::module_& m);
void bind_periodic(pybind11::module_& m);
void bind_report(pybind11::module_& m);

}  // namespace sailcone::python
