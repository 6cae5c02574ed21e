#pragma once
// The acceleration envelope (common/envelope.hpp) of an airframe under this
// controller's thrust limits (cascade.hpp ThrustLimits).
#include "rmpcatch/common/envelope.hpp"
#include "rmpcatch/common/vehicle.hpp"
#include "rmpcatch/control/cascade.hpp"

namespace rmpcatch::control {

AccelerationEnvelope envelopeOf(const VehicleParams& vehicle, const ThrustLimits& limits);

}  // namespace rmpcatch::control
