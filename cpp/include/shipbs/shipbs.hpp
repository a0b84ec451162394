// Umbrella header: the whole public API of shipbs. In every header, "SPEC §n" cites
// section n of docs/spec.md, "(S-n)" its equations and "(n)" the paper's.
#pragma once

#include "shipbs/actuator_limits.hpp"
#include "shipbs/batch.hpp"
#include "shipbs/controller.hpp"
#include "shipbs/disturbance.hpp"
#include "shipbs/disturbance_observer.hpp"
#include "shipbs/filter_compensator.hpp"
#include "shipbs/integrators.hpp"
#include "shipbs/l1_quadratic.hpp"
#include "shipbs/levant_differentiator.hpp"
#include "shipbs/math.hpp"
#include "shipbs/nonsingular_backstepping.hpp"
#include "shipbs/normal_generator.hpp"
#include "shipbs/parameter_error.hpp"
#include "shipbs/reference.hpp"
#include "shipbs/run_metrics.hpp"
#include "shipbs/simulator.hpp"
#include "shipbs/singular_backstepping.hpp"
#include "shipbs/traditional_backstepping.hpp"
#include "shipbs/types.hpp"
#include "shipbs/vessel_model.hpp"
