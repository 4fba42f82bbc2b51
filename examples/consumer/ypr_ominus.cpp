// ypr_geometry behind ominus's interface.  The adapter converts ominus's
// [x y z roll pitch yaw] in radians to this code's [x y z yaw pitch roll] in
// degrees and back; the code gives no Jacobian, so it is judged on its pose.
#include <ominus/ominus.hpp>

#include "ypr_geometry.hpp"

namespace consumer {
namespace {

// ominus::Pose here holds the 6 numbers in the consumer's order and unit.
template <ypr::Pose (*inverse)(const ypr::Pose&)>
ominus::Pose call(const ominus::Pose& t, ominus::Jacobian*) {
  const ypr::Pose r = inverse({t[0], t[1], t[2], t[3], t[4], t[5]});
  ominus::Pose out;
  out << r.x, r.y, r.z, r.yaw, r.pitch, r.roll;
  return out;
}

constexpr ominus::Convention kYawPitchRollDegrees{.pose = ominus::kYawPitchRoll, .unit = ominus::AngleUnit::degrees};

}  // namespace

// [adapter]
extern const ominus::Implementation ypr_degrees;
const ominus::Implementation ypr_degrees = ominus::adapt_value_only<call<ypr::inverse>, kYawPitchRollDegrees>(
    "consumer_ypr_degrees", "ypr::inverse: yaw-pitch-roll in degrees, value only", ominus::kClosedFormClaim);
// [adapter]

extern const ominus::Implementation ypr_degrees_wrong;
const ominus::Implementation ypr_degrees_wrong =
    ominus::adapt_value_only<call<ypr::inverse_with_unrotated_bug>, kYawPitchRollDegrees>(
        "consumer_ypr_degrees_wrong", "ypr::inverse_with_unrotated_bug: p' = -R p", ominus::kClosedFormClaim);

}  // namespace consumer
