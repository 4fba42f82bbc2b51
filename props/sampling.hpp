// Deterministic samples from the properties' own generators, for reports:
// the same distribution the properties test, reproducible from a seed.
#pragma once

#include <rapidcheck.h>

#include <cstdint>
#include <vector>

namespace ominus::props {

template <class T>
std::vector<T> sample(const rc::Gen<T>& gen, std::size_t count, std::uint64_t seed) {
  rc::Random random(seed);
  std::vector<T> values;
  values.reserve(count);
  for (std::size_t i = 0; i < count; ++i) values.push_back(gen(random.split(), 100).value());
  return values;
}

}  // namespace ominus::props
