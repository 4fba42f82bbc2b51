// An implementation brought from outside the registry: the paper's closed form
// exactly as printed, N(3,2) sign included (reports/errata.md).  It shows what
// a user's own file gets: build with
//   cmake --preset test -DOMINUS_EXTRA_IMPLEMENTATIONS=examples/paper_as_printed.cpp
// and `ominus list`, the properties (ctest), the benchmarks and `ominus gate`
// all include it -- and the properties fail on it, each with its shrunk
// counterexample.  A file of one's own follows the same pattern: define a
// `const ominus::Implementation` named like the file, in namespace ominus::impl.
#include "ominus/implementation.hpp"
#include "ominus/reference.hpp"

namespace ominus::impl {

extern const Implementation paper_as_printed;
const Implementation paper_as_printed{
    "paper_as_printed",
    "the paper's closed form exactly as printed (eq. 6 with +a_z x cos(phi) in N(3,2))",
    [](const Pose& t, Jacobian* J) {
      return detail::reference::inverse(t, J, detail::reference::PaperForm::as_printed);
    },
    // The claim the paper's form would earn if it were right (lib/impl/reference.cpp).
    {.rotation_ulps = 16, .rotation_lock_power = 1, .jacobian_ulps = 8, .jacobian_lock_power = 2,
     .min_cos_pitch = 1e-7}};

}  // namespace ominus::impl
