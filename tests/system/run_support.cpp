#include "run_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace awj::system_test {

std::string source_path(const std::string& relative) { return std::string(AWJ_SOURCE_DIR) + "/" + relative; }

std::string fresh_out_dir(const std::string& name) {
  const std::string d = std::string(AWJ_TEST_OUT) + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

Result run(const std::string& command) {
  const std::string full = "AWJ_BIN_DIR='" + std::string(AWJ_BIN_DIR) + "' " + command + " 2>&1";
  FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

Result run_coupled(const std::string& case_file, const std::string& out, int port) {
  return run(source_path("run_coupled.sh") + " " + case_file + " --out " + out + " --bind tcp://127.0.0.1:" +
             std::to_string(port));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::map<std::string, std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream h(line);
  for (std::string n; std::getline(h, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string v;
    for (std::size_t i = 0; i < names.size() && std::getline(r, v, ','); ++i) cols[names[i]].push_back(std::stod(v));
  }
  return cols;
}

std::vector<double> json_numbers(const std::string& path, const std::string& key) {
  const std::string text = read_text(path);
  const std::regex re("\"" + key + "\"\\s*:\\s*(\\[[^\\]]*\\]|[-+0-9.eE]+)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) throw std::runtime_error("no \"" + key + "\" in " + path);
  std::string body = m[1].str();
  std::vector<double> out;
  const std::regex num("[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), num); it != std::sregex_iterator(); ++it) {
    out.push_back(std::stod(it->str()));
  }
  return out;
}

double json_number(const std::string& dir, const std::string& file, const std::string& key) {
  const auto v = json_numbers(dir + "/" + file, key);
  EXPECT_EQ(v.size(), 1u) << key << " in " << dir << "/" << file;
  return v.empty() ? NAN : v[0];
}

Hdf5Files check_hdf5_files(const std::string& dir) {
  Hdf5Files files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".h5") continue;
    ++files.count;
    const hid_t f = H5Fopen(e.path().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) files.unreadable.push_back(e.path().string());
    else H5Fclose(f);
  }
  return files;
}

Snapshot read_snapshot(const std::string& path, const std::vector<std::string>& fields) {
  Snapshot s;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open snapshot " + path);
  const hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &s.time);
  H5Aclose(a);
  auto read = [&](const std::string& name, std::vector<double>& out) {
    const hid_t d = H5Dopen(f, name.c_str(), H5P_DEFAULT);
    if (d < 0) throw std::runtime_error("snapshot " + path + " has no dataset " + name);
    const hid_t space = H5Dget_space(d);
    out.resize(H5Sget_simple_extent_npoints(space));
    if (!out.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Sclose(space);
    H5Dclose(d);
  };
  read("coordinates", s.xyz);
  for (const std::string& name : fields) read(name, s.field[name]);
  H5Fclose(f);
  return s;
}

std::vector<Snapshot> read_snapshots(const std::string& dir, const std::string& prefix,
                                     const std::vector<std::string>& fields) {
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename();
    if (name.rfind(prefix + "_0", 0) == 0 && e.path().extension() == ".h5") paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());  // zero-padded counters: name order is time order
  std::vector<Snapshot> out;
  for (const std::string& path : paths) out.push_back(read_snapshot(path, fields));
  return out;
}

double window_average(const std::vector<double>& time, const std::vector<double>& dt, const std::vector<double>& y,
                      double t0, double t1) {
  double sum = 0, span = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double a = std::max(time[i], t0), b = std::min(time[i] + dt[i], t1);
    if (b > a) {
      sum += y[i] * (b - a);
      span += b - a;
    }
  }
  if (span <= 0) throw std::runtime_error("no window in the averaging interval");
  return sum / span;
}

}  // namespace awj::system_test
