// When the SIMD kernels stream their results past the caches.  Out of line
// and in a file compiled for the baseline: the kernels of every level call
// it, and an inline copy compiled for AVX-512 could be the one the linker
// keeps.  Its own file, so that the tests of simd can link it alone.
#include <algorithm>
#include <cstdint>

#include "ominus/simd_records.hpp"

using namespace ominus::detail;  // lib's internals (lib/ominus/)

namespace ominus::detail::simd {

bool streams_past_caches(std::size_t count, std::size_t bytes, std::initializer_list<const double*> destinations) {
  const bool aligned = std::all_of(destinations.begin(), destinations.end(),
                                   [](const double* p) { return reinterpret_cast<std::uintptr_t>(p) % 16 == 0; });
  return aligned && count * bytes > kStreamAboveBytes;
}

}  // namespace ominus::detail::simd
