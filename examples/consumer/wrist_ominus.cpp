// wrist_geometry behind ominus's interface: its poses are ominus's own
// layout [x y z a1 a2 a3] in the intrinsic sequence 'ZYZ', so the
// convention names only the sequence; value only.
#include <ominus/ominus.hpp>

#include "wrist_geometry.hpp"

namespace consumer {
namespace {

template <wrist::Pose (*inverse)(const wrist::Pose&)>
ominus::Pose call(const ominus::Pose& t, ominus::Jacobian*) {
  const wrist::Pose r = inverse({t[0], t[1], t[2], t[3], t[4], t[5]});
  ominus::Pose out;
  out << r.x, r.y, r.z, r.alpha, r.beta, r.gamma;
  return out;
}

}  // namespace

// [sequence-adapter]
constexpr ominus::Convention kWristZyz{.sequence = ominus::kIntrinsicZyz};  // R = Rz(a1) Ry(a2) Rz(a3)

extern const ominus::Implementation wrist_zyz;
const ominus::Implementation wrist_zyz = ominus::adapt_value_only<call<wrist::inverse>, kWristZyz>(
    "consumer_wrist_zyz", "wrist::inverse: intrinsic ZYZ in radians, value only", ominus::kClosedFormClaim);
// [sequence-adapter]

extern const ominus::Implementation wrist_zyz_wrong;
const ominus::Implementation wrist_zyz_wrong =
    ominus::adapt_value_only<call<wrist::inverse_read_as_extrinsic>, kWristZyz>(
        "consumer_wrist_zyz_wrong", "wrist::inverse_read_as_extrinsic: the angles as extrinsic zyz",
        ominus::kClosedFormClaim);

}  // namespace consumer
