#include "report/speed_plot.hpp"

#include <cmath>
#include <sstream>

#include "io/output_file.hpp"

namespace ominus::verify {

PlotOutcome draw_speed_plot(const std::map<BenchKey, double>& throughput, const std::filesystem::path& png) {
  // Rows: the floors, then each implementation's batch with J (its own layout for simd too).
  std::ostringstream data;
  data << "# label ns_per_pose_1_thread ns_per_pose_2_threads\n";
  int rows = 0;
  auto row = [&](const std::string& label, const std::string& name) {
    const double one = ns_per_item(throughput, name, 1), two = ns_per_item(throughput, name, 2);
    if (std::isnan(one) || std::isnan(two)) return;
    data << '"' << label << "\" " << one << ' ' << two << '\n';
    ++rows;
  };
  row("floor (scalar)", "floor/3_sincos_3_atan2");
  row("floor (vector)", "floor/3_sincos_3_atan2_vector");
  for (const auto& [key, items] : throughput)
    if (key.threads == 1 && key.name.starts_with("inverse/") && key.name.ends_with("/pose+J"))
      row(key.name.substr(8, key.name.size() - 8 - 7), key.name);
  row("simd (SoA rows)", "inverse_soa/simd/pose+J");
  if (rows == 0) return {false, "no batch benchmarks to plot"};

  const std::filesystem::path directory = png.has_parent_path() ? png.parent_path() : std::filesystem::path(".");
  const std::string data_name = png.stem().string() + ".dat";
  write_output_file(directory / data_name, data.str());
  return draw_script(speed_plot_script(png, data_name), png, "gnuplot");
}

std::string speed_plot_script(const std::filesystem::path& png, const std::string& data_name) {
  std::ostringstream script;
  script << "set terminal pngcairo size 1100,520 font 'Sans,10'\n"
         << "set output '" << png.filename().string() << "'\n"
         << "set title 'Time per pose with J, batches of 4096 generic poses (median of the repetitions)'\n"
         << "set ylabel 'ns per pose (log scale)'\nset logscale y\nset grid ytics\n"
         << "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.85 border -1\n"
         // The tick labels are implementation names: as written, not as enhanced text (ceres_jet_value's
         // underscores would be subscripts).
         << "set boxwidth 0.9\nset xtics rotate by -30 nomirror noenhanced\nset key top left\n"
         << "plot '" << data_name << "' using 2:xtic(1) title '1 thread' lc rgb '#1b9e77', "
         << "'' using 3 title '2 threads (wall time per pose)' lc rgb '#7570b3'\n";
  return script.str();
}

}  // namespace ominus::verify
