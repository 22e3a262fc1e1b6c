#pragma once
// Two runs of one case that must agree bit for bit (one host against three,
// an uninterrupted run against one killed and restarted): their files
// compared as written, every number to the last of its 17 digits, except
// what a clock measured.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace awj::system_test {

/// A history column or summary key whose value is a wall-clock measurement.
bool measured_by_clock(const std::string& name);
/// The cells of a CSV file as written, column by column.
std::map<std::string, std::vector<std::string>> csv_text(const std::string& path);
/// Every number of a summary JSON as written, after its key, in file order,
/// without those measured by a clock.
std::vector<std::pair<std::string, std::string>> json_number_text(const std::string& path);

/// The coupler's history: every column but the clock's, cell for cell; it
/// must hold more than 10 windows and a contact force that changes.
void expect_same_history(const std::string& reference, const std::string& other);
/// Whether two history CSVs agree in every column but the clock's, cell for cell.
bool same_table(const std::string& reference, const std::string& other);
/// Any history CSV: every column but the clock's, cell for cell.
void expect_same_table(const std::string& reference, const std::string& other);
/// A summary JSON: every number but the clock's.
void expect_same_numbers(const std::string& reference, const std::string& other);

}  // namespace awj::system_test
