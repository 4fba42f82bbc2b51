#include "report/errata.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "error_model.hpp"
#include "report/report_format.hpp"

namespace ominus::verify {

const std::vector<Erratum>& errata() {
  static const std::vector<Erratum> all = {
      {"6", "N(3,2) = d z' / d theta", kZ, kPitch, "a_z x cos(phi) - a_z y sin(phi) + z sin(theta) cos(psi)",
       "-a_z x cos(phi) - a_z y sin(phi) + z sin(theta) cos(psi)",
       "z' = -a.p and d a / d theta = (cos(phi) cos(theta) cos(psi), sin(phi) cos(theta) cos(psi), -sin(theta) "
       "cos(psi)), so d z' / d theta = -cos(theta) cos(psi) (x cos(phi) + y sin(phi)) + z sin(theta) cos(psi), with "
       "a_z = cos(theta) cos(psi): the first term has the sign of the second, as in N(1,2) and N(2,2).",
       "paper_as_printed", props::printed_n32_difference},
  };
  return all;
}

std::string errata_summary() {
  std::ostringstream md;
  md << errata().size() << " found; details, counterexamples and sizes in [errata.md](errata.md).\n\n"
     << "| equation | entry | printed | correct |\n|---|---|---|---|\n";
  for (const Erratum& e : errata())
    md << "| " << e.equation << " | " << e.entry << " | `" << e.printed << "` | `" << e.correct << "` |\n";
  return md.str();
}

std::string errata_markdown(const OracleSample& generic, std::uint64_t seed, const std::vector<MutantRun>& runs) {
  std::ostringstream s;
  s << "# Errata in the seed derivation\n\n"
    << "Generated " << now_utc() << " by `ominus report`. The reference implementation (lib/impl/reference.cpp) "
    << "transcribes eqs. 3-7; where the transcription disagreed with the oracle, the formula was re-derived, the "
    << "reference fixed, and the printed form kept as a mutant that the properties must reject. Every other "
    << "equation of the seed (1-49, each entry of N and Q, the intermediate derivatives of eqs. 11-49) was "
    << "re-derived symbolically and checked numerically, and holds; eq. 44 writes o_y where o'_y is meant (equal: "
    << "a diagonal entry), and eqs. 35-49 reuse x, y for the arguments of atan2, which is notation only.\n\n";
  for (const Erratum& e : errata()) {
    const props::Subject* mutant = props::find_mutant(e.mutant);
    s << "## Eq. " << e.equation << ", " << e.entry << "\n\n"
      << "| | |\n|---|---|\n"
      << "| printed | `" << e.printed << "` |\n"
      << "| correct | `" << e.correct << "` |\n"
      << "| J(-) entry | row " << e.row + 1 << ", column " << e.column + 1 << " |\n"
      << "| kept as mutant | `" << e.mutant << "` |\n\n"
      << "Derivation: " << e.derivation << "\n\n";
    for (const MutantRun& run : runs) {
      if (run.mutant != mutant) continue;
      s << "Property `" << run.property->name << "` (" << run.property->claim << "), seed " << seed << ": "
        << (run.outcome.passed ? "**did not reject it**"
                               : "rejected it after " + std::to_string(run.outcome.successes) +
                                     " passing cases. Shrunk counterexample:")
        << "\n\n";
      if (!run.outcome.passed) s << code_block(run.outcome.counterexample) << "\n";
    }
    std::vector<double> relative;
    double max_entry = 0, max_mismatch = 0;
    for (std::size_t i = 0; i < generic.poses.size(); ++i) {
      Jacobian J;
      mutant->inverse(generic.poses[i], &J);
      const double entry_error = J(e.row, e.column) - generic.truth[i].J_inv_t(e.row, e.column);
      relative.push_back(props::relative_frobenius_error(J, generic.truth[i].J_inv_t));
      max_entry = std::max(max_entry, std::abs(entry_error));
      const double predicted = e.predicted_difference(generic.poses[i]);
      max_mismatch = std::max(max_mismatch, std::abs(entry_error - predicted) / std::max(1.0, std::abs(predicted)));
    }
    s << "Size of the error over " << generic.poses.size() << " generic poses (the properties' generator, seed " << seed
      << "): the printed entry is off by up to " << sci(max_entry)
      << " in absolute terms; the whole J(-) is off by a Frobenius-relative " << sci(median(relative)) << " (median), "
      << sci(*std::max_element(relative.begin(), relative.end()))
      << " (max). The difference printed - correct is exactly 2 a_z x cos(phi) = 2 cos(theta) cos(psi) x cos(phi): "
      << "measured minus predicted stays below " << sci(max_mismatch) << " (relative).\n\n";
  }
  return s.str();
}

}  // namespace ominus::verify
