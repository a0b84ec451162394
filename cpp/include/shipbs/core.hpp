// The core area: the vocabulary: types, statuses, angles, parameter checks, checked factories and field lists.
#pragma once

#include "shipbs/core/checked.hpp"
#include "shipbs/core/fields_of.hpp"
#include "shipbs/core/math.hpp"
#include "shipbs/core/parameter_error.hpp"
#include "shipbs/core/seeds.hpp"
#include "shipbs/core/types.hpp"
