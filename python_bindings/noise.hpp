// The noise options of the nonsingular law (docs/noise.md) for the controller bindings:
// make_controller passes its `options` dict through apply_noise_options, params_dict
// reports them with add_noise_options; bind_noise binds robust_gains.
#pragma once

#include <pybind11/pybind11.h>

#include "shipbs/controller.hpp"

void apply_noise_options(shipbs::ControllerParams& p, const pybind11::dict& options);
void add_noise_options(pybind11::dict& d, const shipbs::ControllerParams& p);
void bind_noise(pybind11::module_& m);
// controllers.cpp: the parameters as the dict Controller.params returns.
pybind11::dict params_dict(const shipbs::ControllerParams& p);
