// Generators of poses for the properties.  Reals are made from integers so that
// RapidCheck shrinks them toward the simplest value (0, the identity pose).
#pragma once

#include <rapidcheck.h>

#include "ominus/pose.hpp"
#include "show.hpp"

namespace ominus::props {

// Uniform in [-half_width, half_width], shrinking toward 0.
rc::Gen<double> symmetric_real(double half_width);

// A pose whose input pitch and output pitch are both at most 1.3 rad in
// magnitude (cos >= 0.27): generic, far from gimbal lock on either side.
// Translation components in [-10, 10], roll and yaw in [-pi, pi].
rc::Gen<Pose> generic_pose();

// The largest |pitch| of a generic pose, input and output.
inline constexpr double kGenericMaxPitch = 1.3;

}  // namespace ominus::props
