// The reference implementation in the registry: (-)t in the paper's closed
// form with its errata corrected (reference_inverse.cpp), (+) in the plain
// closed form.
#include "ominus/compose_form.hpp"
#include "ominus/implementation.hpp"
#include "ominus/reference.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::impl {
namespace {
// (+) in the plain closed form (compose_form.hpp): R3 = R1 R2 in double and
// J's angle rows from the sines and cosines of the rounded output angles.
PoseResult reference_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  return compose_closed_form(t1, t2, J1, J2, plain_compose_output);
}
}  // namespace

extern const Implementation reference;
const Implementation reference{
    .name = "reference",
    .summary = "the paper's closed form (eqs. 3-7), erratum corrected",
    .inverse = [](const Pose& t, Jacobian* J) { return reference::inverse(t, J, reference::PaperForm::corrected); },
    // R's entries that vanish at lock carry an absolute error ~u, so psi' and
    // phi' (atan2 of them) are off by ~u/c'; Q divides by 1 - a_x^2, which has
    // an absolute error ~u: a relative error ~u/c'^2.  Below c' ~ 1e-8,
    // 1 - a_x^2 rounds to 0 and the reference reports singular.
    .accuracy = kClosedFormClaim,
    .compose = reference_compose,
    // R3's vanishing entries carry absolute errors ~u: roll3 and yaw3 off by
    // ~u/c3, and cos(fl(theta3)) in J's angle rows relatively wrong by as much.
    .compose_accuracy = kClosedFormComposeClaim};
}  // namespace ominus::impl
