#pragma once
// Plots of a run's results folder through the gnuplot program: the channels users look at first,
// grouped into plots of one panel per quantity (see planPlots), with the run's events as markers
// in a lane of their own above the panels.
// gnuplot starts from an argument vector (render::runProgram), never through a shell; its script
// and data go through temporary files in the run folder that are removed afterwards.

#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace moonpool::render {

// Thrown when the results cannot be read, gnuplot cannot be started or fails (the message names
// the file or carries gnuplot's error output).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The columns of timeseries.csv.
struct TimeSeries {
  std::vector<std::string> names;           // channel names in file order (without "t")
  std::vector<double> t;                    // [s] one per row
  std::vector<std::vector<double>> values;  // values[channel][row] in the channel's unit; NaN for "nan"
};

// Read timeseries.csv; throws PlotError naming the file and line when it is missing or malformed.
TimeSeries readTimeSeries(const std::filesystem::path& csv_path);
// A run folder's time series: timeseries.h5 when the run wrote HDF5, else timeseries.csv;
// PlotError naming the file when neither can be read.
TimeSeries readRunTimeSeries(const std::filesystem::path& run_dir);

// One panel of a plot: one quantity in one unit against t. Consecutive specs with the same stem
// form one plot (one PNG): their panels one above the other on one time axis, under a lane of
// the run's events (one row per event type, a marker per event).
struct PlotSpec {
  std::string stem;                  // file name part, e.g. "jacket_motion"
  std::string title;                 // the plot's title, e.g. "jacket: motion"
  std::string y_label;               // the panel's quantity with the plotted unit, e.g. "heave z [m]"
  double scale = 1.0;                // plotted value = scale * channel value (rad -> deg: 180/pi)
  std::vector<std::size_t> columns;  // indices into TimeSeries::names, each varying over the run
  std::vector<std::string> colours;  // per column "#rrggbb": one colour per body, line or element in every plot
  std::vector<std::string> keys;     // per column, the legend entry (the body, line or element)
  std::vector<std::string> event_subjects;  // the lane shows the events of these subjects; empty: all events
};

// Plan the plots, in the order: per body its motion (surge, sway, heave, roll, pitch, yaw), crane
// tip and angles, tensions, contact forces and clearances, slamming and buoyancy, mooring, per
// mating its relative motion and contact force, lifting arms, docking cones, grippers, per bumper
// its force and compression, springs, sea fastenings, wave probes. A channel that stays constant
// (zero included) or has no finite sample is left out, and so is a panel left with no channel.
// units maps channel name -> unit.
std::vector<PlotSpec> planPlots(const TimeSeries& series,
                                const std::map<std::string, std::string>& units);

struct PlotsDef {
  int width = 1200;                  // [px] of each PNG
  int height = 480;                  // [px] of a PNG with one panel
  int panel_height = 200;            // [px] each further panel adds
  std::string program = "gnuplot";   // program name or path
  int max_event_labels = 12;         // event types beyond this many per plot share one lane row "other"

  // problems with this definition, each naming the field; empty when valid
  std::vector<std::string> validate() const;
};

struct PlotFile {
  std::filesystem::path path;  // the PNG, inside the run folder
  std::string title;
};

// Read the run's time series (readRunTimeSeries) and run_dir/summary.json (units, events) and write one PNG per
// planned plot (per stem) as run_dir/plot_NN_<stem>.png. Returns the written files in plan order (empty when
// nothing is worth plotting). Throws PlotError when the definition is invalid, a file cannot be
// read, or gnuplot is missing or fails.
std::vector<PlotFile> writePlots(const std::filesystem::path& run_dir, const PlotsDef& def = {});

}  // namespace moonpool::render
