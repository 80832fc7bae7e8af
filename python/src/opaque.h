// Types held by reference between Python and C++ (edits from Python reach the C++ object);
// included first by every binding file, so that each sees the same declaration.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "core/scenario/scenario.h"

PYBIND11_MAKE_OPAQUE(std::vector<gdch::VehicleDef>)
