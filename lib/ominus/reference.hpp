// The reference implementation: the paper's closed form (eqs. 3-7 of the paper, docs/design.md §4), line by
// line.  Exposed beyond the registry so that the paper's printed form, which
// differs from the corrected one (reports/errata.md), can be run as a mutant.
#pragma once

#include "ominus/pose.hpp"

namespace ominus::detail::reference {

enum class PaperForm {
  corrected,   // eqs. 3-7 of the paper with the erratum fixed (docs/design.md §4.3)
  as_printed,  // eqs. 3-7 exactly as the paper prints them (docs/design.md §4.3)
};

PoseResult inverse(const Pose& t, Jacobian* J_inv_t, PaperForm form);

}  // namespace ominus::detail::reference
