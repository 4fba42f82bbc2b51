// `ominus sweep`: every implementation walked toward gimbal lock (verify/sweep/sweep.hpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "subcommands/sequence_option.hpp"
#include "subcommands/subcommands.hpp"
#include "sweep/approaches.hpp"
#include "sweep/sweep.hpp"

namespace ominus::cli {

void add_sweep_subcommand(CLI::App& app, std::span<const Implementation* const> sweepable) {
  std::string description =
      "Walk every implementation toward gimbal lock on a log grid of the distance 1 - |a_x| (= 1 - |sin theta| of\n"
      "  the pitch that tends to +-pi/2), from several families and directions of approach, both poles, each\n"
      "  point against the oracle.  Writes DIR/sweep.csv, DIR/sweep.md and (with gnuplot) DIR/sweep-jacobian.png,\n"
      "  sweep-norm.png, sweep-rotation.png.  Approaches:\n";
  for (const verify::Approach& a : verify::lock_approaches())
    description += "    " + std::string(a.info.name) + ": " + std::string(a.info.description) + "\n";
  description += "  In a proper-Euler sequence (--sequence zyz, ZXZ, ...) the families are those of a2 -> 0 and pi:\n";
  for (const verify::Approach& a : verify::lock_approaches(kZyz))
    description += "    " + std::string(a.info.name) + ": " + std::string(a.info.description) + "\n";
  description += "  Columns of sweep.csv:\n";
  for (const auto& [name, what] : verify::sweep_columns())
    if (!what.empty()) description += "    " + std::string(name) + ": " + std::string(what) + "\n";
  auto* command = app.add_subcommand("sweep", description);
  auto options = std::make_shared<verify::SweepOptions>();
  options->also_known.assign(sweepable.begin(), sweepable.end());
  command
      ->add_option("--impl", options->implementations,
                   "Implementations (repeat, or a comma list; default: all registered; `peers`: every peer, "
                   "where built)")
      ->delimiter(',');
  command->add_option("--approach", options->approaches, "Families of approach (repeat, or a comma list; default: all)")
      ->delimiter(',');
  command->add_option("--from", options->from, "Grid start, a distance 1 - |a_x|")->capture_default_str();
  command->add_option("--to", options->to, "Grid end (doubles reach about 1e-33)")->capture_default_str();
  command->add_option("--points-per-decade", options->points_per_decade, "Grid points per decade of 1 - |a_x|")
      ->capture_default_str();
  command->add_option("--out", options->directory, "Directory for sweep.csv, sweep.md and the plots")
      ->capture_default_str();
  command->add_flag("--progress", options->progress, "Show progress on stderr (the default on a terminal)");
  command->add_flag("!--no-plots", options->plots, "Write the CSV only");
  command->add_option("--gnuplot", options->gnuplot, "The gnuplot program")->capture_default_str();
  command->add_option("--threads", options->threads, "Worker threads (0: one per hardware thread)")
      ->capture_default_str();
  auto sequence = std::make_shared<std::string>("xyz");
  command
      ->add_option("--sequence", *sequence,
                   "Euler-angle sequence of the poses (default xyz); the implementations that declare it")
      ->check(sequence_name_error)
      ->capture_default_str();
  command->callback([options, sequence] {
    options->sequence = *parse_sequence(*sequence);
    throw CLI::RuntimeError(verify::sweep(*options, std::cout, std::cerr));
  });
}

}  // namespace ominus::cli
