// The proper-Euler core's rows at the active level (simd_dispatch.cpp), for
// the sequences' entries (simd_sequences.cpp); the kernels themselves are in
// simd_proper_kernel.hpp.
#pragma once

#include <cstddef>

#include "ominus/simd.hpp"

namespace ominus::detail::simd {

void proper_inverse_rows(const ::ominus::simd::InverseRows& rows, std::size_t count);
void proper_compose_rows(const ::ominus::simd::ComposeRows& rows, std::size_t count);

}  // namespace ominus::detail::simd
