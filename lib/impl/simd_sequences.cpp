// simd's rows in every Euler-angle sequence: the exact reduction D of
// sequence_reduction.hpp around the core's kernel, 'xyz' for Tait-Bryan
// sequences and 'zyz' for proper Euler ones.  D moves entries and flips
// signs, so the core sees the sequence's rows through permuted pointers; the
// rows whose sign flips are negated into a buffer on the way in and in place
// on the way out, a chunk of poses at a time (in L1), with negated_angle's
// canonical -pi -> pi and -0 -> +0, as ominus::inverse(t, sequence) and
// ominus::compose(t1, t2, sequence) do for one pose: bit for bit the same.
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "ominus/sequence_reduction.hpp"
#include "ominus/simd.hpp"
#include "ominus/simd_proper_rows.hpp"

namespace ominus::simd {
namespace {

using ::ominus::detail::SequenceReduction;

// Poses per pass: the negated rows and the outputs of one chunk stay in L1.
constexpr std::size_t kChunk = 256;

::ominus::detail::SequenceReduction reduction_checked(Sequence sequence, const char* function) {
  if (!sequence.valid()) throw std::invalid_argument(std::string(function) + ": not an Euler-angle sequence");
  return ::ominus::detail::reduction_of(sequence);
}

std::size_t slot(const SequenceReduction& r, std::size_t component) {
  return static_cast<std::size_t>(::ominus::detail::slot_of(r, static_cast<int>(component)));
}
bool flips(const SequenceReduction& r, std::size_t component) {
  return ::ominus::detail::sign_of(r, static_cast<int>(component)) < 0;
}

// D is the identity for the cores themselves.
bool is_identity(const SequenceReduction& r) {
  for (std::size_t c = 0; c < 6; ++c)
    if (slot(r, c) != c || flips(r, c)) return false;
  return true;
}

// The passes over the rows D negates.  (Not target_clones: an ifunc's
// resolver runs while the library is relocated, before ThreadSanitizer's
// runtime is up, and crashes an instrumented build.)
void negate_entries(const double* in, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = -in[i];
}

void negate_angles(const double* in, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = ::ominus::detail::negated_angle(in[i]);
}

// -x of a translation, negated_angle of an angle, for n entries.
void negate(std::size_t component, const double* in, double* out, std::size_t n) {
  if (component < 3)
    negate_entries(in, out, n);
  else
    negate_angles(in, out, n);
}

template <class Row>
Row* offset(Row* row, std::size_t start) {
  return row != nullptr ? row + start : nullptr;
}

// The core's rows of poses start .. start+n-1 from the sequence's: input row
// c is the sequence's row slot(c), negated into buffer[c] where D flips it.
void core_inputs(const SequenceReduction& r, const std::array<const double*, 6>& t, std::size_t start, std::size_t n,
                 double (&buffer)[6][kChunk], std::array<const double*, 6>& core) {
  for (std::size_t c = 0; c < 6; ++c) {
    const double* in = t[slot(r, c)] + start;
    if (flips(r, c)) negate(c, in, buffer[c], n);
    core[c] = flips(r, c) ? buffer[c] : in;
  }
}

void core_outputs(const SequenceReduction& r, const std::array<double*, 6>& pose, std::size_t start,
                  std::array<double*, 6>& core) {
  for (std::size_t c = 0; c < 6; ++c) core[c] = pose[slot(r, c)] + start;
}

// J_core (r, c) is J_s (slot(r), slot(c)), negated where exactly one of them flips.
void core_jacobian(const SequenceReduction& r, const std::array<double*, 36>& J, std::size_t start,
                   std::array<double*, 36>& core) {
  for (std::size_t row = 0; row < 6; ++row)
    for (std::size_t column = 0; column < 6; ++column)
      core[6 * row + column] = offset(J[6 * slot(r, row) + slot(r, column)], start);
}

void from_core_in_place(const SequenceReduction& r, const std::array<double*, 6>& core, std::size_t n) {
  for (std::size_t c = 0; c < 6; ++c)
    if (flips(r, c)) negate(c, core[c], core[c], n);
}

void jacobian_from_core_in_place(const SequenceReduction& r, const std::array<double*, 36>& core, std::size_t n) {
  for (std::size_t row = 0; row < 6; ++row)
    for (std::size_t column = 0; column < 6; ++column) {
      double* entries = core[6 * row + column];
      if (entries == nullptr || flips(r, row) == flips(r, column)) continue;
      negate_entries(entries, entries, n);
    }
}

using InverseKernel = void (*)(const InverseRows& rows, std::size_t count);
using ComposeKernel = void (*)(const ComposeRows& rows, std::size_t count);

void inverse_through(const SequenceReduction& r, InverseKernel kernel, const InverseRows& rows, std::size_t count) {
  if (is_identity(r)) return kernel(rows, count);
  alignas(64) double buffer[6][kChunk];
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t n = std::min(kChunk, count - start);
    InverseRows core{};
    core_inputs(r, rows.t, start, n, buffer, core.t);
    core_outputs(r, rows.pose, start, core.pose);
    core.cos_pitch = rows.cos_pitch + start;
    core.status = rows.status + start;
    core_jacobian(r, rows.J, start, core.J);
    kernel(core, n);
    from_core_in_place(r, core.pose, n);
    jacobian_from_core_in_place(r, core.J, n);
  }
}

void compose_through(const SequenceReduction& r, ComposeKernel kernel, const ComposeRows& rows, std::size_t count) {
  if (is_identity(r)) return kernel(rows, count);
  alignas(64) double buffer1[6][kChunk], buffer2[6][kChunk];
  for (std::size_t start = 0; start < count; start += kChunk) {
    const std::size_t n = std::min(kChunk, count - start);
    ComposeRows core{};
    core_inputs(r, rows.t1, start, n, buffer1, core.t1);
    core_inputs(r, rows.t2, start, n, buffer2, core.t2);
    core_outputs(r, rows.pose, start, core.pose);
    core.cos_pitch = rows.cos_pitch + start;
    core.status = rows.status + start;
    core_jacobian(r, rows.J1, start, core.J1);
    core_jacobian(r, rows.J2, start, core.J2);
    kernel(core, n);
    from_core_in_place(r, core.pose, n);
    jacobian_from_core_in_place(r, core.J1, n);
    jacobian_from_core_in_place(r, core.J2, n);
  }
}

}  // namespace

void inverse_rows(const InverseRows& rows, std::size_t count, Sequence sequence) {
  if (sequence == kXyz) return inverse_rows(rows, count);
  const SequenceReduction r = reduction_checked(sequence, "ominus::simd::inverse_rows");
  const InverseKernel xyz = inverse_rows;
  inverse_through(r, r.proper ? ::ominus::detail::simd::proper_inverse_rows : xyz, rows, count);
}

void compose_rows(const ComposeRows& rows, std::size_t count, Sequence sequence) {
  if (sequence == kXyz) return compose_rows(rows, count);
  const SequenceReduction r = reduction_checked(sequence, "ominus::simd::compose_rows");
  const ComposeKernel xyz = compose_rows;
  compose_through(r, r.proper ? ::ominus::detail::simd::proper_compose_rows : xyz, rows, count);
}

}  // namespace ominus::simd
