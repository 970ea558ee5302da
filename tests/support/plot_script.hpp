// Reading the data blocks of a gnuplot script ("$name << EOD ... EOD"), for the plot tests.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace sailcone::test {

/// The lines of a data block as written (blank lines kept).
inline std::vector<std::string> block_lines(const std::string& script, const std::string& name) {
  const auto at = script.find("$" + name + " << EOD\n");
  EXPECT_NE(at, std::string::npos) << "no data block $" << name;
  std::vector<std::string> out;
  if (at == std::string::npos) return out;
  std::istringstream in(script.substr(at + name.size() + 9));
  std::string line;
  while (std::getline(in, line) && line != "EOD") out.push_back(line);
  return out;
}

/// The numbers of each non-blank line of a data block.
inline std::vector<std::vector<double>> block_rows(const std::string& script, const std::string& name) {
  std::vector<std::vector<double>> rows;
  for (const std::string& line : block_lines(script, name)) {
    if (line.empty()) continue;
    std::istringstream l(line);
    std::vector<double> row;
    double v;
    while (l >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sailcone::test
