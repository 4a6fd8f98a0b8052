// A registered parameter of an experiment: its name, unit, range and description
// (core/params/param.h) bound to the field of ExperimentSpec it sets.
#pragma once

#include "core/params/param.h"
#include "lab/registry/experiment_spec.h"

namespace hexafly {

using ExperimentParam = BoundParam<ExperimentSpec>;

}  // namespace hexafly
