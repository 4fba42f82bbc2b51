// The registry's arrays of structures (spans of Pose, PoseResult and
// Jacobian) through simd's kernels, seen as plain doubles: the kernels never
// touch an Eigen type, whose alignment depends on the instruction set a file
// is compiled for (lib/impl/simd.cpp, compiled for the baseline, makes these
// from the spans).  A vector of records at a time is moved into the kernel's
// rows and back by transposes in registers (simd_record_moves.hpp), one call
// for the whole span: a call per vector, and moves one double at a time,
// cost the spans a quarter of their time.
#pragma once

#include <cstddef>
#include <initializer_list>

#include "ominus/pose.hpp"

namespace ominus::detail::simd {

// Record i's results: the 8 doubles at result + kResultWords i, a
// PoseResult's layout (lib/impl/simd.cpp checks it): the pose, c', and a word
// whose low byte is the status and whose other bytes (a PoseResult's padding)
// are zero.  Written whole, so that a big batch can stream them to memory.
inline constexpr std::size_t kResultWords = 8;

// (-)t of pose i = t[6 i .. 6 i + 5]; J of it column-major at J + 36 i (null: none).
struct InverseRecords {
  const double* t;
  double* result;
  double* J;
};

// t1 (+) t2 of pair i, as InverseRecords; J1, J2 null when not wanted.
struct ComposeRecords {
  const double* t1;
  const double* t2;
  double* result;
  double* J1;
  double* J2;
};

// Above this many bytes of results and J in one call, they are written with
// non-temporal stores, past the caches: such a batch is written once and
// would only evict what its caller still uses, and a stream needs no read of
// the lines it writes (a cached store reads each line first).
inline constexpr std::size_t kStreamAboveBytes = std::size_t{8} << 20;

// Whether a batch of `count` records of `bytes` each is streamed into
// `destinations` (null ones ignored): past kStreamAboveBytes, and only where
// every destination is 16-byte aligned, as a stream needs (a PoseResult and
// a Jacobian are).  At the AVX2 and AVX-512 levels; the one-lane level
// writes through the caches.  (Defined in the baseline's simd_streams.cpp.)
bool streams_past_caches(std::size_t count, std::size_t bytes, std::initializer_list<const double*> destinations);

// Records 0 .. count-1 at the active level (simd_dispatch.cpp).
void inverse_records(const InverseRecords& records, std::size_t count);
void compose_records(const ComposeRecords& records, std::size_t count);

// The instantiations, one per level (each in a file compiled for its target).
void inverse_records_scalar(const InverseRecords& records, std::size_t count);
void inverse_records_avx2(const InverseRecords& records, std::size_t count);
void inverse_records_avx512(const InverseRecords& records, std::size_t count);
void compose_records_scalar(const ComposeRecords& records, std::size_t count);
void compose_records_avx2(const ComposeRecords& records, std::size_t count);
void compose_records_avx512(const ComposeRecords& records, std::size_t count);

}  // namespace ominus::detail::simd
