#pragma once
// What the system tests share: running the programs, reading what they wrote.
#include <map>
#include <string>
#include <vector>

namespace awj::system_test {

std::string source_path(const std::string& relative);
/// A fresh, empty output directory for one test.
std::string fresh_out_dir(const std::string& name);

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr together
};

/// Runs a shell command with AWJ_BIN_DIR set to the built programs.
Result run(const std::string& command);
/// ./run_coupled.sh CASE --out OUT --bind tcp://127.0.0.1:PORT
Result run_coupled(const std::string& case_file, const std::string& out, int port);

/// The columns of a CSV file written by HistoryTable.
std::map<std::string, std::vector<double>> read_csv(const std::string& path);
/// A number or an array of numbers under "key" in a summary JSON file.
std::vector<double> json_numbers(const std::string& path, const std::string& key);
/// The one number under "key" in dir/file; a test failure (and NaN) when
/// there is not exactly one.
double json_number(const std::string& dir, const std::string& file, const std::string& key);
std::string read_text(const std::string& path);

/// One snapshot file of a SnapshotSeries: its time, the point coordinates
/// (x, y, z interleaved) and the requested per-point fields.
struct Snapshot {
  double time = 0;
  std::vector<double> xyz;
  std::map<std::string, std::vector<double>> field;
};
Snapshot read_snapshot(const std::string& path, const std::vector<std::string>& fields);
/// The .h5 files in dir, and which of them HDF5 cannot open (a file a
/// killed process left half written).
struct Hdf5Files {
  int count = 0;
  std::vector<std::string> unreadable;
};
Hdf5Files check_hdf5_files(const std::string& dir);
/// Every <prefix>_NNNNNN.h5 in dir, in time order.
std::vector<Snapshot> read_snapshots(const std::string& dir, const std::string& prefix,
                                     const std::vector<std::string>& fields);

/// Time average of y over [t0, t1] for per-window rows (time = window start, dt = window).
double window_average(const std::vector<double>& time, const std::vector<double>& dt, const std::vector<double>& y,
                      double t0, double t1);

}  // namespace awj::system_test
