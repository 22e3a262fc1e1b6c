#include "same_results.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "run_support.hpp"

namespace awj::system_test {

bool measured_by_clock(const std::string& name) {
  return name.ends_with("_s") || name.find("seconds") != std::string::npos || name == "coupling_overhead";
}

std::map<std::string, std::vector<std::string>> csv_text(const std::string& path) {
  std::stringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream head(line);
  for (std::string n; std::getline(head, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<std::string>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size() && std::getline(row, cell, ','); ++i) cols[names[i]].push_back(cell);
  }
  return cols;
}

std::vector<std::pair<std::string, std::string>> json_number_text(const std::string& path) {
  const std::string text = read_text(path);
  const std::regex entry("\"([A-Za-z0-9_]+)\"\\s*:\\s*(\\[[^\\]\\[{]*\\]|[-+0-9.eE]+)");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    if (!measured_by_clock((*it)[1].str())) out.emplace_back((*it)[1].str(), (*it)[2].str());
  }
  return out;
}

bool same_table(const std::string& reference, const std::string& other) {
  const auto a = csv_text(reference), b = csv_text(other);
  for (const auto& [name, cells] : a) {
    if (measured_by_clock(name)) continue;
    if (!b.count(name) || b.at(name) != cells) return false;
  }
  return !a.empty();
}

void expect_same_table(const std::string& reference, const std::string& other) {
  const auto a = csv_text(reference), b = csv_text(other);
  ASSERT_FALSE(a.empty()) << reference;
  for (const auto& [name, cells] : a) {
    if (measured_by_clock(name)) continue;
    ASSERT_TRUE(b.count(name)) << other << " has no column " << name;
    ASSERT_EQ(cells.size(), b.at(name).size()) << other << " column " << name;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ASSERT_EQ(cells[i], b.at(name)[i]) << other << " column " << name << ", row " << i;
    }
  }
}

void expect_same_history(const std::string& reference, const std::string& other) {
  const auto a = csv_text(reference);
  ASSERT_FALSE(a.empty()) << reference;
  ASSERT_GT(a.at("time").size(), 10u) << "too few windows to compare";
  EXPECT_NE(std::set<std::string>(a.at("force_z").begin(), a.at("force_z").end()).size(), 1u)
      << "no contact force: the comparison would not cover the coupling";
  expect_same_table(reference, other);
}

void expect_same_numbers(const std::string& reference, const std::string& other) {
  const auto a = json_number_text(reference), b = json_number_text(other);
  ASSERT_GT(a.size(), 5u) << reference;
  EXPECT_EQ(a, b) << reference << " and " << other;
}

}  // namespace awj::system_test
