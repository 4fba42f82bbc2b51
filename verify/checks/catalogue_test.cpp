// Every property of the catalogue that applies, on every registered
// implementation: the same entry point a consumer's checks use.
#include <gtest/gtest.h>

#include "ominus/verify.hpp"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ominus::verify::register_property_tests(ominus::registry(), "Catalogue");
  return RUN_ALL_TESTS();
}
