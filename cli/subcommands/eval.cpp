// `ominus eval`: poses as CSV in, results as CSV out (verify/io/eval.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "io/eval.hpp"
#include "subcommands/sequence_option.hpp"
#include "subcommands/subcommands.hpp"

namespace ominus::cli {

void add_eval_subcommand(CLI::App& app) {
  auto* command = app.add_subcommand(
      "eval",
      "Read poses as CSV on stdin, write results as CSV on stdout.\n"
      "inverse: input columns x,y,z,psi,theta,phi; output adds x_inv..phi_inv, J11..J66 (with --jacobian),\n"
      "  status, cos_pitch.  compose: input x1..phi1,x2..phi2; output adds x3..phi3, J1_11..J1_66,\n"
      "  J2_11..J2_66, status.  Other input columns are passed through first.  Numbers have 17\n"
      "  significant digits; status is ok, singular (the Jacobian does not exist) or invalid_input.\n"
      "  A bad line is reported on stderr with its number; the other lines are still processed and\n"
      "  the exit status is 1.");
  auto options = std::make_shared<verify::EvalOptions>();
  auto operation = std::make_shared<std::string>("inverse");
  command
      ->add_option("--impl", options->implementation,
                   "Implementation (see `ominus list`), or `oracle` for the 113-bit reference values")
      ->required();
  command->add_option("--op", *operation, "Operation")
      ->check(CLI::IsMember({"inverse", "compose"}))
      ->capture_default_str();
  command->add_flag("--jacobian", options->jacobian, "inverse: also write the Jacobian J11..J66, row-major");
  auto sequence = std::make_shared<std::string>("xyz");
  command
      ->add_option("--sequence", *sequence,
                   "Euler-angle sequence of the poses: scipy's name (xyz extrinsic, ZYX intrinsic, zyz, ...) or\n"
                   "  transforms3d's (sxyz, rzyx, ...).  Angle columns a1,a2,a3 (psi,theta,phi for xyz); other than\n"
                   "  xyz, --impl analytic and oracle")
      ->check(sequence_name_error)
      ->capture_default_str();
  command->callback([options, operation, sequence] {
    options->operation = *operation == "compose" ? verify::Operation::compose : verify::Operation::inverse;
    options->sequence = *parse_sequence(*sequence);
    throw CLI::RuntimeError(verify::eval(std::cin, std::cout, std::cerr, *options));
  });
}

}  // namespace ominus::cli
