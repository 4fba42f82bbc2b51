// `ominus sweep`: every implementation walked toward gimbal lock on a log
// grid of the distance, from several families and directions of approach,
// each point compared with the oracle.  Writes DIR/sweep.csv (one row per
// point and implementation), DIR/sweep.md (a summary), and, when gnuplot is
// there, PNG plots of the worst error over the directions of each family.
//
// The grid variable is the distance 1 - |a_x| (= 1 - |sin theta|) of the lock
// approached, not c' = cos theta: it is what the accuracy tables of
// `ominus report` are keyed by (so a sweep's points fall in the same
// decades), and the quantity 1 - a_x^2 that the seed's closed form computes
// and loses.  1 - |a_x| ~ c'^2 / 2, so its decades are half decades of c'.
// Doubles reach 1 - |a_x| ~ 1e-33 (c' ~ 6e-17: fl(pi/2) is 6.1e-17 below
// pi/2), hence the default grid 1e-1 .. 1e-32.  The distances written are
// the oracle's exact ones for the double-precision poses, not the targets.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "ominus/implementation.hpp"

namespace ominus::verify {

struct SweepOptions {
  std::vector<std::string> implementations;  // registered names (or of also_known); empty: all registered
  // Implementations that may be named besides the registered ones (the tool's peers).
  std::vector<const Implementation*> also_known;
  std::vector<std::string> approaches;  // names of lock_approaches() (approaches.hpp); empty: all
  // The Euler-angle sequence of the poses (docs/design.md §12): its families
  // of approach, its oracle; the implementations that declare it (all of
  // them by default, an error for one named that does not).
  Sequence sequence = kXyz;
  double from = 1e-1;         // the grid of the approached distance 1 - |a_x|, from ..
  double to = 1e-32;          // .. to (either order)
  int points_per_decade = 2;  // of 1 - |a_x|: 4 a decade of c'
  std::filesystem::path directory = "sweep";
  bool progress = false;  // on stderr; also whenever stderr is a terminal
  bool plots = true;
  std::string gnuplot = "gnuplot";  // the program that draws the plots
  unsigned threads = 0;             // 0: one per hardware thread
};

// The CSV's columns, in order, and what each holds (for --help and the tests).
const std::vector<std::pair<std::string_view, std::string_view>>& sweep_columns();

// Runs the sweep; a summary on `out`, progress and errors on `errors`.
// 0 on success (a plot skipped for want of gnuplot is not an error), 2 for a
// bad option (unknown implementation or approach, empty grid) or an output
// file that cannot be written (the message names it).
int sweep(const SweepOptions& options, std::ostream& out, std::ostream& errors);

}  // namespace ominus::verify
