// The errors against the oracle of a peer in a sequence other than 'xyz':
// verify::measure compares rotations as 'xyz' angles (its oracle samples are
// in 'xyz'), so a peer whose angles are intrinsic 'ZYZ', say, is measured
// here, on poses of its own sequence, with the oracle and the rotation error
// in that sequence.  The peers in other sequences give the value only: the
// rotation and translation errors, the claim ratio, the non-finite results.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ominus/sequence.hpp"
#include "report/accuracy.hpp"
#include "subject.hpp"

namespace ominus::peer {

// `count` draws of the properties' generator of that name ("generic" or "any") in the sequence, with the oracle's
// results in it (for 'xyz', verify::oracle_sample's poses).
verify::OracleSample oracle_sample_in(Sequence sequence, const std::string& generator, std::size_t count,
                                      std::uint64_t seed);

// A sample of the sequence's core (extrinsic 'xyz' or 'zyz', core_of) moved to the sequence by the exact
// reduction D^-1 (lib/ominus/sequence_reduction.hpp): inputs, outputs and J, with the same c'.  Since
// (-)_s = D^-1 (-)_core D exactly (docs/design.md §12.5), the moved truths are the oracle's in the sequence,
// without evaluating the 113-bit oracle once more per sequence (about 5 s a sequence for 60000 poses).
verify::OracleSample moved_to(const verify::OracleSample& core_sample, Sequence sequence);

// The same poses with every input angle reduced to [-pi, pi], the oracle recomputed in the sequence.
verify::OracleSample with_reduced_angles(const verify::OracleSample& sample, Sequence sequence);

// In subject.sequence (for 'xyz', verify::measure and verify::measure_by_decade); value only outside 'xyz'.
verify::Accuracy measure_in_sequence(const props::Subject& subject, const verify::OracleSample& sample);
verify::AccuracyByDecade measure_by_decade_in_sequence(const props::Subject& subject,
                                                       const verify::OracleSample& sample);

}  // namespace ominus::peer
