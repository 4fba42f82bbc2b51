// ominus::verify: ominus's property catalogue on your own implementation,
// inside your own GoogleTest suite (or through ominus_add_checks, which
// generates this main for you):
//
//   #include <gtest/gtest.h>
//   #include <ominus/verify.hpp>
//   extern const ominus::Implementation my_inverse;  // e.g. ominus::adapt<...>(...)
//
//   int main(int argc, char** argv) {
//     testing::InitGoogleTest(&argc, argv);
//     ominus::register_implementation(my_inverse);
//     ominus::verify::register_property_tests({&my_inverse});
//     return RUN_ALL_TESTS();
//   }
//
// Each property that applies to the implementation becomes one test named
// <suite>.<property>__<implementation>.  A failure prints the property's
// claim, RapidCheck's shrunk counterexample and the RC_PARAMS reproduce
// string that replays it.  RC_PARAMS (e.g. "seed=1 max_success=1000") sets
// the seed and the number of cases.
#pragma once

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::verify {

// Registers the tests with GoogleTest; call it after InitGoogleTest and
// before RUN_ALL_TESTS.  Returns the names of the tests registered.
std::vector<std::string> register_property_tests(std::initializer_list<const Implementation*> implementations,
                                                 std::string_view suite = "ominus");
std::vector<std::string> register_property_tests(std::span<const Implementation* const> implementations,
                                                 std::string_view suite = "ominus");

}  // namespace ominus::verify
