#include "csv_table.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace trot::tools {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  return out;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(path + ":1: no column " + name);
  return static_cast<int>(it - header.begin());
}

double CsvTable::number(std::size_t row, int col) const {
  const std::string& s = rows[row][static_cast<std::size_t>(col)];
  try {
    return std::stod(s);
  } catch (const std::exception&) {
    throw std::runtime_error(path + ":" + std::to_string(row + 2) + ": " + header[static_cast<std::size_t>(col)] +
                             " is not a number: '" + s + "'");
  }
}

CsvTable readCsvTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  CsvTable t{path, {}, {}};
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty file");
  t.header = split(line);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    t.rows.push_back(split(line));
    if (t.rows.back().size() != t.header.size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + std::to_string(t.rows.back().size()) +
                               " fields, the header has " + std::to_string(t.header.size()));
  }
  return t;
}

}  // namespace trot::tools
