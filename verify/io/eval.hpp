// `ominus eval`: CSV of poses on a stream in, CSV of results out.
#pragma once

#include <iosfwd>
#include <string>

#include "ominus/sequence.hpp"

namespace ominus::verify {

enum class Operation { inverse, compose };

struct EvalOptions {
  std::string implementation = "reference";  // a registered name, or "oracle"
  Operation operation = Operation::inverse;
  bool jacobian = false;  // inverse only: add J11..J66 (compose always has J1, J2)
  // The poses' Euler-angle sequence (docs/design.md §12): its angle columns are
  // a1, a2, a3 (psi, theta, phi for the default 'xyz').  Other than 'xyz',
  // `analytic` (ominus::inverse and ominus::compose) and `oracle` take it.
  Sequence sequence = kXyz;
};

// Returns 0 when every line was good, 1 when some line was bad (reported on
// `errors` with its line number; the others are still written), 2 when
// nothing could be processed (unknown implementation, bad header).
int eval(std::istream& in, std::ostream& out, std::ostream& errors, const EvalOptions& options);

}  // namespace ominus::verify
