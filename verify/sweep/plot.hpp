// Log-log line plots as PNG, drawn by gnuplot: a figure of one or more panels,
// each a set of curves read from a data file.  The gnuplot script is written
// next to the PNG (so a plot can be redrawn or restyled by hand), then gnuplot
// runs on it; what gnuplot prints is handed back to the caller, never left
// beside the results.  gnuplot is optional: without it the caller keeps its
// data and says the plots were skipped.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace ominus::verify {

struct Curve {
  std::string title;   // the legend entry
  int data_index = 0;  // gnuplot `index` in the figure's data file (blocks separated by two blank lines)
  int x_column = 1;    // 1-based columns of that block
  int y_column = 2;
  std::string style;  // gnuplot style, e.g. "lines lw 2 lc rgb '#1b9e77'" or series_style(i, 1.5)
};

// The style of the i-th series of a plot, drawn with lines and points: a
// colour and a point type that no other index of the same plot shares (the
// colour cycles through a palette, the point type through as many shapes,
// coprime, so that the pair repeats only after their product; the dash type
// steps on after that).
std::string series_style(std::size_t i, double line_width);

struct Panel {
  std::string title;
  std::vector<Curve> curves;
};

struct Figure {
  std::string title;
  std::string x_label, y_label;
  std::filesystem::path data_file;  // every curve reads from it (a name relative to the PNG's directory)
  std::vector<Panel> panels;        // laid out `columns` wide, row by row
  int columns = 2;
  double x_left = 0, x_right = 0;  // the x range, left to right (x_left > x_right draws toward 0 to the right)
  double y_min = 0;                // the bottom of every panel's y range (0: gnuplot's choice)
  // When set, a top axis labelled with c' = cos(theta') for an x that is 1 - |a_x| (c' = sqrt(x (2 - x))).
  bool cos_pitch_top_axis = false;
};

// The gnuplot script that draws `figure` into `png` (pngcairo terminal).
std::string gnuplot_script(const Figure& figure, const std::filesystem::path& png);

struct PlotOutcome {
  bool drawn = false;
  std::string message;  // why not, when not drawn
  std::string warnings =
      {};  // what gnuplot printed (its warnings), for the caller's stderr; empty when it said nothing
};

// Writes the script as PNG-name.gp next to `png` (through the checked
// writer: OutputError when it cannot) and runs `gnuplot_program` on it, in
// the PNG's directory.
PlotOutcome draw(const Figure& figure, const std::filesystem::path& png, const std::string& gnuplot_program);

// The same for a script of the caller's (any other kind of plot).
PlotOutcome draw_script(const std::string& script, const std::filesystem::path& png,
                        const std::string& gnuplot_program);

}  // namespace ominus::verify
