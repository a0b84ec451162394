// Bindings of the noise-robust gain selection (docs/noise.md).
#pragma once

#include <pybind11/pybind11.h>

void bind_noise(pybind11::module_& m);
