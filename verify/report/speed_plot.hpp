// reports/speed.png: ns per pose with J of every implementation on 1 and 2
// threads (batch benchmarks), beside the scalar and vector floors, from the
// benchmark run of the same job.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "gate/bench_results.hpp"
#include "sweep/plot.hpp"

namespace ominus::verify {

PlotOutcome draw_speed_plot(const std::map<BenchKey, double>& throughput, const std::filesystem::path& png);

// Its gnuplot script, reading the rows from data_name beside png.
std::string speed_plot_script(const std::filesystem::path& png, const std::string& data_name);

}  // namespace ominus::verify
