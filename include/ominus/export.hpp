// OMINUS_API marks what libominus.so and libominus_oracle.so export: the
// libraries are built with hidden visibility (lib/CMakeLists.txt), so that
// everything else, the internals of lib/ and the instances of Eigen's and
// the standard library's templates among them, stays inside them.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define OMINUS_API __attribute__((visibility("default")))
#else
#define OMINUS_API
#endif
