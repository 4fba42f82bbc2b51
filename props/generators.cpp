#include "generators.hpp"

#include <cmath>
#include <cstdint>
#include <iomanip>
#include <numbers>

#include "ominus/euler.hpp"

namespace ominus::props {
namespace {
constexpr std::int64_t kSteps = std::int64_t{1} << 53;

// 0, 1, 2, 3, 4 ... -> 0, -1, 1, -2, 2 ...: shrinking toward 0 in k is
// shrinking toward 0 in |result|.
double zigzag(std::int64_t k) { return (k % 2 == 0) ? static_cast<double>(k / 2) : -static_cast<double>((k + 1) / 2); }

// Full range whatever RapidCheck's size (inRange narrows with size otherwise).
rc::Gen<std::int64_t> step() { return rc::gen::resize(100, rc::gen::inRange<std::int64_t>(0, kSteps)); }
}  // namespace

rc::Gen<double> symmetric_real(double half_width) {
  return rc::gen::map(
      step(), [half_width](std::int64_t k) { return half_width * (zigzag(k) / static_cast<double>(kSteps / 2)); });
}

rc::Gen<Pose> generic_pose() {
  const auto pose = rc::gen::apply(
      [](double x, double y, double z, double roll, double pitch, double yaw) {
        Pose t;
        t << x, y, z, roll, pitch, yaw;
        return t;
      },
      symmetric_real(10), symmetric_real(10), symmetric_real(10), symmetric_real(std::numbers::pi),
      symmetric_real(kGenericMaxPitch), symmetric_real(std::numbers::pi));
  // The output pitch is asin(-a_x); about 4 % of these draws exceed the bound.
  return rc::gen::suchThat(pose, [](const Pose& t) {
    const double ax = rotation_from_euler(t[kRoll], t[kPitch], t[kYaw])[0][2];
    return std::abs(ax) <= std::sin(kGenericMaxPitch);
  });
}

}  // namespace ominus::props

void Eigen::showValue(const ominus::Pose& t, std::ostream& os) {
  os << std::setprecision(17) << "[x y z psi theta phi] = [" << t[0] << ", " << t[1] << ", " << t[2] << ", " << t[3]
     << ", " << t[4] << ", " << t[5] << "]";
}
