// Accuracy of implementations against the oracle, overall and per decade of
// the output's distance to gimbal lock, 1 - |a_x|.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ominus/oracle.hpp"
#include "subject.hpp"

namespace ominus::verify {

struct OracleSample {
  std::vector<Pose> poses;
  std::vector<oracle::Inverse> truth;
};

// `count` draws of the properties' generator of that name ("generic" or "any"), with the oracle's results.
OracleSample oracle_sample(const std::string& generator, std::size_t count, std::uint64_t seed);

struct Accuracy {
  int cases = 0;
  double max_rotation_ulps = 0;             // geodesic angle / u
  double max_translation_ulps = 0;          // |dp'| / (u |p|)
  double max_jacobian_block = 0;            // worst output block (translation rows, angle rows), relative
  double max_jacobian_frobenius = 0;        // |dJ|_F / |J|_F
  double max_jacobian_condition_units = 0;  // block error / (condition * u)
  double max_rotation_claim_ratio = 0;      // rotation error / claimed tolerance, inside the claimed domain
  double max_jacobian_claim_ratio = 0;      // block error / claimed tolerance, inside the claimed domain
  std::vector<double> jacobian_frobenius;   // all of them, for medians
  int non_finite = 0;                       // results with a non-finite pose or Jacobian entry
  int singular = 0;                         // of which flagged singular
};

// Keyed by decade: floor(log10(1 - |a_x|)), with everything >= 1e-1 under -1.
using AccuracyByDecade = std::map<int, Accuracy, std::greater<>>;

// The decade key of an output with that cos(theta'): floor(log10(1 - |a_x|)),
// -1 for everything >= 1e-1, -400 exactly at lock.
int decade_of(double cos_pitch);

// A decade key as a row label: "[1e-5, 1e-4)", ">= 1e-1", "0" (exactly at lock)
// (report/decade_table.hpp).
std::string decade_label(int decade);

Accuracy measure(const props::Subject& subject, const OracleSample& sample);
AccuracyByDecade measure_by_decade(const props::Subject& subject, const OracleSample& sample);

// Each subject's accuracy by decade, by name, in the subjects' order.
using AccuracyBySubject = std::vector<std::pair<std::string, AccuracyByDecade>>;
AccuracyBySubject measure_by_decade(const std::vector<props::Subject>& subjects, const OracleSample& sample);

// reports/accuracy.md: one table per measure, decades down, implementations across.
std::string accuracy_markdown(const AccuracyBySubject& measured, const OracleSample& sample, std::uint64_t seed);

}  // namespace ominus::verify
